"""The copilot modules asked through an LLM backend, every answer checked.

Each answer must parse as JSON, pass its jsonschema and name only areas that resolve to
exact map areas (name, name@level, room number, usage, alias, occupant, sector, close
misspellings). A failing answer gets one repair request; then the offline module answers
and the result is flagged ``degraded``. Text from outside (instructions, notifications)
is delimited in the prompt and can only add events and areas to avoid.
"""
from __future__ import annotations

import json
from dataclasses import replace
import os
import re
import time
from datetime import datetime
from pathlib import Path
from string import Template
from typing import Any, Callable, Dict, List, Optional, Sequence, Set, Tuple

import jsonschema
from dateutil import parser as dateparser

from ... import resources
from ...errors import UnknownNameError
from ...map.osmag_map import OsmAgMap
from .compact_map import compact_map
from ..memory.events import Event
from ..notices.time_window import time_window
from ..memory.experience import Experience
from ..judges import (GoalGrounder, GoalGrounding, Judgement, MessageJudge, PathCheck,
                      PathJudge, PlaceRole, ROLES, STRENGTHS)
from .backend import Backend, LLMConfig, LLMError
from ..notices.mentions import Mention, PlaceLexicon, find_mentions
from ..notices.profile import RobotProfile
from ..messages import Message
from ..passage_cost import choose_goal

PROMPTS_ENV = "OSMAG_COPILOT_PROMPTS"
ENUM_LIMIT = 300         # area names sent as an enum up to this many leaf areas
_AREA = {"type": "string", "minLength": 1, "maxLength": 200}     # one area's name
_NAMES = {"type": "array", "maxItems": 500, "items": _AREA}
GOAL_SCHEMA = {"type": "object", "required": ["goal_area", "explanation"],
               "properties": {"goal_area": _AREA,
                              "explanation": {"type": "string", "maxLength": 2000},
                              "passage_costs": {"type": "object",
                                                "additionalProperties": {"type": "number"}}}}
_TIME = {"type": ["string", "null"], "maxLength": 40}
# one place the message names and its role: the fields of judges.PlaceRole, so the
# model's reading and the rules' can be compared field by field
MENTION_SCHEMA = {"type": "object", "required": ["place", "role"],
                  "properties": {"place": _AREA,
                                 "role": {"enum": list(ROLES)},
                                 "strength": {"enum": list(STRENGTHS) + ["none", None]},
                                 "category": {"type": ["string", "null"], "maxLength": 40},
                                 "start": _TIME, "end": _TIME}}
EVENT_SCHEMA = {"type": "object", "required": ["relevant", "reason"],
                "properties": {"relevant": {"type": "boolean"},
                               "reason": {"type": "string", "maxLength": 2000},
                               "mentions": {"type": "array", "maxItems": 200,
                                            "items": MENTION_SCHEMA},
                               "lifted_areas": _NAMES,
                               "event": {"anyOf": [{"type": "null"}, {
                                   "type": "object", "required": ["areas"],
                                   "properties": {"name": {"type": "string"},
                                                  "summary": {"type": "string"},
                                                  "start": {"type": ["string", "null"]},
                                                  "end": {"type": ["string", "null"]},
                                                  "areas": _NAMES, "soft_areas": _NAMES}}]}}}
PATH_SCHEMA = {"type": "object", "required": ["is_valid", "areas_to_avoid", "reason"],
               "properties": {"is_valid": {"type": "boolean"}, "areas_to_avoid": _NAMES,
                              "areas_try_to_avoid": _NAMES,
                              "reason": {"type": "string", "maxLength": 2000}}}


def prompts_dir(override: str = "") -> Path:
    """Where the prompts are: ``override`` (the ``prompts_dir`` setting), then
    $OSMAG_COPILOT_PROMPTS, then ``prompts/`` of the source checkout or the install
    space (:func:`osmag_copilot.resources.find`)."""
    for given in (override, os.environ.get(PROMPTS_ENV, "")):
        if given:
            return Path(given).expanduser()
    try:
        return resources.find("prompts", "path_check.txt")
    except FileNotFoundError as err:
        raise FileNotFoundError(f"{err}; set the prompts_dir setting or "
                                f"${PROMPTS_ENV}") from err


