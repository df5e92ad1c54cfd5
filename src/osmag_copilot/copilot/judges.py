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
from typing import Dict, Optional, Protocol, Sequence, Tuple

from ..map.osmag_map import OsmAgMap
from .events import Event
from .experience import Experience
from .messages import Message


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
