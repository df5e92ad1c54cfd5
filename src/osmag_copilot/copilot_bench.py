"""bench-copilot: the NavigationEventMonitor's path checks on the paper's trials.

Per case: feed its messages in order, ground its instruction, then for each trial plan
from the start area, ask the monitor, add what it says to avoid and replan until it
approves (at most ``max_rounds``). Each check is scored against the case's restricted
areas: a path is truly invalid when it crosses one of them.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, List

from .compact_map import compact_map
from .experience import Experience
from .messages import load_messages
from .navigation_event_monitor import NavigationEventMonitor
from .osmag_map import OsmAgMap
from .passage_cost import ground_goal, passage_costs
from .passage_planner import PassagePlanner, PlanRequest

TRIALS = {"case1": 13, "case2": 8, "case3": 8, "case4": 8}      # the paper's 37 trials


def bench_copilot(m: OsmAgMap, cases_dir: str, messages_file: str,
                  llm: Any = None, max_rounds: int = 5) -> Dict[str, Any]:
    messages = {x.id: x for x in load_messages(messages_file)}
    planner = PassagePlanner(m)
    rows: List[Dict[str, Any]] = []
    per_case: Dict[str, Dict[str, Any]] = {}
    for path in sorted(Path(cases_dir).glob("case*.json")):
        case = next(iter(json.loads(path.read_text(encoding="utf-8")).values()))
        name = path.stem
        closed = m.leaves_named(case["closed_area"])
        mon = NavigationEventMonitor(m, llm=llm)
        for eid in case["events"]:
            if eid in messages:
                mon.receive(messages[eid])
        found = set().union(*(e.areas for e in mon.active())) if mon.active() else set()
        trials = list(case["free_passes"].values())[:TRIALS.get(name, 8)]
        costs = passage_costs(m, Experience(), mon.clock())
        first_ok = 0
        for start_name, goal_name in trials:
            start = m.resolve_area(start_name)
            goal = ground_goal(m, case["human_natural_language_command"], start).goal_area
            avoid: set = set()
            for rnd in range(max_rounds):
                res = planner.plan(PlanRequest(goal_area=goal, start_area=start,
                                               avoid=frozenset(avoid), no_stairs=True,
                                               passage_costs=costs))
                if not res.found:
                    rows.append({"case": name, "round": rnd, "planned": False})
                    break
                check = mon.check_path(res.areas)
                truth = not (set(res.areas) & closed)
                rows.append({"case": name, "round": rnd, "planned": True,
                             "truth_valid": truth, "said_valid": check.is_valid,
                             "entered": sorted(m.display(a) for a in set(res.areas) & closed)})
                if check.is_valid:
                    first_ok += rnd == 0
                    break
                avoid |= set(check.areas_to_avoid)
        per_case[name] = {"trials": len(trials),
                          "closed_areas": len(closed),
                          "closed_found": len(closed & found),
                          "closed_recall": len(closed & found) / len(closed) if closed else 1,
                          "missed": sorted(m.display(a) for a in closed - found)}
    checks = [r for r in rows if r.get("planned")]
    first = [r for r in checks if r["round"] == 0]
    doc: Dict[str, Any] = {"requests": len(checks), "first_plans": len(first)}
    for label, items in (("", checks), ("first_", first)):
        tp = sum(1 for r in items if not r["truth_valid"] and not r["said_valid"])
        tn = sum(1 for r in items if r["truth_valid"] and r["said_valid"])
        fp = sum(1 for r in items if r["truth_valid"] and not r["said_valid"])
        fn = sum(1 for r in items if not r["truth_valid"] and r["said_valid"])
        doc[label + "accuracy"] = (tp + tn) / len(items) if items else None
        doc[label + "recall"] = tp / (tp + fn) if tp + fn else None
        doc[label + "false_positives"] = fp
        doc[label + "invalid_paths"] = tp + fn
    approved = [r for r in rows if r.get("said_valid")]
    doc["approved_paths_entering_restricted"] = sum(1 for r in approved if r["entered"])
    doc["unplanned"] = sum(1 for r in rows if not r.get("planned"))
    doc["cases"] = per_case
    text = compact_map(m)
    doc["compact_map_bytes"] = len(text.encode("utf-8"))
    doc["compact_map_vs_paper_32kb"] = doc["compact_map_bytes"] / (32 * 1024)
    if llm is not None:
        doc["llm"] = dict(llm.stats)
    return doc
