"""bench-copilot --notices/--instructions: the copilot's judgment on an evaluation set.

A notices file labels each notice with its relevance, the areas to avoid (hard) and to try
to avoid (soft), its window and, for the end of an event, the areas it lifts (after the
notices named in ``before``). An instructions file labels each instruction with the areas
that are a correct goal (``goal: []``: nothing in the map matches, the grounder must
refuse). Each case may name its ``language`` (en, zh, mixed, de, ...; en without one).
Labels name areas by id or name; a parent stands for its leaves, and ``elevators``,
``stairs`` and ``outdoor`` for every such leaf. Each notice is judged by a fresh monitor
whose clock is the notice's send time, so no notice sees another (except its ``before``).

Figures (overall, per category and per language): relevance accuracy, precision and
recall; area recall (hard + soft + lifted), precision and recall of hard and of soft areas
(an area counts once per notice); the share of notices with a false hard closure (an area
made hard that the label does not make hard); windows right; lifted areas right (the end
notices whose lifted areas are exactly the labelled ones that were restricted before: an
area labelled lifted that was never restricted is not asked for); Chinese-or-mixed
relevant notices judged relevant (k of n); instructions grounded (a right refusal counts).
A case whose map file is missing is skipped with a note. :data:`TARGETS` are issue 22's
goals.
"""
from __future__ import annotations

import statistics
import time
from dataclasses import dataclass, field, replace
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any, Dict, FrozenSet, List, Optional, Sequence, Set, Tuple

import yaml
from dateutil import parser as dateparser

from ..copilot.builder import build_copilot
from ..copilot.clock import ScriptedClock
from ..copilot.llm.llm_copilot import LLMCopilot
from ..copilot.messages import Message, parse_message
from ..copilot.settings import Settings
from ..errors import OsmAgError, UnknownNameError
from ..map.area import AreaType, VerticalKind
from ..map.loader import load
from ..map.osmag_map import OsmAgMap

TARGETS = {"relevance_accuracy": 0.90, "area_recall": 0.80, "hard_precision": 0.80,
           "false_hard_rate": 0.05, "window_accuracy": 0.80, "lifted_accuracy": 0.80,
           "instruction_accuracy": 0.90, "zh_or_mixed_relevant_recall": 0.90}
# offline speed: one notice judged, ms, on the paper's building (its map file's name)
SPEED_TARGETS = {"judge_ms_p50": 20.0, "judge_ms_p95": 50.0}
SPEED_MAP = "2F_ShanghaiTech_merge.osm"
AT_MOST = frozenset({"false_hard_rate"}) | frozenset(SPEED_TARGETS)   # upper bounds
WINDOW_TOLERANCE = timedelta(minutes=1)
OPEN_END = timedelta(days=30)        # "until further notice": at least this long
CJK_LANGUAGES = frozenset({"zh", "mixed"})
EVAL_DIR = Path(__file__).resolve().parents[3] / "config" / "eval"
# dev: tuned on (the own set, the writers' dev sets, and the blind splits test2-test24, each
# of which joined dev after its single blind scoring); test: the first blind split, scored
# once on an older reader and kept apart; test25: blind, written during session 12, scored
# once when the tuning round before it stops, so out of dev. A new blind split gets
# the next name.
BLIND_SPLITS = ("test", "test2", "test3", "test4", "test5", "test6", "test7", "test8",
                "test9", "test10", "test11", "test12", "test13", "test14", "test15",
                "test16", "test17", "test18", "test19", "test20", "test21", "test22",
                "test23", "test24", "test25")
_JOINED_DEV = ("test2", "test3", "test4", "test5", "test6", "test7", "test8", "test9",
               "test10", "test11", "test12", "test13", "test14", "test15", "test16",
               "test17", "test18", "test19", "test20", "test21", "test22", "test23",
               "test24")
_DEV_NOTICES = ("notices.yaml", "dev/notices.yaml", "dev/notices2.yaml", "dev/notices3.yaml",
                *(f"{name}/notices.yaml" for name in _JOINED_DEV))
_DEV_INSTRUCTIONS = ("instructions.yaml", "dev/instructions.yaml", "dev/instructions2.yaml",
                     "dev/instructions3.yaml",
                     *(f"{name}/instructions.yaml" for name in _JOINED_DEV))
