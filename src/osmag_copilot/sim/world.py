"""The simulated world: an osmAG map, a world file and the true occupancy they imply.

The true world is the building with every passage open except the closed ones, plus the
world file's boxes. Per floor it is kept as a solid mask and its Euclidean distance
transform (metres), which serves both collision checks and LiDAR ray casting.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Tuple

import jsonschema
import numpy as np
import yaml
from shapely.geometry import Point
from shapely.ops import polylabel
from skimage.draw import polygon as draw_polygon

from ..errors import OsmAgError, UnknownNameError, WorldError
from ..map.area import AreaType, VerticalKind
from ..map.osmag_map import OsmAgMap, level_value
from ..planning.d_ij import ROBOT_CLEARANCE
from ..planning.occupancy_grid import FREE, LevelRaster
from .clearance import clearance as clearance_map

CLEARANCE_CAP = 3.0     # m; ray steps and collision checks never need more
_OTHER_MAP = " (is the world file one of another map? give a world file of this map)"

_NUM = {"type": "number"}
_POSE = {"type": "object", "additionalProperties": False,
         "properties": {"x": _NUM, "y": _NUM, "yaw": _NUM, "level": {"type": ["string", "number"]},
                        "area": {"type": "string"}}}
_LIDAR = {"type": "object", "additionalProperties": False,
          "properties": {"range_max": {"type": "number", "exclusiveMinimum": 0},
                         "range_min": {"type": "number", "minimum": 0},
                         "beams": {"type": "integer", "minimum": 1, "maximum": 4096},
                         "fov_deg": {"type": "number", "exclusiveMinimum": 0, "maximum": 360},
                         "noise_std": {"type": "number", "minimum": 0},
                         "rate": {"type": "number", "exclusiveMinimum": 0},
                         "seed": {"type": "integer"}}}
_ROBOT = {"type": "object", "additionalProperties": False,
          "properties": {"name": {"type": "string", "pattern": "^[A-Za-z][A-Za-z0-9_]*$"},
                         "start": _POSE,
                         "radius": {"type": "number", "exclusiveMinimum": 0},
                         "max_vel_x": {"type": "number", "exclusiveMinimum": 0},
                         "max_vel_theta": {"type": "number", "exclusiveMinimum": 0},
                         "acc_lim_x": {"type": "number", "exclusiveMinimum": 0},
                         "acc_lim_theta": {"type": "number", "exclusiveMinimum": 0},
                         "lidar": _LIDAR}}
WORLD_SCHEMA: Dict[str, Any] = {
    "type": "object", "additionalProperties": False,
    "properties": {
        "resolution": {"type": "number", "exclusiveMinimum": 0, "maximum": 1},
        "closed_passages": {"type": "array", "items": {"type": ["string", "integer"]}},
        "door_feed": {"type": "boolean"},
        "obstacles": {"type": "array", "items": {
            "type": "object", "additionalProperties": False,
            "required": ["x", "y", "level"],
            "properties": {"x": _NUM, "y": _NUM, "yaw": _NUM,
                           "level": {"type": ["string", "number"]},
                           "width": {"type": "number", "exclusiveMinimum": 0},
                           "depth": {"type": "number", "exclusiveMinimum": 0}}}},
        "robot": _ROBOT,
        "robots": {"type": "array", "minItems": 1, "items": _ROBOT},
        "lidar": _LIDAR,
        "elevator_ride_time": {"type": "number", "minimum": 0},
        "cmd_vel_timeout": {"type": "number", "exclusiveMinimum": 0},
        "physics_rate": {"type": "number", "minimum": 10, "maximum": 1000},
    }}


@dataclass(frozen=True)
class LidarSpec:
    """A planar LiDAR; the range defaults to the paper's 6 m."""

    range_max: float = 6.0
    range_min: float = 0.05
    beams: int = 360
    fov_deg: float = 360.0
    noise_std: float = 0.01
    rate: float = 10.0
    seed: int = 0

    @cached_property
    def angles(self) -> np.ndarray:
        """Beam angles in the laser frame, counter-clockwise, REP-103 (read-only)."""
        fov = math.radians(self.fov_deg)
        if self.fov_deg >= 360.0:
            out = -math.pi + np.arange(self.beams) * (2 * math.pi / self.beams)
        elif self.beams == 1:
            out = np.zeros(1)
        else:
            out = np.linspace(-fov / 2, fov / 2, self.beams)
        out.setflags(write=False)
        return out


