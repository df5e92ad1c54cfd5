"""Navigation events: what a notification means for the robot, and when.

An event names the areas to avoid (hard) and to try to avoid (soft) during a time window
(read from the text by :mod:`.time_window`).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from datetime import datetime
from typing import Any, Dict, Tuple

from dateutil import parser as dateparser


@dataclass(frozen=True)
class Event:
    """A tracked event; times are naive local datetimes."""

    name: str
    summary: str
    start: datetime
    end: datetime
    areas: Tuple[str, ...] = ()
    soft_areas: Tuple[str, ...] = ()
    source: str = ""
    reason: str = ""
    count: int = 1                        # notices merged into this event
    flags: Tuple[str, ...] = ()           # e.g. "future-send-time", "merged-at-bound"

    def active(self, now: datetime) -> bool:
        return self.start <= now <= self.end

    def expired(self, now: datetime) -> bool:
        return now > self.end

    def to_json(self) -> Dict[str, Any]:
        d = asdict(self)
        d["start"], d["end"] = self.start.isoformat(), self.end.isoformat()
        d["areas"], d["soft_areas"] = list(self.areas), list(self.soft_areas)
        d["flags"] = list(self.flags)
        return d

    @staticmethod
    def from_json(d: Dict[str, Any]) -> "Event":
        return Event(str(d["name"]), str(d.get("summary", "")),
                     dateparser.isoparse(d["start"]), dateparser.isoparse(d["end"]),
                     tuple(d.get("areas", ())), tuple(d.get("soft_areas", ())),
                     str(d.get("source", "")), str(d.get("reason", "")),
                     int(d.get("count", 1)), tuple(str(f) for f in d.get("flags", ())))


__all__ = ["Event"]
