"""Generator of the project's demo building, an osmAG map written in WGS84.

The "Demo Science Building" (SB): two floors, each a floor structure with three sector
structures (A, B, C, tagged "A Sector" ...) along an east-west corridor; rooms north and
south of the corridor with room numbers ('1A-103'), occupants and usages; labs and a
classroom with two doors; an office reached through another office; a lobby on floor 1
with the main entrance; two elevators and two stairwells modelled the osmAG-standard way
(one area per floor joined by an inter-floor passage); an outside area wrapping the
building with three entrances. Doors are handle, automatic or sliding.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from ..map.writer import OsmAgWriter, WaySink
from ..map.projection import LocalFrame

ANCHOR_LAT, ANCHOR_LON = 48.26245, 11.66812      # an arbitrary campus origin
SECTORS = ("A", "B", "C")
SECTOR_W, UNIT_W = 25.0, 5.0
Y_SOUTH, Y_COR_S, Y_COR_N, Y_NORTH = 2.0, 10.0, 13.0, 21.0
FLOORS = (1, 2)
FLOOR_HEIGHT = "3.0"

_PEOPLE = ["Lena Hoffmann", "Ravi Menon", "Akiko Sato", "Marco Bianchi", "Sofia Lindqvist",
           "Daniel Okafor", "Mei Chen", "Jonas Weber", "Priya Raman", "Tomás Herrera",
           "Elif Yilmaz", "Noah Fischer", "Hana Novak", "Omar Haddad", "Clara Dubois",
           "Yuki Tanaka", "Ivan Petrov", "Aisha Bello", "Lukas Brandt", "Sara Costa"]
_LABS = ["robotics lab", "computer vision lab", "embedded systems lab", "networking lab",
         "human-robot interaction lab", "machine learning lab"]


@dataclass
class _Room:
    name: str
    ring: List[Tuple[float, float]]
    sector: str
    usage: str
    doors: List[Tuple[Tuple[float, float], Tuple[float, float], str, str]]  # a, b, to, type
    room_number: Optional[str] = None
    occupant: Optional[str] = None
    alias: Optional[str] = None
    area_type: str = "room"


def _rect(x0: float, y0: float, x1: float, y1: float) -> List[Tuple[float, float]]:
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


class _Plan:
    """Decides rooms, usages and doors; deterministic."""

    def __init__(self) -> None:
        self.people = itertools.cycle(_PEOPLE)
        self.labs = itertools.cycle(_LABS)
        self.counter: Dict[Tuple[int, str], int] = {}

    def number(self, floor: int, sector: str) -> str:
        key = (floor, sector)
        self.counter[key] = self.counter.get(key, 0) + 1
        return f"{floor}{sector}-{floor}{self.counter[key]:02d}"

    def floor_rooms(self, f: int) -> List[_Room]:
        rooms: List[_Room] = []
        for si, s in enumerate(SECTORS):
            x0 = si * SECTOR_W
            cor = f"SB{s.lower()}-F{f}-COR"
            k = 0

            def name() -> str:
                nonlocal k
                k += 1
                return f"SB{s.lower()}-F{f}-{k:02d}"

            # north side, 5 units
            for u in range(5):
                ux = x0 + u * UNIT_W
                if s == "A" and u == 0 or s == "C" and u == 4:
                    continue                               # stairwells
                if s == "B" and u == 0:
                    continue                               # elevators + utility
                if s == "C" and u == 2:
                    continue                               # merged into the lab
                if s == "C" and u == 1:
                    ring = _rect(ux, Y_COR_N, ux + 2 * UNIT_W, Y_NORTH)
                    doors = [((ux + 1.0, Y_COR_N), (ux + 2.2, Y_COR_N), cor, "sliding_door"),
                             ((ux + 7.8, Y_COR_N), (ux + 9.0, Y_COR_N), cor, "sliding_door")]
                    rooms.append(_Room(name(), ring, s, "lab", doors, self.number(f, s),
                                       occupant=next(self.labs)))
                    continue
                ring = _rect(ux, Y_COR_N, ux + UNIT_W, Y_NORTH)
                doors = [((ux + 1.0, Y_COR_N), (ux + 1.9, Y_COR_N), cor, "handle")]
                usage, occ, alias = self.usage_for(f, s, u, north=True)
                if s == "B" and u == 1:
                    doors.append(((ux, 18.0), (ux, 19.0), f"SBb-F{f}-UT", "handle"))
                rooms.append(_Room(name(), ring, s, usage, doors, self.number(f, s), occ, alias))
            # south side
            if f == 1 and s == "B":
                continue                                   # the lobby
            for u in range(5):
                ux = x0 + u * UNIT_W
                if s == "A" and u == 4:
                    continue                               # merged into the classroom
                if s == "A" and u == 3:
                    ring = _rect(ux, Y_SOUTH, ux + 2 * UNIT_W, Y_COR_S)
                    doors = [((ux + 1.0, Y_COR_S), (ux + 2.0, Y_COR_S), cor, "handle"),
                             ((ux + 8.0, Y_COR_S), (ux + 9.0, Y_COR_S), cor, "handle")]
                    rooms.append(_Room(name(), ring, s, "classroom", doors, self.number(f, s),
                                       alias="classroom"))
                    continue
                ring = _rect(ux, Y_SOUTH, ux + UNIT_W, Y_COR_S)
                doors = [((ux + 1.0, Y_COR_S), (ux + 1.9, Y_COR_S), cor, "handle")]
                usage, occ, alias = self.usage_for(f, s, u, north=False)
                if usage == "lab":
                    doors = [((ux + 0.8, Y_COR_S), (ux + 1.8, Y_COR_S), cor, "sliding_door"),
                             ((ux + 3.2, Y_COR_S), (ux + 4.2, Y_COR_S), cor, "sliding_door")]
                rooms.append(_Room(name(), ring, s, usage, doors, self.number(f, s), occ, alias))
        return rooms

    def usage_for(self, f: int, s: str, u: int, north: bool
                  ) -> Tuple[str, Optional[str], Optional[str]]:
        if not north and u == 0:
            return "washroom", None, None
        if north and u == 3 and s != "C":
            return "meeting room", None, None
        if not north and u == 2 and s in "BC":
            return "lab", next(self.labs), None
        if not north and u == 4 and s == "C":
            return ("kitchen" if f == 1 else "storage"), None, None
        return "office", next(self.people), None


def build(frame: Optional[LocalFrame] = None) -> bytes:
    """The demo building as osmAG XML bytes."""
    w = OsmAgWriter(frame or LocalFrame(ANCHOR_LAT, ANCHOR_LON))
    add_building(w)
    add_outside(w, SECTOR_W * len(SECTORS))
    return w.to_bytes()


def add_building(w: WaySink, floors: Tuple[int, ...] = FLOORS,
                 parent: Optional[str] = None) -> None:
    """Add the building's floors (areas, doors, elevators, stairs) to a writer."""
    plan = _Plan()
    for f in floors:
        lv = str(f)
        base = {"level": lv, "height": FLOOR_HEIGHT, "indoor": "room"}
        floor_name = f"SB-F{f}"
        floor_tags = {**base, "name": floor_name, "osmAG:areaType": "structure",
                      "indoor": "level", "osmAG:area_usage": f"floor {f}"}
        if parent:
            floor_tags["osmAG:parent"] = parent
        w.area(_rect(0, Y_SOUTH, SECTOR_W * len(SECTORS), Y_NORTH), floor_tags)
        for si, s in enumerate(SECTORS):
            x0 = si * SECTOR_W
            w.area(_rect(x0, Y_SOUTH, x0 + SECTOR_W, Y_NORTH),
                   {**base, "name": f"SB{s.lower()}-F{f}", "osmAG:areaType": "structure",
                    "osmAG:parent": floor_name, "osmAG:area_usage": f"{s} Sector",
                    "indoor": "area"})
            w.area(_rect(x0, Y_COR_S, x0 + SECTOR_W, Y_COR_N),
                   {**base, "name": f"SB{s.lower()}-F{f}-COR", "osmAG:areaType": "room",
                    "osmAG:parent": f"SB{s.lower()}-F{f}", "indoor": "corridor",
                    "osmAG:area_usage": f"{s} sector main corridor"})
        for x, kind in ((SECTOR_W, "automatic"), (2 * SECTOR_W, "automatic")):
            a, b = SECTORS[int(x // SECTOR_W) - 1], SECTORS[int(x // SECTOR_W)]
            _door(w, (x, Y_COR_S + 0.3), (x, Y_COR_N - 0.3), f"SB{a.lower()}-F{f}-COR",
                  f"SB{b.lower()}-F{f}-COR", lv, kind)
        _vertical(w, f, base, top=f == floors[-1])
        for room in plan.floor_rooms(f):
            tags = {**base, "name": room.name, "osmAG:areaType": room.area_type,
                    "osmAG:parent": f"SB{room.sector.lower()}-F{f}",
                    "osmAG:area_usage": room.usage}
            if room.room_number:
                tags["osmAG:room_number"] = room.room_number
            if room.occupant:
                tags["osmAG:occupied_by"] = room.occupant
            if room.alias:
                tags["alias"] = room.alias
            w.area(room.ring, tags)
            for da, db, to, kind in room.doors:
                _door(w, da, db, room.name, to, lv, kind)
        if f == 1:
            w.area(_rect(SECTOR_W, Y_SOUTH, 2 * SECTOR_W, Y_COR_S),
                   {**base, "name": "SB-F1-LOBBY", "osmAG:areaType": "room",
                    "osmAG:parent": "SBb-F1", "osmAG:area_usage": "lobby",
                    "osmAG:room_number": "1B-100", "alias": "main hall"})
            _door(w, (32.0, Y_COR_S), (43.0, Y_COR_S), "SB-F1-LOBBY", "SBb-F1-COR", lv,
                  "automatic")


def _door(w: WaySink, a, b, frm: str, to: str, level: str, kind: str) -> None:
    w.passage(a, b, {"name": f"{frm}_to_{to}", "osmAG:from": frm, "osmAG:to": to,
                     "level": level, "osmAG:passage_type": kind})


def _vertical(w: WaySink, f: int, base: Dict[str, str], top: bool) -> None:
    """Elevators E1, E2 (sector B) and stairwells ST-A, ST-C: one area per floor."""
    lv = str(f)
    shafts = [("SB-E1", 25.0, 27.5, "SBb"), ("SB-E2", 27.5, 30.0, "SBb")]
    for name, x0, x1, sector in shafts:
        area = f"{name}-F{f}"
        w.area(_rect(x0, Y_COR_N, x1, 16.0),
               {**base, "name": area, "osmAG:areaType": "room", "osmAG:parent": f"{sector}-F{f}",
                "osmAG:area_usage": "elevator", "indoor": "room"})
        _door(w, (x0 + 0.7, Y_COR_N), (x1 - 0.7, Y_COR_N), area, f"{sector}-F{f}-COR", lv,
              "automatic")
        if not top:
            _floor_link(w, (x0 + 0.5, 14.5), (x1 - 0.5, 14.5), name, f, "automatic")
    w.area(_rect(25.0, 16.0, 30.0, Y_NORTH),
           {**base, "name": f"SBb-F{f}-UT", "osmAG:areaType": "room", "osmAG:parent": f"SBb-F{f}",
            "osmAG:area_usage": "server room", "osmAG:room_number": f"{f}B-{f}90"})
    for name, x0, sector in (("SB-STA", 0.0, "SBa"), ("SB-STC", 70.0, "SBc")):
        area = f"{name}-F{f}"
        w.area(_rect(x0, Y_COR_N, x0 + UNIT_W, Y_NORTH),
               {**base, "name": area, "osmAG:areaType": "room", "osmAG:parent": f"{sector}-F{f}",
                "osmAG:area_usage": "stairs"})
        _door(w, (x0 + 1.0, Y_COR_N), (x0 + 2.0, Y_COR_N), area, f"{sector}-F{f}-COR", lv,
              "handle")
        if not top:
            _floor_link(w, (x0 + 1.0, 17.0), (x0 + 4.0, 17.0), name, f, "opening")


def _floor_link(w: WaySink, a, b, name: str, f: int, kind: str) -> None:
    lower, upper = f"{name}-F{f}", f"{name}-F{f + 1}"
    w.passage(a, b, {"name": f"{lower}_to_{upper}", "osmAG:from": lower, "osmAG:to": upper,
                     "level": f"{f};{f + 1}", "osmAG:passage_type": kind})


OUTSIDE_RING = [(-8.0, -8.0), (83.0, -8.0), (83.0, Y_NORTH), (75.0, Y_NORTH), (75.0, Y_SOUTH),
                (0.0, Y_SOUTH), (0.0, Y_NORTH), (-8.0, Y_NORTH)]


def add_outside(w: WaySink, length: float, name: str = "outside",
                parent: Optional[str] = None) -> None:
    tags = {"name": name, "level": "1", "osmAG:areaType": "outside",
            "osmAG:area_usage": "campus grounds"}
    if parent:
        tags["osmAG:parent"] = parent
    w.area(OUTSIDE_RING, tags)
    _door(w, (36.0, Y_SOUTH), (39.0, Y_SOUTH), "SB-F1-LOBBY", name, "1", "automatic")
    _door(w, (0.0, Y_COR_S + 0.5), (0.0, Y_COR_N - 0.5), "SBa-F1-COR", name, "1", "handle")
    _door(w, (length, Y_COR_S + 0.5), (length, Y_COR_N - 0.5), "SBc-F1-COR", name, "1",
          "automatic")


def write(path: Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(build())
    return path
