"""bench-copilot --notices/--instructions: the copilot's judgment on an evaluation set.

A notices file labels each notice with its relevance, the areas to avoid (hard) and to try
to avoid (soft), its window and, for the end of an event, the areas it lifts (after the
notices named in ``before``). An instructions file labels each instruction with the areas
that are a correct goal. Labels name areas by id or name; a parent stands for its leaves,
and ``elevators``, ``stairs`` and ``outdoor`` for every such leaf. Each notice is judged
by a fresh monitor whose clock is the notice's send time, so no notice sees another
(except its ``before``).

Scores per category: relevance precision/recall, area precision/recall of hard and of soft
areas (an area counts once per notice), window accuracy; over the whole set the false
hard closures (notices where an area is made hard that its label does not make hard) and
instruction accuracy. :data:`TARGETS` are the offline targets.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any, Dict, FrozenSet, List, Optional, Sequence, Set, Tuple

import yaml
from dateutil import parser as dateparser

from ..copilot.builder import build_copilot
from ..copilot.clock import ScriptedClock
from ..copilot.llm_copilot import LLMCopilot
from ..copilot.messages import Message, parse_message
from ..copilot.settings import Settings
from ..errors import OsmAgError
from ..map.area import AreaType, VerticalKind
from ..map.loader import load
from ..map.osmag_map import OsmAgMap

TARGETS = {"relevance_accuracy": 0.95, "area_recall": 0.90, "false_hard_rate": 0.02,
           "instruction_accuracy": 0.95}
WINDOW_TOLERANCE = timedelta(minutes=1)
OPEN_END = timedelta(days=30)        # "until further notice": at least this long


class EvalSetError(OsmAgError):
    """An evaluation file that cannot be read."""


@dataclass(frozen=True)
class NoticeCase:
    """One labelled notice."""

    id: str
    map: str
    category: str
    message: Message
    relevant: bool
    hard: Tuple[str, ...] = ()
    soft: Tuple[str, ...] = ()
    window: Optional[Tuple[str, str]] = None
    before: Tuple[str, ...] = ()
    lifted: Tuple[str, ...] = ()


@dataclass
class Tally:
    """Counts of one category."""

    notices: int = 0
    relevance_right: int = 0
    tp_relevant: int = 0
    fp_relevant: int = 0
    fn_relevant: int = 0
    counts: Dict[str, int] = field(default_factory=dict)

    def add(self, key: str, n: int = 1) -> None:
        self.counts[key] = self.counts.get(key, 0) + n


def _read(path: str) -> Dict[str, Any]:
    try:
        doc = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise EvalSetError(f"cannot read evaluation set {path}: {err}") from err
    if not isinstance(doc, dict):
        raise EvalSetError(f"evaluation set {path}: not a mapping")
    return doc


def load_maps(path: str, overrides: Optional[Dict[str, str]] = None
              ) -> Dict[str, OsmAgMap]:
    """The maps an evaluation file names (paths relative to the file)."""
    base = Path(path).resolve().parent
    maps = dict(_read(path).get("maps") or {})
    maps.update(overrides or {})
    return {key: load(str(base / p) if not Path(p).is_absolute() else p)
            for key, p in maps.items()}


def load_notices(path: str) -> List[NoticeCase]:
    out = []
    for item in _read(path).get("notices") or []:
        try:
            msg = parse_message(str(item["id"]), str(item.get("text", "")),
                                str(item["send_time"]), str(item.get("subject", "")))
            window = item.get("window")
            out.append(NoticeCase(
                str(item["id"]), str(item["map"]), str(item.get("category", "")), msg,
                bool(item["relevant"]), tuple(item.get("hard") or ()),
                tuple(item.get("soft") or ()),
                (str(window[0]), str(window[1])) if window else None,
                tuple(item.get("before") or ()), tuple(item.get("lifted") or ())))
        except (KeyError, TypeError, IndexError) as err:
            raise EvalSetError(f"{path}: a bad notice {item!r:.80} ({err})") from err
    return out


def expand(m: OsmAgMap, names: Sequence[str]) -> FrozenSet[str]:
    """Leaf ids of label names ('elevators', 'stairs', 'outdoor' stand for kinds)."""
    kinds = {"elevators": lambda a: a.vertical is VerticalKind.ELEVATOR,
             "stairs": lambda a: a.vertical is VerticalKind.STAIRS,
             "outdoor": lambda a: a.area_type is AreaType.OUTSIDE}
    out: Set[str] = set()
    for name in names:
        if name in kinds:
            out |= {a for a in m.leaf_ids if kinds[name](m.areas[a])}
        else:
            out |= set(m.leaves_named([name]))
    return frozenset(out)


def _restrictions(copilot) -> Tuple[Set[str], Set[str]]:
    events = copilot.monitor.events.values()
    hard = set().union(*(e.areas for e in events)) if events else set()
    soft = set().union(*(e.soft_areas for e in events)) if events else set()
    return hard, soft - hard


def _window_ok(case: NoticeCase, copilot) -> Optional[bool]:
    if case.window is None:
        return None
    mine = [e for e in copilot.monitor.events.values() if case.id in e.source.split(",")]
    if not mine:
        return False
    e = mine[0]
    start = dateparser.parse(case.window[0])
    if abs(e.start - start) > WINDOW_TOLERANCE:
        return False
    if case.window[1] == "open":
        return e.end - e.start >= OPEN_END
    return abs(e.end - dateparser.parse(case.window[1])) <= WINDOW_TOLERANCE


def judge_notices(maps: Dict[str, OsmAgMap], cases: List[NoticeCase],
                  settings: Settings = Settings(), llms: Optional[Dict[str, LLMCopilot]]
                  = None) -> Dict[str, Any]:
    """Scores of the monitor's readings of every notice (per category and overall)."""
    settings = replace(settings, experience_file="", events_file="")
    by_id = {c.id: c for c in cases}
    tallies: Dict[str, Tally] = {}
    misses: List[str] = []
    for case in cases:
        m = maps[case.map]
        clock = ScriptedClock()
        copilot = build_copilot(m, settings, llm=(llms or {}).get(case.map), clock=clock)
        for prior in case.before:
            clock.set(by_id[prior].message.send_time or datetime.now())
            copilot.monitor.receive(by_id[prior].message)
        before_hard, before_soft = _restrictions(copilot)
        clock.set(case.message.send_time or datetime.now())
        decision = copilot.monitor.receive(case.message)
        hard, soft = _restrictions(copilot)
        t = tallies.setdefault(case.category, Tally())
        _score(t, case, m, decision.relevant, (hard, soft), (before_hard, before_soft),
               _window_ok(case, copilot), misses)
    return _summary(tallies, misses)