SPLITS = {"dev": (tuple(EVAL_DIR / f for f in _DEV_NOTICES if (EVAL_DIR / f).exists()),
                  tuple(EVAL_DIR / f for f in _DEV_INSTRUCTIONS if (EVAL_DIR / f).exists())),
          **{name: ((EVAL_DIR / name / "notices.yaml",),
                    (EVAL_DIR / name / "instructions.yaml",)) for name in BLIND_SPLITS}}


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
    language: str = "en"


@dataclass(frozen=True)
class InstructionCase:
    """One labelled instruction (``goal`` empty: the right answer is a refusal)."""

    map: str
    text: str
    goal: Tuple[str, ...]
    start: str = ""
    language: str = "en"
    category: str = ""


@dataclass
class Tally:
    """Counts of one category (or language)."""

    notices: int = 0
    relevance_right: int = 0
    tp_relevant: int = 0
    fp_relevant: int = 0
    fn_relevant: int = 0
    counts: Dict[str, int] = field(default_factory=dict)

    def add(self, key: str, n: int = 1) -> None:
        self.counts[key] = self.counts.get(key, 0) + n

    def merge(self, other: "Tally") -> None:
        self.notices += other.notices
        self.relevance_right += other.relevance_right
        self.tp_relevant += other.tp_relevant
        self.fp_relevant += other.fp_relevant
        self.fn_relevant += other.fn_relevant
        for k, v in other.counts.items():
            self.add(k, v)


def _read(path: str) -> Dict[str, Any]:
    try:
        doc = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise EvalSetError(f"cannot read evaluation set {path}: {err}") from err
    if not isinstance(doc, dict):
        raise EvalSetError(f"evaluation set {path}: not a mapping")
    return doc


def map_paths(path: str, overrides: Optional[Dict[str, str]] = None) -> Dict[str, Path]:
    """The map files an evaluation file names (relative to the file), by key."""
    base = Path(path).resolve().parent
    maps = dict(_read(path).get("maps") or {})
    maps.update(overrides or {})
    return {str(key): Path(p) if Path(p).is_absolute() else (base / p).resolve()
            for key, p in maps.items()}


def load_maps(path: str, overrides: Optional[Dict[str, str]] = None,
              skipped: Optional[List[str]] = None) -> Dict[str, OsmAgMap]:
    """The maps an evaluation file names. With ``skipped`` a missing map file is left
    out with a note there (its cases are then skipped); without, it is an error."""
    out: Dict[str, OsmAgMap] = {}
    for key, p in map_paths(path, overrides).items():
        if skipped is not None and not p.exists():
            skipped.append(f"{path}: map {key!r} ({p}) is missing: its cases are skipped"
                           + (" (tools/fetch_eval_maps.sh fetches it)"
                              if "eval_maps" in str(p) else ""))
            continue
        out[key] = load(str(p))
    return out


def _language(item: Dict[str, Any]) -> str:
    return str(item.get("language") or "en")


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
                tuple(item.get("before") or ()), tuple(item.get("lifted") or ()),
                _language(item)))
        except (KeyError, TypeError, IndexError, AttributeError) as err:
            raise EvalSetError(f"{path}: a bad notice {item!r:.80} ({err})") from err
    return out


def load_instructions(path: str) -> List[InstructionCase]:
    out = []
    for item in _read(path).get("instructions") or []:
        try:
            goal = item["goal"]
            if not isinstance(goal, list):
                raise TypeError("goal must be a list")
            out.append(InstructionCase(str(item["map"]), str(item["text"]),
                                       tuple(str(g) for g in goal),
                                       str(item.get("from") or ""), _language(item),
                                       str(item.get("category") or "")))
        except (KeyError, TypeError, AttributeError) as err:
            raise EvalSetError(f"{path}: a bad instruction {item!r:.80} ({err})") from err
    return out


