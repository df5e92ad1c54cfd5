"""Benchmarks that measure a target against a baseline in the same run.

The timing rule (docs/BENCHMARKS.md): both sides of every ratio are timed the same way
(the same number of calls per input, the same statistic), on the same inputs, with
set-up outside both (building a planner, a grid, a table the figure says exists).

- :func:`bench_plan`: the passage planner's compiled search against its reference A*
  (every request kind) and against a compiled grid planner (skimage.graph.MCP_Geometric)
  on the full rendered floor, same random long routes: ``warm`` (the pc vector's
  all-pairs table exists), ``cold`` (a pc vector never seen, each call paying what it
  triggers) and ``mission_stream`` (missions in a row through the mission loop, the
  experience, and so pc, changing after each).
- :func:`bench_distances`: d_ij by visibility graph against the grid method, the
  cache load against recomputing.
"""
from __future__ import annotations

import math
import random
import tempfile
import time
from dataclasses import replace
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Set, Tuple, TypeVar

import numpy as np

from ..map.area import VerticalKind
from ..copilot.builder import build_copilot, build_planner
from ..copilot.clock import ScriptedClock
from ..copilot.mission.loop import Drive
from ..copilot.settings import Settings
from ..planning.d_ij import ROBOT_CLEARANCE, DijConfig
from ..planning.distance_table import cache_path, compute_table, read_table, save_table
from ..planning.occupancy_grid import FREE, render_level
from ..map.osmag_map import OsmAgMap
from ..planning.passage_planner import PassagePlanner, PlanRequest, PlanResult, Waypoint

T = TypeVar("T")
GRID_REPEATS = 3        # calls per input on both sides of every ratio to the grid
COST_CHOICES = (0.0, 10.0, 10.0, 10.0, 40.0, 100.0)     # pc_i as the cost scheme gives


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


def random_costs(osm_map: OsmAgMap, rng: random.Random) -> Dict[str, float]:
    """A pc_i per passage drawn from the cost scheme's values (a new experience)."""
    return {p: rng.choice(COST_CHOICES) for p in sorted(osm_map.passages)}


def plan_requests(osm_map: OsmAgMap, pairs: List[Tuple[str, str, str]], seed: int
                  ) -> Dict[str, List[PlanRequest]]:
    """Per kind, one request per route: the route alone, with 5 areas to avoid, 8 to try
    to avoid, 6 infeasible passages, an experience's pc_i (one vector for the run), from
    a point inside the start area, or to a random area on another floor."""
    rng = random.Random(seed + 1)
    leaves = [a for a in osm_map.leaf_ids if osm_map.passages_of(a)]
    pids = sorted(osm_map.passages)
    pc = random_costs(osm_map, rng)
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


def _timed(plan: Callable[[PlanRequest], T], req: PlanRequest, repeats: int
           ) -> Tuple[float, float, Optional[T]]:
    """(first call, best of ``repeats``) in ms, and the result."""
    first, best, res = math.inf, math.inf, None
    for i in range(repeats):
        t = time.perf_counter()
        res = plan(req)
        dt = (time.perf_counter() - t) * 1000
        first = dt if i == 0 else first
        best = min(best, dt)
    return first, best, res


def _best_ms(calls: List[Callable[[], T]]) -> Tuple[float, Optional[T]]:
    """The least time of the calls, each timed alone (ms: one call per repeat), and the
    last call's result."""
    best, res = math.inf, None
    for call in calls:
        t = time.perf_counter()
        res = call()
        best = min(best, (time.perf_counter() - t) * 1000)
    return best, res


def _ratio(num: float, den: float) -> Optional[float]:
    return num / den if den > 0 and math.isfinite(num) and math.isfinite(den) else None


