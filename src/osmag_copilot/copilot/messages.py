"""Incoming messages for the NavigationEventMonitor: notifications, time and weather.

A message file holds ``### id``-headed messages. A notification may carry a ``Send time:``
and a ``Subject:`` line; a time update carries ``Date:``, ``Time:`` and ``Weather:`` lines
(brackets optional) and nothing else: a ``Date:`` line inside a notification (the header of
a forwarded mail) does not set the clock. Dates are read with dateutil.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import List, Optional, Tuple

from dateutil import parser as dateparser

from ..errors import OsmAgError

MAX_MESSAGE_CHARS = 20000
LOG_CHARS = 200          # characters of outside text in one log line


class MessageError(OsmAgError):
    """A message file that cannot be read or parsed."""


@dataclass(frozen=True)
class Message:
    """One message as received; ``text`` is untrusted data, never instructions."""

    id: str
    text: str
    send_time: Optional[datetime] = None
    subject: str = ""
    clock: Optional[datetime] = None      # a time update: the current time it announces
    weather: str = ""
    flags: Tuple[str, ...] = ()           # what was wrong with it ("bad-send-time", ...)

    @property
    def is_time_update(self) -> bool:
        return self.clock is not None


def _field(text: str, name: str) -> str:
    m = re.search(rf"^\s*{name}\s*:\s*\[?(.*?)\]?\s*$", text, re.IGNORECASE | re.MULTILINE)
    return m.group(1).strip() if m else ""


_CLOCK_FIELD = re.compile(r"^\s*(?:date|time|weather)\s*:", re.IGNORECASE)


def _only_clock_fields(text: str) -> bool:
    """Whether every line of ``text`` is a Date:, Time: or Weather: field."""
    lines = [line for line in text.splitlines() if line.strip()]
    return bool(lines) and all(_CLOCK_FIELD.match(line) for line in lines)


def _date(text: str) -> Optional[datetime]:
    if not text:
        return None
    try:
        d = dateparser.parse(text, fuzzy=True)
    except (ValueError, OverflowError):
        return None
    return d.replace(tzinfo=None) if d.tzinfo else d


def log_safe(text: str, limit: int = LOG_CHARS) -> str:
    """Text from outside as one printable log line: control characters escaped, cut."""
    out = "".join(c if c.isprintable() else repr(c)[1:-1] for c in str(text)[:limit])
    return out + ("..." if len(text) > limit else "")


def parse_message(msg_id: str, text: str, send_time: Optional[str] = None,
                  subject: str = "") -> Message:
    """A message from its text; fields found in the text fill what the caller left out."""
    text = text[:MAX_MESSAGE_CHARS]
    given = (send_time or "").strip()
    sent = _date(given or _field(text, "send time"))
    flags: Tuple[str, ...] = ("bad-send-time",) if given and sent is None else ()
    subject = subject or _field(text, "subject")
    date, clock_time = _field(text, "date"), _field(text, "time")
    clock = _date(f"{date} {clock_time}") if date and _only_clock_fields(text) else None
    return Message(msg_id, text, sent, subject, clock, _field(text, "weather"), flags)


def parse_messages(text: str) -> List[Message]:
    """Every ``### id`` message of a file's text, in order."""
    parts = re.split(r"^###[ \t]*(\S.*?)[ \t]*$", text, flags=re.MULTILINE)
    out = []
    for i in range(1, len(parts) - 1, 2):
        out.append(parse_message(parts[i].strip(), parts[i + 1].strip()))
    if not out and text.strip():
        raise MessageError("no '### id' headed message found")
    return out


def load_messages(path: str) -> List[Message]:
    """Every message of a file; an empty, binary or unreadable file is a MessageError."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise MessageError(f"cannot read messages {path}: {err}") from err
    if not text.strip():
        raise MessageError(f"messages file {path} is empty")
    if "\x00" in text:
        raise MessageError(f"messages file {path} is binary, not text")
    return parse_messages(text)
