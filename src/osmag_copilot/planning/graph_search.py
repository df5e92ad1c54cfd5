"""Compiled search over AG': CSR arrays built once, per-request weights, scipy's Dijkstra.

The passage graph's edges become directed arcs in one CSR matrix with two virtual
vertices, the start S (an arc to every vertex) and the goal G (an arc from every vertex).
A request only writes a weight vector: every arc costs ``base + pc_u + pc_v`` plus d_soft
where it runs through an area to try to avoid, and ``inf`` where it touches an area to
avoid, a stair (for a wheeled robot) or an infeasible passage; S's arcs carry the start
distances, G's the goal distances, the rest ``inf``. ``scipy.sparse.csgraph.dijkstra``
then searches in compiled code.

The common case pays for itself: per pc vector (and stairs choice) the all-pairs table of
the unmodified graph is computed once, when the vector is asked for a second time (graphs
up to :data:`APSP_MAX_VERTICES`), and kept (:data:`APSP_CACHE` vectors). A request then
takes the cheapest start-goal combination from the table; since avoids, soft areas and
infeasible passages only raise weights, that path is optimal for the request whenever it
touches none of them, and the full search runs only when it does. Costs equal the
reference A*'s (a test compares them).
"""
from __future__ import annotations

import hashlib
import threading
from collections import OrderedDict
from dataclasses import dataclass
from typing import Dict, FrozenSet, List, Mapping, Optional, Sequence, Tuple

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from .passage_graph import PassageGraph
from .region_overlay import (DIRECT, FROM_START, SHORTCUT, TO_GOAL, RegionArcs,
                             RegionOverlay, regions_of)

APSP_MAX_VERTICES = 3000      # all-pairs tables up to this many vertices (72 MB at 3000)
APSP_CACHE = 4                # pc vectors whose tables are kept
# A pc vector's table is built when the vector is asked for the (n / this)-th time (ski
# rental): a table costs about as much as that many requests' full searches (paper's
# building, n = 186: 6.6-13 ms against 0.2-0.5 ms more per request than a table lookup),
# so a vector asked for a few times (one mission's plans) never pays a build, and one
# asked for often pays at most about twice what knowing the future would have cost.
TABLE_AFTER_DIVISOR = 6
INF = np.inf

Chain = List[Tuple[int, int]]          # (vertex, edge into it): -1 start, -2 goal, -3 direct
Table = Tuple[np.ndarray, np.ndarray]  # all-pairs distances, predecessors


@dataclass(frozen=True)
class SearchRequest:
    """What one search needs, in graph indices."""

    start_area: int
    goal_area: int
    start_edges: Sequence[Tuple[int, float]]       # (vertex, distance from the start)
    goal_edges: Mapping[int, float]                # vertex -> distance to the goal
    direct: float                                  # start to goal inside one area
    avoid: FrozenSet[int]                          # area indices (the start area exempt)
    soft: FrozenSet[int]
    infeasible: FrozenSet[str]                     # passage ids
    passage_costs: Mapping[str, float]
    no_stairs: bool
    d_soft: float


