"""bench-sim: the simulator's speed against real time, and its parts against baselines.

- real-time factor: simulated seconds per wall second while one robot drives long routes
  (LiDAR, costmap, controller and replanning all included);
- LiDAR: sphere tracing against plain ray marching, same poses, and the compiled
  tracing against its numpy form (``sim/jit.py``);
- global plan across a floor: coarse-to-fine against the plain fine search, same pairs.
"""
from __future__ import annotations

import math
import resource
import time
from typing import Dict, List

from .bench import long_routes, percentile
from ..map.osmag_map import OsmAgMap
from ..sim.global_planner import make_plan
from ..sim import jit
from ..sim.lidar import cast, cast_marching
from ..sim.move_base import Goal, MoveBaseParams
from ..sim.simulator import SimError, Simulator
from ..sim.world import parse_world


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def bench_sim(osm_map: OsmAgMap, seconds: float = 300.0, seed: int = 0,
              plans: int = 10, baseline: bool = True,
              controller_frequency: float = 10.0) -> Dict[str, object]:
    """Drive one robot for ``seconds`` of simulated time and time every part."""
    routes = long_routes(osm_map, max(plans, 10) * 2, seed)
    level = max({lv for _, _, lv in routes}, key=lambda lv: sum(r[2] == lv for r in routes))
    routes = [r for r in routes if r[2] == level]
    start = osm_map.areas[routes[0][0]].anchor()
    world = parse_world({"robot": {"start": {"x": start[0], "y": start[1], "level": level}}},
                        osm_map)
    t0 = time.perf_counter()
    sim = Simulator(osm_map, world, MoveBaseParams(controller_frequency=controller_frequency))
    robot = sim.robots["robot0"]
    cm = robot.move_base.costmap(level)
    setup_s = time.perf_counter() - t0
    assert cm is not None
    plan_ms: List[float] = []
    base_ms: List[float] = []
    connected = []
    for s, g, _ in routes[:plans]:
        a, b = osm_map.areas[s].anchor(), osm_map.areas[g].anchor()
        out = make_plan(cm, a, b, robot.spec.radius, robot.move_base.p.planner)
        plan_ms.append(out.ms)
        if out.ok:
            connected.append((s, g))
    sim_s = wall_s = 0.0
    reached = goals = 0
    aborted: List[str] = []
    poses = []
    for s, g in connected * 10:
        if sim_s >= seconds:
            break
        try:
            ax, ay = osm_map.areas[s].anchor()
            sim.teleport("robot0", ax, ay, 0.0, level)
        except SimError:
            continue
        bx, by = osm_map.areas[g].anchor()
        drive = sim.drive("robot0", Goal(bx, by, None, level), timeout_s=seconds - sim_s)
        if drive.reason.startswith("timeout"):
            sim_s += drive.sim_s                   # the budget ran out mid-route
            wall_s += drive.wall_s
            break
        goals += 1
        reached += drive.reached
        if not drive.reached:
            aborted.append(drive.reason)
        sim_s += drive.sim_s
        wall_s += drive.wall_s
        st = robot.state
        poses.append((st.x, st.y, st.yaw))
    peak_rss = _peak_rss_mb()        # before the baselines, which are not the simulator
    truth = sim.truth.level(level)
    scan_base: List[float] = []
    scan_numpy: List[float] = []
    scan_same: List[float] = []
    spec = robot.spec.lidar
    if baseline:
        for s, g, _ in routes[:plans]:
            a, b = osm_map.areas[s].anchor(), osm_map.areas[g].anchor()
            base_ms.append(make_plan(cm, a, b, robot.spec.radius, robot.move_base.p.planner,
                                     coarse=False).ms)
        for x, y, yaw in poses[:50]:
            t = time.perf_counter()
            cast_marching(truth, x, y, yaw, spec)
            scan_base.append((time.perf_counter() - t) * 1e3)
            t = time.perf_counter()
            cast(truth, x, y, yaw, spec, compiled=False)
            scan_numpy.append((time.perf_counter() - t) * 1e3)
            t = time.perf_counter()
            cast(truth, x, y, yaw, spec)
            scan_same.append((time.perf_counter() - t) * 1e3)
    scan_ms = percentile(robot.scan_ms, 0.5)
    doc: Dict[str, object] = {
        "level": level, "controller_frequency": controller_frequency,
        "real_time_factor": sim_s / wall_s if wall_s > 0 else None,
        "sim_s": round(sim_s, 1), "wall_s": round(wall_s, 2), "setup_s": round(setup_s, 2),
        "goals": goals, "goals_reached": reached, "aborted": aborted,
        "collisions": robot.collisions,
        "scan_ms_p50": scan_ms, "scan_beams": spec.beams,
        "scan_baseline_ms_p50": percentile(scan_base, 0.5) if scan_base else None,
        "scan_numpy_ms_p50": percentile(scan_numpy, 0.5) if scan_numpy else None,
        "compiled_loops": jit.enabled(),
        "global_plan_ms_p50": percentile(plan_ms, 0.5), "global_plan_ms_max": max(plan_ms),
        "global_plan_baseline_ms_p50": percentile(base_ms, 0.5) if base_ms else None,
        "plans_connected": len(connected), "plans": len(plan_ms),
        "grid_cells": cm.shape[0] * cm.shape[1],
        "peak_rss_mb": round(peak_rss, 1),
    }
    if scan_base and scan_ms:
        doc["scan_speedup"] = doc["scan_baseline_ms_p50"] / scan_ms   # type: ignore
    if scan_numpy and scan_same:      # the same poses: what the compiled loop gains
        doc["scan_compiled_speedup"] = percentile(scan_numpy, 0.5) / \
            percentile(scan_same, 0.5)
    if base_ms:
        doc["global_plan_speedup"] = doc["global_plan_baseline_ms_p50"] / \
            doc["global_plan_ms_p50"]   # type: ignore
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in doc.items()}
