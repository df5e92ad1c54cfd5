"""Generator of a large synthetic campus (for the planner's campus-scale benchmark).

A grid of copies of the demo building, each with ``floors`` floors, under a building
structure, every building wrapped by its own outside area; neighbouring outside areas are
joined by passages, so any two rooms of the campus are connected.
"""
from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence, Tuple

from . import demo_building as db
from ..map.writer import OsmAgWriter
from ..map.projection import LocalFrame

PITCH_X, PITCH_Y = 91.0, 29.0          # outside rings of neighbours share an edge
_NAME_KEYS = ("name", "osmAG:from", "osmAG:to", "osmAG:parent")


class _Placed:
    """Writes one building through a shared writer, shifted and renamed."""

    def __init__(self, w: OsmAgWriter, dx: float, dy: float, code: str) -> None:
        self.w, self.dx, self.dy, self.code = w, dx, dy, code

    def _xy(self, p: Tuple[float, float]) -> Tuple[float, float]:
        return (p[0] + self.dx, p[1] + self.dy)

    def _tags(self, tags: Mapping[str, str]) -> dict:
        out = dict(tags)
        for k in _NAME_KEYS:
            v = out.get(k)
            if v and v.startswith("SB"):
                out[k] = self.code + v[2:]
            elif v == "outside":
                out[k] = f"{self.code}-OUT"
        if "osmAG:room_number" in out:
            out["osmAG:room_number"] = f"{self.code}-{out['osmAG:room_number']}"
        return out

    def area(self, ring: Sequence[Tuple[float, float]], tags: Mapping[str, str]) -> int:
        return self.w.area([self._xy(p) for p in ring], self._tags(tags))

    def passage(self, a: Tuple[float, float], b: Tuple[float, float],
                tags: Mapping[str, str]) -> int:
        return self.w.passage(self._xy(a), self._xy(b), self._tags(tags))


def build(columns: int = 8, rows: int = 8, floors: int = 5) -> bytes:
    """Campus XML; 8 x 8 buildings of 5 floors give about 11,000 areas."""
    w = OsmAgWriter(LocalFrame(db.ANCHOR_LAT, db.ANCHOR_LON))
    w.area([(-8.0, -8.0), (columns * PITCH_X - 8.0, -8.0),
            (columns * PITCH_X - 8.0, rows * PITCH_Y - 8.0), (-8.0, rows * PITCH_Y - 8.0)],
           {"name": "CAMPUS", "level": "1", "osmAG:areaType": "structure"})
    for r in range(rows):
        for c in range(columns):
            code = f"B{r:02d}{c:02d}"
            placed = _Placed(w, c * PITCH_X, r * PITCH_Y, code)
            placed.area([(0, db.Y_SOUTH), (75, db.Y_SOUTH), (75, db.Y_NORTH), (0, db.Y_NORTH)],
                        {"name": code, "level": "1", "osmAG:areaType": "structure",
                         "osmAG:parent": "CAMPUS"})
            db.add_building(placed, tuple(range(1, floors + 1)), parent=code)
            db.add_outside(placed, 75.0, parent="CAMPUS")
            ox, oy = c * PITCH_X, r * PITCH_Y
            if c > 0:
                w.passage((ox - 8.0, oy - 6.0), (ox - 8.0, oy - 2.0),
                          {"name": f"{code}-OUT_west", "osmAG:from": f"B{r:02d}{c - 1:02d}-OUT",
                           "osmAG:to": f"{code}-OUT", "level": "1",
                           "osmAG:passage_type": "opening"})
            if r > 0:
                w.passage((ox - 7.0, oy - 8.0), (ox - 1.0, oy - 8.0),
                          {"name": f"{code}-OUT_south", "osmAG:from": f"B{r - 1:02d}{c:02d}-OUT",
                           "osmAG:to": f"{code}-OUT", "level": "1",
                           "osmAG:passage_type": "opening"})
    return w.to_bytes()


def write(path: Path, columns: int = 8, rows: int = 8, floors: int = 5) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(build(columns, rows, floors))
    return path
