"""Passages of an osmAG map: doors and openings between two areas."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from typing import Mapping, Optional, Tuple

Point2 = Tuple[float, float]


class PassageType(str, Enum):
    """``osmAG:passage_type``: how the door opens (the PassageCostEvaluator weighs it)."""

    HANDLE = "handle"
    AUTOMATIC = "automatic"
    SLIDING = "sliding_door"
    OPENING = "opening"
    UNKNOWN = "unknown"

    @classmethod
    def parse(cls, text: Optional[str]) -> "PassageType":
        value = (text or "").strip().lower().replace(" ", "_").replace("-", "_")
        aliases = {"sliding": cls.SLIDING, "slide": cls.SLIDING, "auto": cls.AUTOMATIC,
                   "no": cls.OPENING, "none": cls.OPENING, "open": cls.OPENING}
        for member in cls:
            if member.value == value:
                return member
        return aliases.get(value, cls.UNKNOWN)


@dataclass(frozen=True)
class Passage:
    """A passage between two areas (way ids), a segment in metres.

    ``from_level``/``to_level`` are the floors on each side: equal for a door, different
    for an osmAG-standard inter-floor passage joining an area per floor.
    """

    id: str
    name: str
    from_area: str
    to_area: str
    a: Point2
    b: Point2
    from_level: str
    to_level: str
    passage_type: PassageType = PassageType.UNKNOWN
    tags: Mapping[str, str] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return self.name or f"way{self.id}"

    @property
    def midpoint(self) -> Point2:
        return ((self.a[0] + self.b[0]) / 2.0, (self.a[1] + self.b[1]) / 2.0)

    @property
    def width(self) -> float:
        return math.hypot(self.b[0] - self.a[0], self.b[1] - self.a[1])

    @property
    def heading(self) -> float:
        """Yaw (rad) of the segment direction a→b."""
        return math.atan2(self.b[1] - self.a[1], self.b[0] - self.a[0])

    @property
    def inter_floor(self) -> bool:
        return self.from_level != self.to_level

    def other(self, area_id: str) -> str:
        """The area on the other side of ``area_id``."""
        return self.to_area if area_id == self.from_area else self.from_area

    def level_in(self, area_id: str) -> str:
        """The floor of this passage seen from ``area_id``."""
        return self.from_level if area_id == self.from_area else self.to_level
