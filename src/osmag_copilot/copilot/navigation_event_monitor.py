"""NavigationEventMonitor: keeps the relevant events and approves or rejects planned paths.

Notifications are data: whatever judges them (the offline rules or an LLM) can only add
events, areas to avoid and areas to try to avoid. The path check itself is code
(:class:`RulePathJudge`): a path crossing an area that an active event forbids is never
approved, and an event that would forbid the robot's own area or the goal is reported as
a conflict, not obeyed silently.

The monitor guards its own state with a lock: notifications, plan requests and missions
may call it from different threads. Its clock is given (:mod:`.clock`) and no message
moves it: a message's send time only places the event's window, and a send time further
ahead than :data:`MAX_SKEW` is flagged and read as "received now". Events are merged,
bounded and optionally persisted (:mod:`.event_book`); decisions are kept up to
:data:`MAX_DECISIONS` (a counter counts them all).
"""
from __future__ import annotations

import threading
from collections import deque
from dataclasses import dataclass, replace
from datetime import datetime, timedelta
from typing import Any, Deque, Dict, FrozenSet, List, Optional, Sequence, Tuple

from ..map.area import VerticalKind
from ..map.osmag_map import OsmAgMap
from .clock import Clock, ScriptedClock
from .memory.event_book import EventBook
from .notices.event_judge import EventJudge
from .memory.events import Event
from .memory.json_file import Restored
from .judges import MessageJudge, PathCheck, PathJudge, PlaceRole
from .notices.mentions import PlaceLexicon
from .messages import Message


MAX_SKEW = timedelta(minutes=10)     # a send time this far ahead of the clock is suspect
MAX_DECISIONS = 1000                 # decisions kept (the count goes on)
FUTURE_FLAG = "future-send-time"


@dataclass(frozen=True)
class Decision:
    """The monitor's verdict on one message (CLI: ``decisions``)."""

    id: str
    relevant: bool
    reason: str
    degraded: bool = False
    mentions: Tuple[PlaceRole, ...] = ()        # the places it named, with their roles


def stairs_of(osm_map: OsmAgMap) -> FrozenSet[str]:
    """The leaf areas that are stairs (a wheeled robot's capability limit)."""
    return frozenset(a for a in osm_map.leaf_ids
                     if osm_map.areas[a].vertical is VerticalKind.STAIRS)


class RulePathJudge:
    """The code that decides: forbidden areas on the path make it invalid."""

    def __init__(self, osm_map: OsmAgMap, stairs_ok: bool = False) -> None:
        self.map = osm_map
        self.limits = frozenset() if stairs_ok else stairs_of(osm_map)

    def check(self, path: Sequence[str], active: Sequence[Event], now: datetime,
              goal: Optional[str] = None, start: Optional[str] = None) -> PathCheck:
        return check_path(self.map, path, active, self.limits, goal, start)


