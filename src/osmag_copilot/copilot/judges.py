"""The three judgements the copilot asks for, as protocols with typed answers.

- a :class:`MessageJudge` reads one notification (is it relevant, which event),
- a :class:`PathJudge` approves or rejects a planned path given the active events,
- a :class:`GoalGrounder` finds the goal area of an instruction (and may add pc_i).

The offline rules implement each one (``EventJudge``, ``RulePathJudge``,
``OfflineGoalGrounder``); the LLM versions in :mod:`.llm_copilot` wrap an offline one
and fall back to it. The monitor, the cost evaluator and the mission loop see only these
protocols, so none of them imports the LLM layer.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from typing import Any, Dict, Optional, Protocol, Sequence, Tuple

from ..map.osmag_map import OsmAgMap
from .memory.events import Event
from .memory.experience import Experience
from .messages import Message


# the role of a place a message names: restricted by it, the alternative to use, said to
# be unaffected, or only where something is (held, collected, a landmark)
ROLES = ("restricted", "alternative", "unaffected", "location")
STRENGTHS = ("hard", "soft", "")


@dataclass(frozen=True)
class PlaceRole:
    """One place a message names and its role there: the unit both readings (the rules'
    and the LLM's, whose JSON schema has the same fields) are compared by."""

    place: str                                     # the phrase as written
    areas: Tuple[str, ...]                         # the leaf areas it stands for (way ids)
    role: str                                      # one of ROLES
    strength: str = ""                             # hard or soft when restricted
    category: str = ""                             # closure, crowd, works, ... or ''
    start: Optional[datetime] = None               # its own window, when restricted
    end: Optional[datetime] = None
    kind: str = ""                                 # name, room_number, usage, sector, ...

    def to_json(self, osm_map: OsmAgMap) -> Dict[str, Any]:
        return {"place": self.place, "areas": [osm_map.display(a) for a in self.areas],
                "role": self.role, "strength": self.strength, "category": self.category,
                "start": self.start.isoformat() if self.start else None,
                "end": self.end.isoformat() if self.end else None, "kind": self.kind}


@dataclass(frozen=True)
class Judgement:
    """What a message judge made of one message."""

    relevant: bool
    reason: str
    event: Optional[Event] = None
    clock: Optional[datetime] = None               # a time update: the time it announces
    named: Tuple[str, ...] = field(default=())     # the place phrases it found
    degraded: bool = False                         # the LLM failed; offline rules answered
    lifts: Tuple[str, ...] = field(default=())     # areas an end notice reopens
    mentions: Tuple[PlaceRole, ...] = field(default=())   # every place named, with its role
    more_events: Tuple[Event, ...] = field(default=())    # restrictions of other windows

    @property
    def events(self) -> Tuple[Event, ...]:
        """Every event of the message: one per window its restrictions hold in."""
        return ((self.event,) if self.event is not None else ()) + self.more_events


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


@dataclass(frozen=True)
class GoalGrounding:
    """The goal area of an instruction, with why and what else matched."""

    goal_area: str
    explanation: str
    alternatives: Tuple[str, ...] = ()
    degraded: bool = False


class MessageJudge(Protocol):
    """Reads one notification against the events already tracked."""

    def judge(self, msg: Message, now: datetime, events: Sequence[Event] = ()
              ) -> Judgement: ...


class PathJudge(Protocol):
    """Approves or rejects a path given as the areas it crosses (start first)."""

    def check(self, path: Sequence[str], active: Sequence[Event], now: datetime,
              goal: Optional[str] = None, start: Optional[str] = None) -> PathCheck: ...


class GoalGrounder(Protocol):
    """The goal area of an instruction, plus any pc_i the grounder adds (empty offline)."""

    def ground(self, instruction: str, current_area: Optional[str],
               experience: Experience, now: datetime
               ) -> Tuple[GoalGrounding, Dict[str, float]]: ...