class GraphSearch:
    """The CSR form of one passage graph; thread-safe for concurrent queries."""

    def __init__(self, graph: PassageGraph, edge_base: Sequence[float],
                 edge_stairs: Sequence[bool]) -> None:
        n, e_count = len(graph.vertices), len(graph.edges)
        self.n, self.S, self.G = n, n, n + 1
        self.pids = sorted({pid for pid, _ in graph.vertices})
        pid_index = {p: i for i, p in enumerate(self.pids)}
        self.vertex_pid = np.array([pid_index[p] for p, _ in graph.vertices], dtype=np.int64)
        self.pid_vertices: Dict[str, List[int]] = {}
        for v, (p, _) in enumerate(graph.vertices):
            self.pid_vertices.setdefault(p, []).append(v)
        n_areas = len(graph.area_ids)
        eu = np.array([e.u for e in graph.edges], dtype=np.int64)
        ev = np.array([e.v for e in graph.edges], dtype=np.int64)
        ea0 = np.array([e.areas[0] for e in graph.edges], dtype=np.int64)
        ea1 = np.array([e.areas[1] if len(e.areas) > 1 else n_areas for e in graph.edges],
                       dtype=np.int64)
        base = np.asarray(edge_base, dtype=float)
        stairs = np.asarray(edge_stairs, dtype=bool)
        verts = np.arange(n, dtype=np.int64)
        # arcs: graph both ways, then v -> G for every v, then S -> v for every v, S -> G
        src = np.concatenate([eu, ev, verts, np.full(n, self.S), [self.S]])
        dst = np.concatenate([ev, eu, np.full(n, self.G), verts, [self.G]])
        kind = np.concatenate([np.arange(e_count), np.arange(e_count), np.full(n, -2),
                               np.full(n, -1), [-3]])
        order = np.argsort(src, kind="stable")
        self.src, self.dst, self.kind = src[order], dst[order], kind[order]
        self.indptr = np.searchsorted(self.src, np.arange(n + 3)).astype(np.int32)
        self.indices = self.dst.astype(np.int32)
        graph_arc = self.kind >= 0
        self.graph_pos = np.nonzero(graph_arc)[0]
        g_edge = self.kind[self.graph_pos]
        self.g_src, self.g_dst = self.src[self.graph_pos], self.dst[self.graph_pos]
        self.g_base, self.g_stairs = base[g_edge], stairs[g_edge]
        self.g_area0, self.g_area1 = ea0[g_edge], ea1[g_edge]
        self.n_areas = n_areas
        self.goal_pos = np.empty(n, dtype=np.int64)       # arc position of v -> G
        self.start_pos = np.empty(n, dtype=np.int64)      # arc position of S -> v
        gp = np.nonzero(self.kind == -2)[0]
        self.goal_pos[self.src[gp]] = gp
        sp = np.nonzero(self.kind == -1)[0]
        self.start_pos[self.dst[sp]] = sp
        self.direct_pos = int(np.nonzero(self.kind == -3)[0][0])
        # the cheapest edge between two vertices (parallel edges differ in base only),
        # with and without stairs: the all-pairs tables use one arc per vertex pair
        self.best_edge: Dict[Tuple[bool, int, int], int] = {}
        for e in range(e_count):
            for a, b in ((int(eu[e]), int(ev[e])), (int(ev[e]), int(eu[e]))):
                for no_st in (False, True):
                    if no_st and stairs[e]:
                        continue
                    k = self.best_edge.get((no_st, a, b))
                    if k is None or base[e] < base[k]:
                        self.best_edge[(no_st, a, b)] = e
        self.pairs: Dict[bool, Tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        for no_st in (False, True):
            items = [(a, b, e) for (ns, a, b), e in self.best_edge.items() if ns == no_st]
            arr = np.array(items, dtype=np.int64).reshape(-1, 3)
            self.pairs[no_st] = (arr[:, 0], arr[:, 1], arr[:, 2])
        arcs: Dict[Tuple[int, int], List[int]] = {}               # (a, b) -> arc positions
        positions: List[int] = [int(k) for k in self.graph_pos.tolist()]
        for k in positions:
            arcs.setdefault((int(self.src[k]), int(self.dst[k])), []).append(k)
        self.parallel = {ab: np.array(ks, dtype=np.int64) for ab, ks in arcs.items()}
        self._csr = csr_matrix((np.zeros(len(self.kind)), self.indices, self.indptr),
                               shape=(n + 2, n + 2))
        self._lock = threading.Lock()             # the CSR's weights are per request
        self._zeros = np.zeros(n)
        self._last_pc: Optional[Tuple[Mapping[str, float], np.ndarray]] = None
        self._pcl: Optional[Tuple[np.ndarray, List[float]]] = None
        self._last_table: Optional[Tuple[np.ndarray, bool, Table]] = None
        self.edge_areas = [tuple(e.areas) for e in graph.edges]
        self.edge_base = base
        self._tables: "OrderedDict[bytes, Table]" = OrderedDict()
        self._seen: "OrderedDict[bytes, int]" = OrderedDict()   # vector -> times asked
        self.table_after = max(2, n // TABLE_AFTER_DIVISOR)
        self.g_edge = g_edge
        self.area_pos = _grouped(np.concatenate([self.g_area0, self.g_area1]),
                                 np.concatenate([self.graph_pos, self.graph_pos]), n_areas + 1)
        self.vertex_pos = _grouped(np.concatenate([self.g_src, self.g_dst]),
                                   np.concatenate([self.graph_pos, self.graph_pos]), n)
        self._arc_base: "OrderedDict[bytes, np.ndarray]" = OrderedDict()
        self.overlay: Optional[RegionOverlay] = None
        if n > APSP_MAX_VERTICES:              # too large for a table: shortcuts per region
            self.overlay = RegionOverlay(
                n, RegionArcs(self.g_src, self.g_dst, g_edge, self.g_area0, self.g_area1),
                regions_of(_region_names(graph), graph.area_ids),
                self.pairs, base)

    # --- weights ---------------------------------------------------------------------------
    def pc_vector(self, pc: Mapping[str, float]) -> np.ndarray:
        """pc_i per vertex (the last mapping's vector is kept: a request's pc_i are
        read as immutable, and the approval rounds of one mission share them)."""
        if not pc:
            return self._zeros
        last = self._last_pc
        if last is not None and last[0] is pc:
            return last[1]
        per_pid = np.fromiter((pc.get(p, 0.0) for p in self.pids), dtype=float,
                              count=len(self.pids))
        vec = per_pid[self.vertex_pid]
        self._last_pc = (pc, vec)
        return vec

    def _pc_list(self, pcv: np.ndarray) -> List[float]:
        """``pcv`` as a list (kept for the last vector)."""
        last = self._pcl
        if last is None or last[0] is not pcv:
            last = self._pcl = (pcv, pcv.tolist())
        return last[1]

    def _table(self, pcv: np.ndarray, no_stairs: bool) -> Optional[Table]:
        """All-pairs distances and predecessors of the unmodified graph (cached; the last
        vector's table is found by identity, without hashing it)."""
        if self.n > APSP_MAX_VERTICES:
            return None
        last = self._last_table
        if last is not None and last[0] is pcv and last[1] == no_stairs:
            return last[2]
        table = self._table_of(pcv, no_stairs)
        if table is not None:
            self._last_table = (pcv, no_stairs, table)
        return table

    def tabulate(self, pc: Mapping[str, float], no_stairs: bool) -> bool:
        """Build (or find) the all-pairs table of a pc vector now, for a caller that
        knows the vector will be asked for often (benchmarks' set-up); False where the
        graph is too large for tables."""
        if self.n > APSP_MAX_VERTICES:
            return False
        self._table_of(self.pc_vector(pc), no_stairs, build=True)
        return True

    def _table_of(self, pcv: np.ndarray, no_stairs: bool, build: bool = False
                  ) -> Optional[Table]:
        key = hashlib.blake2b(pcv.tobytes() + bytes([no_stairs]), digest_size=16).digest()
        hit = self._tables.get(key)
        if hit is not None:
            self._tables.move_to_end(key)
            return hit
        if not build:              # built once the vector's searches cost as much
            asked = self._seen.pop(key, 0) + 1
            if asked < self.table_after:
                self._seen[key] = asked
                while len(self._seen) > 64:
                    self._seen.popitem(last=False)
                return None
        a, b, e = self.pairs[no_stairs]
        w = self.edge_base[e] + pcv[a] + pcv[b]
        m = csr_matrix((w, (a, b)), shape=(self.n, self.n))     # one arc per pair
        dist, pred = dijkstra(m, directed=True, return_predecessors=True)
        self._tables[key] = (dist, pred)
        while len(self._tables) > APSP_CACHE:
            self._tables.popitem(last=False)
        return dist, pred

    # --- search ----------------------------------------------------------------------------
    def search(self, q: SearchRequest) -> Tuple[Optional[Chain], float]:
        """The cheapest chain S -> ... -> G and its cost (None, inf without a path)."""
        pcv = self.pc_vector(q.passage_costs)
        pcl = self._pc_list(pcv)                 # Python floats: the same sums, no numpy
        soft_start = q.d_soft if q.start_area in q.soft else 0.0
        soft_goal = q.d_soft if q.goal_area in q.soft else 0.0
        starts = [(v, d + soft_start + pcl[v]) for v, d in q.start_edges
                  if self.pids[self.vertex_pid[v]] not in q.infeasible]
        goals = [(v, d + pcl[v] + soft_goal) for v, d in q.goal_edges.items()]
        direct = q.direct + soft_start
        if self.overlay is not None:
            return self._overlay_search(pcv, starts, goals, direct, q)
        table = self._table(pcv, q.no_stairs)
        if table is not None:
            found = self._from_table(table, starts, goals, direct, q)
            if found is not None:
                return found
        return self._dijkstra(pcv, starts, goals, direct, q)

    def _overlay_search(self, pcv: np.ndarray, starts: List[Tuple[int, float]],
                        goals: List[Tuple[int, float]], direct: float, q: SearchRequest
                        ) -> Tuple[Optional[Chain], float]:
        """The search on the region overlay: raw arcs where the request changes weights,
        shortcuts elsewhere (region_overlay.py)."""
        ov = self.overlay
        assert ov is not None
        base = self._base_weights(pcv, q.no_stairs)
        shortcuts = ov.shortcuts(pcv, q.no_stairs, lambda: base[self.graph_pos])
        bad_v = {v for p in q.infeasible for v in self.pid_vertices.get(p, [])}
        dirty = ov.dirty(shortcuts, (q.start_area, q.goal_area), set(q.avoid) | set(q.soft),
                         bad_v)
        soft, hard = self._changed_arcs(q)      # graph arc k sits at position graph_pos[k]
        hops, cost = ov.search((np.searchsorted(self.graph_pos, soft), q.d_soft),
                               np.searchsorted(self.graph_pos, hard),
                               shortcuts, dirty, starts, goals, direct)
        if hops is None:
            return None, INF
        chain: Chain = []
        for u, v, kind, ref in hops:
            if kind == DIRECT:
                chain.append((-2, -3))
            elif kind == FROM_START:
                chain.append((v, -1))
            elif kind == TO_GOAL:
                chain.append((-2, -2))
            elif kind == SHORTCUT:
                path = ov.expand(shortcuts, ref)
                chain.extend((b, self.best_edge[(q.no_stairs, a, b)])
                             for a, b in zip(path, path[1:]))
            else:
                chain.append((v, int(self.g_edge[ref])))
        return chain, cost

    def _arc_weights(self, pcv: np.ndarray, q: SearchRequest) -> np.ndarray:
        """Every arc's weight for a request: base + pc_u + pc_v on the graph arcs (kept
        per pc vector), inf for stairs (a wheeled robot), plus d_soft through areas to try
        to avoid, inf through areas to avoid (the start area exempt) and at infeasible
        passages, each applied on its own arcs only; S's and G's arcs inf."""
        w = self._base_weights(pcv, q.no_stairs).copy()
        if q.soft or q.avoid or q.infeasible:
            soft, hard = self._changed_arcs(q)
            w[soft] += q.d_soft
            w[hard] = INF
        return w

    def _base_weights(self, pcv: np.ndarray, no_stairs: bool) -> np.ndarray:
        """The arc weights of a pc vector before any request's changes (kept, read-only)."""
        key = pcv.tobytes() + bytes([no_stairs])
        base = self._arc_base.get(key)
        if base is None:
            base = np.full(len(self.kind), INF)
            w = self.g_base + pcv[self.g_src] + pcv[self.g_dst]
            base[self.graph_pos] = np.where(self.g_stairs, INF, w) if no_stairs else w
            base.setflags(write=False)
            self._arc_base[key] = base
            while len(self._arc_base) > APSP_CACHE:
                self._arc_base.popitem(last=False)
        return base

    def _changed_arcs(self, q: SearchRequest) -> Tuple[np.ndarray, np.ndarray]:
        """Arc positions a request changes: through areas to try to avoid (each once), and
        through areas to avoid (the start area exempt) or at infeasible passages."""
        none = np.zeros(0, dtype=np.int64)
        soft = _union(self.area_pos, q.soft) if q.soft else none
        hard = [_union(self.area_pos, [a for a in q.avoid if a != q.start_area])] \
            if q.avoid else []
        if q.infeasible:
            hard.append(_union(self.vertex_pos, [v for p in q.infeasible
                                                 for v in self.pid_vertices.get(p, [])]))
        return soft, (np.concatenate(hard) if hard else none)

    def _from_table(self, table: Table,
                    starts: List[Tuple[int, float]], goals: List[Tuple[int, float]],
                    direct: float, q: SearchRequest) -> Optional[Tuple[Optional[Chain],
                                                                       float]]:
        """The table's answer if the request changes nothing on its path, else None."""
        dist, pred = table
        best, chain = direct, [(-2, -3)] if np.isfinite(direct) else None
        if starts and goals:           # a few doors each: the first least total, in floats
            top, at = INF, (0, 0)
            gvs = [v for v, _ in goals]
            for s, sc in starts:
                row = dist[s, gvs].tolist()
                for (g, gc), d in zip(goals, row):
                    t = sc + d + gc
                    if t < top:
                        top, at = t, (s, g)
            if top < best:
                best = float(top)
                chain = self._table_chain(pred, at[0], at[1], q.no_stairs)
        if chain is None:
            return None, INF           # no path even unmodified: none with restrictions
        if not self._untouched(chain, q):
            return None
        return chain, best

    def _table_chain(self, pred: np.ndarray, s: int, g: int, no_stairs: bool) -> Chain:
        path = [g]
        while path[-1] != s:
            path.append(int(pred[s, path[-1]]))
        path.reverse()
        chain: Chain = [(s, -1)]
        for a, b in zip(path, path[1:]):
            chain.append((b, self.best_edge[(no_stairs, a, b)]))
        chain.append((-2, -2))
        return chain

    def _untouched(self, chain: Chain, q: SearchRequest) -> bool:
        """No area to avoid or try to avoid, no infeasible passage on the chain."""
        for v, e in chain:
            if v >= 0 and self.pids[self.vertex_pid[v]] in q.infeasible:
                return False
            if e >= 0:
                for a in self.edge_areas[e]:
                    if a in q.soft or (a in q.avoid and a != q.start_area):
                        return False
        return True

    def _dijkstra(self, pcv: np.ndarray, starts: List[Tuple[int, float]],
                  goals: List[Tuple[int, float]], direct: float, q: SearchRequest
                  ) -> Tuple[Optional[Chain], float]:
        """The full search on this request's weights (no ``limit``: a bound would change
        scipy's heap, and with it which of two equal-cost paths comes back)."""
        w = self._arc_weights(pcv, q)
        for v, c in starts:
            w[self.start_pos[v]] = min(c, w[self.start_pos[v]])
        for v, c in goals:
            w[self.goal_pos[v]] = c
        w[self.direct_pos] = direct
        with self._lock:
            self._csr.data[:] = w
            dist, pred = dijkstra(self._csr, directed=True, indices=self.S,
                                  return_predecessors=True)
        cost = float(dist[self.G])
        if not np.isfinite(cost):
            return None, INF
        return self._chain(pred, w, cost), cost

    def _chain(self, pred: np.ndarray, w: np.ndarray, cost: float) -> Chain:
        path = [self.G]
        while path[-1] != self.S:
            path.append(int(pred[path[-1]]))
        path.reverse()                                   # S, v1, ..., G
        if len(path) == 2:
            return [(-2, -3)]
        chain: Chain = [(path[1], -1)]
        for a, b in zip(path[1:-1], path[2:-1]):
            chain.append((b, self._edge_between(a, b, w)))
        chain.append((-2, -2))
        return chain

    def _edge_between(self, a: int, b: int, w: np.ndarray) -> int:
        """The cheapest arc a -> b under this request's weights (parallel edges)."""
        pos = self.parallel[(a, b)]
        return int(self.kind[pos[int(np.argmin(w[pos]))]] if len(pos) > 1 else
                   self.kind[pos[0]])


Grouped = Tuple[np.ndarray, np.ndarray]   # values sorted by key, each key's start in them


def _grouped(keys: np.ndarray, values: np.ndarray, n: int) -> Grouped:
    """``values`` grouped by ``keys`` in 0..n-1, each group sorted and without repeats:
    group ``m`` is ``values[bounds[m]:bounds[m + 1]]``."""
    order = np.lexsort((values, keys))
    keys, values = keys[order], values[order]
    first = np.ones(len(keys), dtype=bool)           # drop repeated (key, value) pairs
    first[1:] = (keys[1:] != keys[:-1]) | (values[1:] != values[:-1])
    keys, values = keys[first], values[first]
    return values, np.searchsorted(keys, np.arange(n + 1))


def _union(groups: Grouped, members) -> np.ndarray:
    """The values of every group in ``members``, each once."""
    values, bounds = groups
    parts = [values[bounds[m]:bounds[m + 1]] for m in members]
    if not parts:
        return np.zeros(0, dtype=np.int64)
    return parts[0] if len(parts) == 1 else np.unique(np.concatenate(parts))


def _region_names(graph: PassageGraph) -> List[Optional[str]]:
    """Each area's region: its ancestor just below the map's top where all areas share
    one top (the buildings of a campus), else its top ancestor (None: no parent)."""
    m = graph.map
    chains = [m.ancestors(a) for a in graph.area_ids]
    tops = {c[-1] if c else a for c, a in zip(chains, graph.area_ids)}
    depth = 2 if len(tops) == 1 else 1
    return [c[-depth] if len(c) >= depth else (c[-1] if c else None) for c in chains]
