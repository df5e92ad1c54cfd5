"""Areas of an osmAG map: rooms, corridors, structures (sectors, floors) and outside."""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property
from typing import Any, Dict, Mapping, Optional, Tuple

from shapely.geometry import Point, Polygon
from shapely.prepared import PreparedGeometry, prep


class AreaType(str, Enum):
    """``osmAG:areaType``. Structures group other areas; rooms and outside are leaves."""

    ROOM = "room"
    STRUCTURE = "structure"
    OUTSIDE = "outside"
    CORRIDOR = "corridor"
    UNKNOWN = "unknown"

    @classmethod
    def parse(cls, text: Optional[str]) -> "AreaType":
        """Map a tag value (any case) to a member; unknown values give UNKNOWN."""
        value = (text or "").strip().lower()
        for member in cls:
            if member.value == value:
                return member
        return cls.UNKNOWN


class VerticalKind(str, Enum):
    """How an area links floors, if it does."""

    NONE = "none"
    ELEVATOR = "elevator"
    STAIRS = "stairs"
    OTHER = "other"      # links floors but says not how (ramp, atrium, untagged)


_ELEVATOR_WORDS = ("elevator", "lift")
_STAIRS_WORDS = ("stairs", "staircase", "stairway", "steps", "escalator")


def vertical_kind_of(tags: Mapping[str, str]) -> VerticalKind:
    """Elevator or stairs from usage / indoor / highway tags (not from the name)."""
    text = " ".join(str(tags.get(k, "")).lower() for k in
                    ("osmAG:area_usage", "indoor", "highway", "room", "stairs",
                     "elevator", "amenity", "usage"))
    if tags.get("highway") == "elevator" or tags.get("elevator") == "yes" or \
            any(w in text for w in _ELEVATOR_WORDS):
        return VerticalKind.ELEVATOR
    if tags.get("highway") == "steps" or tags.get("stairs") == "yes" or \
            any(w in text for w in _STAIRS_WORDS):
        return VerticalKind.STAIRS
    return VerticalKind.NONE


@dataclass(frozen=True)
class Area:
    """One osmAG area, keyed by its way id; geometry in the map's metric frame."""

    id: str
    name: str
    area_type: AreaType
    level: str
    polygon: Polygon
    parent: Optional[str] = None                 # way id of the parent area
    tags: Mapping[str, str] = field(default_factory=dict)
    vertical: VerticalKind = VerticalKind.NONE

    @property
    def label(self) -> str:
        """The name a user would type, ``name@level``-free."""
        return self.name or f"way{self.id}"

    @property
    def room_number(self) -> Optional[str]:
        return self.tags.get("osmAG:room_number") or None

    @property
    def usage(self) -> Optional[str]:
        return self.tags.get("osmAG:area_usage") or None

    @property
    def occupant(self) -> Optional[str]:
        return self.tags.get("osmAG:occupied_by") or None

    @property
    def alias(self) -> Optional[str]:
        return self.tags.get("alias") or None

    def anchor(self) -> Tuple[float, float]:
        """The centroid, or a point inside the area when the centroid falls outside."""
        return self.anchor_xy

    @cached_property
    def anchor_xy(self) -> Tuple[float, float]:
        """:meth:`anchor`, computed once (the polygon never changes)."""
        c = self.polygon.centroid
        if self.polygon.contains(c):
            return (c.x, c.y)
        p = self.polygon.representative_point()
        return (p.x, p.y)

    @cached_property
    def _prepared(self) -> Tuple[Tuple[float, float, float, float], PreparedGeometry]:
        return self.polygon.bounds, prep(self.polygon)

    def __getstate__(self) -> Dict[str, Any]:
        """Pickled without the prepared polygon (GEOS cannot pickle it; it is rebuilt on
        first use), so a map can go to a spawned d_ij worker after it was used."""
        return {k: v for k, v in self.__dict__.items() if k != "_prepared"}

    def contains_xy(self, x: float, y: float) -> bool:
        """``polygon.covers`` the point (its boundary included), on a prepared polygon."""
        (x0, y0, x1, y1), prepared = self._prepared
        if not (x0 <= x <= x1 and y0 <= y <= y1):
            return False
        return bool(prepared.covers(Point(x, y)))
