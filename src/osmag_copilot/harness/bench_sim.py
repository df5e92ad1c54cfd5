"""bench-sim: the simulator's speed against real time, and its parts against baselines.

Each ratio's two sides are timed the same way on the same inputs (docs/BENCHMARKS.md):

- real-time factor: simulated seconds per wall second while one robot drives long routes
  (LiDAR, costmap, controller and replanning all included);
- LiDAR: on the same sample of the drive's scan poses (the robot moving), one noiseless
  cast each: sphere tracing against plain ray marching (``scan_speedup``) and the
  compiled tracing against its numpy form (``scan_compiled_speedup``); the robot-at-rest
  shortcut (a robot that has not moved keeps its noiseless scan and draws fresh noise)
  apart, on the drive's at-rest poses, or where its routes ended when it never rested
  mid-drive (``scan_at_rest_speedup``, ``scan_at_rest_poses``);
- global plan across a floor: coarse-to-fine against the plain fine search, same pairs,
  on the same costmap (the one the drive left), one plan each; the coarse path's length
  checked against the fine one's (within :data:`COARSE_LENGTH_BOUND`).
"""
from __future__ import annotations

import math
import resource
import time
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from .bench import long_routes, percentile
from ..map.osmag_map import OsmAgMap
from ..sim.global_planner import make_plan
from ..sim import jit
from ..sim.lidar import add_noise, cast, cast_marching
from ..sim.move_base import Goal, MoveBaseParams
from ..sim.simulator import SimError, Simulator
from ..sim.world import parse_world


COARSE_LENGTH_BOUND = 0.03     # |coarse length / fine length - 1| the bench accepts
SCAN_SAMPLE = 50               # drive poses each LiDAR ratio is timed on


Pose = Tuple[float, float, float, str]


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
    scan_poses: List[Pose] = []                    # every scan's pose, in order
    feed = robot.move_base.on_scan

    def on_scan(x: float, y: float, yaw: float, lv: str, *rest: Any) -> None:
        scan_poses.append((x, y, yaw, lv))
        feed(x, y, yaw, lv, *rest)
    setattr(robot.move_base, "on_scan", on_scan)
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
    ends: List[Pose] = []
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
        ends.append((st.x, st.y, st.yaw, st.level))   # where the robot stopped
    peak_rss = _peak_rss_mb()        # before the baselines, which are not the simulator
    setattr(robot.move_base, "on_scan", feed)
    truth = sim.truth.level(level)
    spec = robot.spec.lidar
    rest = [i > 0 and scan_poses[i] == scan_poses[i - 1] for i in
            range(len(scan_poses))]                   # the simulator's own at-rest test
    moving_ms = [ms for ms, r in zip(robot.scan_ms, rest) if not r]
    rest_ms = [ms for ms, r in zip(robot.scan_ms, rest) if r]
    lidar: Dict[str, List[float]] = {k: [] for k in ("march", "numpy", "compiled",
                                                     "fresh", "kept")}
    plans_after: List[Dict[str, float]] = []
    if baseline:
        on_level = [(p, r) for p, r in zip(scan_poses, rest) if p[3] == level]
        resting = [p for p, r in on_level if r] or [p for p in ends if p[3] == level]
        _time_scans(truth, spec, _sample([p for p, r in on_level if not r]),
                    _sample(resting), lidar)
        for s, g in connected:             # one plan each, timed alike, same costmap
            a, b = osm_map.areas[s].anchor(), osm_map.areas[g].anchor()
            timed = []
            for coarse in (True, False):
                t = time.perf_counter()
                out = make_plan(cm, a, b, robot.spec.radius, robot.move_base.p.planner,
                                coarse=coarse)
                timed.append(((time.perf_counter() - t) * 1e3, out))
            (co_ms, co), (fi_ms, fi) = timed
            base_ms.append(fi_ms)
            if co.ok and fi.ok and fi.length_m > 0:
                plans_after.append({"coarse_ms": co_ms, "fine_ms": fi_ms,
                                    "excess": co.length_m / fi.length_m - 1.0})
    scan_ms = percentile(robot.scan_ms, 0.5)
    doc: Dict[str, object] = {
        "level": level, "controller_frequency": controller_frequency,
        "real_time_factor": sim_s / wall_s if wall_s > 0 else None,
        "sim_s": round(sim_s, 1), "wall_s": round(wall_s, 2), "setup_s": round(setup_s, 2),
        "goals": goals, "goals_reached": reached, "aborted": aborted,
        "collisions": robot.collisions,
        "scan_ms_p50": scan_ms, "scan_beams": spec.beams,
        "scans": len(robot.scan_ms), "scans_at_rest": len(rest_ms),
        "scan_moving_ms_p50": _p50(moving_ms), "scan_at_rest_ms_p50": _p50(rest_ms),
        "scan_poses_timed": len(lidar["march"]),
        "scan_baseline_ms_p50": _p50(lidar["march"]),
        "scan_numpy_ms_p50": _p50(lidar["numpy"]),
        "scan_same_poses_ms_p50": _p50(lidar["compiled"]),
        "compiled_loops": jit.enabled(),
        "global_plan_ms_p50": percentile(plan_ms, 0.5), "global_plan_ms_max": max(plan_ms),
        "global_plan_baseline_ms_p50": _p50(base_ms),
        "global_plan_same_costmap_ms_p50": _p50([p["coarse_ms"] for p in plans_after]),
        "plans_connected": len(connected), "plans": len(plan_ms),
        "grid_cells": cm.shape[0] * cm.shape[1],
        "peak_rss_mb": round(peak_rss, 1),
    }
    if lidar["march"]:               # the same poses, one noiseless cast each
        doc["scan_speedup"] = _ratio(lidar["march"], lidar["compiled"])
        doc["scan_compiled_speedup"] = _ratio(lidar["numpy"], lidar["compiled"])
    if lidar["kept"]:                # the same at-rest poses: a fresh cast and noise, or noise
        doc["scan_at_rest_speedup"] = _ratio(lidar["fresh"], lidar["kept"])
        doc["scan_at_rest_poses_timed"] = len(lidar["kept"])
        doc["scan_at_rest_poses"] = "drive" if rest_ms else "route ends"
    if plans_after:                  # the same pairs on the same costmap, one plan each
        excess = [p["excess"] for p in plans_after]
        doc["global_plan_speedup"] = _ratio([p["fine_ms"] for p in plans_after],
                                            [p["coarse_ms"] for p in plans_after])
        doc["global_plan_length_excess_max"] = max(excess)
        doc["global_plan_length_excess_min"] = min(excess)
        doc["global_plan_length_bound"] = COARSE_LENGTH_BOUND
        doc["global_plan_length_within_bound"] = all(abs(e) <= COARSE_LENGTH_BOUND
                                                     for e in excess)
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in doc.items()}