PROMPTS = ("passage_cost_evaluator", "event_tracking", "path_check", "repair")


def load_prompt(name: str, directory: Optional[Path] = None) -> Template:
    """One prompt template; a missing or unreadable one is an :class:`LLMError` (the
    callers fall back to the offline rules)."""
    path = (directory or prompts_dir()) / f"{name}.txt"
    try:
        return Template(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as err:
        raise LLMError(f"cannot read prompt {path}: {err}") from err


def missing_prompts(directory: Path) -> List[str]:
    """The prompt files a directory lacks (empty: it has them all)."""
    return [n for n in PROMPTS if not (directory / f"{n}.txt").is_file()]


def untrusted(text: str) -> str:
    """Text from outside, made unable to close its delimiters."""
    return text.replace("<<<", "‹‹‹").replace(">>>", "›››")


def parse_json(raw: str) -> Any:
    text = raw.strip()
    fence = re.search(r"```(?:json)?\s*(.*?)```", text, re.DOTALL)
    if fence:
        text = fence.group(1)
    start, end = text.find("{"), text.rfind("}")
    if start < 0 or end < start:
        raise ValueError("no JSON object in the answer")
    return json.loads(text[start:end + 1])


class Grounder:
    """Names in LLM answers to exact leaf areas."""

    def __init__(self, osm_map: OsmAgMap, lexicon: PlaceLexicon) -> None:
        self.map, self.lexicon = osm_map, lexicon

    def ground(self, name: str) -> Set[str]:
        name = name.strip()
        if not name:
            return set()
        try:
            aid = self.map.resolve_area(name)
            return set(self.map.leaves_under(aid)) or {aid}
        except UnknownNameError:
            pass
        found = [m for m in find_mentions(self.lexicon, name) if m.kind != "floor"]
        if found:
            return set().union(*(m.areas for m in found))
        hits = self.map.index.fuzzy(name, cutoff=0.85)
        if hits:
            aid = hits[0][1].area_id
            return set(self.map.leaves_under(aid)) or {aid}
        return set()

    def ground_all(self, names: Sequence[str]) -> Tuple[Set[str], List[str]]:
        ids: Set[str] = set()
        bad: List[str] = []
        for n in names:
            got = self.ground(n)
            if got:
                ids |= got
            else:
                bad.append(n)
        return ids, bad


class LLMCopilot:
    """One backend shared by the modules; counts answers, repairs and fallbacks."""

    def __init__(self, backend: Backend, osm_map: OsmAgMap,
                 config: LLMConfig = LLMConfig(), prompts: Optional[Path] = None) -> None:
        """``prompts``: the prompts directory (default: :func:`prompts_dir`)."""
        self.backend, self.map, self.config = backend, osm_map, config
        self.prompts = prompts or prompts_dir()
        self.lexicon = PlaceLexicon(osm_map)
        self.grounder = Grounder(osm_map, self.lexicon)
        self.map_text = compact_map(osm_map)
        self.area_names = sorted({osm_map.display(a) for a in osm_map.leaf_ids})
        self.stats: Dict[str, float] = {"requests": 0, "repairs": 0, "fallbacks": 0,
                                        "latency_s": 0.0}

    def ask(self, prompt: str, fields: Dict[str, str], schema: Dict[str, Any],
            check: Callable[[Any], List[str]]) -> Any:
        """One answer that passes schema and ``check``, after at most one repair."""
        text = load_prompt(prompt, self.prompts).safe_substitute(map=self.map_text, **fields)
        messages: List[Dict[str, str]] = [
            {"role": "system", "content": "You answer with one JSON object only."},
            {"role": "user", "content": text}]
        problem = ""
        for attempt in range(2):
            self.stats["requests"] += 1
            t0 = time.perf_counter()
            try:
                raw = self.backend.complete(messages, self.config, self.bound(schema))
            finally:
                self.stats["latency_s"] += time.perf_counter() - t0
            try:
                doc = parse_json(raw)
                jsonschema.validate(doc, schema)
                problems = check(doc)
            except (ValueError, jsonschema.ValidationError) as err:
                problems = [str(err).splitlines()[0][:300]]
            if not problems:
                return doc
            problem = "; ".join(problems)
            if attempt == 0:
                self.stats["repairs"] += 1
                repair = load_prompt("repair", self.prompts).safe_substitute(problem=problem)
                messages += [{"role": "assistant", "content": raw[:4000]},
                             {"role": "user", "content": repair}]
        raise LLMError(f"unusable answer after a repair: {problem}")

    def bound(self, schema: Any) -> Any:
        """``schema`` as sent to the server: every area name an enum of the map's leaf
        names when there are at most :data:`ENUM_LIMIT` (else free text, checked and
        re-asked once). Answers are still validated against ``schema`` itself."""
        if schema is _AREA:
            names = self.area_names
            return {"type": "string", "enum": names} if len(names) <= ENUM_LIMIT else schema
        if isinstance(schema, dict):
            return {k: self.bound(v) for k, v in schema.items()}
        if isinstance(schema, list):
            return [self.bound(v) for v in schema]
        return schema

    def unresolved(self, names: Sequence[str]) -> List[str]:
        """A problem line when some names are no area of the map."""
        bad = self.grounder.ground_all(names)[1]
        return [f"these names are no area of the map: {bad}"] if bad else []

    def fell_back(self) -> None:
        self.stats["fallbacks"] += 1


class LLMGoalGrounder:
    """The PassageCostEvaluator's goal asked of the model; ``fallback`` when unusable."""

    def __init__(self, llm: LLMCopilot, fallback: GoalGrounder) -> None:
        self.llm, self.fallback, self.map = llm, fallback, llm.map

    def ground(self, instruction: str, current_area: Optional[str],
               experience: Experience, now: datetime
               ) -> Tuple[GoalGrounding, Dict[str, float]]:
        """Goal and LLM passage costs (empty when it gave none); offline if unusable."""
        m = self.map
        exp_lines = []
        for pid, ts in sorted(experience.records.items()):
            if pid in m.passages:
                p = m.passages[pid]
                hist = ", ".join(f"{t.time:%Y-%m-%d %H:%M} {'ok' if t.success else 'FAILED'}"
                                 for t in ts)
                exp_lines.append(f"{m.display_passage(pid)} ({p.passage_type.value}): {hist}")
        fields = {"instruction": untrusted(instruction), "now": now.isoformat(),
                  "current_area": m.display(current_area) if current_area else "unknown",
                  "experience": "\n".join(exp_lines) or "(none yet)"}

        def check(doc: Any) -> List[str]:
            return self.llm.unresolved([doc["goal_area"]])
        try:
            doc = self.llm.ask("passage_cost_evaluator", fields, GOAL_SCHEMA, check)
        except LLMError as err:
            self.llm.fell_back()
            g, offline_costs = self.fallback.ground(instruction, current_area, experience,
                                                    now)
            return GoalGrounding(g.goal_area, f"{g.explanation} [offline: {err}]",
                                 g.alternatives, degraded=True), offline_costs
        ids = self.llm.grounder.ground(doc["goal_area"])
        g = choose_goal(m, Mention(doc["goal_area"], "name", frozenset(ids)), current_area,
                        None)
        costs: Dict[str, float] = {}
        for name, value in (doc.get("passage_costs") or {}).items():
            try:
                pid = m.resolve_passage(name)
            except UnknownNameError:
                continue                                  # not a passage: ignored
            costs[pid] = float(min(max(value, 0.0), 100.0))
        return GoalGrounding(g.goal_area, str(doc["explanation"])[:500], g.alternatives), costs


class LLMMessageJudge:
    """The NavigationEventMonitor's reading of a message asked of the model; time
    updates and unusable answers go to ``fallback`` (the latter flagged degraded).

    The model can add restrictions, never drop them: what ``fallback`` (the offline
    rules) closes stays closed. The verdicts are merged restrictively (relevant if either
    says so; the union of areas, hard winning over soft; the wider window) and both are
    recorded in the reason, unless ``trust_llm_alone``."""

    def __init__(self, llm: LLMCopilot, fallback: MessageJudge,
                 trust_llm_alone: bool = False, profile: RobotProfile = RobotProfile()
                 ) -> None:
        self.llm, self.fallback, self.trust_llm_alone = llm, fallback, trust_llm_alone
        self.profile = profile

    def judge(self, msg: Message, now: datetime, events: Sequence[Event] = ()
              ) -> Judgement:
        if msg.is_time_update:
            return self.fallback.judge(msg, now, events)
        model = self._ask(msg, now, events)
        if model.degraded or self.trust_llm_alone:
            return model
        return merge_restrictively(model, self.fallback.judge(msg, now, events), msg)

    def _ask(self, msg: Message, now: datetime, events: Sequence[Event]) -> Judgement:
        fields = {"now": now.isoformat(), "message_id": untrusted(msg.id)[:80],
                  "robot": self.profile.describe(),
                  "message": untrusted(msg.text),
                  "events": "\n".join(f"- {e.name}: {e.summary} ({e.start:%Y-%m-%d %H:%M}"
                                      f" to {e.end:%Y-%m-%d %H:%M})" for e in events)
                  or "(none)"}

        def check(doc: Any) -> List[str]:
            ev = doc.get("event")
            if not doc["relevant"] or not ev:
                return []
            return self.llm.unresolved(list(ev.get("areas", [])) +
                                       list(ev.get("soft_areas", [])) +
                                       [r["place"] for r in _restricted(doc)])
        try:
            doc = self.llm.ask("event_tracking", fields, EVENT_SCHEMA, check)
        except LLMError as err:
            self.llm.fell_back()
            j = self.fallback.judge(msg, now, events)
            return Judgement(j.relevant, f"{j.reason} [offline: {err}]", j.event, j.clock,
                             j.named, degraded=True, lifts=j.lifts)
        ev = doc.get("event")
        lifted, _ = self.llm.grounder.ground_all(doc.get("lifted_areas") or [])
        roles = self._roles(doc)
        if not doc["relevant"] or not ev:
            return Judgement(bool(doc["relevant"] and lifted), str(doc["reason"])[:500],
                             lifts=tuple(sorted(lifted)), mentions=roles)
        hard, _ = self.llm.grounder.ground_all(ev.get("areas", []))
        soft, _ = self.llm.grounder.ground_all(ev.get("soft_areas", []))
        for r in roles:                       # a restricted mention restricts, as 'areas'
            if r.role == "restricted":
                (hard if r.strength == "hard" else soft).update(r.areas)
        start, end, _how = time_window(msg.text, msg.send_time, now)
        start = _iso(ev.get("start")) or start
        end = _iso(ev.get("end")) or end
        event = Event(msg.id, str(ev.get("summary", ""))[:300] or msg.subject, start,
                      max(end, start), tuple(sorted(hard)), tuple(sorted(soft - hard)),
                      msg.id, str(doc["reason"])[:500])
        return Judgement(True, event.reason, event, lifts=tuple(sorted(lifted)),
                         mentions=roles)

    def _roles(self, doc: Dict[str, Any]) -> Tuple[PlaceRole, ...]:
        """The model's mentions as :class:`PlaceRole` (places grounded in the map; a
        mention whose place is not in the map is dropped)."""
        out = []
        for r in doc.get("mentions") or []:
            areas, _ = self.llm.grounder.ground_all([r["place"]])
            if not areas:
                continue
            strength = r.get("strength") or ""
            out.append(PlaceRole(str(r["place"])[:200], tuple(sorted(areas)), r["role"],
                                 strength if strength in ("hard", "soft") else "",
                                 str(r.get("category") or "")[:40], _iso(r.get("start")),
                                 _iso(r.get("end"))))
        return tuple(out)


def _restricted(doc: Dict[str, Any]) -> List[Dict[str, Any]]:
    """The mentions of an answer that it restricts."""
    return [r for r in doc.get("mentions") or [] if r.get("role") == "restricted"]


def merge_restrictively(model: Judgement, rules: Judgement, msg: Message) -> Judgement:
    """The model's and the rules' verdicts on one message, merged so that neither can
    lift what the other restricts (the rules' events of other windows are kept)."""
    merged = _merge(model, rules, msg)
    return replace(merged, mentions=rules.mentions + model.mentions,
                   more_events=rules.more_events)


def _merge(model: Judgement, rules: Judgement, msg: Message) -> Judgement:
    reason = f"llm: {model.reason}; rules: {rules.reason}"
    a, b = model.event, rules.event
    restricted = {x for e in (a, b) if e is not None for x in e.areas + e.soft_areas}
    lifts = tuple(sorted(set(model.lifts) & set(rules.lifts) - restricted))
    if a is None and b is None:
        return Judgement(model.relevant or rules.relevant, reason, clock=rules.clock,
                         named=rules.named, lifts=lifts)
    if a is None or b is None:
        kept = a if a is not None else b
        assert kept is not None
        return Judgement(True, reason, replace(kept, reason=reason[:500]), rules.clock,
                         rules.named, lifts=lifts)
    hard = set(a.areas) | set(b.areas)
    soft = (set(a.soft_areas) | set(b.soft_areas)) - hard
    event = replace(b, start=min(a.start, b.start), end=max(a.end, b.end),
                    areas=tuple(sorted(hard)), soft_areas=tuple(sorted(soft)),
                    summary=b.summary or a.summary, reason=reason[:500], source=msg.id)
    return Judgement(True, reason, event, rules.clock, rules.named, lifts=lifts)


class LLMPathJudge:
    """The model's view of a path merged into ``fallback``'s verdict (the code's): it
    may only add restrictions."""

    def __init__(self, llm: LLMCopilot, fallback: PathJudge) -> None:
        self.llm, self.fallback, self.map = llm, fallback, llm.map

    def check(self, path: Sequence[str], active: Sequence[Event], now: datetime,
              goal: Optional[str] = None, start: Optional[str] = None) -> PathCheck:
        code = self.fallback.check(path, active, now, goal, start)
        m = self.map
        fields = {"now": now.isoformat(),
                  "path": " -> ".join(m.display(a) for a in path),
                  "events": "\n".join(f"- {e.name}: {untrusted(e.summary)}; avoid "
                                      f"{[m.display(a) for a in e.areas]}; try to "
                                      f"avoid {[m.display(a) for a in e.soft_areas]}"
                                      for e in active) or "(none)"}

        def check(doc: Any) -> List[str]:
            return self.llm.unresolved(list(doc["areas_to_avoid"]) +
                                       list(doc.get("areas_try_to_avoid", [])))
        try:
            doc = self.llm.ask("path_check", fields, PATH_SCHEMA, check)
        except LLMError as err:
            self.llm.fell_back()
            return PathCheck(code.is_valid, code.areas_to_avoid, code.areas_try_to_avoid,
                             f"{code.reason} [offline: {err}]", code.conflicts, True)
        avoid, _ = self.llm.grounder.ground_all(doc["areas_to_avoid"])
        soft, _ = self.llm.grounder.ground_all(doc.get("areas_try_to_avoid", []))
        ends = {path[0], path[-1]} if path else set()
        conflicts = tuple(sorted(set(code.conflicts) | (avoid & ends)))
        avoid_all = tuple(sorted((set(code.areas_to_avoid) | avoid) - set(conflicts)))
        crossing = set(path) & avoid
        valid = code.is_valid and not crossing and not conflicts
        reason = code.reason if not valid and not code.is_valid else \
            str(doc["reason"])[:500] if not valid else code.reason
        return PathCheck(valid, avoid_all,
                         tuple(sorted((set(code.areas_try_to_avoid) | soft) -
                                      set(avoid_all))), reason, conflicts)


def _iso(value: Optional[str]) -> Optional[datetime]:
    if not value:
        return None
    try:
        d = dateparser.parse(value)
    except (ValueError, OverflowError):
        return None
    return d.replace(tzinfo=None) if d.tzinfo else d
