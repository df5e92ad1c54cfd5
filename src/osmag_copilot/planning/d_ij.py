"""In-area driving distances d_ij: shortest collision-free paths inside one area polygon.

Method (the paper's): a visibility graph. The polygon is eroded by the clearance (the
robot radius); the shortest path between two points of the eroded polygon bends only at
its reflex vertices, so the graph of the points and those vertices, with an edge wherever
the straight segment stays inside, solved by Dijkstra (scipy.sparse.csgraph), gives the
exact geodesic. A door midpoint lies on the wall, so it is joined to its nearest point of
the eroded polygon by a straight leg. Where the eroded polygon cuts two points apart (a
narrow spot), the pair is retried with less clearance (half, a quarter, 1 cm); a pair
unreachable even then is reported.

A grid method (raster + distance transform + skimage.graph.MCP_Geometric) is kept to
measure against (``bench-distances``); it is slower and less exact.
"""
from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np
from scipy.sparse import coo_matrix, csr_matrix
from scipy.sparse.csgraph import dijkstra, shortest_path
from shapely.geometry import LineString, MultiPolygon, Point, Polygon
from shapely.geometry.polygon import orient
from shapely.ops import nearest_points
from shapely.prepared import prep

Point2 = Tuple[float, float]
_TOL = 1e-4           # metres: segments may graze the eroded boundary by this much
MIN_CLEARANCE = 0.01
QUAD_SEGMENTS = 2     # segments per quarter circle of a buffer (positional: 1.8 and 2.x)
_SMALL_GRAPH_EDGES = 3000  # a point's search below this many arcs: Python beats scipy's call
# The robot's clearance: the distance d_ij keeps from walls, the radius of the simulated
# robot and of its costmap's inscribed circle, the clearance of the grid baseline. The
# one default; Settings.clearance overrides it for a robot.
ROBOT_CLEARANCE = 0.25


@dataclass(frozen=True)
class DijConfig:
    """How d_ij is computed. ``method`` is 'visibility' (default) or 'grid'."""

    clearance: float = ROBOT_CLEARANCE
    method: str = "visibility"
    resolution: float = 0.05          # grid method only

    def ladder(self) -> List[float]:
        """Clearances tried in turn for pairs the full clearance cannot join."""
        steps = [self.clearance, self.clearance / 2, self.clearance / 4, MIN_CLEARANCE]
        out: List[float] = []
        for c in steps:
            c = max(c, MIN_CLEARANCE)
            if not out or c < out[-1] - 1e-9:
                out.append(c)
        return out


@dataclass(frozen=True)
class PairResult:
    """Distances between k points of one area; ``clearance[i][j]`` is what was kept."""

    lengths: np.ndarray        # (k, k) metres, inf where unreachable
    clearance: np.ndarray      # (k, k) metres kept from walls, nan where unreachable


def in_area_distances(polygon: Polygon, points: Sequence[Point2],
                      config: DijConfig = DijConfig()) -> PairResult:
    """All pairwise driving distances between ``points`` inside ``polygon``."""
    k = len(points)
    lengths = np.full((k, k), np.inf)
    kept = np.full((k, k), np.nan)
    np.fill_diagonal(lengths, 0.0)
    np.fill_diagonal(kept, config.clearance)
    if k < 2:
        return PairResult(lengths, kept)
    solver = _grid_lengths if config.method == "grid" else _visibility_lengths
    for clearance in config.ladder():
        todo = ~np.isfinite(lengths)
        if not todo.any():
            break
        free = _eroded(polygon, clearance)
        if free is None:
            continue
        d = solver(free, points, config.resolution, clearance, todo)
        better = todo & np.isfinite(d)
        lengths[better] = d[better]
        kept[better] = clearance
    return PairResult(lengths, kept)


def point_distances(polygon: Polygon, source: Point2, targets: Sequence[Point2],
                    config: DijConfig = DijConfig()) -> np.ndarray:
    """Driving distances from one point (e.g. the robot) to ``targets`` in the area."""
    res = in_area_distances(polygon, [source, *targets], config)
    return res.lengths[0, 1:]


