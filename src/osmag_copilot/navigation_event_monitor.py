"""NavigationEventMonitor: keeps the relevant events and approves or rejects planned paths.

Notifications are data: whatever judges them (the offline rules or an LLM) can only add
events, areas to avoid and areas to try to avoid. The path check itself is code: a path
crossing an area that an active event forbids is never approved, and an event that would
forbid the robot's own area or the goal is reported as a conflict, not obeyed silently.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .event_judge import EventJudge, Judgement
from .events import Event
from .mentions import PlaceLexicon
from .messages import Message
from .osmag_map import OsmAgMap


@dataclass(frozen=True)
class Decision:
    """The monitor's verdict on one message (CLI: ``decisions``)."""

    id: str
    relevant: bool
    reason: str
    degraded: bool = False


@dataclass(frozen=True)
class PathCheck:
    """The verdict on one planned path (CLI ``check-path``)."""

    is_valid: bool
    areas_to_avoid: Tuple[str, ...]
    areas_try_to_avoid: Tuple[str, ...]
    reason: str
    conflicts: Tuple[str, ...] = ()
    degraded: bool = False

    def to_json(self, osm_map: OsmAgMap) -> Dict[str, object]:
        return {"is_valid": self.is_valid,
                "areas_to_avoid": [osm_map.display(a) for a in self.areas_to_avoid],
                "areas_try_to_avoid": [osm_map.display(a) for a in self.areas_try_to_avoid],
                "reason": self.reason,
                "conflicts": [osm_map.display(a) for a in self.conflicts],
                "degraded": self.degraded}


@dataclass
class NavigationEventMonitor:
    """Tracks events from messages; ``judge`` may be replaced by an LLM-backed one."""

    map: OsmAgMap
    stairs_ok: bool = False
    now: Optional[datetime] = None
    events: Dict[str, Event] = field(default_factory=dict)
    decisions: List[Decision] = field(default_factory=list)
    llm: Optional[Any] = None               # copilot_llm.LLMCopilot; None: offline rules

    def __post_init__(self) -> None:
        self.offline = EventJudge(PlaceLexicon(self.map), self.stairs_ok)

    def clock(self) -> datetime:
        return self.now or datetime.now()

    def receive(self, msg: Message) -> Decision:
        """Judge one message, update the events, expire the past ones.

        The clock: the last time update, moved on by any later send time (a message
        cannot arrive before it was sent); the system clock only if neither is known.
        """
        if msg.send_time is not None and (self.now is None or msg.send_time > self.now):
            self.now = msg.send_time
        judgement, degraded = self._judge(msg)
        if judgement.clock is not None:
            self.now = judgement.clock
        if judgement.event is not None:
            self.events[judgement.event.name] = judgement.event
        self.expire()
        decision = Decision(msg.id, judgement.relevant, judgement.reason, degraded)
        self.decisions.append(decision)
        return decision

    def _judge(self, msg: Message) -> Tuple[Judgement, bool]:
        if self.llm is None or msg.is_time_update:
            return self.offline.judge(msg, self.clock()), False
        return self.llm.judge_message(msg, self.clock(), self.offline,
                                      list(self.events.values()))

    def expire(self) -> List[str]:
        """Drop events whose window has passed; returns their names."""
        now = self.clock()
        gone = [n for n, e in self.events.items() if e.expired(now)]
        for n in gone:
            del self.events[n]
        return gone

    def active(self) -> List[Event]:
        now = self.clock()
        return [e for e in self.events.values() if e.active(now)]

    def check_path(self, areas: Sequence[str], goal: Optional[str] = None,
                   start: Optional[str] = None) -> PathCheck:
        """Approve or reject a path given as the areas it crosses (start first)."""
        code = check_path(self.map, areas, self.active(),
                          self.offline.capability_limits(), goal, start)
        if self.llm is None:
            return code
        return self.llm.judge_path(code, list(areas), self.active(), self.clock())

    def events_json(self) -> List[Dict[str, object]]:
        return [{**e.to_json(), "areas": [self.map.display(a) for a in e.areas],
                 "soft_areas": [self.map.display(a) for a in e.soft_areas]}
                for e in sorted(self.events.values(), key=lambda e: e.start)]


def check_path(osm_map: OsmAgMap, areas: Sequence[str], active: Sequence[Event],
               limits: frozenset = frozenset(), goal: Optional[str] = None,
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