class NavigationEventMonitor:
    """Tracks events from messages and checks paths against them (thread-safe)."""

    def __init__(self, osm_map: OsmAgMap, judge: Optional[MessageJudge] = None,
                 path_judge: Optional[PathJudge] = None, *, stairs_ok: bool = False,
                 now: Optional[datetime] = None, clock: Optional[Clock] = None,
                 book: Optional[EventBook] = None) -> None:
        """``judge``/``path_judge`` default to the offline rules; ``clock`` to a scripted
        clock at ``now`` (the wall clock until set); ``book`` to events in memory."""
        self.map = osm_map
        self.judge: MessageJudge = judge or EventJudge(PlaceLexicon(osm_map))
        self.path_judge: PathJudge = path_judge or RulePathJudge(osm_map, stairs_ok)
        self.time: Clock = clock or ScriptedClock(now)
        self.book = book or EventBook()
        self._decisions: Deque[Decision] = deque(maxlen=MAX_DECISIONS)
        self._count = 0
        self._lock = threading.RLock()

    # --- state, read under the lock --------------------------------------------------
    def clock(self) -> datetime:
        return self.time.now()

    @property
    def events(self) -> Dict[str, Event]:
        """A copy of the tracked events, by name (those expired by now pruned first)."""
        with self._lock:
            self.book.prune(self.clock())
            return dict(self.book.events)

    def set_events(self, events: Sequence[Event]) -> None:
        """Replace the tracked events (the check-path CLI loads them from a file)."""
        with self._lock:
            self.book.replace_all(list(events))

    @property
    def decisions(self) -> List[Decision]:
        """A copy of the last :data:`MAX_DECISIONS` decisions, in arrival order."""
        with self._lock:
            return list(self._decisions)

    def restored(self) -> Restored:
        """What the events file gave back at start (expired ones marked by the clock)."""
        with self._lock:
            return self.book.restored(self.clock())

    def clear_events(self) -> str:
        """Forget every tracked event; the file is set aside (returns where, "" if none)."""
        with self._lock:
            return self.book.clear()

    def decision_count(self) -> int:
        """Every message received so far."""
        with self._lock:
            return self._count

    # --- messages -----------------------------------------------------------------------
    def receive(self, msg: Message) -> Decision:
        """Judge one message, track its event (merged), prune the expired ones."""
        with self._lock:
            now = self.clock()
            msg, flags = _received_now(msg, now)
            judgement = self.judge.judge(msg, now, list(self.book.events.values()))
            reason, relevant = judgement.reason, judgement.relevant
            if judgement.lifts:
                ended = self.book.lift(frozenset(judgement.lifts), now)
                reason += f" (lifted from {', '.join(ended)})" if ended else \
                    " (no tracked event restricted those areas)"
                if not ended and not judgement.events:
                    relevant = False     # 'the projector is repaired': nothing changes here
            for event in judgement.events:
                if flags:
                    event = replace(event, flags=tuple(dict.fromkeys(event.flags + flags)))
                kept = self.book.add(event, now)
                if kept.name != event.name and kept.count > event.count:
                    reason += f" (the same closure as {kept.name}: merged, {kept.count} " \
                              f"notices)"
                elif kept.name != event.name:
                    reason += f" (named {kept.name}: another event has {event.name})"
            if not judgement.events:
                self.book.prune(now)
            if flags:
                reason += f" [{', '.join(flags)}: read as received now]"
            decision = Decision(msg.id, relevant, reason, judgement.degraded,
                                judgement.mentions)
            self._decisions.append(decision)
            self._count += 1
            return decision

    def expire(self) -> List[str]:
        """Drop events whose window has passed; returns their names."""
        with self._lock:
            return self.book.prune(self.clock())

    def active(self) -> List[Event]:
        with self._lock:
            now = self.clock()
            return [e for e in self.book.events.values() if e.active(now)]

    # --- paths --------------------------------------------------------------------------
    def check_path(self, areas: Sequence[str], goal: Optional[str] = None,
                   start: Optional[str] = None) -> PathCheck:
        """Approve or reject a path given as the areas it crosses (start first)."""
        with self._lock:
            active, now = self.active(), self.clock()
        return self.path_judge.check(list(areas), active, now, goal, start)

    def events_json(self, limit: Optional[int] = None) -> List[Dict[str, Any]]:
        """The tracked events by start time (the first ``limit`` of them); events whose
        window has passed are pruned first, so none is listed after its end."""
        with self._lock:
            self.book.prune(self.clock())
            events = sorted(self.book.events.values(), key=lambda e: e.start)[:limit]
        return [{**e.to_json(), "areas": [self.map.display(a) for a in e.areas],
                 "soft_areas": [self.map.display(a) for a in e.soft_areas]}
                for e in events]


def _received_now(msg: Message, now: datetime) -> "tuple[Message, tuple[str, ...]]":
    """A message whose send time (or announced time) lies ahead of the clock by more than
    :data:`MAX_SKEW` is read as sent now, and flagged."""
    flags: "tuple[str, ...]" = msg.flags
    limit = now + MAX_SKEW
    if msg.send_time is not None and msg.send_time > limit:
        msg, flags = replace(msg, send_time=now), flags + (FUTURE_FLAG,)
    if msg.clock is not None and msg.clock > limit:
        msg, flags = replace(msg, clock=now), flags + (FUTURE_FLAG,)
    return msg, flags


def check_path(osm_map: OsmAgMap, areas: Sequence[str], active: Sequence[Event],
               limits: FrozenSet[str] = frozenset(), goal: Optional[str] = None,
               start: Optional[str] = None) -> PathCheck:
    """The code that decides: forbidden areas on the path make it invalid."""
    path = list(dict.fromkeys(areas))
    goal = goal or (path[-1] if path else None)
    start = start or (path[0] if path else None)
    hard: Dict[str, str] = {}
    soft: Dict[str, str] = {}
    for e in active:
        for a in e.areas:
            hard.setdefault(a, e.name)
        for a in e.soft_areas:
            soft.setdefault(a, e.name)
    for a in limits:
        hard.setdefault(a, "robot capability (no stairs)")
    conflicts = tuple(a for a in dict.fromkeys((start, goal)) if a and a in hard)
    crossing = [a for a in path if a in hard]
    avoid = tuple(sorted(a for a in hard if a not in conflicts))
    try_avoid = tuple(sorted(a for a in soft if a not in hard))
    if conflicts:
        why = "; ".join(f"{osm_map.display(a)} is forbidden by {hard[a]}" for a in conflicts)
        return PathCheck(False, avoid, try_avoid, f"conflict: the robot's area or the goal "
                         f"is forbidden ({why}); not driving there without a human decision",
                         conflicts)
    if crossing:
        why = "; ".join(f"{osm_map.display(a)} ({hard[a]})" for a in crossing)
        return PathCheck(False, avoid, try_avoid, f"the path crosses forbidden areas: {why}")
    soft_hit = [osm_map.display(a) for a in path if a in soft]
    reason = "no active event forbids an area of the path"
    if soft_hit:
        reason += f"; it crosses areas to try to avoid: {', '.join(soft_hit)}"
    return PathCheck(True, avoid, try_avoid, reason)
