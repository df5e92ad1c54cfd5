"""experiment --fleet N: a case's trials spread over N robots, sharing or not.

Trial k goes to robot k mod N (in the case's order, one at a time, in one simulated
world). ``fleet_shared``: the robots share one fleet's experience (each robot's records
reach the fleet after its trial, and every robot's copy before its next plan; a door that
failed is infeasible for ``failure_validity_s``); ``fleet_alone``: each robot learns only
from its own trials. Both copilots are the full ``ours``; the notifications reach every
robot. Per configuration: total driven length, closed doors met (door failures),
restricted-area entries.
"""
from __future__ import annotations

import multiprocessing
import time
from dataclasses import replace
from typing import Any, Dict, List, Sequence, Tuple

from ..copilot.builder import build_copilot, build_planner
from ..copilot.clock import ScriptedClock, replay
from ..copilot.memory.fleet import FleetLedger, FleetMember
from ..copilot.settings import Settings
from .experiment import (Case, case_sim, copilot_settings, copilot_trial,
                         map_at, start_trial, summarize, trial_row)

FLEET_CONFIGS = ("fleet_shared", "fleet_alone")
FLEET_VALIDITY_S = 600.0      # failure_validity_s when the settings leave it at 0


def run_fleet_unit(args: Tuple[str, Case, str, int, int, Settings]) -> Dict[str, Any]:
    """All trials of one case over ``n`` robots under one fleet configuration."""
    map_path, case, config, n, seed, settings = args
    t0 = time.perf_counter()
    m = map_at(case.extra.get("map") or map_path)
    closed = m.leaves_named(case.closed_areas)
    sim = case_sim(m, case, seed, settings)
    robot = sim.robots["robot0"]
    if settings.failure_validity_s <= 0:
        settings = replace(settings, failure_validity_s=FLEET_VALIDITY_S)
    run_settings = copilot_settings(settings, case, "ours", "")
    planner = build_planner(m, run_settings)
    ledger = FleetLedger()
    members = [FleetMember(f"robot{i}") for i in range(n)]
    copilots = []
    for member in members:
        clock = ScriptedClock()
        cp = build_copilot(m, run_settings, planner=planner, clock=clock,
                           store=member if config == "fleet_shared" else None)
        replay(clock, cp.monitor.receive, case.messages)
        copilots.append(cp)
    trials: List[Dict[str, Any]] = []
    for k, (start, goal) in enumerate(case.trials):
        i = k % n
        if config == "fleet_shared":
            members[i].on_fleet_state(ledger.records(), [])     # the latest fleet state
        start_trial(m, sim, start)
        since = (robot.distance, sim.time, time.perf_counter())
        failures0 = _failures(copilots[i])
        outcome = copilot_trial(m, sim, copilots[i], case, goal)
        row = trial_row(m, sim, closed, start, goal, since, outcome)
        row["robot"] = f"robot{i}"
        row["door_failures"] = _failures(copilots[i]) - failures0
        trials.append(row)
        if config == "fleet_shared":
            members[i].acknowledged(ledger.add(members[i].unsent()))
    doc = summarize(case, config, trials, t0)
    doc["robots"] = n
    doc["total_length_m"] = round(sum(t["length_m"] for t in trials), 1)
    doc["door_failures"] = sum(t["door_failures"] for t in trials)
    return doc


def _failures(copilot: Any) -> int:
    exp = copilot.experience()
    return sum(1 for ts in exp.records.values() for t in ts if not t.success)


def run_fleet_experiment(map_path: str, cases: Sequence[Case], n: int, seed: int = 0,
                         settings: Settings = Settings(), processes: int = 2
                         ) -> Dict[str, Any]:
    """Every case under both fleet configurations with ``n`` robots."""
    units = [(map_path, c, cfg, n, seed, settings) for c in cases for cfg in FLEET_CONFIGS]
    t0 = time.perf_counter()
    if processes > 1 and len(units) > 1:
        with multiprocessing.get_context("fork").Pool(processes) as pool:
            results = list(pool.imap_unordered(run_fleet_unit, units))
    else:
        results = [run_fleet_unit(u) for u in units]
    out: Dict[str, Any] = {"cases": {}, "seed": seed, "llm": settings.llm, "robots": n}
    for r in sorted(results, key=lambda r: (r["case"], FLEET_CONFIGS.index(r["config"]))):
        out["cases"].setdefault(r["case"], {"configs": {}})["configs"][r["config"]] = r
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    return out


def fleet_report(results: Dict[str, Any]) -> str:
    """report.md of a fleet run: per case and configuration the totals."""
    n = results["robots"]
    lines = ["# Fleet experiment", "",
             f"{n} robots, trials spread round-robin; seed {results['seed']}, wall "
             f"{results['wall_s']:.0f} s. Per configuration: total driven length (m) / "
             "closed doors met (door failures) / restricted-area entries / failed trials.",
             "", "| case | " + " | ".join(FLEET_CONFIGS) + " |",
             "|---|" + "---|" * len(FLEET_CONFIGS)]
    for case, doc in sorted(results["cases"].items()):
        cells = []
        for cfg in FLEET_CONFIGS:
            r = doc["configs"].get(cfg)
            cells.append("" if r is None else f"{r['total_length_m']:.1f} / "
                         f"{r['door_failures']} / {r['restricted_entries']} / "
                         f"{r['failures']}")
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