@dataclass(frozen=True)
class Pose2D:
    x: float
    y: float
    yaw: float
    level: str


@dataclass(frozen=True)
class RobotSpec:
    """A differential-drive disc robot; limits named as in base_local_planner."""

    name: str
    start: Pose2D
    radius: float = ROBOT_CLEARANCE
    max_vel_x: float = 0.8
    max_vel_theta: float = 1.5
    acc_lim_x: float = 1.0
    acc_lim_theta: float = 2.5
    lidar: LidarSpec = field(default_factory=LidarSpec)


@dataclass(frozen=True)
class Box:
    """A static obstacle the map does not show (a cart, a barrier)."""

    level: str
    x: float
    y: float
    width: float = 0.5
    depth: float = 0.5
    yaw: float = 0.0

    def corners(self) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hw, hd = self.width / 2, self.depth / 2
        local = np.array([(-hw, -hd), (hw, -hd), (hw, hd), (-hw, hd)])
        return local @ np.array([[c, s], [-s, c]]) + (self.x, self.y)


@dataclass(frozen=True)
class WorldConfig:
    """A parsed world file (see docs/SIMULATOR.md for the format)."""

    robots: Tuple[RobotSpec, ...]
    closed_passages: Tuple[str, ...] = ()
    door_feed: bool = False          # stage_sim publishes the doors' true states
    obstacles: Tuple[Box, ...] = ()
    resolution: float = 0.05
    elevator_ride_time: float = 10.0
    cmd_vel_timeout: float = 0.5
    physics_rate: float = 50.0
    warnings: Tuple[str, ...] = ()   # fallbacks taken (a start the map lacks), to be shown


def _pose(data: Mapping[str, Any], osm_map: OsmAgMap, where: str) -> Pose2D:
    if "area" in data:
        try:
            aid = osm_map.resolve_area(str(data["area"]))
        except UnknownNameError as err:
            raise WorldError(f"{where}: {err}") from err
        x, y = osm_map.areas[aid].anchor()
        level = str(data.get("level", osm_map.areas[aid].level))
        return Pose2D(float(data.get("x", x)), float(data.get("y", y)),
                      float(data.get("yaw", 0.0)), level)
    if "x" not in data or "y" not in data or "level" not in data:
        raise WorldError(f"{where}: give either area or x, y and level")
    return Pose2D(float(data["x"]), float(data["y"]), float(data.get("yaw", 0.0)),
                  str(data["level"]))


def parse_world(data: Optional[Mapping[str, Any]], osm_map: OsmAgMap,
                clearance: float = ROBOT_CLEARANCE) -> WorldConfig:
    """Validate a world document against :data:`WORLD_SCHEMA` and the map; a robot
    without a ``radius`` gets ``clearance`` (the setting the planner keeps too)."""
    data = dict(data or {})
    try:
        jsonschema.validate(data, WORLD_SCHEMA)
    except jsonschema.ValidationError as err:
        path = "/".join(str(p) for p in err.absolute_path) or "(top)"
        raise WorldError(f"world file, at {path}: {err.message}") from err
    lidar_default = data.get("lidar", {})
    robot_docs = list(data.get("robots", []))
    if "robot" in data:
        robot_docs.insert(0, data["robot"])
    if not robot_docs:
        robot_docs = [{}]
    robots: List[RobotSpec] = []
    warnings: List[str] = []
    foreign = _names_of_another_map(data, robot_docs, osm_map)
    if foreign:
        warnings.append(f"the world names nothing of this map ({', '.join(foreign)}): read "
                        f"as a world of another map, its start areas, closed passages and "
                        f"obstacles are not used; give a world file of this map")
        data = {k: v for k, v in data.items() if k not in ("closed_passages", "obstacles")}
    for i, doc in enumerate(robot_docs):
        name = doc.get("name", "robot0" if i == 0 else f"robot{i}")
        lidar = LidarSpec(**{**lidar_default, **doc.get("lidar", {})})
        limits = {k: float(doc[k]) for k in ("radius", "max_vel_x", "max_vel_theta",
                                             "acc_lim_x", "acc_lim_theta") if k in doc}
        limits.setdefault("radius", float(clearance))
        start = _start_of(doc.get("start"), osm_map, name, i, limits["radius"], warnings,
                          "" if foreign else _OTHER_MAP)
        if start.level not in osm_map.levels:
            raise WorldError(f"robot {name} start: no level {start.level!r} in the map")
        robots.append(RobotSpec(name=name, start=start, lidar=lidar, **limits))
    names = [r.name for r in robots]
    if len(set(names)) != len(names):
        raise WorldError(f"robot names must be unique, got {names}")
    closed = []
    for ref in data.get("closed_passages", []):
        try:
            closed.append(osm_map.resolve_passage(str(ref)))
        except UnknownNameError as err:
            raise WorldError(f"closed_passages: {err}{_OTHER_MAP}") from err
    boxes = tuple(Box(level=str(b["level"]), x=float(b["x"]), y=float(b["y"]),
                      width=float(b.get("width", 0.5)), depth=float(b.get("depth", 0.5)),
                      yaw=float(b.get("yaw", 0.0))) for b in data.get("obstacles", []))
    return WorldConfig(robots=tuple(robots), closed_passages=tuple(closed), obstacles=boxes,
                       door_feed=bool(data.get("door_feed", False)),
                       resolution=float(data.get("resolution", 0.05)),
                       elevator_ride_time=float(data.get("elevator_ride_time", 10.0)),
                       cmd_vel_timeout=float(data.get("cmd_vel_timeout", 0.5)),
                       physics_rate=float(data.get("physics_rate", 50.0)),
                       warnings=tuple(warnings))


