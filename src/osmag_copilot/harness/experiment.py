"""Reproduction of the paper's experiments in the in-process simulator.

A case: an instruction, its notification(s) in event order, restricted areas (for
scoring), doors closed in the simulated world, and trials (start area, goal area).
Each (case, configuration) runs its trials in order with experience kept across them;
units run in parallel processes. Configurations: ``ours``, ``no_monitor``,
``no_cost_evaluator``, ``move_base_cleared``, ``move_base_kept``.
"""
from __future__ import annotations

import json
import multiprocessing
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import yaml

from ..copilot.builder import build_copilot, build_llm
from ..copilot.clock import ScriptedClock, replay
from ..copilot.messages import Message, load_messages, parse_message
from ..copilot.settings import Settings
from ..errors import OsmAgError, UnknownNameError
from ..map.loader import load
from ..map.osmag_map import OsmAgMap
from ..sim import Goal, Simulator, parse_world
from .paper import PAPER_TRIALS
from .sim_executor import SimExecutor

CONFIGS = ("ours", "no_monitor", "no_cost_evaluator", "move_base_cleared",
           "move_base_kept")
COPILOT_CONFIGS = CONFIGS[:3]          # the copilot's own; the others drive move_base alone


class CaseError(OsmAgError):
    """A case file that cannot be used."""


@dataclass
class Case:
    name: str
    instruction: str
    messages: List[Message]
    closed_areas: List[str]
    closed_passages: List[str]
    trials: List[Tuple[str, str]]
    source: str = ""
    floor: str = "1"
    timeout_s: float = 1500.0
    extra: Dict[str, Any] = field(default_factory=dict)


def load_case(path: str, messages_file: Optional[str] = None) -> Case:
    """A paper case JSON (with its notifications file) or a project YAML case."""
    p = Path(path)
    try:
        raw = p.read_text(encoding="utf-8")
        doc = json.loads(raw) if p.suffix == ".json" else yaml.safe_load(raw)
    except (OSError, ValueError, yaml.YAMLError) as err:
        raise CaseError(f"cannot read case {path}: {err}") from err
    if not isinstance(doc, dict):
        raise CaseError(f"case {path}: expected a mapping")
    if "human_natural_language_command" in next(iter(doc.values()), {}):
        return _paper_case(p, next(iter(doc.values())), messages_file)
    return _yaml_case(p, doc)


def _paper_case(p: Path, d: Dict[str, Any], messages_file: Optional[str]) -> Case:
    notes = Path(messages_file) if messages_file else p.parent.parent / "notifications.md"
    by_id = {m.id: m for m in load_messages(str(notes))}
    name = str(d.get("case_num", p.stem))
    msgs = [by_id[e] for e in d.get("events", []) if e in by_id]
    trials = [(str(v[0]), str(v[1])) for v in d["free_passes"].values()]
    return Case(name, d["human_natural_language_command"], msgs, list(d["closed_area"]),
                list(d.get("closed_passage", [])),
                trials[:PAPER_TRIALS.get(name, len(trials))], str(p))


def _yaml_case(p: Path, d: Dict[str, Any]) -> Case:
    try:
        msgs = [parse_message(str(m.get("id", f"m{i}")), str(m.get("body", "")),
                              m.get("send_time"), str(m.get("subject", "")))
                for i, m in enumerate(d.get("messages", []))]
        return Case(str(d["name"]), str(d["instruction"]), msgs,
                    list(d.get("closed_areas", [])), list(d.get("closed_passages", [])),
                    [(str(t[0]), str(t[1])) for t in d["trials"]], str(p),
                    str(d.get("floor", "1")),
                    float(d.get("timeout_s", 1500.0)),
                    {"map": d.get("map"), "stairs_ok": bool(d.get("stairs_ok", False)),
                     "configs": list(d.get("configs", CONFIGS))})
    except (KeyError, TypeError, ValueError) as err:
        raise CaseError(f"case {p}: {err}") from err


