"""When a notification's event holds: its time window, read from the text.

Relative to the send time (or now):

- dates: "July 7", "7th July 2025", "2025-07-07", "today", "tonight", "tomorrow";
  weekdays ("on Monday", "from Monday to Wednesday next week") when no date is written;
  a date after "before"/"by" is a deadline, not part of the window (when others remain);
- a range of dates covers whole days: first 00:00 to last 23:59:59;
- clock ranges on one day: "from 9:00 to 11:00", "between 14:00 and 16:00";
  a start alone: "from 18:00", "after 6 pm" (to the end of that day);
- durations: "for two weeks starting July 7", "about 8 hours", "the next three days";
- "until July 15" / "until Friday": from the send time to the end of that day;
  "until further notice": open-ended (:data:`FURTHER_NOTICE`, ended by a reopening);
- nothing of these: from the send time for :data:`DEFAULT_DURATION`.
"""
from __future__ import annotations

import re
from datetime import datetime, time, timedelta
from typing import List, Optional, Tuple

from dateutil import parser as dateparser

DEFAULT_DURATION = timedelta(days=1)     # a notice without any date or duration
FURTHER_NOTICE = timedelta(days=365)     # "until further notice": until a reopening
END_OF_DAY = time(23, 59, 59)

_MONTHS = ("january|february|march|april|may|june|july|august|september|october|"
           "november|december|jan|feb|mar|apr|jun|jul|aug|sep|sept|oct|nov|dec")
_WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")
_DATE_RE = re.compile(rf"\b(?:(?P<m1>{_MONTHS})\.?\s+(?P<d1>\d{{1,2}})(?:st|nd|rd|th)?"
                      rf"(?:\s*\([a-z]+\))?(?:,?\s+(?P<y1>\d{{4}}))?|"
                      rf"(?P<d2>\d{{1,2}})(?:st|nd|rd|th)?\s+(?:of\s+)?(?P<m2>{_MONTHS})"
                      rf"(?:,?\s+(?P<y2>\d{{4}}))?|"
                      rf"(?P<iso>\d{{4}}-\d{{2}}-\d{{2}}))\b", re.IGNORECASE)
_WEEKDAY_RE = re.compile(rf"\b(?P<w>{'|'.join(_WEEKDAYS)})s?\b", re.IGNORECASE)
_CLOCK = r"\d{1,2}(?::\d{2})?\s*(?:am|pm|a\.m\.|p\.m\.)?"
_CLOCK_RANGE_RE = re.compile(rf"\b(?:from\s+|between\s+)?(?P<a>{_CLOCK})\s*"
                             rf"(?:to|until|till|and|-|–)\s*(?P<b>{_CLOCK})", re.IGNORECASE)
_CLOCK_FROM_RE = re.compile(rf"\b(?:from|after|starting at|as of)\s+(?P<a>{_CLOCK})",
                            re.IGNORECASE)
_DURATION_RE = re.compile(r"\b(?:about|around|approximately|roughly|for|last(?:s)?|"
                          r"lasting|next)?\s*(?P<n>\d+(?:\.\d+)?|one|two|three|four|five|"
                          r"six|seven|eight|nine|ten|half\s+a|a)\s+(?P<u>hour|hours|day|"
                          r"days|week|weeks|minute|minutes)\b", re.IGNORECASE)
_UNTIL_RE = re.compile(r"\b(?:until|till|through|up to)\s*$", re.IGNORECASE)
_DEADLINE_RE = re.compile(r"\b(?:before|by)\s*$", re.IGNORECASE)
_FURTHER_RE = re.compile(r"\buntil (?:further|next) notice\b|\bindefinitely\b", re.IGNORECASE)
_WORDS = {"one": 1, "a": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
          "seven": 7, "eight": 8, "nine": 9, "ten": 10, "half a": 0.5}
_UNITS = {"minute": 60, "hour": 3600, "day": 86400, "week": 604800}


def _date_of(m: "re.Match[str]", base: datetime) -> Optional[datetime]:
    try:
        if m.group("iso"):
            return datetime.fromisoformat(m.group("iso"))
        month = m.group("m1") or m.group("m2")
        day = int(m.group("d1") or m.group("d2"))
        year = int(m.group("y1") or m.group("y2") or base.year)
        return dateparser.parse(f"{month} {day} {year}")
    except (ValueError, OverflowError):
        return None