def bench_plan(osm_map: OsmAgMap, routes: int = 50, seed: int = 0, grid: bool = True,
               repeats: int = 5, settings: Settings = Settings(), missions: int = 30,
               grid_repeats: int = GRID_REPEATS) -> Dict[str, Any]:
    """The compiled search against the reference A* (every request kind) and the grid
    planner (plain routes, warm and cold; a mission stream), on the same random long
    routes. Every ratio's two sides are timed alike (see the module's rule)."""
    planner = build_planner(osm_map, settings)
    pairs = long_routes(osm_map, routes, seed)
    requests = plan_requests(osm_map, pairs, seed)
    for reqs in requests.values():             # set-up: the tables these vectors use
        for req in reqs[:1]:
            planner.tabulate(req.passage_costs, req.no_stairs)
    kinds: Dict[str, Dict[str, float]] = {}
    mismatches = 0
    for kind, reqs in requests.items():
        new_ms, old_ms, cold_ms = [], [], []
        for req in reqs:
            cold, best, res = _timed(planner.plan, req, repeats)
            _cold, ref_best, ref = _timed(planner.plan_reference, req, repeats)
            new_ms.append(best)
            cold_ms.append(cold)
            old_ms.append(ref_best)
            assert res is not None and ref is not None
            mismatches += int(bool(res.found != ref.found or (
                res.found and abs(float(res.cost) - float(ref.cost)) > 1e-9)))
        p50, old50 = percentile(new_ms, 0.5), percentile(old_ms, 0.5)
        kinds[kind] = {"requests": len(reqs), "plan_us_p50": 1000 * p50,
                       "plan_us_p95": 1000 * percentile(new_ms, 0.95),
                       "first_call_us_p50": 1000 * percentile(cold_ms, 0.5),
                       "first_call_us_p95": 1000 * percentile(cold_ms, 0.95),
                       "astar_us_p50": 1000 * old50,
                       "astar_us_p95": 1000 * percentile(old_ms, 0.95),
                       "speedup_vs_astar_p50": old50 / p50 if p50 > 0 else math.nan}
    grids: Dict[str, GridPlanner] = {}

    def grid_of(level: str) -> GridPlanner:
        if level not in grids:
            grids[level] = GridPlanner(osm_map, level, clearance=settings.clearance)
        return grids[level]
    figures = _warm_and_cold(osm_map, planner, pairs, requests["plain"], seed,
                             grid_of if grid else None, grid_repeats)
    warm = figures["warm"]
    out: Dict[str, Any] = {
        "routes": len(pairs), "seed": seed, "kinds": kinds, "cost_mismatches": mismatches,
        "graph_plan_ms_p50": warm["plan_us_p50"] / 1000,
        "graph_plan_ms_p95": warm["plan_us_p95"] / 1000,
        "grid_plan_ms_p50": warm["grid_ms_p50"],
        "speedup_p50": warm["speedup_p50"], "length_overhead_p50": None,
        "timing": {"kinds": f"each request best of {repeats} calls on both sides, the "
                            "pc vectors' tables built before",
                   "grid": f"each route best of {grid_repeats} calls on both sides; "
                           "speedup_p50 is the warm figure"},
        "warm": warm, "cold": figures["cold"]}
    out.update(figures["lengths"])
    out["mission_stream"] = mission_stream(osm_map, settings, planner, missions, seed,
                                           grid_of if grid else None, grid_repeats)
    return out


def _warm_and_cold(osm_map: OsmAgMap, planner: PassagePlanner,
                   pairs: List[Tuple[str, str, str]], plain: List[PlanRequest], seed: int,
                   grid_of: Optional[Callable[[str], GridPlanner]], repeats: int
                   ) -> Dict[str, Dict[str, Any]]:
    """Per plain route, ``repeats`` calls of each: warm (the table exists), cold (each
    call a pc vector never seen) and the grid, interleaved route by route; the best of
    each side per route, then p50 / p95 over the routes."""
    rng = random.Random(seed + 2)
    warm_ms: List[float] = []
    cold_ms: List[float] = []
    grid_ms: List[float] = []
    overhead: List[float] = []
    bound: List[float] = []
    for (s, g, lv), req in zip(pairs, plain):
        planner.tabulate(req.passage_costs, req.no_stairs)
        res = planner.plan(req)                   # the length; the route's poses cached
        warm_ms.append(_best_ms([lambda: planner.plan(req)] * repeats)[0])
        fresh = [replace(req, passage_costs=random_costs(osm_map, rng))
                 for _ in range(repeats)]
        cold_ms.append(_best_ms([_plan_call(planner, r) for r in fresh])[0])
        if grid_of is None:
            continue
        gp = grid_of(lv)
        a, b = osm_map.areas[s].anchor(), osm_map.areas[g].anchor()
        best, length = _best_ms([lambda: gp.plan(a, b)] * repeats)
        grid_ms.append(best)
        assert length is not None
        if res.found and math.isfinite(length) and length > 0:
            overhead.append(res.length_m / length - 1.0)
            bound.append(res.length_m * OCTILE_MAX / length - 1.0)
    grid50 = percentile(grid_ms, 0.5) if grid_ms else None
    out: Dict[str, Dict[str, Any]] = {}
    for name, times in (("warm", warm_ms), ("cold", cold_ms)):
        p50 = percentile(times, 0.5)
        out[name] = {"routes": len(times), "repeats": repeats,
                     "plan_us_p50": 1000 * p50,
                     "plan_us_p95": 1000 * percentile(times, 0.95),
                     "grid_ms_p50": grid50,
                     "speedup_p50": _ratio(grid50, p50) if grid50 is not None else None}
    out["lengths"] = {
        "length_overhead_p50": percentile(overhead, 0.5) if overhead else None,
        "length_overhead_max": max(overhead) if overhead else None,
        "length_overhead_bound_p50": percentile(bound, 0.5) if bound else None,
        "grid_routes_compared": len(overhead)} if grid_of is not None else {}
    return out


