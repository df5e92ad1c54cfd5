"""Benchmarks that measure a target against a baseline in the same run.

- :func:`bench_plan`: the passage planner's compiled search against its reference A*
  (every request kind) and against a compiled grid planner (skimage.graph.MCP_Geometric)
  on the full rendered floor, same random long routes.
- :func:`bench_distances`: d_ij by visibility graph against the grid method, the
  cache load against recomputing.
"""
from __future__ import annotations

import math
import random
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from ..map.area import VerticalKind
from ..copilot.builder import build_planner
from ..copilot.settings import Settings
from ..planning.d_ij import ROBOT_CLEARANCE, DijConfig
from ..planning.distance_table import cache_path, compute_table, read_table, save_table
from ..planning.occupancy_grid import FREE, render_level
from ..map.osmag_map import OsmAgMap
from ..planning.passage_planner import PlanRequest


def percentile(values: List[float], q: float) -> float:
    if not values:
        return math.nan
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def long_routes(osm_map: OsmAgMap, n: int, seed: int) -> List[Tuple[str, str, str]]:
    """``n`` random (start, goal, level) pairs of same-floor rooms, the longer half."""
    rng = random.Random(seed)
    by_level: Dict[str, List[str]] = {}
    for a in osm_map.leaf_ids:
        area = osm_map.areas[a]
        if area.vertical is VerticalKind.NONE and osm_map.passages_of(a) and \
                len(osm_map.levels_of(a)) == 1:
            by_level.setdefault(area.level, []).append(a)
    levels = [lv for lv, v in by_level.items() if len(v) > 1]
    pairs = []
    for _ in range(n * 4):
        lv = rng.choice(levels)
        s, g = rng.sample(by_level[lv], 2)
        d = math.dist(osm_map.areas[s].anchor(), osm_map.areas[g].anchor())
        pairs.append((d, s, g, lv))
    pairs.sort(reverse=True)
    chosen = pairs[: max(n * 2, 1)]
    rng.shuffle(chosen)
    return [(s, g, lv) for _, s, g, lv in chosen[:n]]


OCTILE_MAX = 1.0 / math.cos(math.pi / 8)      # worst 8-connected stretch, 1.0824


class GridPlanner:
    """The baseline: 8-connected geodesic search on one rendered floor, robot inflated.

    Its lengths overestimate true geodesics by 0 to 8.2 % (the octile metric), so the
    true overhead of a passage route lies between ``graph/grid - 1`` and
    ``graph * OCTILE_MAX / grid - 1``; both are reported.
    """

    def __init__(self, osm_map: OsmAgMap, level: str, resolution: float = 0.05,
                 clearance: float = ROBOT_CLEARANCE) -> None:
        from scipy.ndimage import distance_transform_edt
        from skimage.graph import MCP_Geometric

        self.grid = render_level(osm_map, level, resolution)
        free = self.grid.data == FREE
        dist = distance_transform_edt(free) * resolution
        passable = dist > clearance
        self.passable = passable
        self.costs = np.where(passable, 1.0, np.inf)
        self.mcp = MCP_Geometric(self.costs, fully_connected=True)
        _, self._nearest = distance_transform_edt(~passable, return_indices=True)

    def _cell(self, xy: Tuple[float, float]) -> Tuple[int, int]:
        r, c = self.grid.cell(*xy)
        r = min(max(r, 0), self.grid.height - 1)
        c = min(max(c, 0), self.grid.width - 1)
        return int(self._nearest[0][r, c]), int(self._nearest[1][r, c])

    def plan(self, a: Tuple[float, float], b: Tuple[float, float]) -> float:
        """Path length in metres between two points (inf if none)."""
        start, goal = self._cell(a), self._cell(b)
        cum, _ = self.mcp.find_costs([start], [goal], find_all_ends=False)
        if not np.isfinite(cum[goal]):
            return math.inf
        path = np.asarray(self.mcp.traceback(goal), dtype=float)
        steps = np.hypot(*np.diff(path, axis=0).T).sum() * self.grid.resolution
        return float(steps)


