"""The tracked events: merged, bounded and kept on disk.

- **Merged.** A new event with the same effect as a tracked one (the same areas to avoid
  and to try to avoid) and a window that overlaps or touches its window is the same
  closure: the tracked event's window grows to cover both and its count goes up. Repeated
  or near-duplicate notices therefore make one event.
- **Bounded.** Expired events are pruned on every change. Past :data:`MAX_EVENTS` live
  events a new one is merged into the most similar tracked one, taking the union of their
  areas and windows: the bound can only widen a restriction, never lift one.
- **Persisted.** With a path, every change is written (locked, atomic: :mod:`.json_file`)
  and the events are read back on start, so a restart forgets no closure. Given the map,
  the file records its content hash and is read back only on that map (a file of another
  map, or an older file naming areas this map lacks, is set aside: :mod:`.json_file`).
- **Named once.** A new event never replaces a tracked event of another effect that has
  its name (a restarted node numbering its messages from 1 again): it is renamed
  ``NAME#2``. :meth:`EventBook.last_serial` tells a node where its numbering stopped.
"""
from __future__ import annotations

import re
from dataclasses import replace
from datetime import datetime
from typing import Dict, FrozenSet, List, Optional, Tuple

from ...errors import OsmAgError
from ...map.osmag_map import OsmAgMap
from .events import Event
from .json_file import Doc, LockedJsonFile, Restored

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

    def __init__(self, path: str = "", max_events: int = MAX_EVENTS,
                 osm_map: Optional[OsmAgMap] = None, clear: bool = False) -> None:
        """``osm_map`` binds the file to that map; ``clear`` sets the file aside at start
        (the node's ``clear_events``) instead of restoring it."""
        self.file = LockedJsonFile(path, EventStoreError, "events",
                                   osm_map.content_hash if osm_map else "",
                                   osm_map.source if osm_map else "") if path else None
        self.max_events = max_events
        self.events: Dict[str, Event] = {}
        self._restored: List[Event] = []
        self._warning = self._cleared = ""
        if self.file is not None:
            claim = self.file.claim(lambda doc: _unknown_areas(doc, osm_map))
            self.events, self._warning = _from_doc(claim.doc), claim.warning
            self._restored = list(self.events.values())
            if clear:
                self._cleared = self.clear() or "(no file)"

    def restored(self, now: Optional[datetime] = None) -> Restored:
        """What the file gave back at start (each ``NAME until END``; expired at ``now``
        marked), and why it was set aside if it was."""
        items = tuple(f"{e.name} until {e.end.isoformat(' ', 'minutes')}"
                      + (" (expired)" if now is not None and e.expired(now) else "")
                      for e in sorted(self._restored, key=lambda e: e.start))
        return Restored("events", str(self.file.path) if self.file else "",
                        len(self._restored), items, self._warning, self._cleared)

    def clear(self) -> str:
        """Forget every event; the file is set aside (``FILE.cleared-TIME``), not deleted.
        Returns where it went ("" when there was none)."""
        self.events = {}
        return self.file.set_aside() if self.file is not None else ""

    def last_serial(self, prefix: str) -> int:
        """The highest N of the message ids ``PREFIX{N}:...`` in the tracked events' names
        and sources (0: none): a restarted node numbers its messages on from there."""
        pattern = re.compile(rf"^{re.escape(prefix)}(\d+):")
        ids = [i for e in self.events.values() for i in [e.name] + e.source.split(",")]
        return max((int(m.group(1)) for m in map(pattern.match, ids) if m), default=0)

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
            kept = _free_name(event, self.events)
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


def _free_name(event: Event, held: Dict[str, Event]) -> Event:
    """``event``, renamed ``NAME#k`` when another tracked event has its name."""
    if event.name not in held:
        return event
    k = 2
    while f"{event.name}#{k}" in held:
        k += 1
    return replace(event, name=f"{event.name}#{k}")


def _unknown_areas(doc: Doc, osm_map: Optional[OsmAgMap]) -> List[str]:
    """The area ids the file's events name that ``osm_map`` lacks (an unstamped file)."""
    if osm_map is None:
        return []
    ids = {a for e in _from_doc(doc).values() for a in e.areas + e.soft_areas}
    return sorted(a for a in ids if a not in osm_map.areas)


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