class PointSolver:
    """``point_distances`` from many points to the same targets of one area (the robot's
    poses to its area's doors), with the same values.

    Per clearance of the ladder the eroded polygon, the snapped targets and the sight
    lines among targets and reflex vertices are found once; a new point adds only its own
    sight lines (n segment tests instead of n squared) and one Dijkstra over the graph
    assembled in ``point_distances``' own edge order, so the sums are the same to the bit.
    """

    def __init__(self, polygon: Polygon, targets: Sequence[Point2],
                 config: DijConfig = DijConfig()) -> None:
        self.polygon, self.targets, self.config = polygon, list(targets), config
        self._rungs: dict = {}

    def distances(self, source: Point2) -> np.ndarray:
        k = len(self.targets)
        if self.config.method != "visibility" or k == 0:
            return point_distances(self.polygon, source, self.targets, self.config)
        out = np.full(k, np.inf)
        for clearance in self.config.ladder():
            todo = ~np.isfinite(out)
            if not todo.any():
                break
            rung = self._rung(clearance)
            if rung is None:
                continue
            d = rung.from_point(source)
            better = todo & np.isfinite(d)
            out[better] = d[better]
        return out

    def _rung(self, clearance: float) -> "Optional[_Rung]":
        if clearance not in self._rungs:
            free = _eroded(self.polygon, clearance)
            self._rungs[clearance] = None if free is None else _Rung(free, self.targets)
        return self._rungs[clearance]


class _Rung:
    """The visibility graph of one eroded polygon without the source point."""

    def __init__(self, free, targets: Sequence[Point2]) -> None:
        self.free, self.pfree = free, prep(free)
        self.snapped, self.legs = _snap(free, targets)
        self.convex = len(_components(free)) == 1 and _is_convex(free)
        if self.convex:
            return
        self.nodes = self.snapped + _reflex_vertices(free)
        grown = free.buffer(_TOL, QUAD_SEGMENTS)
        self.inside = prep(grown)
        self.walls = _ring_edges(grown)
        self.node_xy = np.asarray(self.nodes, dtype=float).reshape(-1, 2)
        rows, cols, vals = _sight_lines(self.inside, self.nodes)
        # the sight lines both ways as CSR rows 1..m (the source is node 0, whose row
        # each point adds): a directed search from the source over the same edges
        # settles the same distances as the undirected one, to the bit (each is the
        # least of dist + edge over the same neighbours)
        m = len(self.nodes)
        r = np.asarray(rows + cols, dtype=np.intp)
        order = np.argsort(r, kind="stable")
        self.data = np.asarray(vals + vals, dtype=float)[order]
        self.indices = (np.asarray(cols + rows, dtype=np.int32) + 1)[order]
        self.ends = np.cumsum(np.bincount(r, minlength=m))     # row ends, before node 0's
        self.adj: Optional[List[List[Tuple[int, float]]]] = None
        if len(self.data) <= _SMALL_GRAPH_EDGES:      # searched in Python floats instead
            self.adj = [[] for _ in range(m + 1)]
            for a, b, w in zip(rows, cols, vals):
                self.adj[a + 1].append((b + 1, w))
                self.adj[b + 1].append((a + 1, w))

    def from_point(self, source: Point2) -> np.ndarray:
        (sx, sy), leg = self._snap_source(source)
        k = len(self.snapped)
        if self.convex:
            xy = np.asarray([(sx, sy), *self.snapped])
            diff = xy[0] - xy[1:]
            return np.hypot(diff[:, 0], diff[:, 1]) + leg + self.legs
        n = len(self.nodes) + 1
        scol, sval = _sight_lines_from(self.inside, self.walls, (sx, sy), self.nodes,
                                       self.node_xy)
        if self.adj is not None:
            return np.array(_settle(self.adj, list(zip(scol, sval)), k)) + leg + self.legs
        s = len(sval)
        indptr = np.empty(n + 1, dtype=np.int32)
        indptr[0], indptr[1] = 0, s
        indptr[2:] = self.ends + s
        graph = csr_matrix((np.concatenate([np.asarray(sval, dtype=float), self.data]),
                            np.concatenate([np.asarray(scol, dtype=np.int32), self.indices]),
                            indptr), shape=(n, n))
        dist = dijkstra(graph, directed=True, indices=0)[1:k + 1]
        return dist + leg + self.legs

    def _snap_source(self, source: Point2) -> Tuple[Point2, float]:
        return _snap_point(self.free, self.pfree, source)


def _settle(adj: List[List[Tuple[int, float]]], first: List[Tuple[int, float]], k: int
            ) -> List[float]:
    """Dijkstra from node 0 (its edges ``first``) until nodes 1..k are settled: their
    distances. Each settled distance is the least ``dist + edge`` over its neighbours,
    which has one solution, so they are scipy's to the bit (a test compares them)."""
    n = len(adj)
    dist = [math.inf] * n
    dist[0] = 0.0
    done = bytearray(n)
    heap: List[Tuple[float, int]] = [(0.0, 0)]
    left = k
    while heap and left:
        d, u = heapq.heappop(heap)
        if done[u]:
            continue
        done[u] = 1
        if 1 <= u <= k:
            left -= 1
        for v, w in (first if u == 0 else adj[u]):
            nd = d + w
            if nd < dist[v]:
                dist[v] = nd
                heapq.heappush(heap, (nd, v))
    return dist[1:k + 1]


