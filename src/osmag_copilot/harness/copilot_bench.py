"""bench-copilot: the NavigationEventMonitor's path checks on the paper's trials.

Per case: feed its messages in order, ground its instruction, then for each trial let
:meth:`Copilot.approve` plan from the start area and ask the monitor round by round (it
adds what the monitor names to avoid and replans until approval). Each check is scored
against the case's restricted areas: a path is truly invalid when it crosses one of them.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any, Dict, List, Optional, Set

from ..copilot.builder import build_copilot
from ..copilot.clock import ScriptedClock, replay
from ..copilot.llm.compact_map import compact_map
from ..copilot.judges import PathCheck
from ..copilot.llm.llm_copilot import LLMCopilot
from ..copilot.settings import Settings
from ..map.osmag_map import OsmAgMap
from ..planning.passage_planner import PassagePlanner, PlanResult
from .experiment import load_case


def bench_copilot(m: OsmAgMap, cases_dir: str, messages_file: str,
                  settings: Settings = Settings(), llm: Optional[LLMCopilot] = None
                  ) -> Dict[str, Any]:
    """Scores of every path check over the paper's case files in ``cases_dir``."""
    settings = replace(settings, experience_file="", events_file="")   # a bench keeps nothing
    planner: Optional[PassagePlanner] = None
    rows: List[Dict[str, Any]] = []
    per_case: Dict[str, Dict[str, Any]] = {}
    for path in sorted(Path(cases_dir).glob("case*.json")):
        case = load_case(str(path), messages_file)
        clock = ScriptedClock()
        copilot = build_copilot(m, settings, llm=llm, planner=planner, clock=clock)
        planner = copilot.planner
        replay(clock, copilot.monitor.receive, case.messages)
        active = copilot.monitor.active()
        found: Set[str] = set().union(*(e.areas for e in active)) if active else set()
        # closed in the world: what the notices close (hard); soft and unannounced
        # closures are met by driving (the door fails, the path is replanned)
        closed = m.leaves_named(case.closed_areas)
        for start_name, _goal_name in case.trials:
            start = m.resolve_area(start_name)
            goal, costs, _degraded, _why = copilot.ground(case.instruction, "", start)

            def observe(rnd: int, res: PlanResult, check: Optional[PathCheck],
                        case_name: str = case.name) -> None:
                entered = set(res.areas) & closed
                rows.append({"case": case_name, "round": rnd - 1, "planned": True,
                             "truth_valid": not entered,
                             "said_valid": bool(check and check.is_valid),
                             "entered": sorted(m.display(a) for a in entered)})
            approval = copilot.approve(goal, None, m.areas[start].level, costs, set(),
                                       start_area=start, observe=observe)
            if approval.plan is None and not approval.found:
                rows.append({"case": case.name, "round": approval.rounds - 1,
                             "planned": False})
        per_case[case.name] = {"trials": len(case.trials), "closed_areas": len(closed),
                               "closed_found": len(closed & found),
                               "closed_recall": len(closed & found) / len(closed)
                               if closed else 1,
                               "missed": sorted(m.display(a) for a in closed - found),
                               "approved_entering": sum(
                                   1 for r in rows if r["case"] == case.name and
                                   r.get("said_valid") and r["entered"])}
    doc = _scores(rows)
    doc["cases"] = per_case
    text = compact_map(m)
    doc["compact_map_bytes"] = len(text.encode("utf-8"))
    doc["compact_map_vs_paper_32kb"] = doc["compact_map_bytes"] / (32 * 1024)
    if llm is not None:
        doc["llm"] = dict(llm.stats)
    return doc


def _scores(rows: List[Dict[str, Any]]) -> Dict[str, Any]:
    """Accuracy, recall and false positives of all checks and of the first plans."""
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
    return doc