def _passage(m: OsmAgMap, name: str, floor: str) -> Optional[str]:
    try:
        return m.resolve_passage(name)
    except UnknownNameError as err:
        for cand in err.candidates:
            if cand.endswith(f"@{floor}"):
                return m.resolve_passage(cand)
        return None


def _entries(m: OsmAgMap, trace, closed: set) -> Tuple[int, int]:
    """(entries into closed areas, samples inside them) along a trace."""
    polys = [(a, m.areas[a]) for a in closed]
    inside_prev, entries, samples = False, 0, 0
    for x, y, lv in trace:
        inside = any(lv in m.levels_of(a) and area.contains_xy(x, y) for a, area in polys)
        samples += inside
        entries += inside and not inside_prev
        inside_prev = inside
    return entries, samples


MAPS: Dict[str, OsmAgMap] = {}


def map_at(path: str) -> OsmAgMap:
    if path not in MAPS:
        MAPS[path] = load(path)
    return MAPS[path]


def case_sim(m: OsmAgMap, case: Case, seed: int, settings: Settings) -> Simulator:
    """The case's world: its closed doors, one robot at the first trial's start."""
    closed_doors = [pid for pid in (_passage(m, n, case.floor) for n in case.closed_passages)
                    if pid]
    start0 = m.areas[m.resolve_area(case.trials[0][0])]
    x0, y0 = start0.anchor()
    world = parse_world({"closed_passages": closed_doors, "lidar": {"seed": seed},
                         "robot": {"start": {"x": x0, "y": y0, "level": start0.level}}}, m,
                        settings.clearance)
    sim = Simulator(m, world)
    sim.record_trace = True
    return sim


def copilot_settings(settings: Settings, case: Case, config: str, experience_file: str
                     ) -> Settings:
    """A copilot configuration's settings for one case (a bench keeps no events)."""
    return replace(settings, use_monitor=config != "no_monitor",
                   use_cost_evaluator=config != "no_cost_evaluator",
                   stairs_ok=bool(case.extra.get("stairs_ok", False)),
                   experience_file=experience_file, events_file="")


def start_trial(m: OsmAgMap, sim: Simulator, start: str, clear: bool = True) -> None:
    sa = m.areas[m.resolve_area(start)]
    sx, sy = sa.anchor()
    sim.teleport("robot0", sx, sy, 0.0, sa.level, clear_costmaps=clear)
    sim.robots["robot0"].trace = []


def copilot_trial(m: OsmAgMap, sim: Simulator, copilot: Any, case: Case, goal: str
                  ) -> Tuple[bool, int, str, str]:
    """One copilot mission: (failed, replans, message, goal grounded)."""
    robot = sim.robots["robot0"]
    res = copilot.run(case.instruction, SimExecutor(sim, timeout_s=case.timeout_s))
    here = m.area_at(robot.state.x, robot.state.y, robot.state.level)
    failed = not res.success or (here is not None and m.display(here) != goal and
                                 here != m.resolve_area(goal))
    return failed, res.replans, res.message, m.display(res.goal_area) if res.goal_area \
        else ""


def trial_row(m: OsmAgMap, sim: Simulator, closed: set, start: str, goal: str,
              since: Tuple[float, float, float], outcome: Tuple[bool, int, str, str]
              ) -> Dict[str, Any]:
    """One trial's figures; ``since``: (distance, sim time, wall time) at its start."""
    robot = sim.robots["robot0"]
    failed, replans, message, grounded = outcome
    entries, samples = _entries(m, robot.trace, closed)
    return {"start": start, "goal": goal, "goal_grounded": grounded,
            "length_m": round(robot.distance - since[0], 2),
            "restricted_entries": entries, "restricted_samples": samples,
            "failed": bool(failed), "replans": replans,
            "sim_s": round(sim.time - since[1], 1),
            "wall_s": round(time.perf_counter() - since[2], 2),
            "message": message[:200],
            "path": [(round(x, 2), round(y, 2), lv) for x, y, lv in robot.trace[::5]]}