def expand(m: OsmAgMap, names: Sequence[str]) -> FrozenSet[str]:
    """Leaf ids of label names ('elevators', 'stairs', 'outdoor' stand for kinds; a name
    several areas carry, such as a staircase drawn on each floor, stands for all of them)."""
    kinds = {"elevators": lambda a: a.vertical is VerticalKind.ELEVATOR,
             "stairs": lambda a: a.vertical is VerticalKind.STAIRS,
             "outdoor": lambda a: a.area_type is AreaType.OUTSIDE}
    out: Set[str] = set()
    for name in names:
        if name in kinds:
            out |= {a for a in m.leaf_ids if kinds[name](m.areas[a])}
        else:
            try:
                out |= set(m.leaves_named([name]))
            except UnknownNameError as err:
                if not err.candidates:
                    raise
                out |= set(m.leaves_named(list(err.candidates)))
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
    sent = case.message.send_time
    if sent is not None:            # before it was sent, a window restricts no one: 'closed
        start = max(start, sent)    # today' from 00:00 or from the send time is one window
    if abs((max(e.start, sent) if sent else e.start) - start) > WINDOW_TOLERANCE:
        return False
    if case.window[1] == "open":
        return e.end - e.start >= OPEN_END
    return abs(e.end - dateparser.parse(case.window[1])) <= WINDOW_TOLERANCE


def judge_notices(maps: Dict[str, OsmAgMap], cases: List[NoticeCase],
                  settings: Settings = Settings(), llms: Optional[Dict[str, LLMCopilot]]
                  = None, skipped: Optional[List[str]] = None) -> Dict[str, Any]:
    """Scores of the monitor's readings of every notice (overall, per category and per
    language). A case on a map not in ``maps`` is skipped (noted in ``skipped``)."""
    settings = replace(settings, experience_file="", events_file="")
    by_id = {c.id: c for c in cases}
    tallies: Dict[str, Tally] = {}
    languages: Dict[str, Tally] = {}
    misses: List[str] = []
    notes = list(skipped or [])
    left_out = 0
    latency: Dict[str, List[float]] = {}
    _warm_up(maps, settings)
    for case in cases:
        if case.map not in maps:
            left_out += 1
            continue
        m = maps[case.map]
        clock = ScriptedClock()
        copilot = build_copilot(m, settings, llm=(llms or {}).get(case.map), clock=clock)
        for prior in case.before:
            if prior not in by_id:
                raise EvalSetError(f"notice {case.id}: before names an unknown notice "
                                   f"{prior!r}")
            clock.set(by_id[prior].message.send_time or datetime.now())
            copilot.monitor.receive(by_id[prior].message)
        before_hard, before_soft = _restrictions(copilot)
        clock.set(case.message.send_time or datetime.now())
        t0 = time.perf_counter()
        decision = copilot.monitor.receive(case.message)
        latency.setdefault(Path(case.map).name, []).append((time.perf_counter() - t0) * 1e3)
        hard, soft = _restrictions(copilot)
        t = Tally()
        _score(t, case, m, decision.relevant, (hard, soft), (before_hard, before_soft),
               _window_ok(case, copilot), misses)
        for key, book in ((case.category, tallies), (case.language, languages)):
            book.setdefault(key, Tally()).merge(t)
    if left_out:
        notes.append(f"{left_out} notices skipped: their map is missing")
    return {**_summary(tallies, languages, misses, notes), **_speed(latency)}


def _warm_up(maps: Dict[str, OsmAgMap], settings: Settings) -> None:
    """Load what a process loads once (jieba, its tables) before any notice is timed."""
    for m in list(maps.values())[:1]:
        copilot = build_copilot(m, settings, clock=ScriptedClock())
        copilot.monitor.receive(parse_message("warm-up", "二楼湿实验室今天关闭。The lobby is "
                                              "closed today.", "2025-01-01 08:00"))


