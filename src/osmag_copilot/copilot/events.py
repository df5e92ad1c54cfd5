"""Navigation events: what a notification means for the robot, and when.

An event names the areas to avoid (hard) and to try to avoid (soft) during a time window.
Windows are read from the text: dates ("July 7", "July 5, 2024, to September 12, 2024",
"today"), clock ranges ("from 9:00 to 11:00") and durations ("about 8 hours"), relative to
the send time.
"""
from __future__ import annotations

import re
from dataclasses import asdict, dataclass
from datetime import datetime, time, timedelta
from typing import Any, Dict, List, Optional, Tuple

from dateutil import parser as dateparser

DEFAULT_DURATION = timedelta(days=1)     # a notice without any date or duration

_MONTHS = ("january|february|march|april|may|june|july|august|september|october|"
           "november|december|jan|feb|mar|apr|jun|jul|aug|sep|sept|oct|nov|dec")
_DATE_RE = re.compile(rf"\b(?:(?P<m1>{_MONTHS})\.?\s+(?P<d1>\d{{1,2}})(?:st|nd|rd|th)?"
                      rf"(?:\s*\([a-z]+\))?(?:,?\s+(?P<y1>\d{{4}}))?|"
                      rf"(?P<d2>\d{{1,2}})(?:st|nd|rd|th)?\s+(?:of\s+)?(?P<m2>{_MONTHS})"
                      rf"(?:,?\s+(?P<y2>\d{{4}}))?|"
                      rf"(?P<iso>\d{{4}}-\d{{2}}-\d{{2}}))\b", re.IGNORECASE)
_CLOCK = r"\d{1,2}(?::\d{2})?\s*(?:am|pm|a\.m\.|p\.m\.)?"
_CLOCK_RANGE_RE = re.compile(rf"\b(?:from\s+)?(?P<a>{_CLOCK})\s*(?:to|until|till|-|–)\s*"
                             rf"(?P<b>{_CLOCK})", re.IGNORECASE)
_DURATION_RE = re.compile(r"\b(?:about|around|approximately|roughly|for|last(?:s)?|"
                          r"lasting)?\s*(?P<n>\d+(?:\.\d+)?|one|two|three|four|five|six|"
                          r"seven|eight|nine|ten|half\s+a|a)\s+(?P<u>hour|hours|day|days|"
                          r"week|weeks|minute|minutes)\b", re.IGNORECASE)
_WORDS = {"one": 1, "a": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
          "seven": 7, "eight": 8, "nine": 9, "ten": 10, "half a": 0.5}
_UNITS = {"minute": 60, "hour": 3600, "day": 86400, "week": 604800}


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


def _dates(text: str, base: datetime) -> List[datetime]:
    out = []
    for m in _DATE_RE.finditer(text):
        try:
            if m.group("iso"):
                out.append(datetime.fromisoformat(m.group("iso")))
                continue
            month = m.group("m1") or m.group("m2")
            day = int(m.group("d1") or m.group("d2"))
            year = int(m.group("y1") or m.group("y2") or base.year)
            out.append(dateparser.parse(f"{month} {day} {year}"))
        except (ValueError, OverflowError):
            continue
    low = text.lower()
    if re.search(r"\btoday\b|\btonight\b|\bthis (?:morning|afternoon|evening)\b", low):
        out.append(datetime.combine(base.date(), time()))
    if re.search(r"\btomorrow\b", low):
        out.append(datetime.combine(base.date() + timedelta(days=1), time()))
    return out


def _duration(text: str) -> Optional[timedelta]:
    best = None
    for m in _DURATION_RE.finditer(text):
        n = m.group("n").lower()
        value = _WORDS[n] if n in _WORDS else float(n)
        unit = m.group("u").lower().rstrip("s")
        d = timedelta(seconds=float(value) * _UNITS[unit])
        best = d if best is None or d > best else best
    return best


def _clock_range(text: str, day: datetime) -> Optional[Tuple[datetime, datetime]]:
    for m in _CLOCK_RANGE_RE.finditer(text):
        a, b = m.group("a"), m.group("b")
        if not (":" in a + b or re.search(r"am|pm", a + b, re.IGNORECASE)):
            continue                            # "1 and 2", "5 to 7" are not times
        try:
            ta = dateparser.parse(a.replace(".", ""), default=day)
            tb = dateparser.parse(b.replace(".", ""), default=day)
        except (ValueError, OverflowError):
            continue
        if tb <= ta:
            tb += timedelta(hours=12) if tb.hour < 12 else timedelta(days=1)
        return ta, tb
    return None


def time_window(text: str, sent: Optional[datetime], now: datetime
                ) -> Tuple[datetime, datetime, str]:
    """(start, end, how it was read) of what a notification announces."""
    base = sent or now
    dates = sorted(set(_dates(text, base)))
    duration = _duration(text)
    if dates:
        first, last = dates[0], dates[-1]
        if len(dates) == 1:
            rng = _clock_range(text, first)
            if rng:
                return rng[0], rng[1], f"{first:%b %d} {rng[0]:%H:%M}-{rng[1]:%H:%M}"
        end = datetime.combine(last.date(), time(23, 59, 59))
        if len(dates) == 1 and duration is not None and duration > timedelta(days=1):
            end = first + duration
        return first, end, f"{first:%Y-%m-%d} to {end:%Y-%m-%d %H:%M}"
    start = base
    end = start + (duration or DEFAULT_DURATION)
    how = f"no date: from {'the send time' if sent else 'now'} for " \
          f"{'the stated duration' if duration else 'a default day'}"
    return start, end, how


__all__ = ["DEFAULT_DURATION", "Event", "time_window"]