# --- geometry helpers -------------------------------------------------------------------
def _eroded(polygon: Polygon, clearance: float):
    free = polygon.buffer(-clearance, QUAD_SEGMENTS, join_style=1)   # quad_segs in 2.x
    if free.is_empty:
        return None
    return free


def _components(free) -> List[Polygon]:
    if isinstance(free, MultiPolygon):
        return list(free.geoms)
    if isinstance(free, Polygon):
        return [free]
    return [g for g in getattr(free, "geoms", []) if isinstance(g, Polygon)]


def _reflex_vertices(free) -> List[Point2]:
    """Vertices where the free space turns around an obstacle (only these bend paths)."""
    out: List[Point2] = []
    for comp in _components(free):
        comp = orient(comp, 1.0)              # exterior CCW, holes CW: free space on the left
        for ring in [comp.exterior, *comp.interiors]:
            c = list(ring.coords)[:-1]
            n = len(c)
            for i in range(n):
                (x0, y0), (x1, y1), (x2, y2) = c[i - 1], c[i], c[(i + 1) % n]
                if (x1 - x0) * (y2 - y1) - (y1 - y0) * (x2 - x1) < -1e-12:
                    out.append((x1, y1))
    return out


def _snap(free, pts: Sequence[Point2]) -> Tuple[List[Point2], np.ndarray]:
    """Each point moved to its nearest point of the free space; the leg lengths."""
    pfree = prep(free)
    both = [_snap_point(free, pfree, pt) for pt in pts]
    return [pt for pt, _ in both], np.array([leg for _, leg in both], dtype=float)


def _snap_point(free, pfree, pt: Point2) -> Tuple[Point2, float]:
    """A point moved to its nearest point of the free space, and the leg's length."""
    x, y = pt
    p = Point(x, y)
    if pfree.contains(p):
        return (x, y), 0.0
    q = nearest_points(free, p)[0]
    return (q.x, q.y), math.hypot(q.x - x, q.y - y)


def _visibility_lengths(free, pts: Sequence[Point2], _resolution: float,
                        _clearance: float, _todo: Optional[np.ndarray] = None
                        ) -> np.ndarray:
    k = len(pts)
    snapped, legs = _snap(free, pts)
    if len(_components(free)) == 1 and _is_convex(free):
        xy = np.asarray(snapped)             # convex: every pair sees each other
        diff = xy[:, None, :] - xy[None, :, :]
        out = np.hypot(diff[..., 0], diff[..., 1]) + legs[:, None] + legs[None, :]
        np.fill_diagonal(out, 0.0)
        return out
    nodes = snapped + _reflex_vertices(free)
    inside = prep(free.buffer(_TOL, QUAD_SEGMENTS))
    rows, cols, vals = _sight_lines(inside, nodes)
    n = len(nodes)
    graph = coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr()
    dist = shortest_path(graph, method="D", directed=False, indices=list(range(k)))[:, :k]
    out = dist + legs[:, None] + legs[None, :]
    np.fill_diagonal(out, 0.0)
    return out


def _sight_lines(inside, nodes: Sequence[Point2], only: Optional[int] = None
                 ) -> Tuple[List[int], List[int], List[float]]:
    """Edges (i < j) of the visibility graph, in row order; ``only``: of node i alone."""
    rows: List[int] = []
    cols: List[int] = []
    vals: List[float] = []
    n = len(nodes)
    for i in range(n) if only is None else (only,):
        xi, yi = nodes[i]
        for j in range(i + 1, n):
            xj, yj = nodes[j]
            if inside.covers(LineString([(xi, yi), (xj, yj)])):
                rows.append(i)
                cols.append(j)
                vals.append(max(math.hypot(xj - xi, yj - yi), 1e-9))
    return rows, cols, vals