KINDS = ("plain", "hard_avoid", "soft_avoid", "infeasible", "passage_costs",
         "start_point", "multi_floor")


def plan_requests(osm_map: OsmAgMap, pairs: List[Tuple[str, str, str]], seed: int
                  ) -> Dict[str, List[PlanRequest]]:
    """Per kind, one request per route: the route alone, with 5 areas to avoid, 8 to try
    to avoid, 6 infeasible passages, an experience's pc_i (one vector for the run), from
    a point inside the start area, or to a random area on another floor."""
    rng = random.Random(seed + 1)
    leaves = [a for a in osm_map.leaf_ids if osm_map.passages_of(a)]
    pids = sorted(osm_map.passages)
    pc = {p: rng.choice([0.0, 10.0, 10.0, 10.0, 40.0, 100.0]) for p in pids}
    other = {lv: [a for a in leaves if osm_map.areas[a].level != lv]
             for lv in osm_map.levels}
    out: Dict[str, List[PlanRequest]] = {k: [] for k in KINDS}
    for s, g, lv in pairs:
        base = PlanRequest(goal_area=g, start_area=s)
        out["plain"].append(base)
        out["hard_avoid"].append(replace(base, avoid=frozenset(rng.sample(leaves, 5)) -
                                         {s, g}))
        out["soft_avoid"].append(replace(base, soft_avoid=frozenset(rng.sample(leaves, 8))))
        out["infeasible"].append(replace(base, infeasible=frozenset(rng.sample(pids, 6))))
        out["passage_costs"].append(replace(base, passage_costs=pc))
        pt = osm_map.areas[s].polygon.representative_point()
        out["start_point"].append(replace(base, start_area=None, start_xy=(pt.x, pt.y),
                                          start_level=lv))
        if other.get(lv):
            out["multi_floor"].append(replace(base, goal_area=rng.choice(other[lv])))
    return out


def _timed(plan, req: PlanRequest, repeats: int) -> Tuple[float, float, Any]:
    """(first call, best of ``repeats``) in ms, and the result."""
    first, best, res = math.inf, math.inf, None
    for i in range(repeats):
        t = time.perf_counter()
        res = plan(req)
        dt = (time.perf_counter() - t) * 1000
        first = dt if i == 0 else first
        best = min(best, dt)
    return first, best, res


