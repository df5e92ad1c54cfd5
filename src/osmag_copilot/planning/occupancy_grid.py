"""Render one floor of an osmAG map into a 2D occupancy grid (and map_server PGM + YAML).

Free space inside areas, walls on their boundaries, door gaps where passages are open.
The restricted variant (the map the paper gives move_base) frees only the chosen areas
and opens only the chosen passages. Rasterised with PIL (area fills) and skimage.draw
(walls, doors).
"""
from __future__ import annotations

import math
import os
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, FrozenSet, Iterable, List, Optional, Set, Tuple

import numpy as np
from PIL import Image, ImageDraw
from skimage.draw import line as draw_line
from shapely.geometry import Point
from skimage.draw import polygon as draw_polygon

from ..map.area import AreaType
from ..map.osmag_map import OsmAgMap

FREE, OCCUPIED, UNKNOWN = 0, 100, -1
WALL_THICKNESS = 0.1          # metres drawn as wall on each area boundary
GRID_CACHE = 6                # restricted grids kept per floor (each is one byte a cell)
MAX_DOOR_GAP = 1.0            # m; a door farther than this from an outline is a map error


@dataclass(frozen=True)
class OccupancyGrid:
    """ROS-style grid: ``data[row, col]``, row 0 at ``origin`` (the lowest y), int8."""

    data: np.ndarray
    resolution: float
    origin: Tuple[float, float]
    level: str

    @property
    def width(self) -> int:
        return int(self.data.shape[1])

    @property
    def height(self) -> int:
        return int(self.data.shape[0])

    def cell(self, x: float, y: float) -> Tuple[int, int]:
        """(row, col) of a point in the map frame."""
        return (int(math.floor((y - self.origin[1]) / self.resolution)),
                int(math.floor((x - self.origin[0]) / self.resolution)))

    def value_at(self, x: float, y: float) -> int:
        r, c = self.cell(x, y)
        if 0 <= r < self.height and 0 <= c < self.width:
            return int(self.data[r, c])
        return UNKNOWN