def _p50(values: List[float]) -> Optional[float]:
    return percentile(values, 0.5) if values else None


def _ratio(baseline: List[float], target: List[float]) -> Optional[float]:
    """p50 of the baseline's times over p50 of the target's (same inputs, one call each)."""
    b, t = _p50(baseline), _p50(target)
    return b / t if b is not None and t else None


def _sample(poses: List[Pose], n: int = SCAN_SAMPLE) -> List[Pose]:
    """``n`` poses spread evenly over the drive, each pose once."""
    distinct = list(dict.fromkeys(poses))
    if len(distinct) <= n:
        return distinct
    return [distinct[round(i * (len(distinct) - 1) / (n - 1))] for i in range(n)]


def _time_scans(truth: Any, spec: Any, moving: List[Pose], at_rest: List[Pose],
                out: Dict[str, List[float]]) -> None:
    """One call of each form per pose, interleaved pose by pose, in ms: plain marching,
    the numpy tracing and the compiled tracing on the moving poses; on the at-rest poses
    a fresh cast with noise against the kept scan's noise alone (what the simulator
    does with a robot at rest)."""
    rng = np.random.default_rng(0)
    for x, y, yaw, _lv in moving:
        for key, fn in (("march", lambda: cast_marching(truth, x, y, yaw, spec)),
                        ("numpy", lambda: cast(truth, x, y, yaw, spec, compiled=False)),
                        ("compiled", lambda: cast(truth, x, y, yaw, spec))):
            t = time.perf_counter()
            fn()
            out[key].append((time.perf_counter() - t) * 1e3)
    for x, y, yaw, _lv in at_rest:
        clean = cast(truth, x, y, yaw, spec)
        t = time.perf_counter()
        add_noise(cast(truth, x, y, yaw, spec).copy(), spec, rng)
        out["fresh"].append((time.perf_counter() - t) * 1e3)
        t = time.perf_counter()
        add_noise(clean.copy(), spec, rng)
        out["kept"].append((time.perf_counter() - t) * 1e3)
