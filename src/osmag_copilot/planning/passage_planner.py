"""The passage planner: A* over AG' = (V', E'') as the paper defines it.

V' holds the passages, the start position (joined to every passage of its area) and the
goal area's anchor (joined to every passage of the goal area). An edge costs
``t_ij = d_ij + d_soft + pc_i + pc_j``: d_soft for edges through areas to try to avoid,
pc from the PassageCostEvaluator. Areas to avoid drop every edge touching them,
infeasible passages are removed, a wheeled robot may exclude stairs. The heuristic
(straight-line distance plus the floor height per floor) never exceeds the true cost.

Hierarchy (as osmAG-Nav): the search is first confined to the subtree of the lowest
common ancestor of the start and goal areas and widened one level at a time when no path
exists there, or when a path leaving the subtree could still be cheaper: every edge that
leaves the scope from an expanded vertex gives a lower bound (cost so far + edge + h),
and a scoped path is kept only if it costs no more than all of them, so the result is
the same as the flat search.
"""
from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field, replace
from typing import Dict, FrozenSet, Iterable, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from ..map.area import VerticalKind
from .d_ij import DijConfig, PointSolver
from .distance_table import ANCHOR, DistanceTable, load_or_compute
from ..map.connectivity import Connectivity, connectivity, why_unreachable
from ..map.elevation import elevation
from ..map.osmag_map import OsmAgMap
from .graph_search import Chain, GraphSearch, SearchRequest
from .passage_graph import GraphConfig, PassageGraph

_S, _G = -1, -2          # virtual start and goal vertices
D_SOFT = 10.0            # metres added to edges through areas to try to avoid


@dataclass(frozen=True)
class PlanRequest:
    """One planning query; names are way ids (resolve user text with the map first)."""

    goal_area: str
    start_area: Optional[str] = None
    start_xy: Optional[Tuple[float, float]] = None
    start_level: Optional[str] = None
    avoid: FrozenSet[str] = frozenset()              # areas to avoid (hard)
    soft_avoid: FrozenSet[str] = frozenset()         # areas to try to avoid
    infeasible: FrozenSet[str] = frozenset()         # passages that failed or are closed
    passage_costs: Mapping[str, float] = field(default_factory=dict)   # pc_i
    no_stairs: bool = False
    d_soft: float = D_SOFT
    hierarchical: bool = True


@dataclass(frozen=True)
class Waypoint:
    """A pose at a passage (facing across it), or the goal pose (``passage`` None)."""

    x: float
    y: float
    yaw: float
    level: str
    passage: Optional[str]


@dataclass(frozen=True)
class PlanResult:
    found: bool
    reason: str
    passages: Tuple[str, ...] = ()
    areas: Tuple[str, ...] = ()
    length_m: float = math.inf
    cost: float = math.inf
    waypoints: Tuple[Waypoint, ...] = ()
    scope: Optional[str] = None            # area the search was confined to (None: all)
    expanded: int = 0


@dataclass
class _Query:
    start_area: int
    start_xy: Tuple[float, float]
    start_level: str
    start_edges: List[Tuple[int, float]]
    goal_area: int
    goal_xy: Tuple[float, float]
    goal_edges: Dict[int, float]
    goal_z: Tuple[float, ...]
    direct: float                           # start to goal inside one area, else inf


