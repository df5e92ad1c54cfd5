"""Shortcuts between the entrances of each region (building), for graphs too large for an
all-pairs table (a campus).

The osmAG hierarchy splits the map into regions: the areas below the top of the tree
(buildings), each leaf in one. A vertex where arcs of two regions meet is a boundary
vertex (an entrance). Per pc vector (and stairs choice), each region's boundary vertices
are joined by shortcut arcs costing the cheapest path inside the region.

A request searches one small graph: the raw arcs of the regions it touches (start, goal,
areas to avoid or try to avoid, infeasible passages) and of the small regions, the
shortcuts of every other region, and the start and goal arcs. Any path decomposes into
pieces inside regions between boundary vertices, and a piece in an untouched region is
never cheaper than its shortcut, so the search is exact; shortcuts on the result are
expanded back into passages.
"""
from __future__ import annotations

import hashlib
from collections import OrderedDict
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence, Set, Tuple

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

INF = np.inf
MIN_REGION_VERTICES = 24      # smaller regions (and open spaces) are always searched raw
TABLE_CACHE = 4               # pc vectors whose shortcuts are kept
SHORTCUT, TO_GOAL, FROM_START, DIRECT = -4, -2, -1, -3      # arc kinds (>= 0: a raw arc)
Hop = Tuple[int, int, int, int]        # (from, to, kind, raw arc or shortcut index)


@dataclass(frozen=True)
class RegionArcs:
    """The graph's arcs (both directions of every edge): ends, edge and areas."""

    src: np.ndarray
    dst: np.ndarray
    edge: np.ndarray
    area0: np.ndarray
    area1: np.ndarray          # n_areas where the edge runs through one area


@dataclass
class _Region:
    vertices: np.ndarray       # global vertex ids
    boundary: np.ndarray       # global ids of its boundary vertices
    local: Dict[int, int]      # global id -> index in ``vertices``


@dataclass
class _Shortcuts:
    weight: np.ndarray         # per shortcut arc
    weight_at: np.ndarray      # per arc position: raw arcs' unchanged weights, shortcuts'
    pred: Dict[int, np.ndarray]    # region -> predecessors (boundary x local vertices)
    areas: Dict[int, Set[int]]     # region -> areas its shortcuts' paths run through
    vertices: Dict[int, Set[int]]  # region -> vertices on those paths


def regions_of(top_levels: Sequence[Optional[str]], area_ids: Sequence[str]) -> np.ndarray:
    """A region index per area index (areas with no region get their own)."""
    names: Dict[str, int] = {}
    out = np.empty(len(area_ids) + 1, dtype=np.int64)
    for i, (a, top) in enumerate(zip(area_ids, top_levels)):
        out[i] = names.setdefault(top or a, len(names))
    out[len(area_ids)] = -1
    return out