def load_world(path: Optional[str], osm_map: OsmAgMap,
               clearance: float = ROBOT_CLEARANCE) -> WorldConfig:
    """Read a YAML world file (None: the defaults, one robot at the map's first room)."""
    if path is None:
        return parse_world({}, osm_map, clearance)
    try:
        text = Path(path).read_text(encoding="utf-8")
        if not text.strip():
            raise WorldError(f"world file {path} is empty")
        data = yaml.safe_load(text)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise WorldError(f"cannot read world file {path}: {str(err).splitlines()[0]}") \
            from err
    if data is not None and not isinstance(data, dict):
        raise WorldError(f"world file {path}: expected a mapping at the top")
    return parse_world(data, osm_map, clearance)


def _start_of(doc: Optional[Mapping[str, Any]], osm_map: OsmAgMap, name: str, index: int,
              radius: float, warnings: List[str], hint: str = _OTHER_MAP) -> Pose2D:
    """The robot's start pose. No start, or a start ``area`` the map does not have (a
    world of another map): the ``index``-th of :func:`default_start_areas`, warned."""
    where = f"robot {name} start"
    if doc:
        try:
            return _pose(doc, osm_map, where)
        except WorldError as err:
            cause = err.__cause__
            if not isinstance(cause, UnknownNameError) or cause.candidates:
                raise                      # a bad pose, or an ambiguous name: say so
            why = f"{where}: {cause}{hint}"
    else:
        why = f"robot {name}: the world names no start"
    areas = default_start_areas(osm_map)
    if not areas:
        raise WorldError(f"{why}; and the map has no area with a passage to start in")
    aid = areas[index % len(areas)]
    x, y = start_point(osm_map, aid, radius)
    area = osm_map.areas[aid]
    warnings.append(f"{why}; it starts in {osm_map.display(aid)} (level {area.level}, "
                    f"x {x:.2f}, y {y:.2f}), start area {index % len(areas) + 1} of the "
                    f"map (corridors first, the lowest floor, the most passages)")
    return Pose2D(x, y, float((doc or {}).get("yaw", 0.0)), area.level)


def _names_of_another_map(data: Mapping[str, Any], robot_docs: List[Mapping[str, Any]],
                          osm_map: OsmAgMap) -> List[str]:
    """The world's names (start areas, closed passages) when it names a start area and
    the map knows none of them (an ambiguous name is known); else [] (a world of this
    map, whose bad names are errors)."""
    def known(resolve, ref: str) -> bool:
        try:
            resolve(ref)
        except UnknownNameError as err:
            return bool(err.candidates)
        return True
    starts = [str(d["start"]["area"]) for d in robot_docs
              if isinstance(d.get("start"), Mapping) and "area" in d["start"]]
    closed = [str(ref) for ref in data.get("closed_passages", [])]
    if not starts or any(known(osm_map.resolve_area, a) for a in starts) or \
            any(known(osm_map.resolve_passage, c) for c in closed):
        return []
    return [f"start area {a!r}" for a in starts] + [f"closed passage {c!r}" for c in closed]


