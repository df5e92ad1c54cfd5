"""The map server's logic, ROS-free: which floor, which restriction, what grid and markers.

The ``osmag_map_server`` node only turns this into nav_msgs/OccupancyGrid and
visualization_msgs/MarkerArray. A restriction frees the chosen areas and opens the chosen
passages (the paper's restricted map); a reset returns to the full map.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

from .occupancy_grid import LevelRaster, OccupancyGrid
from ..map.elevation import DEFAULT_FLOOR_HEIGHT, elevation
from ..map.osmag_map import OsmAgMap


class PassageState(Enum):
    """How a passage is drawn in rviz."""

    OPEN = "open"
    CHOSEN = "chosen"
    CLOSED = "closed"
    INFEASIBLE = "infeasible"


COLOURS: Dict[str, Tuple[float, float, float, float]] = {
    PassageState.OPEN.value: (0.2, 0.8, 0.2, 1.0),
    PassageState.CHOSEN.value: (0.1, 0.4, 1.0, 1.0),
    PassageState.CLOSED.value: (0.9, 0.1, 0.1, 1.0),
    PassageState.INFEASIBLE.value: (1.0, 0.6, 0.0, 1.0),
    "area": (0.6, 0.6, 0.6, 0.8),
    "area_chosen": (0.3, 0.6, 1.0, 1.0),
    "label": (1.0, 1.0, 1.0, 0.9),
    "robot": (1.0, 0.0, 1.0, 1.0),              # magenta: no route, area or passage has it
    "robot_heading": (1.0, 0.0, 1.0, 0.55),
}

LABEL_MIN_HEIGHT = 0.5     # m: area labels never smaller (a small room's may overflow)
LABEL_MAX_HEIGHT = 1.5     # m: nor larger (a wide hall's)
LABEL_CHAR_WIDTH = 0.48    # m of rviz text width per character and m of height (measured)
ROBOT_MARKER_SIZE = 2.5    # m: length of the robot's heading pointer


@dataclass(frozen=True)
class MarkerSpec:
    """One rviz marker, independent of visualization_msgs."""

    ns: str
    id: int
    kind: str                          # "line_strip", "line_list", "triangle_list", "text"
    points: Tuple[Tuple[float, float], ...]
    colour: Tuple[float, float, float, float]
    z: float = 0.0
    text: str = ""
    width: float = 0.05


@dataclass(frozen=True)
class Restriction:
    areas: frozenset
    passages: frozenset


class MapServerCore:
    """One osmAG map served floor by floor, full or restricted to a route."""

    def __init__(self, osm_map: OsmAgMap, level: Optional[str] = None,
                 resolution: float = 0.05, floor_height: float = DEFAULT_FLOOR_HEIGHT,
                 closed: Sequence[str] = (), label_height: float = 0.0) -> None:
        self.map, self.resolution, self.floor_height = osm_map, resolution, floor_height
        if not math.isfinite(label_height) or label_height < 0.0:
            raise ValueError(f"label_height {label_height!r}: a height in m, or 0 for one "
                             f"from each area's size")
        self.label_height = float(label_height)
        self.level = self._check_level(level if level is not None else osm_map.levels[0])
        self.restriction: Optional[Restriction] = None
        self.closed = frozenset(osm_map.resolve_passage(p) for p in closed)
        self.infeasible: frozenset = frozenset()
        self._rasters: Dict[str, LevelRaster] = {}
        self._grid: Optional[OccupancyGrid] = None

    def _check_level(self, level: str) -> str:
        level = str(level)
        if level not in self.map.levels:
            raise ValueError(f"no level {level!r} in the map (levels {self.map.levels})")
        return level

    def elevation(self, level: Optional[str] = None) -> float:
        """Height of a floor, published as the map origin's z so floors stay apart."""
        return elevation(self.level if level is None else level, self.floor_height)

    def set_level(self, level: str) -> bool:
        """Serve another floor; True when it changed."""
        level = self._check_level(level)
        if level == self.level:
            return False
        self.level, self._grid = level, None
        return True

    def restrict(self, areas: Iterable[str], passages: Iterable[str] = (),
                 infeasible: Iterable[str] = ()) -> Restriction:
        """Only ``areas`` free and ``passages`` open (empty: those joining two areas).

        Names resolve as everywhere (name, name@level, way id, room number); an unknown
        name raises UnknownNameError and leaves the served map as it was.
        """
        area_ids = frozenset(self.map.resolve_area(a) for a in areas)
        if not area_ids:
            raise ValueError("a restriction needs at least one area")
        pids = [self.map.resolve_passage(p) for p in passages]
        if not pids:
            pids = [p.id for p in self.map.passages.values()
                    if p.from_area in area_ids and p.to_area in area_ids]
        bad = frozenset(self.map.resolve_passage(p) for p in infeasible)
        self.restriction = Restriction(area_ids, frozenset(pids))
        self.infeasible, self._grid = bad, None
        return self.restriction

    def reset(self) -> None:
        """Back to the full map: every area free, every passage open."""
        self.restriction, self.infeasible, self._grid = None, frozenset(), None

    def raster(self, level: str) -> LevelRaster:
        if level not in self._rasters:
            self._rasters[level] = LevelRaster(self.map, level, self.resolution)
        return self._rasters[level]

    def grid(self) -> OccupancyGrid:
        """The grid of the current floor under the current restriction (cached)."""
        if self._grid is None:
            raster = self.raster(self.level)
            if self.restriction is None:
                self._grid = raster.grid()
            else:
                self._grid = raster.grid(self.restriction.areas, self.restriction.passages)
        return self._grid

    def passage_state(self, pid: str) -> PassageState:
        if pid in self.infeasible:
            return PassageState.INFEASIBLE
        if pid in self.closed:
            return PassageState.CLOSED
        if self.restriction is not None and pid in self.restriction.passages:
            return PassageState.CHOSEN
        return PassageState.OPEN

    def markers(self) -> List[MarkerSpec]:
        """Area outlines, passages coloured by state and area labels of this floor."""
        z = self.elevation()
        out: List[MarkerSpec] = []
        chosen = self.restriction.areas if self.restriction else frozenset()
        for i, aid in enumerate(self.map.leaves_on_level(self.level)):
            area = self.map.areas[aid]
            ring = tuple((float(x), float(y)) for x, y in area.polygon.exterior.coords)
            colour = COLOURS["area_chosen" if aid in chosen else "area"]
            out.append(MarkerSpec("areas", i, "line_strip", ring, colour, z))
            cx, cy = area.anchor()
            text = self.map.display(aid)
            x0, y0, x1, y1 = area.polygon.bounds
            height = self.label_height or label_height(text, x1 - x0, y1 - y0)
            out.append(MarkerSpec("labels", i, "text", ((cx, cy),), COLOURS["label"],
                                  z + 0.5, text=text, width=height))
        for i, p in enumerate(sorted(self.map.passages.values(), key=lambda p: p.id)):
            if self.level not in (p.from_level, p.to_level):
                continue
            state = self.passage_state(p.id)
            out.append(MarkerSpec(f"passages/{state.value}", i, "line_list",
                                  (p.a, p.b), COLOURS[state.value], z + 0.05,
                                  width=0.15))
        return out