def bench_plan(osm_map: OsmAgMap, routes: int = 50, seed: int = 0, grid: bool = True,
               repeats: int = 5, settings: Settings = Settings()
               ) -> Dict[str, Any]:
    """The compiled search against the reference A* (every request kind) and the grid
    planner (plain routes), on the same random long routes."""
    planner = build_planner(osm_map, settings)
    pairs = long_routes(osm_map, routes, seed)
    requests = plan_requests(osm_map, pairs, seed)
    kinds: Dict[str, Dict[str, float]] = {}
    graph_ms: List[float] = []
    graph_len: Dict[int, float] = {}
    mismatches = 0
    for kind, reqs in requests.items():
        new_ms, old_ms, cold_ms = [], [], []
        for i, req in enumerate(reqs):
            cold, best, res = _timed(planner.plan, req, repeats)
            _cold, ref_best, ref = _timed(planner.plan_reference, req, repeats)
            new_ms.append(best)
            cold_ms.append(cold)
            old_ms.append(ref_best)
            mismatches += int(bool(res.found != ref.found or (
                res.found and abs(float(res.cost) - float(ref.cost)) > 1e-9)))
            if kind == "plain":
                graph_ms.append(best)
                if res.found:
                    graph_len[i] = res.length_m
        p50, old50 = percentile(new_ms, 0.5), percentile(old_ms, 0.5)
        kinds[kind] = {"requests": len(reqs), "plan_us_p50": 1000 * p50,
                       "plan_us_p95": 1000 * percentile(new_ms, 0.95),
                       "first_call_us_p50": 1000 * percentile(cold_ms, 0.5),
                       "first_call_us_p95": 1000 * percentile(cold_ms, 0.95),
                       "astar_us_p50": 1000 * old50,
                       "astar_us_p95": 1000 * percentile(old_ms, 0.95),
                       "speedup_vs_astar_p50": old50 / p50 if p50 > 0 else math.nan}
    out: Dict[str, Any] = {
        "routes": len(pairs), "seed": seed, "kinds": kinds, "cost_mismatches": mismatches,
        "graph_plan_ms_p50": percentile(graph_ms, 0.5),
        "graph_plan_ms_p95": percentile(graph_ms, 0.95), "grid_plan_ms_p50": None,
        "speedup_p50": None, "length_overhead_p50": None}
    if not grid:
        return out
    grids: Dict[str, GridPlanner] = {}
    grid_ms: List[float] = []
    overhead: List[float] = []
    bound: List[float] = []
    for i, (s, g, lv) in enumerate(pairs):
        gp = grids.get(lv) or grids.setdefault(lv, GridPlanner(osm_map, lv,
                                                               clearance=settings.clearance))
        t = time.perf_counter()
        length = gp.plan(osm_map.areas[s].anchor(), osm_map.areas[g].anchor())
        grid_ms.append((time.perf_counter() - t) * 1000)
        if i in graph_len and math.isfinite(length) and length > 0:
            overhead.append(graph_len[i] / length - 1.0)
            bound.append(graph_len[i] * OCTILE_MAX / length - 1.0)
    grid_p50, graph_p50 = percentile(grid_ms, 0.5), percentile(graph_ms, 0.5)
    out["grid_plan_ms_p50"] = grid_p50
    out["speedup_p50"] = grid_p50 / graph_p50
    out["length_overhead_p50"] = percentile(overhead, 0.5)
    out["length_overhead_max"] = max(overhead) if overhead else None
    out["length_overhead_bound_p50"] = percentile(bound, 0.5)
    out["grid_routes_compared"] = len(overhead)
    return out


def bench_distances(osm_map: OsmAgMap, clearance: float = ROBOT_CLEARANCE, grid: bool = True
                    ) -> Dict[str, Optional[float]]:
    """d_ij: visibility graph vs grid, and the cache against recomputing."""
    cfg = DijConfig(clearance=clearance)
    t = time.perf_counter()
    table = compute_table(osm_map, cfg)
    vis_s = time.perf_counter() - t
    with tempfile.TemporaryDirectory() as tmp:
        path = cache_path(osm_map, cfg, Path(tmp))
        save_table(table, path)
        loads = []
        for _ in range(5):
            t = time.perf_counter()
            read_table(path, osm_map, cfg)
            loads.append(time.perf_counter() - t)
    load_ms = min(loads) * 1000
    pairs = sum(len(d.keys) * (len(d.keys) - 1) // 2 for d in table.areas.values())
    out: Dict[str, Optional[float]] = {
        "areas": len(table.areas), "pairs": pairs,
        "unreachable_pairs": sum(len(v) for v in table.unreachable().values()),
        "visibility_s": vis_s, "cache_load_ms": load_ms,
        "cache_speedup": vis_s * 1000 / load_ms}
    if grid:
        t = time.perf_counter()
        gtable = compute_table(osm_map, DijConfig(clearance=clearance, method="grid"))
        out["grid_s"] = time.perf_counter() - t
        errs = []
        for aid, d in table.areas.items():
            gd = gtable.areas[aid]
            mask = np.isfinite(d.lengths) & np.isfinite(gd.lengths) & (d.lengths > 0.5)
            errs.extend(list(np.abs(gd.lengths[mask] / d.lengths[mask] - 1.0)))
        out["grid_error_p50"] = percentile(errs, 0.5)
        out["grid_error_p95"] = percentile(errs, 0.95)
        out["grid_error_max"] = max(errs) if errs else None
        out["grid_pairs_over_2pct"] = sum(1 for e in errs if e > 0.02) / 2
    return out
