"""The copilot modules asked through an LLM backend, every answer checked.

Each answer must parse as JSON, pass its jsonschema and name only areas that resolve to
exact map areas (name, name@level, room number, usage, alias, occupant, sector, close
misspellings). A failing answer gets one repair request; then the offline module answers
and the result is flagged ``degraded``. Text from outside (instructions, notifications)
is delimited in the prompt and can only add events and areas to avoid.
"""
from __future__ import annotations

import json
import os
import re
import time
from datetime import datetime
from pathlib import Path
from string import Template
from typing import Any, Callable, Dict, List, Optional, Sequence, Set, Tuple

import jsonschema
from dateutil import parser as dateparser

from .compact_map import compact_map
from .errors import UnknownNameError
from .event_judge import EventJudge, Judgement
from .events import Event, time_window
from .experience import Experience
from .llm_backend import Backend, LLMConfig, LLMError
from .mentions import Mention, PlaceLexicon, find_mentions
from .messages import Message
from .navigation_event_monitor import PathCheck
from .osmag_map import OsmAgMap
from .passage_cost import GoalGrounding, _choose, ground_goal

PROMPTS_ENV = "OSMAG_COPILOT_PROMPTS"
_NAMES = {"type": "array", "maxItems": 500, "items": {"type": "string", "maxLength": 200}}
GOAL_SCHEMA = {"type": "object", "required": ["goal_area", "explanation"],
               "properties": {"goal_area": {"type": "string", "minLength": 1,
                                            "maxLength": 200},
                              "explanation": {"type": "string", "maxLength": 2000},
                              "passage_costs": {"type": "object",
                                                "additionalProperties": {"type": "number"}}}}