def _plan_call(planner: PassagePlanner, req: PlanRequest) -> Callable[[], PlanResult]:
    return lambda: planner.plan(req)


class StreamExecutor:
    """A robot that reaches every waypoint at once, except at closed doors: it stops
    ``STOP_M`` before one and reports the door failed (the mission loop then records the
    failure and replans from there). A reached door leaves it at the door's midpoint."""

    STOP_M = 0.5

    def __init__(self, closed: Set[str], x: float, y: float, level: str) -> None:
        self.closed, self.x, self.y, self.level = closed, x, y, level

    def pose(self) -> Tuple[float, float, str]:
        return self.x, self.y, self.level

    def restrict(self, areas: Tuple[str, ...], passages: Tuple[str, ...]) -> None:
        pass

    def go(self, waypoint: Waypoint) -> Drive:
        x, y = waypoint.x, waypoint.y
        failed = waypoint.passage is not None and waypoint.passage in self.closed
        if failed:
            x -= self.STOP_M * math.cos(waypoint.yaw)
            y -= self.STOP_M * math.sin(waypoint.yaw)
        length = math.hypot(x - self.x, y - self.y)
        self.x, self.y, self.level = x, y, waypoint.level
        return Drive(not failed, "the door is closed" if failed else "", length)


def mission_stream(osm_map: OsmAgMap, settings: Settings, planner: PassagePlanner,
                   missions: int, seed: int,
                   grid_of: Optional[Callable[[str], GridPlanner]],
                   repeats: int = GRID_REPEATS) -> Dict[str, Any]:
    """``missions`` missions in a row through :meth:`Copilot.run` (the offline copilot,
    the experience in memory, a clock 20 minutes on after each mission), a tenth of the
    doors closed: the experience changes pc after every mission, as in use. The missions
    are long same-floor routes the robot could drive with every door open (a floor's
    parts joined only by stairs or by the other floor are left out); the robot starts
    each at its start room's anchor. Every ``plan()`` call of a mission is timed,
    and the grid on the same start and goal, each ``repeats`` times: the live run,
    then replays of the same calls in order on a new planner (the same state at every
    call); each call's best, summed per mission."""
    rng = random.Random(seed + 3)
    fresh = build_planner(osm_map, settings, table=planner.table)   # no tables yet
    fresh.prepare_poses()           # set-up: every area's sight lines, as the grid's EDT
    doors = sorted(p for p, passage in osm_map.passages.items() if not passage.inter_floor)
    closed = set(rng.sample(doors, max(1, len(doors) // 10))) if doors else set()
    calls: List[Tuple[float, PlanRequest, PlanResult]] = []
    plan = fresh.plan

    def timed(req: PlanRequest) -> PlanResult:
        t = time.perf_counter()
        res = plan(req)
        calls.append(((time.perf_counter() - t) * 1000, req, res))
        return res
    setattr(fresh, "plan", timed)
    clock = ScriptedClock(datetime(2026, 1, 5, 8, 0))
    copilot = build_copilot(osm_map, replace(settings, experience_file="", events_file="",
                                             llm="offline"),
                            planner=fresh, clock=clock)
    no_stairs = not settings.stairs_ok      # missions the robot could do, doors open
    candidates = [(PlanRequest(goal_area=g, start_area=s, no_stairs=no_stairs), lv)
                  for s, g, lv in long_routes(osm_map, missions * 4, seed + 3)]
    tasks = [(req, lv) for req, lv in candidates if plan(req).found]
    per_mission: List[List[Tuple[float, PlanRequest, PlanResult]]] = []
    succeeded = 0
    for task, lv in tasks[:missions]:
        x, y = osm_map.areas[str(task.start_area)].anchor()
        calls.clear()
        result = copilot.run("", StreamExecutor(closed, x, y, lv), goal_area=task.goal_area)
        succeeded += int(result.success)
        per_mission.append(list(calls))
        clock.set(clock.now() + timedelta(minutes=20))
    best = [[ms for ms, _, _ in m] for m in per_mission]
    for _ in range(repeats - 1):     # the same plan() calls again on a planner in the
        again = build_planner(osm_map, settings, table=planner.table)   # same state
        again.prepare_poses()
        for req, _lv in candidates:
            again.plan(req)
        for times, m in zip(best, per_mission):
            for i, (_ms, req, _res) in enumerate(m):
                times[i] = min(times[i], _best_ms([_plan_call(again, req)])[0])
    graph = [sum(times) for times in best]
    out: Dict[str, Any] = {
        "missions": len(per_mission), "succeeded": succeeded,
        "doors_closed": len(closed),
        "plans": sum(len(m) for m in per_mission),
        "plans_per_mission_max": max((len(m) for m in per_mission), default=0),
        "repeats": repeats,
        "plan_ms_per_mission_p50": percentile(graph, 0.5),
        "plan_ms_per_mission_mean": sum(graph) / len(graph) if graph else None,
        "grid_ms_per_mission_p50": None, "speedup_p50": None, "speedup_total": None}
    if grid_of is None:
        return out
    grid: List[float] = []
    for m in per_mission:
        total = 0.0
        for _ms, req, _res in m:
            level = req.start_level or osm_map.areas[req.goal_area].level
            a = req.start_xy or osm_map.areas[str(req.start_area)].anchor()
            b = osm_map.areas[req.goal_area].anchor()
            gp = grid_of(level)
            total += _best_ms([lambda: gp.plan(a, b)] * repeats)[0]
        grid.append(total)
    out["grid_ms_per_mission_p50"] = percentile(grid, 0.5)
    out["grid_ms_per_mission_mean"] = sum(grid) / len(grid) if grid else None
    out["speedup_p50"] = _ratio(percentile(grid, 0.5), percentile(graph, 0.5))
    out["speedup_total"] = _ratio(sum(grid), sum(graph))
    ratios = [gr / gh for gr, gh in zip(grid, graph) if gh > 0]
    out["speedup_min"] = min(ratios) if ratios else None
    return out


def bench_distances(osm_map: OsmAgMap, clearance: float = ROBOT_CLEARANCE, grid: bool = True,
                    repeats: int = 3) -> Dict[str, Optional[float]]:
    """d_ij: visibility graph vs grid (one computation each), and the cache load against
    recomputing (best of ``repeats`` of each; writing the cache is outside both)."""
    cfg = DijConfig(clearance=clearance)
    vis: List[float] = []
    table = None
    for _ in range(repeats):
        t = time.perf_counter()
        table = compute_table(osm_map, cfg)
        vis.append(time.perf_counter() - t)
    assert table is not None
    with tempfile.TemporaryDirectory() as tmp:
        path = cache_path(osm_map, cfg, Path(tmp))
        save_table(table, path)
        loads = []
        for _ in range(repeats):
            t = time.perf_counter()
            read_table(path, osm_map, cfg)
            loads.append(time.perf_counter() - t)
    load_ms = min(loads) * 1000
    pairs = sum(len(d.keys) * (len(d.keys) - 1) // 2 for d in table.areas.values())
    out: Dict[str, Optional[float]] = {
        "areas": len(table.areas), "pairs": pairs,
        "unreachable_pairs": sum(len(v) for v in table.unreachable().values()),
        "repeats": repeats, "visibility_s": min(vis), "visibility_first_s": vis[0],
        "cache_load_ms": load_ms, "cache_speedup": min(vis) * 1000 / load_ms}
    if grid:
        t = time.perf_counter()
        gtable = compute_table(osm_map, DijConfig(clearance=clearance, method="grid"))
        grid_s = time.perf_counter() - t
        out["grid_s"] = grid_s
        out["grid_vs_visibility"] = grid_s / vis[0]         # one computation each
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
