"""Render one floor of an osmAG map into a 2D occupancy grid (and map_server PGM + YAML).

Free space inside areas, walls on their boundaries, door gaps where passages are open.
The restricted variant (the map the paper gives move_base) frees only the chosen areas
and opens only the chosen passages. Rasterised with skimage.draw.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Optional, Tuple

import numpy as np
from skimage.draw import line as draw_line
from skimage.draw import polygon as draw_polygon

from .osmag_map import OsmAgMap

FREE, OCCUPIED, UNKNOWN = 0, 100, -1
WALL_THICKNESS = 0.1          # metres drawn as wall on each area boundary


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


def render_level(osm_map: OsmAgMap, level: str, resolution: float = 0.05,
                 areas: Optional[Iterable[str]] = None,
                 passages: Optional[Iterable[str]] = None,
                 margin: float = 1.0) -> OccupancyGrid:
    """Rasterise a floor. ``areas``/``passages`` None: all of them; else only those free."""
    on_level = osm_map.leaves_on_level(level)
    if not on_level:
        raise ValueError(f"level {level!r} has no area")
    chosen_areas = set(on_level if areas is None else areas) & set(on_level)
    all_p = [p for p in osm_map.passages.values()
             if level in (p.from_level, p.to_level)]
    chosen_p = {p.id for p in all_p} if passages is None else set(passages)
    bounds = np.array([osm_map.areas[a].polygon.bounds for a in on_level])
    minx, miny = bounds[:, 0].min() - margin, bounds[:, 1].min() - margin
    maxx, maxy = bounds[:, 2].max() + margin, bounds[:, 3].max() + margin
    cols = int(math.ceil((maxx - minx) / resolution))
    rows = int(math.ceil((maxy - miny) / resolution))
    data = np.full((rows, cols), UNKNOWN, dtype=np.int8)

    def rc(coords) -> Tuple[np.ndarray, np.ndarray]:
        xy = np.asarray(coords, dtype=float)
        return (xy[:, 1] - miny) / resolution - 0.5, (xy[:, 0] - minx) / resolution - 0.5

    walls = np.zeros((rows, cols), dtype=bool)
    for aid in sorted(on_level, key=lambda a: a in chosen_areas):   # chosen drawn last
        poly = osm_map.areas[aid].polygon
        r, c = rc(poly.exterior.coords)
        rr, cc = draw_polygon(r, c, data.shape)
        data[rr, cc] = FREE if aid in chosen_areas else OCCUPIED
        _stroke(walls, r, c)
    wall_cells = max(1, int(round(WALL_THICKNESS / resolution)))
    if wall_cells > 1:
        from scipy.ndimage import binary_dilation
        walls = binary_dilation(walls, iterations=wall_cells // 2)
    data[walls] = OCCUPIED
    for p in all_p:
        if p.id not in chosen_p:
            continue
        if p.from_area not in chosen_areas and p.to_area not in chosen_areas:
            continue
        _open_door(data, p.a, p.b, minx, miny, resolution, wall_cells)
    return OccupancyGrid(data, resolution, (float(minx), float(miny)), level)


def _stroke(mask: np.ndarray, r: np.ndarray, c: np.ndarray) -> None:
    ri, ci = np.round(r).astype(int), np.round(c).astype(int)
    for i in range(len(ri) - 1):
        rr, cc = draw_line(ri[i], ci[i], ri[i + 1], ci[i + 1])
        ok = (rr >= 0) & (rr < mask.shape[0]) & (cc >= 0) & (cc < mask.shape[1])
        mask[rr[ok], cc[ok]] = True


def _open_door(data: np.ndarray, a, b, minx: float, miny: float, res: float,
               wall_cells: int) -> None:
    """Free a rectangle along the door segment, as deep as the wall plus a cell a side."""
    ax, ay = a
    bx, by = b
    length = math.hypot(bx - ax, by - ay)
    if length < 1e-6:                      # a point door: open a default 0.8 m gap
        ax, bx = ax - 0.4, ax + 0.4
        length = 0.8
    ux, uy = (bx - ax) / length, (by - ay) / length
    nx, ny = -uy, ux
    half = (wall_cells + 2) * res
    corners = [(ax + nx * half, ay + ny * half), (bx + nx * half, by + ny * half),
               (bx - nx * half, by - ny * half), (ax - nx * half, ay - ny * half)]
    xy = np.asarray(corners)
    rr, cc = draw_polygon((xy[:, 1] - miny) / res - 0.5, (xy[:, 0] - minx) / res - 0.5,
                          data.shape)
    data[rr, cc] = FREE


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
    parts = []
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