def run_unit(args: Tuple[str, Case, str, int, Settings]) -> Dict[str, Any]:
    """All trials of one case under one configuration (runs in a worker process)."""
    map_path, case, config, seed, settings = args
    t0 = time.perf_counter()
    m = map_at(case.extra.get("map") or map_path)
    closed = m.leaves_named(case.closed_areas)
    sim = case_sim(m, case, seed, settings)
    robot = sim.robots["robot0"]
    llm = build_llm(m, settings) if config in COPILOT_CONFIGS else None
    trials: List[Dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        copilot = None
        if config in COPILOT_CONFIGS:
            clock = ScriptedClock()          # the case's scripted time messages move it
            copilot = build_copilot(m, copilot_settings(settings, case, config, str(
                Path(tmp) / "experience.json")), llm=llm, clock=clock)
            replay(clock, copilot.monitor.receive, case.messages)
        for start, goal in case.trials:
            start_trial(m, sim, start, clear=config != "move_base_kept")
            since = (robot.distance, sim.time, time.perf_counter())
            calls0 = dict(llm.stats) if llm else {}
            if copilot is not None:
                outcome = copilot_trial(m, sim, copilot, case, goal)
            else:
                sim.reset_map("robot0")
                ga = m.areas[m.resolve_area(goal)]
                gx, gy = ga.anchor()
                plans0 = robot.move_base.plans_made          # counted over every trial
                out = sim.drive("robot0", Goal(gx, gy, None, ga.level), case.timeout_s)
                outcome = (not out.reached, max(robot.move_base.plans_made - plans0 - 1, 0),
                           out.reason, goal)
            row = trial_row(m, sim, closed, start, goal, since, outcome)
            row["llm_calls"] = int(llm.stats["requests"] - calls0.get("requests", 0)) \
                if llm else 0
            row["llm_latency_s"] = round(llm.stats["latency_s"] -
                                         calls0.get("latency_s", 0.0), 3) if llm else 0.0
            trials.append(row)
    return summarize(case, config, trials, t0)


def summarize(case: Case, config: str, trials: List[Dict[str, Any]], t0: float
              ) -> Dict[str, Any]:
    lengths = [t["length_m"] for t in trials]
    return {"case": case.name, "config": config, "closed_areas": case.closed_areas,
            "mean_length_m": round(sum(lengths) / len(lengths), 1) if lengths else None,
            "restricted_entries": sum(t["restricted_entries"] for t in trials),
            "failures": sum(t["failed"] for t in trials),
            "replans": sum(t["replans"] for t in trials), "trials": trials,
            "wall_s": round(time.perf_counter() - t0, 1)}


def run_experiment(map_path: str, cases: Sequence[Case], configs: Sequence[str] = CONFIGS,
                   seed: int = 0, settings: Settings = Settings(), processes: int = 2,
                   progress: bool = True, trials: Optional[int] = None) -> Dict[str, Any]:
    if trials is not None:
        cases = [Case(c.name, c.instruction, c.messages, c.closed_areas, c.closed_passages,
                      c.trials[:trials], c.source, c.floor, c.timeout_s, c.extra)
                 for c in cases]
    units = [(map_path, c, cfg, seed, settings) for c in cases for cfg in configs
             if cfg in c.extra.get("configs", CONFIGS)]
    units.sort(key=lambda u: -len(u[1].trials))           # long units first
    t0 = time.perf_counter()
    results: List[Dict[str, Any]] = []
    if processes > 1 and len(units) > 1:
        ctx = multiprocessing.get_context("fork")
        with ctx.Pool(processes) as pool:
            it = pool.imap_unordered(run_unit, units)
            results = list(_progress(it, len(units), progress))
    else:
        results = list(_progress(map(run_unit, units), len(units), progress))
    out: Dict[str, Any] = {"cases": {}, "seed": seed, "llm": settings.llm}
    for r in sorted(results, key=lambda r: (r["case"], CONFIGS.index(r["config"]))):
        out["cases"].setdefault(r["case"], {"configs": {}})["configs"][r["config"]] = r
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    return out


def _progress(it, total: int, enabled: bool):
    if not enabled:
        return it
    try:
        from tqdm import tqdm
    except ImportError:
        return it
    return tqdm(it, total=total, desc="experiment units", unit="unit")