def _percentile(values: List[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def _speed(latency: Dict[str, List[float]]) -> Dict[str, Any]:
    """Per notice judged: ms p50 and p95 on the paper's building (else over all maps),
    and per map."""
    every = [x for xs in latency.values() for x in xs]
    if not every:
        return {}
    ref = latency.get(SPEED_MAP) or every
    return {"judge_ms_p50": round(statistics.median(ref), 2),
            "judge_ms_p95": round(_percentile(ref, 0.95), 2),
            "judge_ms_map": SPEED_MAP if SPEED_MAP in latency else "all",
            "judge_ms_by_map": {k: {"n": len(v), "p50": round(statistics.median(v), 2),
                                    "p95": round(_percentile(v, 0.95), 2)}
                                for k, v in sorted(latency.items())}}


def _score(t: Tally, case: NoticeCase, m: OsmAgMap, relevant: bool,
           now: Tuple[Set[str], Set[str]], before: Tuple[Set[str], Set[str]],
           window_ok: Optional[bool], misses: List[str]) -> None:
    t.notices += 1
    t.relevance_right += relevant == case.relevant
    t.tp_relevant += relevant and case.relevant
    t.fp_relevant += relevant and not case.relevant
    t.fn_relevant += case.relevant and not relevant
    if case.relevant and case.language in CJK_LANGUAGES:
        t.add("zh_or_mixed_relevant")
        t.add("zh_or_mixed_relevant_judged", int(relevant))
    if relevant != case.relevant:
        misses.append(f"{case.id}: relevance {relevant}, label {case.relevant}")
    if case.before:
        _score_lifted(t, case, m, now, before, misses)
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


def _score_lifted(t: Tally, case: NoticeCase, m: OsmAgMap, now: Tuple[Set[str], Set[str]],
                  before: Tuple[Set[str], Set[str]], misses: List[str]) -> None:
    """An end notice: what it lifted of what was restricted before it. A labelled area
    that was never restricted cannot be lifted and is not asked for."""
    was = before[0] | before[1]
    lifted = was - (now[0] | now[1])
    want = expand(m, case.lifted) & was
    t.add("lifted_labelled", len(want))
    t.add("lifted_found", len(want & lifted))
    t.add("lifted_extra", len(lifted - want))
    t.add("lifted_notices")
    t.add("lifted_right", int(lifted == want))
    if now[0] - before[0] - expand(m, case.hard):
        t.add("false_hard")             # an end notice that closes something new, unlabelled
    #                                     (a correction's new room is labelled hard)
    if want - lifted:
        misses.append(f"{case.id}: not lifted {sorted(m.display(a) for a in want - lifted)}")
    if lifted - want:
        misses.append(f"{case.id}: lifted too {sorted(m.display(a) for a in lifted - want)}")


def _ratio(a: int, b: int) -> Optional[float]:
    return a / b if b else None


def _summary(tallies: Dict[str, Tally], languages: Dict[str, Tally], misses: List[str],
             skipped: List[str]) -> Dict[str, Any]:
    total = Tally()
    for t in tallies.values():
        total.merge(t)
    return {"notices": total.notices, **_figures(total),
            "per_category": {k: _figures(t) for k, t in sorted(tallies.items())},
            "per_language": {k: _figures(t) for k, t in sorted(languages.items())},
            "misses": misses, "skipped": skipped}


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
        "lifted_precision": _ratio(c("lifted_found", 0),
                                   c("lifted_found", 0) + c("lifted_extra", 0)),
        "lifted_accuracy": _ratio(c("lifted_right", 0), c("lifted_notices", 0)),
        "area_recall": _ratio(found, labelled),
        "false_hard_rate": _ratio(c("false_hard", 0), t.notices),
        "window_accuracy": _ratio(c("windows_right", 0), c("windows", 0)),
        "windows": c("windows", 0),
        "lifted_notices": c("lifted_notices", 0),
        "zh_or_mixed_relevant": c("zh_or_mixed_relevant", 0),
        "zh_or_mixed_relevant_judged": c("zh_or_mixed_relevant_judged", 0),
        "zh_or_mixed_relevant_recall": _ratio(c("zh_or_mixed_relevant_judged", 0),
                                              c("zh_or_mixed_relevant", 0)),
    }


def judge_instructions(maps: Dict[str, OsmAgMap], path: Any,
                       settings: Settings = Settings(),
                       llms: Optional[Dict[str, LLMCopilot]] = None,
                       skipped: Optional[List[str]] = None) -> Dict[str, Any]:
    """Accuracy of the goal grounding over an instructions file (or a list of
    :class:`InstructionCase`): a goal among the labelled ones is right, and so is a
    refusal where the label is ``goal: []``."""
    cases = load_instructions(str(path)) if isinstance(path, (str, Path)) else list(path)
    settings = replace(settings, experience_file="", events_file="")
    copilots = {key: build_copilot(m, settings, llm=(llms or {}).get(key))
                for key, m in maps.items()}
    rows: Dict[str, List[int]] = {}
    refusals = [0, 0]
    misses: List[str] = []
    notes = list(skipped or [])
    left_out = 0
    for case in cases:
        if case.map not in maps:
            left_out += 1
            continue
        m, copilot = maps[case.map], copilots[case.map]
        try:
            start = m.resolve_area(case.start) if case.start else None
            want = expand(m, case.goal)
        except OsmAgError as err:
            raise EvalSetError(f"instruction {case.text!r}: a bad label ({err})") from err
        ok = _ground_right(m, copilot, case, start, want, misses)
        if not case.goal:
            refusals[0] += 1
            refusals[1] += ok
        rows.setdefault(case.language, [0, 0])
        rows[case.language][0] += 1
        rows[case.language][1] += ok
    if left_out:
        notes.append(f"{left_out} instructions skipped: their map is missing")
    n, right = sum(r[0] for r in rows.values()), sum(r[1] for r in rows.values())
    return {"instructions": n, "instruction_accuracy": _ratio(right, n),
            "refusals": refusals[0], "refusals_right": refusals[1],
            "per_language": {k: {"instructions": v[0], "instruction_accuracy":
                                 _ratio(v[1], v[0])} for k, v in sorted(rows.items())},
            "misses": misses, "skipped": notes}


def _ground_right(m: OsmAgMap, copilot, case: InstructionCase, start: Optional[str],
                  want: FrozenSet[str], misses: List[str]) -> bool:
    try:
        goal = copilot.ground(case.text, "", start)[0]
    except OsmAgError as err:
        if case.goal:
            misses.append(f"{case.text!r}: {err}")
        return not case.goal
    if goal in want:
        return True
    misses.append(f"{case.text!r}: {m.display(goal)}, want "
                  f"{sorted(m.display(a) for a in want) or 'a refusal'}")
    return False


def judge_files(notices: Sequence[str] = (), instructions: Sequence[str] = (),
                settings: Settings = Settings(), overrides: Optional[Dict[str, str]] = None,
                llm=None) -> Dict[str, Any]:
    """Several notices and instructions files scored as one set (maps keyed by their
    file, so two files may use one key for different maps); ``llm(map)`` builds a
    map's LLM (None: offline)."""
    doc: Dict[str, Any] = {}
    for key, paths in (("notices", notices), ("instructions", instructions)):
        if not paths:
            continue
        maps: Dict[str, OsmAgMap] = {}
        skipped: List[str] = []
        cases: List[Any] = []
        seen: Set[str] = set()
        for path in paths:
            files = map_paths(str(path), overrides)
            for k, m in load_maps(str(path), overrides, skipped).items():
                maps[str(files[k])] = m
            loaded: List[Any] = list(load_notices(str(path))) if key == "notices" \
                else list(load_instructions(str(path)))
            for c in loaded:
                if key == "notices":
                    if c.id in seen:
                        raise EvalSetError(f"{path}: notice id {c.id!r} is used twice")
                    seen.add(c.id)
                cases.append(replace(c, map=str(files.get(c.map, f"{path}:{c.map}"))))
        llms = {k: llm(m) for k, m in maps.items()} if llm else None
        doc[key] = judge_notices(maps, cases, settings, llms, skipped) \
            if key == "notices" else judge_instructions(maps, cases, settings, llms, skipped)
    doc["targets"] = {**TARGETS, **SPEED_TARGETS}
    doc["targets_met"] = targets_met(doc.get("notices"), doc.get("instructions"))
    return doc


def split_files(name: str) -> Tuple[Tuple[str, ...], Tuple[str, ...]]:
    """The notices and instructions files of a split (a key of :data:`SPLITS`)."""
    if name not in SPLITS:
        raise EvalSetError(f"unknown split {name!r} ({', '.join(SPLITS)})")
    notices, instructions = SPLITS[name]
    missing = [str(p) for p in notices + instructions if not p.exists()]
    if missing:
        raise EvalSetError(f"split {name}: missing {', '.join(missing)}")
    return tuple(map(str, notices)), tuple(map(str, instructions))


def targets_met(notices: Optional[Dict[str, Any]], instructions: Optional[Dict[str, Any]]
                ) -> Dict[str, bool]:
    """Each target against the figures (missing figures: not checked)."""
    out: Dict[str, bool] = {}
    for doc in (notices or {}), (instructions or {}):
        for key, target in {**TARGETS, **SPEED_TARGETS}.items():
            value = doc.get(key)
            if value is None:
                continue
            out[key] = value <= target if key in AT_MOST else value >= target
    return out