def label_height(text: str, width: float, depth: float) -> float:
    """Text height (m) of an area's label: as large as fits the area's bounding box
    (``width`` x ``depth`` m, the text across at most 90 % of its width and 40 % of its
    depth), within LABEL_MIN_HEIGHT..LABEL_MAX_HEIGHT."""
    fit = min(0.9 * width / (LABEL_CHAR_WIDTH * max(len(text), 1)), 0.4 * depth)
    return max(LABEL_MIN_HEIGHT, min(LABEL_MAX_HEIGHT, fit))


def _disc(radius: float, sides: int = 24) -> Tuple[Tuple[float, float], ...]:
    """A disc as a triangle fan around (0, 0), three points per triangle."""
    ring = [(radius * math.cos(2 * math.pi * k / sides),
             radius * math.sin(2 * math.pi * k / sides)) for k in range(sides + 1)]
    return tuple(p for k in range(sides) for p in ((0.0, 0.0), ring[k], ring[k + 1]))


def robot_markers(radius: float, z: float = 0.0, size: float = ROBOT_MARKER_SIZE
                  ) -> List[MarkerSpec]:
    """The robot for rviz, in its own frame (``base_link``: x ahead): its footprint, a
    filled disc of ``radius``, and over it a translucent pointer ``size`` m long whose
    tip shows the heading, large enough to find the robot in a view of the whole floor
    (``size`` 0: the footprint only). Magenta, a colour no other marker uses."""
    if not (math.isfinite(radius) and radius > 0.0):
        raise ValueError(f"robot radius {radius!r}: a positive number of m")
    if not (math.isfinite(size) and size >= 0.0):
        raise ValueError(f"robot marker size {size!r}: a number of m, 0 or more")
    out = [MarkerSpec("robot", 0, "triangle_list", _disc(radius), COLOURS["robot"], z + 0.02)]
    if size > 0.0:
        length = max(size, 3.0 * radius)
        tip, notch = (0.6 * length, 0.0), (-0.15 * length, 0.0)
        left, right = (-0.4 * length, 0.4 * length), (-0.4 * length, -0.4 * length)
        out.append(MarkerSpec("robot", 1, "triangle_list", (tip, left, notch, tip, notch, right),
                              COLOURS["robot_heading"], z))
    return out


def route_markers(osm_map: OsmAgMap, level: str, route_areas: Iterable[str],
                  avoid: Iterable[str] = (), soft: Iterable[str] = (),
                  infeasible: Iterable[str] = (), floor_height: float = DEFAULT_FLOOR_HEIGHT
                  ) -> List[MarkerSpec]:
    """The copilot's view for rviz: route areas, avoided and soft areas, failed doors."""
    z = elevation(level, floor_height) + 0.1
    out: List[MarkerSpec] = []
    groups = (("route", route_areas, COLOURS[PassageState.CHOSEN.value]),
              ("avoid", avoid, COLOURS[PassageState.CLOSED.value]),
              ("soft", soft, COLOURS[PassageState.INFEASIBLE.value]))
    for ns, ids, colour in groups:
        for i, aid in enumerate(sorted(set(ids))):
            area = osm_map.areas.get(aid)
            if area is None or level not in osm_map.levels_of(aid):
                continue
            ring = tuple((float(x), float(y)) for x, y in area.polygon.exterior.coords)
            out.append(MarkerSpec(ns, i, "line_strip", ring, colour, z, width=0.12))
    for i, pid in enumerate(sorted(set(infeasible))):
        p = osm_map.passages.get(pid)
        if p is not None and level in (p.from_level, p.to_level):
            out.append(MarkerSpec("infeasible", i, "line_list", (p.a, p.b),
                                  COLOURS[PassageState.CLOSED.value], z, width=0.3))
    return out