def _ring_edges(geom) -> np.ndarray:
    """Every boundary edge of a polygon or multipolygon as rows (x0, y0, x1, y1), edges
    of length 0 left out."""
    parts = list(geom.geoms) if isinstance(geom, MultiPolygon) else [geom]
    rings = [r for p in parts for r in (p.exterior, *p.interiors)]
    edges = [np.column_stack([xy[:-1], xy[1:]]) for xy in
             (np.asarray(r.coords, dtype=float)[:, :2] for r in rings) if len(xy) > 1]
    out = np.concatenate(edges) if edges else np.zeros((0, 4))
    return out[(out[:, 0] != out[:, 2]) | (out[:, 1] != out[:, 3])]


_SURE = 1e-7          # metres: a sign decided this far from 0 cannot be a rounding error
_SIGHT_CHUNK = 200_000    # node-edge pairs tested at once


def _sight_lines_from(inside, walls: np.ndarray, source: Point2, nodes: Sequence[Point2],
                      node_xy: np.ndarray) -> Tuple[List[int], List[float]]:
    """``_sight_lines(inside, [source, *nodes], only=0)``'s columns and values, with the
    same answer for every node: a segment that crosses a wall edge with every sign
    clear of rounding (by :data:`_SURE`) leaves the polygon; one clear of every edge
    stays inside (the source is inside); shapely decides the few others."""
    sx, sy = source
    m = len(nodes)
    verdict = np.zeros(m, dtype=np.int8)          # 1 seen, -1 blocked, 0 ask shapely
    if len(walls) and m:
        ax, ay, bx, by = walls[:, 0], walls[:, 1], walls[:, 2], walls[:, 3]
        ex, ey = bx - ax, by - ay
        elen = np.hypot(ex, ey)
        d1 = (ex * (sy - ay) - ey * (sx - ax)) / elen            # the source from each wall
        step = max(1, _SIGHT_CHUNK // len(walls))
        for lo in range(0, m, step):
            px, py = node_xy[lo:lo + step, 0:1], node_xy[lo:lo + step, 1:2]
            d2 = (ex * (py - ay) - ey * (px - ax)) / elen        # each node from each wall
            dx, dy = px - sx, py - sy
            slen = np.hypot(dx, dy)
            slen[slen == 0] = np.nan                              # a point: shapely's call
            d3 = (dx * (ay - sy) - dy * (ax - sx)) / slen        # the walls' ends from
            d4 = (dx * (by - sy) - dy * (bx - sx)) / slen        # each sight line
            sure12 = (np.abs(d1) > _SURE) & (np.abs(d2) > _SURE)
            sure34 = (np.abs(d3) > _SURE) & (np.abs(d4) > _SURE)
            apart = (sure12 & ((d1 > 0) == (d2 > 0))) | (sure34 & ((d3 > 0) == (d4 > 0)))
            cross = sure12 & sure34 & ((d1 > 0) != (d2 > 0)) & ((d3 > 0) != (d4 > 0))
            v = np.where(cross.any(axis=1), -1, np.where(apart.all(axis=1), 1, 0))
            v[np.isnan(slen[:, 0])] = 0
            verdict[lo:lo + step] = v
    cols: List[int] = []
    vals: List[float] = []
    for j, ok in enumerate(verdict.tolist()):
        xj, yj = nodes[j]
        if ok == 0:
            ok = 1 if inside.covers(LineString([(sx, sy), (xj, yj)])) else -1
        if ok == 1:
            cols.append(j + 1)
            vals.append(max(math.hypot(xj - sx, yj - sy), 1e-9))
    return cols, vals


def polygon_mask(r: np.ndarray, c: np.ndarray, shape: Tuple[int, ...]) -> np.ndarray:
    """The cells ``skimage.draw.polygon(r, c, shape)`` gives, as a mask, found row by row.

    skimage tests every cell of the bounding box against every edge (its crossing-number
    test, edges and vertices inside). Per row this counts the edges' crossings right and
    left of each cell centre with sorted arrays; cells within a rounding tolerance of a
    crossing or a vertex are decided by skimage's own test (``points_in_poly``), so the
    result is the same.
    """
    from skimage.measure import points_in_poly
    r, c = np.asarray(r, dtype=float), np.asarray(c, dtype=float)
    rows, cols = shape
    mask = np.zeros(shape, dtype=bool)
    minr, maxr = int(max(0, r.min())), min(rows - 1, int(math.ceil(r.max())))
    minc, maxc = int(max(0, c.min())), min(cols - 1, int(math.ceil(c.max())))
    if maxr < minr or maxc < minc:
        return mask
    y0, y1, x0, x1 = r, np.roll(r, 1), c, np.roll(c, 1)      # edge (i - 1, i)
    xs = np.arange(minc, maxc + 1, dtype=float)
    unsure: List[Tuple[int, np.ndarray]] = []
    for row in range(minr, maxr + 1):
        y = float(row)
        right, left = (y0 > y) != (y1 > y), (y0 < y) != (y1 < y)
        near = np.zeros(len(xs), dtype=bool)
        at_vertex = np.abs(r - y) < 1e-6
        for vx in c[at_vertex]:
            near[slice(*np.searchsorted(xs, [vx - 1e-6, vx + 1e-6]))] = True
        either = right | left
        if either.any():
            a0, a1, b0, b1 = y0[either], y1[either], x0[either], x1[either]
            cross = b0 + (y - a0) * (b1 - b0) / (a1 - a0)
            tol = 1e-6 + 1e-9 * (np.abs(b0) + np.abs(b1)) * \
                (1.0 + 1.0 / np.maximum(np.abs(a1 - a0), 1e-300))
            rx, lx = np.sort(cross[right[either]]), np.sort(cross[left[either]])
            n_right = len(rx) - np.searchsorted(rx, xs, side="right")
            n_left = np.searchsorted(lx, xs, side="left")
            mask[row, minc:maxc + 1] = ((n_right & 1) == 1) | ((n_left & 1) == 1)
            for lo, hi in zip(np.searchsorted(xs, cross - tol), np.searchsorted(xs, cross + tol)):
                near[lo:hi] = True
        if near.any():
            unsure.append((row, xs[near]))
    if unsure:
        ur = np.concatenate([np.full(len(x), float(row)) for row, x in unsure])
        uc = np.concatenate([x for _, x in unsure])
        mask[ur.astype(np.intp), uc.astype(np.intp)] = points_in_poly(
            np.column_stack([uc, ur]), np.column_stack([c, r]))
    return mask


def _is_convex(poly) -> bool:
    return isinstance(poly, Polygon) and not poly.interiors and \
        poly.convex_hull.area - poly.area <= 1e-9 * max(poly.area, 1.0)


def _grid_lengths(free, pts: Sequence[Point2], resolution: float,
                  clearance: float, todo: Optional[np.ndarray] = None) -> np.ndarray:
    """Grid geodesics on a raster of the free space (MCP_Geometric, 8-connected)."""
    from skimage.graph import MCP_Geometric
    from scipy.ndimage import distance_transform_edt

    k = len(pts)
    minx, miny, maxx, maxy = free.bounds
    pad = 2 * resolution
    ox, oy = minx - pad, miny - pad
    cols = int(math.ceil((maxx - minx + 2 * pad) / resolution)) + 1
    rows = int(math.ceil((maxy - miny + 2 * pad) / resolution)) + 1
    mask = np.zeros((rows, cols), dtype=bool)
    for comp in _components(free):
        ex = np.asarray(comp.exterior.coords)
        mask |= polygon_mask((ex[:, 1] - oy) / resolution, (ex[:, 0] - ox) / resolution,
                             mask.shape)
        for hole in comp.interiors:
            h = np.asarray(hole.coords)
            mask &= ~polygon_mask((h[:, 1] - oy) / resolution, (h[:, 0] - ox) / resolution,
                                  mask.shape)
    out = np.full((k, k), np.inf)
    if not mask.any():
        return out
    _, (ir, ic) = distance_transform_edt(~mask, return_indices=True)
    cells = []
    legs = np.zeros(k)
    for i, (x, y) in enumerate(pts):
        r = min(max(int(round((y - oy) / resolution)), 0), rows - 1)
        c = min(max(int(round((x - ox) / resolution)), 0), cols - 1)
        r2, c2 = int(ir[r, c]), int(ic[r, c])
        cells.append((r2, c2))
        legs[i] = math.hypot(ox + c2 * resolution - x, oy + r2 * resolution - y)
    costs = np.where(mask, 1.0, np.inf)
    mcp = MCP_Geometric(costs, fully_connected=True)
    for i in range(k - 1):          # symmetric: each source searches until its later points
        later = [j for j in range(i + 1, k) if todo is None or todo[i, j]]
        if not later:
            continue                # (a finer clearance: only the pairs still unreached)
        cum, _ = mcp.find_costs([cells[i]], [cells[j] for j in later], find_all_ends=True)
        for j in later:
            v = cum[cells[j]] * resolution
            if np.isfinite(v):
                out[i, j] = out[j, i] = v + legs[i] + legs[j]
    np.fill_diagonal(out, 0.0)
    return out


__all__ = ["ROBOT_CLEARANCE", "DijConfig", "PairResult", "PointSolver", "in_area_distances",
           "point_distances"]
