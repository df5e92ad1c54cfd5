"""The tracked events: merged, bounded and kept on disk.

- **Merged.** A new event with the same effect as a tracked one (the same areas to avoid
  and to try to avoid) and a window that overlaps or touches its window is the same
  closure: the tracked event's window grows to cover both and its count goes up. Repeated
  or near-duplicate notices therefore make one event.
- **Bounded.** Expired events are pruned on every change. Past :data:`MAX_EVENTS` live
  events a new one is merged into the most similar tracked one, taking the union of their
  areas and windows: the bound can only widen a restriction, never lift one.
- **Persisted.** With a path, every change is written (locked, atomic: :mod:`.json_file`)
  and the events are read back on start, so a restart forgets no closure.
"""
from __future__ import annotations

from dataclasses import replace
from datetime import datetime
from typing import Dict, FrozenSet, List, Tuple

from ..errors import OsmAgError
from .events import Event
from .json_file import Doc, LockedJsonFile

MAX_EVENTS = 256          # live events tracked at once (beyond: merged, never dropped)
MAX_SOURCES_SHOWN = 5     # message ids kept in an event's ``source``


class EventStoreError(OsmAgError):
    """The events file cannot be read or written."""


def _effect(e: Event) -> Tuple[object, ...]:
    """What an event restricts, where and when (not how often it was announced)."""
    return (e.areas, e.soft_areas, e.start, e.end, e.flags)


def _same_effect(a: Event, b: Event) -> bool:
    return set(a.areas) == set(b.areas) and set(a.soft_areas) == set(b.soft_areas)


def _overlap(a: Event, b: Event) -> bool:
    return a.start <= b.end and b.start <= a.end


def _similarity(a: Event, b: Event) -> float:
    sa, sb = set(a.areas) | set(a.soft_areas), set(b.areas) | set(b.soft_areas)
    return len(sa & sb) / max(len(sa | sb), 1)


def _sources(a: str, b: str) -> str:
    ids = list(dict.fromkeys([s for s in (a.split(",") + b.split(",")) if s]))
    return ",".join(ids[:MAX_SOURCES_SHOWN])


def combine(kept: Event, new: Event, flag: str = "") -> Event:
    """``kept`` widened to cover ``new``: union of windows and areas (hard wins over soft)."""
    hard = set(kept.areas) | set(new.areas)
    soft = (set(kept.soft_areas) | set(new.soft_areas)) - hard
    flags = tuple(dict.fromkeys(kept.flags + new.flags + ((flag,) if flag else ())))
    return replace(kept, start=min(kept.start, new.start), end=max(kept.end, new.end),
                   areas=tuple(sorted(hard)), soft_areas=tuple(sorted(soft)),
                   source=_sources(kept.source, new.source), count=kept.count + new.count,
                   flags=flags)


class EventBook:
    """Events by name; not thread-safe on its own (the monitor holds its lock)."""

    def __init__(self, path: str = "", max_events: int = MAX_EVENTS) -> None:
        self.file = LockedJsonFile(path, EventStoreError, "events") if path else None
        self.max_events = max_events
        self.events: Dict[str, Event] = {}
        if self.file is not None:
            self.events = _from_doc(self.file.read())

    def add(self, event: Event, now: datetime) -> Event:
        """Track ``event`` (merged where it is the same closure); returns what is kept."""
        self.prune(now, save=False)
        twin = next((e for e in self.events.values()
                     if _same_effect(e, event) and _overlap(e, event)), None)
        if twin is not None:
            kept = combine(twin, event)
        elif len(self.events) >= self.max_events:
            twin = max(self.events.values(), key=lambda e: _similarity(e, event))
            kept = combine(twin, event, "merged-at-bound")
        else:
            kept = event
        self.events[kept.name] = kept
        if twin is None or _effect(twin) != _effect(kept):
            self.save()            # a new or widened restriction; a repeat only counts
        return kept

    def lift(self, areas: FrozenSet[str], now: datetime) -> List[str]:
        """An end notice: ``areas`` leave every tracked event; an event left restricting
        nothing ends. Returns the names of the events it changed."""
        changed = []
        for name, e in list(self.events.items()):
            hard = tuple(a for a in e.areas if a not in areas)
            soft = tuple(a for a in e.soft_areas if a not in areas)
            if (hard, soft) == (e.areas, e.soft_areas):
                continue
            changed.append(name)
            if hard or soft:
                self.events[name] = replace(e, areas=hard, soft_areas=soft)
            else:
                del self.events[name]
        self.prune(now, save=False)
        if changed:
            self.save()
        return changed

    def replace_all(self, events: List[Event]) -> None:
        """Take these events (a fleet's state, a file); written only when they differ."""
        new = {e.name: e for e in events}
        if new == self.events:
            return
        self.events = new
        self.save()

    def prune(self, now: datetime, save: bool = True) -> List[str]:
        """Drop the events whose window has passed; returns their names."""
        gone = [n for n, e in self.events.items() if e.expired(now)]
        for n in gone:
            del self.events[n]
        if gone and save:
            self.save()
        return gone

    def save(self) -> None:
        if self.file is not None:
            doc = {"events": [e.to_json() for e in self.events.values()]}
            self.file.update(lambda _old: doc)


def _from_doc(doc: Doc) -> Dict[str, Event]:
    out: Dict[str, Event] = {}
    items = doc.get("events", [])
    if not isinstance(items, list):
        raise EventStoreError("events file: 'events' is not a list")
    for item in items:
        try:
            e = Event.from_json(item)
        except (KeyError, TypeError, ValueError) as err:
            raise EventStoreError(f"events file: a bad event ({err})") from err
        out[e.name] = e
    return out