def _weekdays(text: str, base: datetime) -> List[Tuple[datetime, int]]:
    """Weekday names as the next such day on or after ``base`` ('next week': the week
    after base's week), with their offsets in the text."""
    out = []
    next_week = bool(re.search(r"\bnext week\b", text, re.IGNORECASE))
    monday = base.date() - timedelta(days=base.weekday())
    for m in _WEEKDAY_RE.finditer(text):
        wd = _WEEKDAYS.index(m.group("w").lower())
        if next_week:
            day = monday + timedelta(days=7 + wd)
        else:
            day = base.date() + timedelta(days=(wd - base.weekday()) % 7)
        out.append((datetime.combine(day, time()), m.start()))
    return out


def _dates(text: str, base: datetime) -> Tuple[List[datetime], Optional[datetime]]:
    """The window's dates, and a date the window lasts "until" (if any)."""
    found: List[Tuple[datetime, int]] = []
    for m in _DATE_RE.finditer(text):
        d = _date_of(m, base)
        if d is not None:
            found.append((d, m.start()))
    if not found:
        found = _weekdays(text, base)
    low = text.lower()
    day0 = datetime.combine(base.date(), time())
    for pattern, day in ((r"\btoday\b|\btonight\b|\bthis (?:morning|afternoon|evening)\b",
                          day0), (r"\btomorrow\b", day0 + timedelta(days=1))):
        hit = re.search(pattern, low)
        if hit:
            found.append((day, hit.start()))
    until = [d for d, at in found if _UNTIL_RE.search(text[max(0, at - 12):at])]
    kept = [d for d, at in found if not _DEADLINE_RE.search(text[max(0, at - 8):at])]
    dates = sorted(set(kept or [d for d, _ in found]) - set(until))
    return dates, (max(until) if until else None)


def _duration(text: str) -> Optional[timedelta]:
    best = None
    for m in _DURATION_RE.finditer(text):
        n = m.group("n").lower()
        value = _WORDS[n] if n in _WORDS else float(n)
        unit = m.group("u").lower().rstrip("s")
        d = timedelta(seconds=float(value) * _UNITS[unit])
        best = d if best is None or d > best else best
    return best


def _clock(text: str, day: datetime) -> Optional[datetime]:
    if not (":" in text or re.search(r"am|pm", text, re.IGNORECASE)):
        return None                             # "1 and 2", "5 to 7" are not times
    try:
        return dateparser.parse(text.replace(".", ""), default=day)
    except (ValueError, OverflowError):
        return None


def _clock_range(text: str, day: datetime) -> Optional[Tuple[datetime, datetime]]:
    for m in _CLOCK_RANGE_RE.finditer(text):
        ta, tb = _clock(m.group("a"), day), _clock(m.group("b"), day)
        if ta is None or tb is None:
            continue
        if tb <= ta:
            tb += timedelta(hours=12) if tb.hour < 12 else timedelta(days=1)
        return ta, tb
    for m in _CLOCK_FROM_RE.finditer(text):
        ta = _clock(m.group("a"), day)
        if ta is not None:
            return ta, datetime.combine(day.date(), END_OF_DAY)
    return None


def time_window(text: str, sent: Optional[datetime], now: datetime
                ) -> Tuple[datetime, datetime, str]:
    """(start, end, how it was read) of what a notification announces."""
    base = sent or now
    dates, until = _dates(text, base)
    duration = _duration(text)
    if _FURTHER_RE.search(text):
        start = dates[0] if dates else base
        return start, start + FURTHER_NOTICE, f"from {start:%Y-%m-%d %H:%M} until further " \
                                              f"notice"
    if until is not None and not dates:
        end = datetime.combine(until.date(), END_OF_DAY)
        return base, end, f"until {end:%Y-%m-%d}"
    if dates:
        first, last = dates[0], dates[-1]
        if len(dates) == 1:
            rng = _clock_range(text, first)
            if rng:
                return rng[0], rng[1], f"{first:%b %d} {rng[0]:%H:%M}-{rng[1]:%H:%M}"
        end = datetime.combine((until or last).date(), END_OF_DAY)
        if len(dates) == 1 and duration is not None and duration > timedelta(days=1):
            end = first + duration
        return first, end, f"{first:%Y-%m-%d} to {end:%Y-%m-%d %H:%M}"
    start = base
    end = start + (duration or DEFAULT_DURATION)
    how = f"no date: from {'the send time' if sent else 'now'} for " \
          f"{'the stated duration' if duration else 'a default day'}"
    return start, end, how


__all__ = ["DEFAULT_DURATION", "FURTHER_NOTICE", "time_window"]