def _score(t: Tally, case: NoticeCase, m: OsmAgMap, relevant: bool,
           now: Tuple[Set[str], Set[str]], before: Tuple[Set[str], Set[str]],
           window_ok: Optional[bool], misses: List[str]) -> None:
    t.notices += 1
    t.relevance_right += relevant == case.relevant
    t.tp_relevant += relevant and case.relevant
    t.fp_relevant += relevant and not case.relevant
    t.fn_relevant += case.relevant and not relevant
    if relevant != case.relevant:
        misses.append(f"{case.id}: relevance {relevant}, label {case.relevant}")
    if case.before:
        lifted = (before[0] | before[1]) - (now[0] | now[1])
        want = expand(m, case.lifted)
        t.add("lifted_labelled", len(want))
        t.add("lifted_found", len(want & lifted))
        t.add("lifted_extra", len(lifted - want))
        if want - lifted:
            misses.append(f"{case.id}: not lifted {sorted(m.display(a) for a in want - lifted)}")
        return
    hard, soft = now
    want_hard, want_soft = expand(m, case.hard), expand(m, case.soft) - expand(m, case.hard)
    for kind, got, want in (("hard", hard, want_hard), ("soft", soft, want_soft)):
        t.add(f"{kind}_labelled", len(want))
        t.add(f"{kind}_found", len(got & want))
        t.add(f"{kind}_judged", len(got))
        if got != want:
            misses.append(f"{case.id}: {kind} extra {sorted(m.display(a) for a in got - want)}"
                          f" missing {sorted(m.display(a) for a in want - got)}")
    if hard - want_hard:
        t.add("false_hard")
    if window_ok is not None:
        t.add("windows")
        t.add("windows_right", int(window_ok))
        if not window_ok:
            misses.append(f"{case.id}: window wrong")