EVENT_SCHEMA = {"type": "object", "required": ["relevant", "reason"],
                "properties": {"relevant": {"type": "boolean"},
                               "reason": {"type": "string", "maxLength": 2000},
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


def prompts_dir() -> Path:
    env = os.environ.get(PROMPTS_ENV)
    if env:
        return Path(env)
    here = Path(__file__).resolve()
    for cand in (here.parents[2] / "prompts", here.parent / "prompts"):
        if cand.is_dir():
            return cand
    return here.parents[2] / "prompts"


def load_prompt(name: str) -> Template:
    return Template((prompts_dir() / f"{name}.txt").read_text(encoding="utf-8"))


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
                 config: LLMConfig = LLMConfig()) -> None:
        self.backend, self.map, self.config = backend, osm_map, config
        self.lexicon = PlaceLexicon(osm_map)
        self.grounder = Grounder(osm_map, self.lexicon)
        self.map_text = compact_map(osm_map)
        self.stats = {"requests": 0, "repairs": 0, "fallbacks": 0, "latency_s": 0.0}

    def ask(self, prompt: str, fields: Dict[str, str], schema: Dict[str, Any],
            check: Callable[[Any], List[str]]) -> Any:
        """One answer that passes schema and ``check``, after at most one repair."""
        text = load_prompt(prompt).safe_substitute(map=self.map_text, **fields)
        messages: List[Dict[str, str]] = [
            {"role": "system", "content": "You answer with one JSON object only."},
            {"role": "user", "content": text}]
        problem = ""
        for attempt in range(2):
            self.stats["requests"] += 1
            t0 = time.perf_counter()
            try:
                raw = self.backend.complete(messages, self.config)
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
                repair = load_prompt("repair").safe_substitute(problem=problem)
                messages += [{"role": "assistant", "content": raw[:4000]},
                             {"role": "user", "content": repair}]
        raise LLMError(f"unusable answer after a repair: {problem}")

    def _unresolved(self, names: Sequence[str]) -> List[str]:
        bad = self.grounder.ground_all(names)[1]
        return [f"these names are no area of the map: {bad}"] if bad else []

    # --- PassageCostEvaluator -------------------------------------------------------------
    def ground_goal(self, instruction: str, current: Optional[str], experience: Experience,
                    now: datetime) -> Tuple[GoalGrounding, Dict[str, float]]:
        """Goal and LLM passage costs (empty when it gave none); offline if unusable."""
        exp_lines = []
        for pid, ts in sorted(experience.records.items()):
            if pid in self.map.passages:
                p = self.map.passages[pid]
                hist = ", ".join(f"{t.time:%Y-%m-%d %H:%M} {'ok' if t.success else 'FAILED'}"
                                 for t in ts)
                exp_lines.append(f"{self.map.display_passage(pid)} ({p.passage_type.value}):"
                                 f" {hist}")
        fields = {"instruction": untrusted(instruction), "now": now.isoformat(),
                  "current_area": self.map.display(current) if current else "unknown",
                  "experience": "\n".join(exp_lines) or "(none yet)"}

        def check(doc: Any) -> List[str]:
            return self._unresolved([doc["goal_area"]])
        try:
            doc = self.ask("passage_cost_evaluator", fields, GOAL_SCHEMA, check)
        except LLMError as err:
            self.stats["fallbacks"] += 1
            g = ground_goal(self.map, instruction, current, self.lexicon)
            return GoalGrounding(g.goal_area, f"{g.explanation} [offline: {err}]",
                                 g.alternatives, degraded=True), {}
        ids = self.grounder.ground(doc["goal_area"])
        g = _choose(self.map, Mention(doc["goal_area"], "name", frozenset(ids)), current, None)
        costs: Dict[str, float] = {}
        for name, value in (doc.get("passage_costs") or {}).items():
            try:
                pid = self.map.resolve_passage(name)
            except UnknownNameError:
                continue                                  # not a passage: ignored
            costs[pid] = float(min(max(value, 0.0), 100.0))
        return GoalGrounding(g.goal_area, str(doc["explanation"])[:500], g.alternatives), costs

    # --- NavigationEventMonitor ------------------------------------------------------------
    def judge_message(self, msg: Message, now: datetime, offline: EventJudge,
                      events: Sequence[Event] = ()) -> Tuple[Judgement, bool]:
        """The LLM's judgement of a message, or the offline one (degraded)."""
        fields = {"now": now.isoformat(), "message_id": untrusted(msg.id)[:80],
                  "message": untrusted(msg.text),
                  "events": "\n".join(f"- {e.name}: {e.summary} ({e.start:%Y-%m-%d %H:%M}"
                                      f" to {e.end:%Y-%m-%d %H:%M})" for e in events)
                  or "(none)"}

        def check(doc: Any) -> List[str]:
            ev = doc.get("event")
            if not doc["relevant"] or not ev:
                return []
            return self._unresolved(list(ev.get("areas", [])) + list(ev.get("soft_areas", [])))
        try:
            doc = self.ask("event_tracking", fields, EVENT_SCHEMA, check)
        except LLMError as err:
            self.stats["fallbacks"] += 1
            j = offline.judge(msg, now)
            return Judgement(j.relevant, f"{j.reason} [offline: {err}]", j.event, j.clock,
                             j.named), True
        ev = doc.get("event")
        if not doc["relevant"] or not ev:
            return Judgement(False, str(doc["reason"])[:500]), False
        hard, _ = self.grounder.ground_all(ev.get("areas", []))
        soft, _ = self.grounder.ground_all(ev.get("soft_areas", []))
        start, end, _how = time_window(msg.text, msg.send_time, now)
        start = _iso(ev.get("start")) or start
        end = _iso(ev.get("end")) or end
        event = Event(msg.id, str(ev.get("summary", ""))[:300] or msg.subject, start,
                      max(end, start), tuple(sorted(hard)), tuple(sorted(soft - hard)),
                      msg.id, str(doc["reason"])[:500])
        return Judgement(True, event.reason, event), False

    def judge_path(self, code: PathCheck, path: Sequence[str], events: Sequence[Event],
                   now: datetime) -> PathCheck:
        """The LLM's view merged into the code's verdict: it may only add restrictions."""
        fields = {"now": now.isoformat(),
                  "path": " -> ".join(self.map.display(a) for a in path),
                  "events": "\n".join(f"- {e.name}: {untrusted(e.summary)}; avoid "
                                      f"{[self.map.display(a) for a in e.areas]}; try to "
                                      f"avoid {[self.map.display(a) for a in e.soft_areas]}"
                                      for e in events) or "(none)"}

        def check(doc: Any) -> List[str]:
            return self._unresolved(list(doc["areas_to_avoid"]) +
                                    list(doc.get("areas_try_to_avoid", [])))
        try:
            doc = self.ask("path_check", fields, PATH_SCHEMA, check)
        except LLMError as err:
            self.stats["fallbacks"] += 1
            return PathCheck(code.is_valid, code.areas_to_avoid, code.areas_try_to_avoid,
                             f"{code.reason} [offline: {err}]", code.conflicts, True)
        avoid, _ = self.grounder.ground_all(doc["areas_to_avoid"])
        soft, _ = self.grounder.ground_all(doc.get("areas_try_to_avoid", []))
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