class PassagePlanner:
    """Plans on one map; build once, query many times."""

    def __init__(self, osm_map: OsmAgMap, table: Optional[DistanceTable] = None,
                 graph_config: GraphConfig = GraphConfig(),
                 dij_config: DijConfig = DijConfig()) -> None:
        self.map = osm_map
        self.dij_config = table.config if table is not None else dij_config
        self.table = table if table is not None else load_or_compute(osm_map, dij_config)
        self.graph = PassageGraph(osm_map, self.table, graph_config)
        self._point_cache: Dict[Tuple[str, float, float], List[float]] = {}
        self._solvers: Dict[Tuple[str, bool], PointSolver] = {}
        self._connectivity: Optional[Connectivity] = None
        g = self.graph
        self._vertex_pid = [v[0] for v in g.vertices]
        self._edge_areas = [e.areas for e in g.edges]
        self._edge_base = [e.length + e.penalty for e in g.edges]
        self._edge_len = [e.length for e in g.edges]
        stairs_areas = {g.area_index[a] for a in g.area_ids
                        if osm_map.areas[a].vertical is VerticalKind.STAIRS}
        self._edge_stairs = [e.stairs or any(a in stairs_areas for a in e.areas)
                             for e in g.edges]
        self.search = GraphSearch(g, self._edge_base, self._edge_stairs)
        self._anchor_cache: Dict[str, List[float]] = {}
        self._area_cache: Dict[Tuple[str, float, float], Optional[str]] = {}
        self._level_boxes: Dict[str, Tuple[List[str], np.ndarray]] = {}
        self._geometry: Optional[Tuple[List[Tuple[float, float]],
                                       List[Tuple[float, float]]]] = None

    # --- public -----------------------------------------------------------------------
    def plan(self, request: PlanRequest) -> PlanResult:
        """Plan a route; a result without a path carries the reason, never an exception.
        The search is compiled (:mod:`.graph_search`); ``hierarchical`` is ignored."""
        query, refused = self._admit(request)
        if query is None:
            return refused
        chain, cost = self.search.search(self._search_request(query, request))
        if chain is None:
            return PlanResult(False, self._no_path_reason(query, request))
        return self._result(query, request, chain, cost, None)

    def tabulate(self, passage_costs: Mapping[str, float], no_stairs: bool = False) -> bool:
        """Build the all-pairs table of these pc_i now (:meth:`GraphSearch.tabulate`):
        set-up for a caller that will plan with them often; False on a graph too large
        for tables."""
        return self.search.tabulate(passage_costs, no_stairs)

    def prepare_poses(self, areas: Optional[Iterable[str]] = None) -> int:
        """Build now what the first plan from a pose in each area (default: every leaf
        with a passage) would build: the area's sight lines among its doors and reflex
        vertices (up to about 0.8 s in the paper's largest corridors), and once per
        planner the floors' area boxes and the doors' geometry. Later poses in the area
        pay only their own. Returns the number of areas prepared."""
        self._vertex_geometry()
        for level in self.map.levels:
            self._area_containing(0.0, 0.0, level)
        done = 0
        for area in (self.graph.area_ids if areas is None else areas):
            g = self.graph
            if area in g.area_index and g.area_vertices[g.area_index[area]]:
                self._solver(area, False).distances(self.map.areas[area].anchor())
                done += 1
        return done

    def _admit(self, request: PlanRequest) -> Tuple[Optional[_Query], PlanResult]:
        """The query of a request, or why it is refused before any search."""
        query, why = self._prepare(request)
        if query is None:
            return None, PlanResult(False, why)
        if request.goal_area in request.avoid:
            return None, PlanResult(False, f"the goal area "
                                    f"{self.map.display(request.goal_area)} is in the areas "
                                    "to avoid")
        return query, PlanResult(False, "")

    def _search_request(self, q: _Query, r: PlanRequest) -> SearchRequest:
        index = self.graph.area_index
        return SearchRequest(
            q.start_area, q.goal_area, q.start_edges, q.goal_edges, q.direct,
            frozenset(index[a] for a in r.avoid if a in index),
            frozenset(index[a] for a in r.soft_avoid if a in index), r.infeasible,
            r.passage_costs, r.no_stairs, r.d_soft)

    def plan_reference(self, request: PlanRequest) -> PlanResult:
        """The same plan by the A* in Python (hierarchical when the request says): the
        baseline of bench-plan and of the equality test."""
        query, refused = self._admit(request)
        if query is None:
            return refused
        scopes = self._scopes(request) if request.hierarchical else [None]
        expanded = 0
        for scope in scopes:
            allowed = None if scope is None else set(self.map.leaves_under(scope))
            found = self._astar(query, request, allowed)
            expanded += found[2]
            if found[0] is not None and found[1] <= found[3] + 1e-9:
                res = self._result(query, request, _chain_of(found[0]), found[1], scope)
                return replace(res, expanded=expanded)
        reason = self._no_path_reason(query, request)
        return PlanResult(False, reason, expanded=expanded)

    # --- query set-up -----------------------------------------------------------------
    def _prepare(self, r: PlanRequest) -> Tuple[Optional[_Query], str]:
        m, g = self.map, self.graph
        if r.goal_area not in g.area_index:
            return None, f"goal {r.goal_area!r} is not a leaf area of the map"
        start_area = r.start_area
        level = r.start_level
        if r.start_xy is not None:
            if level is None:
                level = m.areas[start_area].level if start_area else m.levels[0]
            if start_area is None:
                start_area = self._area_at(r.start_xy[0], r.start_xy[1], level)
                if start_area is None:
                    return None, (f"the start position ({r.start_xy[0]:.2f}, "
                                  f"{r.start_xy[1]:.2f}) is inside no area on level {level}")
        if start_area is None or start_area not in g.area_index:
            return None, f"start {start_area!r} is not a leaf area of the map"
        sa, ga = g.area_index[start_area], g.area_index[r.goal_area]
        sverts = g.area_vertices[sa]
        if r.start_xy is None:
            start_xy = m.areas[start_area].anchor()
            lengths = self._anchor_lengths(start_area)
        else:
            start_xy = (float(r.start_xy[0]), float(r.start_xy[1]))
            key = (start_area, round(start_xy[0], 2), round(start_xy[1], 2))
            cached = self._point_cache.get(key)
            if cached is not None:
                lengths = cached
            else:                        # replanning rounds start from the same pose
                lengths = list(self._solver(start_area, False).distances(start_xy))
                if len(self._point_cache) > 256:
                    self._point_cache.clear()
                self._point_cache[key] = lengths
        start_level = level or m.areas[start_area].level
        goal_edges = dict(zip(g.area_vertices[ga], self._anchor_lengths(r.goal_area)))
        goal_xy = m.areas[r.goal_area].anchor()
        goal_z = tuple(elevation(lv, g.config.floor_height)
                       for lv in m.levels_of(r.goal_area))
        direct = math.inf
        if sa == ga:
            if r.start_xy is None:
                direct = 0.0
            else:
                direct = float(self._solver(start_area, True).distances(start_xy)[0])
        start_edges = [(v, d) for v, d in zip(sverts, lengths) if math.isfinite(d)]
        return _Query(sa, start_xy, start_level, start_edges, ga, goal_xy, goal_edges, goal_z,
                      direct), ""

    def _solver(self, area: str, to_anchor: bool) -> PointSolver:
        """d_ij from any point of ``area`` to its vertices (or to its anchor), kept per
        area: a replan from a new pose reuses the area's sight lines."""
        key = (area, to_anchor)
        if key not in self._solvers:
            g = self.graph
            pts = [self.map.areas[area].anchor()] if to_anchor else \
                [g.xy[v] for v in g.area_vertices[g.area_index[area]]]
            self._solvers[key] = PointSolver(self.map.areas[area].polygon, pts,
                                             self.dij_config)
        return self._solvers[key]

    def _area_at(self, x: float, y: float, level: str) -> Optional[str]:
        """The leaf area at a pose (kept per centimetre: replanning starts from one pose)."""
        key = (level, round(x, 2), round(y, 2))
        if key not in self._area_cache:
            if len(self._area_cache) > 256:
                self._area_cache.clear()
            self._area_cache[key] = self._area_containing(x, y, level)
        return self._area_cache[key]

    def _area_containing(self, x: float, y: float, level: str) -> Optional[str]:
        """``map.area_at``'s answer, the leaves' bounding boxes tested at once first."""
        boxes = self._level_boxes.get(level)
        if boxes is None:
            ids = self.map.leaves_on_level(level)
            boxes = self._level_boxes[level] = (ids, np.array(
                [self.map.areas[a].polygon.bounds for a in ids], dtype=float).reshape(-1, 4))
        ids, b = boxes
        near = np.nonzero((b[:, 0] <= x) & (x <= b[:, 2]) & (b[:, 1] <= y) & (y <= b[:, 3]))[0]
        hits = [ids[i] for i in near.tolist() if self.map.areas[ids[i]].contains_xy(x, y)]
        if not hits:
            return None
        return min(hits, key=lambda a: self.map.areas[a].polygon.area)

    def _anchor_lengths(self, area: str) -> List[float]:
        """d_ij from the area's anchor to each of its vertices (kept per area)."""
        got = self._anchor_cache.get(area)
        if got is None:
            g, dist = self.graph, self.table.areas[area]
            got = [dist.length(g.vertices[v][0], ANCHOR)
                   for v in g.area_vertices[g.area_index[area]]]
            self._anchor_cache[area] = got
        return got

    def _scopes(self, r: PlanRequest) -> List[Optional[str]]:
        """LCA of start and goal, then its ancestors, then the whole map (None)."""
        m = self.map
        start = r.start_area or (m.area_at(r.start_xy[0], r.start_xy[1], r.start_level or
                                           m.levels[0]) if r.start_xy else None)
        if start is None:
            return [None]
        lca = m.lowest_common_ancestor(start, r.goal_area)
        if lca is None or m.is_leaf(lca):
            return [None]
        return [lca, *m.ancestors(lca), None]

    # --- search -----------------------------------------------------------------------
    def _astar(self, q: _Query, r: PlanRequest, allowed: Optional[set]):
        g = self.graph
        area_ids = g.area_ids
        ok = bytearray(b"\x01") * len(area_ids)
        inscope = ok
        if allowed is not None:
            inscope = bytearray(len(area_ids))
            for a in allowed:
                i = g.area_index.get(a)
                if i is not None:
                    inscope[i] = 1
        exit_bound = math.inf                    # cheapest conceivable path leaving scope
        for a in r.avoid:
            i = g.area_index.get(a)
            if i is not None and i != q.start_area:
                ok[i] = 0
        soft = bytearray(len(area_ids))
        for a in r.soft_avoid:
            i = g.area_index.get(a)
            if i is not None:
                soft[i] = 1
        vpid = self._vertex_pid
        infeasible = r.infeasible
        pc = r.passage_costs
        d_soft = r.d_soft
        no_stairs = r.no_stairs
        xy, z = g.xy, g.z
        gx, gy = q.goal_xy
        gz = q.goal_z
        adj = g.adj
        e_areas, e_base, e_stairs = self._edge_areas, self._edge_base, self._edge_stairs
        goal_edges = q.goal_edges
        hypot = math.hypot

        def h(v: int) -> float:
            zv = z[v]
            return hypot(xy[v][0] - gx, xy[v][1] - gy) + min(abs(zv - x) for x in gz)

        best: Dict[int, float] = {}
        parent: Dict[int, Tuple[int, int]] = {}
        heap: List[Tuple[float, float, int]] = []
        soft_start = d_soft if soft[q.start_area] else 0.0
        if math.isfinite(q.direct):
            best[_G] = q.direct + soft_start
            parent[_G] = (_S, -3)
            heap.append((best[_G], best[_G], _G))
        for v, d in q.start_edges:
            if vpid[v] in infeasible:
                continue
            c = d + soft_start + (pc.get(vpid[v], 0.0) if pc else 0.0)
            if c < best.get(v, math.inf):
                best[v] = c
                parent[v] = (_S, -1)
                heapq.heappush(heap, (c + h(v), c, v))
        expanded = 0
        while heap:
            f, cost, u = heapq.heappop(heap)
            if cost > best.get(u, math.inf):
                continue
            if u == _G:
                return parent, cost, expanded, exit_bound
            expanded += 1
            pcu = pc.get(vpid[u], 0.0) if pc else 0.0
            gd = goal_edges.get(u)
            if gd is not None:
                c = cost + gd + pcu + (d_soft if soft[q.goal_area] else 0.0)
                if c < best.get(_G, math.inf):
                    best[_G] = c
                    parent[_G] = (u, -2)
                    heapq.heappush(heap, (c, c, _G))
            for v, e in adj[u]:
                areas = e_areas[e]
                if len(areas) == 1:
                    if not ok[areas[0]]:
                        continue
                    extra = d_soft if soft[areas[0]] else 0.0
                else:
                    if not all(ok[a] for a in areas):
                        continue
                    extra = d_soft if any(soft[a] for a in areas) else 0.0
                if no_stairs and e_stairs[e]:
                    continue
                pv = vpid[v]
                if pv in infeasible:
                    continue
                c = cost + e_base[e] + extra + pcu + (pc.get(pv, 0.0) if pc else 0.0)
                if not all(inscope[a] for a in areas):
                    exit_bound = min(exit_bound, c + h(v))
                    continue
                if c < best.get(v, math.inf):
                    best[v] = c
                    parent[v] = (u, e)
                    heapq.heappush(heap, (c + h(v), c, v))
        return None, math.inf, expanded, exit_bound

    # --- results ----------------------------------------------------------------------
    def _result(self, q: _Query, r: PlanRequest, chain: Chain, cost: float,
                scope: Optional[str]) -> PlanResult:
        g, m = self.graph, self.map
        verts = [v for v, _ in chain if v >= 0]
        areas: List[str] = [m.areas[g.area_ids[q.start_area]].id]
        length = 0.0
        for v, e in chain:
            if e >= 0:
                length += self._edge_len[e]
                for a in self._edge_areas[e]:
                    if areas[-1] != g.area_ids[a]:
                        areas.append(g.area_ids[a])
            elif e == -1:
                length += dict(q.start_edges)[v]
            elif e == -2:
                length += q.goal_edges[chain[-2][0]]
            elif e == -3:
                length += q.direct
        goal_id = g.area_ids[q.goal_area]
        if areas[-1] != goal_id:
            areas.append(goal_id)
        passages: List[str] = []
        for v in verts:
            pid = g.vertices[v][0]
            if not passages or passages[-1] != pid:
                passages.append(pid)
        waypoints = self._waypoints(q, verts)
        scope_txt = "" if scope is None else f" within {m.display(scope)}"
        return PlanResult(True, f"path found{scope_txt}", tuple(passages), tuple(areas),
                          length, cost, waypoints, scope)

    def _waypoints(self, q: _Query, verts: Sequence[int]) -> Tuple[Waypoint, ...]:
        g, m = self.graph, self.map
        mids, normals = self._vertex_geometry()
        pts = [q.start_xy] + [g.xy[v] for v in verts] + [q.goal_xy]
        out: List[Waypoint] = []
        atan2 = math.atan2
        for i, v in enumerate(verts):
            pid, level = g.vertices[v]
            prev, nxt = pts[i], pts[i + 2]
            tx, ty = nxt[0] - prev[0], nxt[1] - prev[1]
            nx, ny = normals[v]
            if nx == 0.0 and ny == 0.0:
                nx, ny = tx, ty
            elif nx * tx + ny * ty < 0:
                nx, ny = -nx, -ny
            out.append(Waypoint(mids[v][0], mids[v][1], atan2(ny, nx), level, pid))
        last = pts[-2]
        yaw = atan2(q.goal_xy[1] - last[1], q.goal_xy[0] - last[0]) if verts else 0.0
        goal_level = m.areas[g.area_ids[q.goal_area]].level
        if verts:
            goal_level = g.vertices[verts[-1]][1]
        out.append(Waypoint(q.goal_xy[0], q.goal_xy[1], yaw, goal_level, None))
        return tuple(out)

    def _vertex_geometry(self) -> Tuple[List[Tuple[float, float]], List[Tuple[float, float]]]:
        """Per vertex: its passage's midpoint and normal ((0, 0) for a point passage)."""
        if self._geometry is None:
            mids, normals = [], []
            for pid, _level in self.graph.vertices:
                p = self.map.passages[pid]
                nx, ny = -(p.b[1] - p.a[1]), p.b[0] - p.a[0]
                mids.append(p.midpoint)
                normals.append((0.0, 0.0) if math.hypot(nx, ny) < 1e-6 else (nx, ny))
            self._geometry = (mids, normals)
        return self._geometry

    def _no_path_reason(self, q: _Query, r: PlanRequest) -> str:
        """Which constraint cut the graph: relax each in turn and see if a path appears."""
        m = self.map
        # (constraint, the request without it, whether the request has it): relaxing one
        # it does not have gives the same request back, which has no path
        relax = [
            ("infeasible", replace(r, infeasible=frozenset()), bool(r.infeasible)),
            ("avoid", replace(r, avoid=frozenset()), bool(r.avoid)),
            ("stairs", replace(r, no_stairs=False), r.no_stairs),
        ]
        cut = [name for name, rr, active in relax
               if active and self.search.search(self._search_request(q, rr))[0] is not None]
        closed = sorted(m.display_passage(p) for p in r.infeasible if p in m.passages)
        names = {
            "infeasible": f"the closed or infeasible passages {closed}",
            "avoid": f"the areas to avoid {sorted(m.display(a) for a in r.avoid if a in m.areas)}",
            "stairs": "the exclusion of stairs (the goal is reachable only by stairs)",
        }
        goal = m.display(r.goal_area)
        if cut:
            return f"no path to {goal}: cut off by " + " or by ".join(names[c] for c in cut)
        if sum(active for _, _, active in relax) >= 2 and self.search.search(
                self._search_request(q, replace(
                r, infeasible=frozenset(), avoid=frozenset(), no_stairs=False)))[0] is not None:
            return (f"no path to {goal}: cut off by the closed passages, areas to avoid and "
                    "stairs exclusion together")
        if not q.goal_edges:
            return f"no path to {goal}: the goal area has no passage"
        start = (self.graph.area_ids[q.start_area], q.start_level)
        why = why_unreachable(m, self.connectivity(), start,
                              (r.goal_area, m.areas[r.goal_area].level))
        return f"no path to {goal}: " + (why or "it is not connected to the start area "
                                         "in the map")

    def connectivity(self) -> Connectivity:
        """How the map hangs together (computed once)."""
        if self._connectivity is None:
            self._connectivity = connectivity(self.map)
        return self._connectivity


def _chain_of(parent: Dict[int, Tuple[int, int]]) -> Chain:
    """The A*'s parent links as a chain of (vertex, edge into it), start first."""
    chain: Chain = []
    v = _G
    while v != _S:
        u, e = parent[v]
        chain.append((v, e))
        v = u
    chain.reverse()
    return chain