class LevelRaster:
    """One floor rasterised once; any restriction of it is then a few array operations.

    Holds the building mask (cells inside some area), the wall mask and, lazily, one
    cropped mask per area and one door rectangle per passage.
    """

    def __init__(self, osm_map: OsmAgMap, level: str, resolution: float = 0.05,
                 margin: float = 1.0) -> None:
        on_level = osm_map.leaves_on_level(level)
        if not on_level:
            raise ValueError(f"level {level!r} has no area")
        self.map, self.level, self.resolution = osm_map, level, float(resolution)
        self.area_ids = list(on_level)
        self.passage_ids = [p.id for p in osm_map.passages.values()
                            if level in (p.from_level, p.to_level)]
        bounds = np.array([osm_map.areas[a].polygon.bounds for a in on_level])
        self.minx = float(bounds[:, 0].min() - margin)
        self.miny = float(bounds[:, 1].min() - margin)
        cols = int(math.ceil((bounds[:, 2].max() + margin - self.minx) / resolution))
        rows = int(math.ceil((bounds[:, 3].max() + margin - self.miny) / resolution))
        self.shape = (rows, cols)
        self._masks: Dict[str, Tuple[slice, slice, np.ndarray]] = {}
        self.inside = np.zeros(self.shape, dtype=bool)
        walls = np.zeros(self.shape, dtype=bool)
        for aid in on_level:
            sl_r, sl_c, mask = self.area_mask(aid)
            self.inside[sl_r, sl_c] |= mask
            r, c = self._rc(osm_map.areas[aid].polygon.exterior.coords)
            _stroke(walls, r, c)
        self.wall_cells = max(1, int(round(WALL_THICKNESS / resolution)))
        if self.wall_cells > 1:
            from scipy.ndimage import binary_dilation
            walls = binary_dilation(walls, iterations=self.wall_cells // 2)
        self.walls = walls
        self._doors: Dict[str, Tuple[np.ndarray, np.ndarray]] = {}
        self._grids: "OrderedDict[Tuple[FrozenSet[str], FrozenSet[str]], OccupancyGrid]" = \
            OrderedDict()

    def _rc(self, coords) -> Tuple[np.ndarray, np.ndarray]:
        xy = np.asarray(coords, dtype=float)
        return ((xy[:, 1] - self.miny) / self.resolution - 0.5,
                (xy[:, 0] - self.minx) / self.resolution - 0.5)

    def area_mask(self, area_id: str) -> Tuple[slice, slice, np.ndarray]:
        """(row slice, col slice, mask) of an area's interior, cropped to its bounds."""
        if area_id not in self._masks:
            r, c = self._rc(self.map.areas[area_id].polygon.exterior.coords)
            r0, c0 = max(int(math.floor(r.min())), 0), max(int(math.floor(c.min())), 0)
            r1 = min(int(math.ceil(r.max())) + 1, self.shape[0])
            c1 = min(int(math.ceil(c.max())) + 1, self.shape[1])
            mask = _fill_polygon(r - r0, c - c0, (max(r1 - r0, 0), max(c1 - c0, 0)))
            if self.map.areas[area_id].area_type is AreaType.OUTSIDE:
                # an outside area drawn over the building is not the building's rooms
                for other in self.area_ids:
                    if other != area_id and \
                            self.map.areas[other].area_type is not AreaType.OUTSIDE:
                        orr, occ, omask = self.area_mask(other)
                        rs = slice(max(orr.start, r0), min(orr.stop, r1))
                        cs = slice(max(occ.start, c0), min(occ.stop, c1))
                        if rs.start < rs.stop and cs.start < cs.stop:
                            mask[rs.start - r0:rs.stop - r0, cs.start - c0:cs.stop - c0] &= \
                                ~omask[rs.start - orr.start:rs.stop - orr.start,
                                       cs.start - occ.start:cs.stop - occ.start]
            self._masks[area_id] = (slice(r0, r1), slice(c0, c1), mask)
        return self._masks[area_id]

    def door_cells(self, passage_id: str) -> Tuple[np.ndarray, np.ndarray]:
        """Cells of the gap a passage cuts through the walls."""
        if passage_id not in self._doors:
            p = self.map.passages[passage_id]
            self._doors[passage_id] = _door_cells(p.a, p.b, self.minx, self.miny,
                                                  self.resolution, self.wall_cells,
                                                  self.shape, self._door_gap(p))
        return self._doors[passage_id]

    def _door_gap(self, p) -> float:
        """How far the door segment lies from either area's outline (mapped apart walls).

        Where two areas' polygons do not share the door's edge, the gap must be cut
        through as well, or the far wall closes the door.
        """
        ends = (Point(p.a), Point(p.b))
        gap = 0.0
        for aid in (p.from_area, p.to_area):
            if aid in self.map.areas:
                ring = self.map.areas[aid].polygon.exterior
                gap = max(gap, *(ring.distance(e) for e in ends))
        return min(gap, MAX_DOOR_GAP)

    def grid(self, areas: Optional[Iterable[str]] = None,
             passages: Optional[Iterable[str]] = None,
             closed: Iterable[str] = ()) -> OccupancyGrid:
        """The floor with ``areas`` free (None: all) and ``passages`` open (None: all)
        except ``closed``; other areas inside the building are occupied."""
        chosen_areas = set(self.area_ids if areas is None else areas) & set(self.area_ids)
        chosen_p = set(self.passage_ids if passages is None else passages) - set(closed)
        key = (frozenset(chosen_areas), frozenset(chosen_p))
        hit = self._grids.get(key)
        if hit is not None:                 # restrictions recur: every replan, every trial
            self._grids.move_to_end(key)
            return hit
        grid = self._render(chosen_areas, chosen_p)
        grid.data.setflags(write=False)     # shared: nobody may change a served map
        self._grids[key] = grid
        while len(self._grids) > GRID_CACHE:
            self._grids.popitem(last=False)
        return grid

    def _render(self, chosen_areas: Set[str], chosen_p: Set[str]) -> OccupancyGrid:
        data = np.where(self.inside, np.int8(OCCUPIED), np.int8(UNKNOWN)).astype(np.int8)
        for aid in chosen_areas:
            sl_r, sl_c, mask = self.area_mask(aid)
            data[sl_r, sl_c][mask] = FREE
        data[self.walls] = OCCUPIED
        for pid in self.passage_ids:
            p = self.map.passages[pid]
            if pid in chosen_p and (p.from_area in chosen_areas or p.to_area in chosen_areas):
                rr, cc = self.door_cells(pid)
                data[rr, cc] = FREE
        return OccupancyGrid(data, self.resolution, (self.minx, self.miny), self.level)


def render_level(osm_map: OsmAgMap, level: str, resolution: float = 0.05,
                 areas: Optional[Iterable[str]] = None,
                 passages: Optional[Iterable[str]] = None,
                 margin: float = 1.0) -> OccupancyGrid:
    """Rasterise a floor. ``areas``/``passages`` None: all of them; else only those free."""
    return LevelRaster(osm_map, level, resolution, margin).grid(areas, passages)


def _fill_polygon(r: np.ndarray, c: np.ndarray, shape: Tuple[int, int]) -> np.ndarray:
    """Boolean mask of a polygon given in cell coordinates (centres at integers).

    PIL's scan-line fill writes straight into the mask; skimage.draw.polygon would first
    list every inside cell, gigabytes for a campus-sized outdoor area.
    """
    if shape[0] == 0 or shape[1] == 0:
        return np.zeros(shape, dtype=bool)
    img = Image.new("1", (shape[1], shape[0]), 0)
    ImageDraw.Draw(img).polygon([(float(x), float(y)) for x, y in zip(c, r)], fill=1)
    return np.array(img, dtype=bool)


def _stroke(mask: np.ndarray, r: np.ndarray, c: np.ndarray) -> None:
    ri, ci = np.round(r).astype(int), np.round(c).astype(int)
    for i in range(len(ri) - 1):
        rr, cc = draw_line(ri[i], ci[i], ri[i + 1], ci[i + 1])
        ok = (rr >= 0) & (rr < mask.shape[0]) & (cc >= 0) & (cc < mask.shape[1])
        mask[rr[ok], cc[ok]] = True


def _door_cells(a, b, minx: float, miny: float, res: float, wall_cells: int,
                shape: Tuple[int, int], gap: float = 0.0) -> Tuple[np.ndarray, np.ndarray]:
    """A rectangle along the door segment, as deep as the wall (and the gap to the other
    area's outline) plus a cell a side."""
    ax, ay = a
    bx, by = b
    length = math.hypot(bx - ax, by - ay)
    if length < 1e-6:                      # a point door: open a default 0.8 m gap
        ax, bx = ax - 0.4, ax + 0.4
        length = 0.8
    ux, uy = (bx - ax) / length, (by - ay) / length
    nx, ny = -uy, ux
    half = gap + (wall_cells + 2) * res
    corners = [(ax + nx * half, ay + ny * half), (bx + nx * half, by + ny * half),
               (bx - nx * half, by - ny * half), (ax - nx * half, ay - ny * half)]
    xy = np.asarray(corners)
    return draw_polygon((xy[:, 1] - miny) / res - 0.5, (xy[:, 0] - minx) / res - 0.5, shape)


def write_map_server(grid: OccupancyGrid, prefix: str) -> Tuple[Path, Path]:
    """Write PREFIX.pgm and PREFIX.yaml as map_server reads them (top row = max y)."""
    pgm, yml = Path(prefix + ".pgm"), Path(prefix + ".yaml")
    pgm.parent.mkdir(parents=True, exist_ok=True)
    img = np.full(grid.data.shape, 205, dtype=np.uint8)
    img[grid.data == FREE] = 254
    img[grid.data == OCCUPIED] = 0
    img = img[::-1]
    header = f"P5\n# osmag_copilot level {grid.level}\n{grid.width} {grid.height}\n255\n"
    tmp = str(pgm) + ".tmp"
    with open(tmp, "wb") as fh:
        fh.write(header.encode("ascii"))
        fh.write(img.tobytes())
    os.replace(tmp, pgm)
    yml.write_text(
        f"image: {pgm.name}\nresolution: {grid.resolution}\n"
        f"origin: [{grid.origin[0]:.4f}, {grid.origin[1]:.4f}, 0.0]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
        f"# osmAG level: {grid.level}\n", encoding="utf-8")
    return pgm, yml


def read_pgm(path: str) -> np.ndarray:
    """Read a binary PGM (P5) written by :func:`write_map_server` (top row first)."""
    raw = Path(path).read_bytes()
    parts: List[bytes] = []
    pos = 0
    while len(parts) < 4:
        end = raw.index(b"\n", pos)
        line = raw[pos:end].strip()
        pos = end + 1
        if line.startswith(b"#"):
            continue
        parts.extend(line.split())
    w, h = int(parts[1]), int(parts[2])
    return np.frombuffer(raw[pos:pos + w * h], dtype=np.uint8).reshape(h, w)