def _ratio(a: int, b: int) -> Optional[float]:
    return a / b if b else None


def _summary(tallies: Dict[str, Tally], misses: List[str]) -> Dict[str, Any]:
    per: Dict[str, Any] = {}
    total = Tally()
    for cat, t in sorted(tallies.items()):
        per[cat] = _figures(t)
        total.notices += t.notices
        total.relevance_right += t.relevance_right
        total.tp_relevant += t.tp_relevant
        total.fp_relevant += t.fp_relevant
        total.fn_relevant += t.fn_relevant
        for k, v in t.counts.items():
            total.add(k, v)
    doc = {"notices": total.notices, **_figures(total), "per_category": per,
           "misses": misses}
    return doc


def _figures(t: Tally) -> Dict[str, Any]:
    c = t.counts.get
    labelled = c("hard_labelled", 0) + c("soft_labelled", 0) + c("lifted_labelled", 0)
    found = c("hard_found", 0) + c("soft_found", 0) + c("lifted_found", 0)
    return {
        "notices": t.notices,
        "relevance_accuracy": _ratio(t.relevance_right, t.notices),
        "relevance_precision": _ratio(t.tp_relevant, t.tp_relevant + t.fp_relevant),
        "relevance_recall": _ratio(t.tp_relevant, t.tp_relevant + t.fn_relevant),
        "hard_precision": _ratio(c("hard_found", 0), c("hard_judged", 0)),
        "hard_recall": _ratio(c("hard_found", 0), c("hard_labelled", 0)),
        "soft_precision": _ratio(c("soft_found", 0), c("soft_judged", 0)),
        "soft_recall": _ratio(c("soft_found", 0), c("soft_labelled", 0)),
        "lifted_recall": _ratio(c("lifted_found", 0), c("lifted_labelled", 0)),
        "area_recall": _ratio(found, labelled),
        "false_hard_rate": _ratio(c("false_hard", 0), t.notices),
        "window_accuracy": _ratio(c("windows_right", 0), c("windows", 0)),
    }


def judge_instructions(maps: Dict[str, OsmAgMap], path: str,
                       settings: Settings = Settings(),
                       llms: Optional[Dict[str, LLMCopilot]] = None) -> Dict[str, Any]:
    """Accuracy of the goal grounding over an instructions file."""
    settings = replace(settings, experience_file="", events_file="")
    right, rows, misses = 0, 0, []
    copilots = {key: build_copilot(m, settings, llm=(llms or {}).get(key))
                for key, m in maps.items()}
    for item in _read(path).get("instructions") or []:
        try:
            key, text = str(item["map"]), str(item["text"])
            m, copilot = maps[key], copilots[key]
            start = m.resolve_area(str(item["from"])) if item.get("from") else None
            want = expand(m, [str(g) for g in item["goal"]])
        except (KeyError, TypeError) as err:
            raise EvalSetError(f"{path}: a bad instruction {item!r:.80} ({err})") from err
        rows += 1
        try:
            goal = copilot.ground(text, "", start)[0]
        except OsmAgError as err:
            misses.append(f"{text!r}: {err}")
            continue
        if goal in want:
            right += 1
        else:
            misses.append(f"{text!r}: {m.display(goal)}, want "
                          f"{sorted(m.display(a) for a in want)}")
    return {"instructions": rows, "instruction_accuracy": _ratio(right, rows),
            "misses": misses}


def targets_met(notices: Optional[Dict[str, Any]], instructions: Optional[Dict[str, Any]]
                ) -> Dict[str, bool]:
    """Each offline target against the figures (missing figures: not checked)."""
    out: Dict[str, bool] = {}
    for doc in (notices or {}), (instructions or {}):
        for key, target in TARGETS.items():
            value = doc.get(key)
            if value is None:
                continue
            out[key] = value <= target if key == "false_hard_rate" else value >= target
    return out