def default_start_areas(osm_map: OsmAgMap) -> List[str]:
    """Where a robot starts when its world names no start, best first (deterministic):
    navigable leaf areas with a passage, not an elevator or stairs; corridors before other
    areas and the outside last, then the lowest floor, the most passages (the hub), the
    larger area, the way id."""
    def key(aid: str) -> Tuple[Any, ...]:
        a = osm_map.areas[aid]
        return (a.area_type is not AreaType.CORRIDOR, a.area_type is AreaType.OUTSIDE,
                level_value(a.level), -len(osm_map.passages_of(aid)), -a.polygon.area, aid)
    return sorted((aid for aid in osm_map.leaf_ids if osm_map.passages_of(aid) and
                   osm_map.areas[aid].vertical is VerticalKind.NONE), key=key)


def start_point(osm_map: OsmAgMap, area_id: str, radius: float) -> Tuple[float, float]:
    """The area's anchor, or where it is widest when the anchor lies within ``radius``
    (and 0.1 m) of its outline."""
    poly = osm_map.areas[area_id].polygon
    x, y = osm_map.areas[area_id].anchor()
    if poly.exterior.distance(Point(x, y)) >= radius + 0.1:
        return x, y
    p = polylabel(poly.buffer(0), tolerance=0.05)
    return float(p.x), float(p.y)


def _default_start(osm_map: OsmAgMap) -> str:
    areas = default_start_areas(osm_map)
    if not areas:
        raise WorldError("the map has no area with a passage to start in")
    return osm_map.display(areas[0])


@dataclass
class TrueLevel:
    """One floor of the true world: solid mask and clearance (metres to the nearest solid)."""

    level: str
    resolution: float
    origin: Tuple[float, float]
    solid: np.ndarray
    clearance: np.ndarray

    _steps: Optional[np.ndarray] = field(default=None, repr=False, compare=False)

    def ray_steps(self) -> np.ndarray:
        """Per cell (flat), the LiDAR's sphere-tracing step in cells: the clearance less a
        cell, at least half a cell, as float32; 0 in solid cells, where a ray stops (made
        once per floor)."""
        if self._steps is None:
            d = self.clearance.ravel().copy()
            solid = d <= 0.0
            d *= 1.0 / self.resolution
            d -= 1.0
            steps = np.maximum(d, 0.5)
            steps[solid] = 0.0
            self._steps = steps
        return self._steps

    def cell(self, x: float, y: float) -> Tuple[int, int]:
        return (int(math.floor((y - self.origin[1]) / self.resolution)),
                int(math.floor((x - self.origin[0]) / self.resolution)))

    def clearance_at(self, x: float, y: float) -> float:
        """Distance (m) from (x, y) to the nearest solid cell; 0 outside the grid."""
        r, c = self.cell(x, y)
        if 0 <= r < self.solid.shape[0] and 0 <= c < self.solid.shape[1]:
            return float(self.clearance[r, c])
        return 0.0


class TrueWorld:
    """The building as it really is, floor by floor, built lazily and kept."""

    def __init__(self, osm_map: OsmAgMap, config: WorldConfig) -> None:
        self.map, self.config = osm_map, config
        self._rasters: Dict[str, LevelRaster] = {}
        self._levels: Dict[str, TrueLevel] = {}

    def raster(self, level: str) -> LevelRaster:
        if level not in self._rasters:
            try:
                self._rasters[level] = LevelRaster(self.map, level, self.config.resolution)
            except ValueError as err:
                raise OsmAgError(str(err)) from err
        return self._rasters[level]

    def level(self, level: str) -> TrueLevel:
        if level not in self._levels:
            grid = self.raster(level).grid(closed=self.config.closed_passages)
            solid = grid.data != FREE
            res = grid.resolution
            for box in self.config.obstacles:
                if box.level == level:
                    xy = box.corners()
                    rr, cc = draw_polygon((xy[:, 1] - grid.origin[1]) / res - 0.5,
                                          (xy[:, 0] - grid.origin[0]) / res - 0.5, solid.shape)
                    solid[rr, cc] = True
            clearance = clearance_map(solid, res, CLEARANCE_CAP)
            self._levels[level] = TrueLevel(level, res, grid.origin, solid, clearance)
        return self._levels[level]
