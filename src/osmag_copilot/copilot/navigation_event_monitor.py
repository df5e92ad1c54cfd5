"""NavigationEventMonitor: keeps the relevant events and approves or rejects planned paths.

Notifications are data: whatever judges them (the offline rules or an LLM) can only add
events, areas to avoid and areas to try to avoid. The path check itself is code
(:class:`RulePathJudge`): a path crossing an area that an active event forbids is never
approved, and an event that would forbid the robot's own area or the goal is reported as
a conflict, not obeyed silently.

The monitor guards its own state with a lock: notifications, plan requests and missions
may call it from different threads.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass
from datetime import datetime
from typing import Any, Dict, FrozenSet, List, Optional, Sequence

from ..map.area import VerticalKind
from ..map.osmag_map import OsmAgMap
from .event_judge import EventJudge
from .events import Event
from .judges import Judgement, MessageJudge, PathCheck, PathJudge
from .mentions import PlaceLexicon
from .messages import Message


@dataclass(frozen=True)
class Decision:
    """The monitor's verdict on one message (CLI: ``decisions``)."""

    id: str
    relevant: bool
    reason: str
    degraded: bool = False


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
                 now: Optional[datetime] = None) -> None:
        """``judge``/``path_judge`` default to the offline rules."""
        self.map = osm_map
        self.judge: MessageJudge = judge or EventJudge(PlaceLexicon(osm_map))
        self.path_judge: PathJudge = path_judge or RulePathJudge(osm_map, stairs_ok)
        self.now = now
        self._events: Dict[str, Event] = {}
        self._decisions: List[Decision] = []
        self._lock = threading.RLock()

    # --- state, read under the lock --------------------------------------------------
    def clock(self) -> datetime:
        with self._lock:
            return self.now or datetime.now()

    @property
    def events(self) -> Dict[str, Event]:
        """A copy of the tracked events, by name."""
        with self._lock:
            return dict(self._events)

    def set_events(self, events: Sequence[Event]) -> None:
        """Replace the tracked events (the check-path CLI loads them from a file)."""
        with self._lock:
            self._events = {e.name: e for e in events}

    @property
    def decisions(self) -> List[Decision]:
        """A copy of every decision so far, in arrival order."""
        with self._lock:
            return list(self._decisions)

    def decision_count(self) -> int:
        with self._lock:
            return len(self._decisions)

    # --- messages -----------------------------------------------------------------------
    def receive(self, msg: Message) -> Decision:
        """Judge one message, update the events, expire the past ones.

        The clock: the last time update, moved on by any later send time (a message
        cannot arrive before it was sent); the system clock only if neither is known.
        """
        with self._lock:
            if msg.send_time is not None and (self.now is None or msg.send_time > self.now):
                self.now = msg.send_time
            judgement = self._judge(msg)
            if judgement.clock is not None:
                self.now = judgement.clock
            if judgement.event is not None:
                self._events[judgement.event.name] = judgement.event
            self._expire()
            decision = Decision(msg.id, judgement.relevant, judgement.reason,
                                judgement.degraded)
            self._decisions.append(decision)
            return decision

    def _judge(self, msg: Message) -> Judgement:
        return self.judge.judge(msg, self.clock(), list(self._events.values()))

    def expire(self) -> List[str]:
        """Drop events whose window has passed; returns their names."""
        with self._lock:
            return self._expire()

    def _expire(self) -> List[str]:
        now = self.clock()
        gone = [n for n, e in self._events.items() if e.expired(now)]
        for n in gone:
            del self._events[n]
        return gone

    def active(self) -> List[Event]:
        with self._lock:
            now = self.clock()
            return [e for e in self._events.values() if e.active(now)]

    # --- paths --------------------------------------------------------------------------
    def check_path(self, areas: Sequence[str], goal: Optional[str] = None,
                   start: Optional[str] = None) -> PathCheck:
        """Approve or reject a path given as the areas it crosses (start first)."""
        with self._lock:
            active, now = self.active(), self.clock()
        return self.path_judge.check(list(areas), active, now, goal, start)

    def events_json(self) -> List[Dict[str, Any]]:
        with self._lock:
            events = sorted(self._events.values(), key=lambda e: e.start)
        return [{**e.to_json(), "areas": [self.map.display(a) for a in e.areas],
                 "soft_areas": [self.map.display(a) for a in e.soft_areas]}
                for e in events]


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