class RegionOverlay:
    """The shortcut graph of one passage graph (see the module's docstring)."""

    def __init__(self, n: int, arcs: RegionArcs, region_of_area: np.ndarray,
                 pairs: Dict[bool, Tuple[np.ndarray, np.ndarray, np.ndarray]],
                 edge_base: np.ndarray) -> None:
        self.n, self.S, self.G = n, n, n + 1
        self.arcs, self.edge_base, self.pairs = arcs, edge_base, pairs
        r0, r1 = region_of_area[arcs.area0], region_of_area[arcs.area1]
        self.arc_region = np.where((r1 == -1) | (r1 == r0), r0, -1)
        self.region_of_area = region_of_area
        self.regions: Dict[int, _Region] = {}
        self.vertex_regions: List[Set[int]] = [set() for _ in range(n)]
        for s, r in zip(arcs.src.tolist(), self.arc_region.tolist()):
            self.vertex_regions[s].add(r)
        boundary = np.array([len(rs) > 1 or -1 in rs for rs in self.vertex_regions])
        self.edge_region = np.full(len(edge_base), -1, dtype=np.int64)
        self.edge_region[arcs.edge] = self.arc_region
        self.edge_areas = np.empty((len(edge_base), 2), dtype=np.int64)
        self.edge_areas[arcs.edge, 0], self.edge_areas[arcs.edge, 1] = arcs.area0, arcs.area1
        for r in np.unique(self.arc_region):
            if r < 0:
                continue
            mine = self.arc_region == r
            verts = np.unique(arcs.src[mine])
            b = verts[boundary[verts]]
            # shortcuts pay where they are fewer than the region's own arcs (a building
            # with a few entrances), not in the open space joining every entrance
            if len(verts) < MIN_REGION_VERTICES or len(b) * (len(b) - 1) >= int(mine.sum()):
                continue
            local = {int(v): i for i, v in enumerate(verts)}
            self.regions[int(r)] = _Region(verts, b, local)
        self._build_arcs()
        self._cache: "OrderedDict[bytes, _Shortcuts]" = OrderedDict()
        self._last: Optional[Tuple[np.ndarray, bool, _Shortcuts]] = None

    # --- static arc list ---------------------------------------------------------------
    def _build_arcs(self) -> None:
        """Every arc a request may use, sorted by source: raw arcs, shortcuts, S and G."""
        a, n = self.arcs, self.n
        sc_src, sc_dst, sc_region, sc_row, sc_col = [], [], [], [], []
        for r, reg in self.regions.items():
            for i, u in enumerate(reg.boundary.tolist()):
                for j, v in enumerate(reg.boundary.tolist()):
                    if u != v:
                        sc_src.append(u)
                        sc_dst.append(v)
                        sc_region.append(r)
                        sc_row.append(i)
                        sc_col.append(reg.local[v])
        n_raw, n_sc = len(a.src), len(sc_src)
        verts = np.arange(n, dtype=np.int64)
        src = np.concatenate([a.src, np.asarray(sc_src, dtype=np.int64), verts,
                              np.full(n, self.S), [self.S]])
        dst = np.concatenate([a.dst, np.asarray(sc_dst, dtype=np.int64), np.full(n, self.G),
                              verts, [self.G]])
        kind = np.concatenate([np.arange(n_raw), np.full(n_sc, SHORTCUT),
                               np.full(n, TO_GOAL), np.full(n, FROM_START), [DIRECT]])
        ref = np.concatenate([np.arange(n_raw), np.arange(n_sc), verts, verts, [0]])
        order = np.argsort(src, kind="stable")
        self.src, self.dst, self.kind, self.ref = src[order], dst[order], kind[order], \
            ref[order]
        where = np.empty(len(order), dtype=np.int64)
        where[order] = np.arange(len(order))
        self.raw_at = where[:n_raw]                     # raw arc k -> position
        self.sc_at = where[n_raw:n_raw + n_sc]          # shortcut k -> position
        self.goal_at = where[n_raw + n_sc:n_raw + n_sc + n]
        self.start_at = where[n_raw + n_sc + n:n_raw + n_sc + 2 * n]
        self.direct_at = int(where[-1])
        self.sc_region = np.asarray(sc_region, dtype=np.int64)
        self.sc_row = np.asarray(sc_row, dtype=np.int64)
        self.sc_col = np.asarray(sc_col, dtype=np.int64)
        big = np.isin(self.arc_region, list(self.regions))
        self.small_raw = np.sort(self.raw_at[~big])     # always searched raw
        order = np.argsort(self.sc_at)
        self.sc_sorted = self.sc_at[order]              # every shortcut, by position
        self.sc_rank = {r: np.flatnonzero(self.sc_region[order] == r) for r in self.regions}
        self.region_raw = {r: np.sort(self.raw_at[self.arc_region == r]) for r in self.regions}
        self.dst32 = self.dst.astype(np.int32)

    # --- shortcuts per pc vector ---------------------------------------------------------
    def shortcuts(self, pcv: np.ndarray, no_stairs: bool,
                  raw_weights: Callable[[], np.ndarray]) -> _Shortcuts:
        """Shortcut weights (and paths) of the unmodified graph for one pc vector;
        ``raw_weights()``: the raw arcs' weights under it (asked on a cache miss only)."""
        last = self._last
        if last is not None and last[0] is pcv and last[1] == no_stairs:
            return last[2]                  # the approval rounds of a mission share pc_i
        key = hashlib.blake2b(pcv.tobytes() + bytes([no_stairs]), digest_size=16).digest()
        hit = self._cache.get(key)
        if hit is not None:
            self._last = (pcv, no_stairs, hit)
            self._cache.move_to_end(key)
            return hit
        a, b, e = self.pairs[no_stairs]
        weight = np.full(len(self.sc_region), INF)
        weight_at = np.full(len(self.src), INF)
        weight_at[self.raw_at] = raw_weights()
        out = _Shortcuts(weight, weight_at, {}, {}, {})
        for r, reg in self.regions.items():
            inside = self.edge_region[e] == r
            la = np.fromiter((reg.local[int(v)] for v in a[inside]), dtype=np.int64)
            lb = np.fromiter((reg.local[int(v)] for v in b[inside]), dtype=np.int64)
            w = self.edge_base[e[inside]] + pcv[a[inside]] + pcv[b[inside]]
            m = csr_matrix((w, (la, lb)), shape=(len(reg.vertices),) * 2)   # one per pair
            rows = [reg.local[int(v)] for v in reg.boundary]
            if not rows:
                continue
            dist, pred = dijkstra(m, directed=True, indices=rows, return_predecessors=True)
            out.pred[r] = pred
            sel = np.flatnonzero(self.sc_region == r)
            weight[sel] = dist[self.sc_row[sel], self.sc_col[sel]]
            edge_of = dict(zip(zip(a[inside].tolist(), b[inside].tolist()), e[inside].tolist()))
            self._touched(out, r, sel, edge_of)
        weight_at[self.sc_at] = weight
        self._cache[key] = out
        self._last = (pcv, no_stairs, out)
        while len(self._cache) > TABLE_CACHE:
            self._cache.popitem(last=False)
        return out

    def _touched(self, out: _Shortcuts, r: int, sel: np.ndarray,
                 edge_of: Dict[Tuple[int, int], int]) -> None:
        """What the paths of region r's shortcuts run through."""
        areas: Set[int] = set()
        verts: Set[int] = set()
        for sc in sel.tolist():
            if not np.isfinite(out.weight[sc]):
                continue
            path = self.expand(out, sc)
            verts.update(path)
            for u, v in zip(path, path[1:]):
                areas.update(self.edge_areas[edge_of[(u, v)]].tolist())
        out.areas[r], out.vertices[r] = areas, verts

    # --- one request -------------------------------------------------------------------
    def dirty(self, shortcuts: _Shortcuts, ends: Sequence[int], areas: Set[int],
              vertices: Set[int]) -> Set[int]:
        """Regions a request must search raw: those of the start and goal areas
        (``ends``), and those whose shortcuts run through one of ``areas`` (to avoid or
        try to avoid) or ``vertices`` (infeasible). Elsewhere weights only rise off the
        shortcuts' paths, so the shortcuts stay exact."""
        out = {int(self.region_of_area[x]) for x in ends} & set(self.regions)
        for r in self.regions:
            if r not in out and (not areas.isdisjoint(shortcuts.areas.get(r, ())) or
                                 not vertices.isdisjoint(shortcuts.vertices.get(r, ()))):
                out.add(r)
        return out

    def search(self, soft: Tuple[np.ndarray, float], hard: np.ndarray,
               shortcuts: _Shortcuts, dirty: Set[int], starts: Sequence[Tuple[int, float]],
               goals: Sequence[Tuple[int, float]], direct: float
               ) -> Tuple[Optional[List[Hop]], float]:
        """Dijkstra S -> G on the request's arcs, the shortcuts' pc vector's weights
        changed by the request: ``soft`` raw arcs cost ``d_soft`` more, ``hard`` raw arcs
        are closed. Returns the hops and the cost."""
        sv = np.fromiter((v for v, _ in starts), dtype=np.int64, count=len(starts))
        gv = np.fromiter((v for v, _ in goals), dtype=np.int64, count=len(goals))
        sel = self._selection(dirty, np.unique(sv), np.unique(gv))
        w = shortcuts.weight_at[sel]
        w[self._selected(sel, soft[0])] += soft[1]    # the sums of the whole arc vector
        w[self._selected(sel, hard)] = INF
        pos = np.searchsorted(sel, self.start_at[sv])
        w[pos] = INF
        np.minimum.at(w, pos, np.fromiter((c for _, c in starts), dtype=float,
                                          count=len(starts)))
        w[np.searchsorted(sel, self.goal_at[gv])] = np.fromiter(
            (c for _, c in goals), dtype=float, count=len(goals))
        w[np.searchsorted(sel, self.direct_at)] = direct
        src, dst = self.src[sel], self.dst[sel]
        indptr = np.zeros(self.n + 3, dtype=np.int32)
        np.cumsum(np.bincount(src, minlength=self.n + 2), out=indptr[1:])
        m = csr_matrix((w, self.dst32[sel], indptr), shape=(self.n + 2, self.n + 2))
        dist, pred = dijkstra(m, directed=True, indices=self.S, return_predecessors=True)
        cost = float(dist[self.G])
        if not np.isfinite(cost):
            return None, INF
        return self._hops(pred, sel, src, dst, w), cost

    def _selection(self, dirty: Set[int], sv: np.ndarray, gv: np.ndarray) -> np.ndarray:
        """Sorted positions of a request's arcs: the small regions' raw arcs, every other
        region's shortcuts or, where dirty, its raw arcs, and the start and goal arcs
        (``sv``, ``gv`` without repeats). Each part is sorted, so the stable sort (a
        timsort) only merges runs."""
        sc = self.sc_sorted
        if dirty:
            keep = np.ones(len(sc), dtype=bool)
            for r in dirty:
                keep[self.sc_rank[r]] = False
            sc = sc[keep]
        parts = [self.small_raw, sc, *(self.region_raw[r] for r in dirty),
                 self.start_at[sv], self.goal_at[gv], [self.direct_at]]
        return np.sort(np.concatenate(parts), kind="stable")

    def _selected(self, sel: np.ndarray, raw_arcs: np.ndarray) -> np.ndarray:
        """Indices into ``sel`` of those raw arcs that are selected."""
        if raw_arcs.size == 0:
            return raw_arcs
        at = self.raw_at[raw_arcs]
        i = np.minimum(np.searchsorted(sel, at), len(sel) - 1)
        return i[sel[i] == at]

    def _hops(self, pred: np.ndarray, sel: np.ndarray, src: np.ndarray, dst: np.ndarray,
              w: np.ndarray) -> List[Hop]:
        """The arcs of the found path: per hop the cheapest selected arc u -> v."""
        path = [self.G]
        while path[-1] != self.S:
            path.append(int(pred[path[-1]]))
        path.reverse()
        us, vs = np.asarray(path[:-1]), np.asarray(path[1:])
        los, his = np.searchsorted(src, us), np.searchsorted(src, us + 1)
        lens = his - los                         # each hop's arcs out of u, all at once
        hop = np.repeat(np.arange(len(us)), lens)
        arc = np.repeat(los - np.cumsum(lens) + lens, lens) + np.arange(int(lens.sum()))
        hit = dst[arc] == vs[hop]
        hop, arc = hop[hit], arc[hit]
        order = np.lexsort((arc, w[arc], hop))   # per hop the cheapest, the first on ties
        first = np.ones(len(order), dtype=bool)
        first[1:] = hop[order][1:] != hop[order][:-1]
        best = sel[arc[order][first]]
        return [(u, v, int(k), int(r)) for u, v, k, r in
                zip(path, path[1:], self.kind[best].tolist(), self.ref[best].tolist())]

    def expand(self, shortcuts: _Shortcuts, sc: int) -> List[int]:
        """The vertices of shortcut ``sc``'s path, first to last."""
        r = int(self.sc_region[sc])
        reg = self.regions[r]
        row, col = int(self.sc_row[sc]), int(self.sc_col[sc])
        pred = shortcuts.pred[r][row]
        start = reg.local[int(reg.boundary[row])]
        path = [col]
        while path[-1] != start:
            path.append(int(pred[path[-1]]))
        return [int(reg.vertices[i]) for i in reversed(path)]
