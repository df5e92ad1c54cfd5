"""A costmap_2d-style costmap: static layer, obstacle layer from the scan, inflation.

Costs are uint8 with costmap_2d's meaning: 0 free, 1..252 inflated, 253 inscribed,
254 lethal, 255 unknown. The static layer is inflated once per map; scan updates
re-inflate only a window around the robot, and only when the obstacle layer changed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from collections import OrderedDict
from typing import Callable, Optional, Tuple

import numpy as np

from ..planning.d_ij import ROBOT_CLEARANCE
from ..planning.occupancy_grid import UNKNOWN, OccupancyGrid
from .clearance import DistanceMemory, sparse_clearance

FREE_SPACE, INSCRIBED, LETHAL, NO_INFORMATION = 0, 253, 254, 255

INFLATION_MARGIN = 0.30     # m of decaying cost beyond the robot's radius
STATIC_TILE = 256           # cells: a static map's distances, tile by tile (DistanceMemory)


@dataclass(frozen=True)
class CostmapParams:
    """Parameters under their costmap_2d names."""

    robot_radius: float = ROBOT_CLEARANCE
    inflation_radius: float = ROBOT_CLEARANCE + INFLATION_MARGIN
    cost_scaling_factor: float = 10.0
    obstacle_range: float = 5.5
    raytrace_range: float = 6.0
    clearing: bool = True
    marking: bool = True
    track_unknown_space: bool = True
    update_frequency: float = 5.0
    known_obstacle_margin: float = 0.1


def inflate(lethal: np.ndarray, resolution: float, p: CostmapParams) -> np.ndarray:
    """Inflated cost of every cell of a lethal mask (uint8, no unknown)."""
    if not lethal.any():
        return np.zeros(lethal.shape, dtype=np.uint8)
    dist, box = sparse_clearance(lethal, resolution, p.inflation_radius + resolution)
    if box is None:
        return cost_of(dist, lethal, p)
    cost = np.zeros(lethal.shape, dtype=np.uint8)      # beyond the box: nothing within cap
    cost[box] = cost_of(dist[box], lethal[box], p)
    return cost


def cost_of(dist: np.ndarray, lethal: np.ndarray, p: CostmapParams) -> np.ndarray:
    """costmap_2d's inflation of distances to the nearest lethal cell (metres)."""
    cost = np.zeros(lethal.shape, dtype=np.uint8)
    ring = (dist > p.robot_radius) & (dist <= p.inflation_radius)
    cost[ring] = (252.0 * np.exp(-p.cost_scaling_factor * (dist[ring] - p.robot_radius))
                  ).astype(np.uint8)
    cost[dist <= p.robot_radius] = INSCRIBED
    cost[lethal] = LETHAL
    return cost


StaticLayer = Tuple[np.ndarray, np.ndarray, np.ndarray]
Box = Tuple[int, int, int, int]          # rows r0:r1, cols c0:c1
MEMORY_FRAMES = 4            # floors whose last static distances are kept
_MEMORY: "OrderedDict[tuple, DistanceMemory]" = OrderedDict()
STATIC_CACHE = 6             # static layers kept (a restricted map recurs every replan)
_STATIC: "OrderedDict[Tuple[int, CostmapParams], Tuple[np.ndarray, StaticLayer]]" = \
    OrderedDict()


def _static_layer(grid: OccupancyGrid, p: CostmapParams,
                  inflate_static: Callable[[np.ndarray, np.ndarray], np.ndarray]
                  ) -> StaticLayer:
    """(lethal, unknown, inflated cost) of a static map; kept for a read-only map (the map
    server's restricted grids are), else computed."""
    data = grid.data
    key = (id(data), p)
    hit = _STATIC.get(key)
    if hit is not None and hit[0] is data:
        _STATIC.move_to_end(key)
        return hit[1]
    lethal = data >= 65                           # map_server's occupied_thresh
    unknown = data == UNKNOWN if p.track_unknown_space else np.zeros(data.shape, bool)
    cost = inflate_static(lethal, unknown)
    layer = (lethal, unknown, cost)
    if not data.flags.writeable:
        for a in layer:
            a.setflags(write=False)
        _STATIC[key] = (data, layer)
        while len(_STATIC) > STATIC_CACHE:
            _STATIC.popitem(last=False)
    return layer


def block_min(cost: np.ndarray, k: int) -> np.ndarray:
    """Minimum over k x k blocks; cells past the grid's edge count as inf."""
    rows, cols = cost.shape
    by_rows = np.full((-(-rows // k), cols), np.inf, dtype=cost.dtype)
    for i in range(k):                      # k strided views: no reshape, no padded copy
        part = cost[i::k]
        np.minimum(by_rows[:part.shape[0]], part, out=by_rows[:part.shape[0]])
    out = np.full((by_rows.shape[0], -(-cols // k)), np.inf, dtype=cost.dtype)
    for j in range(k):
        part = by_rows[:, j::k]
        np.minimum(out[:, :part.shape[1]], part, out=out[:, :part.shape[1]])
    return out


def update_block_min(blocks: np.ndarray, cost: np.ndarray, k: int,
                     win: Tuple[slice, slice]) -> None:
    """Recompute, in place, the blocks of ``block_min(cost, k)`` that ``win`` touches."""
    b0, b1 = win[0].start // k, -(-win[0].stop // k)
    d0, d1 = win[1].start // k, -(-win[1].stop // k)
    blocks[b0:b1, d0:d1] = block_min(cost[b0 * k:b1 * k, d0 * k:d1 * k], k)


class Costmap:
    """The costmap of one floor, built on a static map (nav_msgs/OccupancyGrid semantics)."""

    def __init__(self, grid: OccupancyGrid, params: CostmapParams) -> None:
        self.params, self.resolution, self.level = params, grid.resolution, grid.level
        self.origin = grid.origin
        self.shape = grid.data.shape
        self._margin = int(math.ceil(params.inflation_radius / self.resolution)) + 1
        static = _static_layer(grid, params, self._inflate_static)
        self.static_lethal, self.unknown, self.static_cost = static
        # Hits this close to a wall the map shows are that wall, not a new obstacle: the
        # cells within ``near`` steps (4-connected, as binary_dilation's iterations).
        near = int(math.ceil(params.known_obstacle_margin / grid.resolution))
        self._near = np.array([(dr, dc) for dr in range(-near, near + 1)
                               for dc in range(-near, near + 1) if abs(dr) + abs(dc) <= near],
                              dtype=np.intp).reshape(-1, 2)
        self.obstacles = np.zeros(self.shape, dtype=bool)
        self._obox: Optional[Box] = None             # holds every obstacle cell (or more)
        self.costs = self.static_cost.copy()
        self._trav: Optional[np.ndarray] = None      # search costs (global planner), kept
        self._trav_key: Tuple[float, bool] = (0.0, False)
        self._blocks: Optional[np.ndarray] = None    # per-block minimum of _trav
        self._block_k = 0

    def known(self, r: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Whether cells (in the grid) lie within ``known_obstacle_margin`` of a wall of
        the static map: the map's lethal cells dilated, looked up only where asked."""
        rr = r[None, :] + self._near[:, 0:1]
        cc = c[None, :] + self._near[:, 1:2]
        ok = (rr >= 0) & (rr < self.shape[0]) & (cc >= 0) & (cc < self.shape[1])
        np.clip(rr, 0, self.shape[0] - 1, out=rr)
        np.clip(cc, 0, self.shape[1] - 1, out=cc)
        return (self.static_lethal[rr, cc] & ok).any(axis=0)

    def block_minimum(self, k: int) -> np.ndarray:
        """The minimum of ``traversal`` over k x k blocks (the global planner's coarse
        grid; cells past the edge count as inf), kept and updated where costs change.
        Call it with the traversal costs as the costmap holds them (not patched)."""
        if self._trav is None:
            raise ValueError("block_minimum before traversal")
        if self._blocks is None or self._block_k != k:
            self._block_k = k
            self._blocks = block_min(self._trav, k)
        return self._blocks

    def traversal(self, cost_factor: float, allow_unknown: bool) -> np.ndarray:
        """Per-cell search cost ``1 + cost_factor * cost / 252``, ``inf`` where the
        robot cannot stand; updated where the costs change (read-only for callers)."""
        key = (cost_factor, allow_unknown)
        if self._trav is None or self._trav_key != key:
            self._trav_key = key
            self._trav = self._traversal_of(self.costs)
            self._blocks = None
        return self._trav

    def _traversal_of(self, c: np.ndarray) -> np.ndarray:
        cost_factor, allow_unknown = self._trav_key
        cost = 1.0 + cost_factor * (c.astype(np.float32) / 252.0)
        blocked = c >= INSCRIBED
        if allow_unknown:
            blocked &= c != 255
        cost[blocked] = np.inf
        return cost

    def _costs_changed(self, win: Optional[Tuple[slice, slice]] = None) -> None:
        if self._trav is not None:
            if win is None:
                self._trav = self._traversal_of(self.costs)
                self._blocks = None
            else:
                self._trav[win] = self._traversal_of(self.costs[win])
                if self._blocks is not None:
                    update_block_min(self._blocks, self._trav, self._block_k, win)

    def _inflate_static(self, static_lethal: np.ndarray, unknown: np.ndarray) -> np.ndarray:
        cost = np.full(self.shape, LETHAL, dtype=np.uint8)
        open_ = ~static_lethal & ~unknown
        if open_.any():
            rows, cols = np.nonzero(open_.any(axis=1))[0], np.nonzero(open_.any(axis=0))[0]
            m = int(math.ceil(self.params.inflation_radius / self.resolution)) + 2
            win = (slice(max(rows[0] - m, 0), min(rows[-1] + m + 1, self.shape[0])),
                   slice(max(cols[0] - m, 0), min(cols[-1] + m + 1, self.shape[1])))
            dist = self._memory().distances(static_lethal, open_)
            cost[win] = cost_of(dist[win], static_lethal[win], self.params)
        cost[unknown] = NO_INFORMATION
        return cost

    def _memory(self) -> DistanceMemory:
        """The distance memory of this costmap's frame (the last static map on it)."""
        cap = self.params.inflation_radius + self.resolution
        key = (self.shape, self.origin, self.resolution, self.level, cap, STATIC_TILE)
        mem = _MEMORY.get(key)
        if mem is None:
            mem = _MEMORY[key] = DistanceMemory(self.resolution, cap, STATIC_TILE)
            while len(_MEMORY) > MEMORY_FRAMES:
                _MEMORY.popitem(last=False)
        _MEMORY.move_to_end(key)
        return mem

    # --- coordinates --------------------------------------------------------------------
    def cells(self, x: np.ndarray, y: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        return (np.floor((np.asarray(y) - self.origin[1]) / self.resolution).astype(np.intp),
                np.floor((np.asarray(x) - self.origin[0]) / self.resolution).astype(np.intp))

    def cost_at(self, x, y) -> np.ndarray:
        """Cost at points (vectorised); NO_INFORMATION outside the grid."""
        r, c = self.cells(np.atleast_1d(x), np.atleast_1d(y))
        if r.size and r.min() >= 0 and c.min() >= 0 and r.max() < self.shape[0] and \
                c.max() < self.shape[1]:
            return self.costs[r, c]                  # all on the grid (a fresh array)
        ok = (r >= 0) & (r < self.shape[0]) & (c >= 0) & (c < self.shape[1])
        out = np.full(r.shape, NO_INFORMATION, dtype=np.uint8)
        out[ok] = self.costs[r[ok], c[ok]]
        return out

    def point_cost(self, x: float, y: float) -> int:
        """Cost at one point (``cost_at`` without numpy's per-call cost)."""
        r = math.floor((y - self.origin[1]) / self.resolution)
        c = math.floor((x - self.origin[0]) / self.resolution)
        if 0 <= r < self.shape[0] and 0 <= c < self.shape[1]:
            return int(self.costs[r, c])
        return NO_INFORMATION

    def to_world(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Cell centres as an (N, 2) array of x, y."""
        return np.column_stack(((np.asarray(cols) + 0.5) * self.resolution + self.origin[0],
                                (np.asarray(rows) + 0.5) * self.resolution + self.origin[1]))

    # --- obstacle layer ---------------------------------------------------------------
    def _window(self, x: float, y: float, reach: float) -> Tuple[slice, slice]:
        r, c = self.cells(np.array([x]), np.array([y]))
        n = int(math.ceil(reach / self.resolution)) + self._margin
        return (slice(max(int(r[0]) - n, 0), min(int(r[0]) + n + 1, self.shape[0])),
                slice(max(int(c[0]) - n, 0), min(int(c[0]) + n + 1, self.shape[1])))

    def update(self, x: float, y: float, yaw: float, angles: np.ndarray,
               ranges: np.ndarray) -> bool:
        """Mark scan hits, clear along the beams; returns True when the layer changed."""
        p = self.params
        world_angles = angles + yaw
        changed = False
        win = self._window(x, y, p.raytrace_range)
        beams = self._beams_through(x, y, world_angles, win) if p.clearing else None
        if beams is not None and beams.any():
            reach = np.where(np.isfinite(ranges[beams]), ranges[beams] - self.resolution,
                             p.raytrace_range)
            reach = np.minimum(reach, p.raytrace_range)
            t = np.arange(0.0, p.raytrace_range, 0.5 * self.resolution)
            keep = t[None, :] < reach[:, None]
            px = (x + np.cos(world_angles[beams])[:, None] * t[None, :])[keep]
            py = (y + np.sin(world_angles[beams])[:, None] * t[None, :])[keep]
            r, c = self._in_grid(*self.cells(px, py))
            if self.obstacles[r, c].any():
                self.obstacles[r, c] = False
                changed = True
        if p.marking:
            hit = np.isfinite(ranges) & (ranges <= p.obstacle_range)
            hx = x + np.cos(world_angles[hit]) * ranges[hit]
            hy = y + np.sin(world_angles[hit]) * ranges[hit]
            r, c = self._in_grid(*self.cells(hx, hy))
            new = ~self.known(r, c) & ~self.obstacles[r, c]
            if new.any():
                self.obstacles[r[new], c[new]] = True
                self._grow_box(r[new], c[new])
                changed = True
        if changed:
            self._reinflate(win)
        return changed

    def _beams_through(self, x: float, y: float, world_angles: np.ndarray,
                       win: Tuple[slice, slice]) -> Optional[np.ndarray]:
        """The beams whose clearing samples may fall in an obstacle cell of the window
        (None: no obstacle there). A cell is seen from (x, y) within the half-angle of its
        circumscribed circle; beams outside every such interval (1e-6 rad to spare) sample
        no obstacle, so clearing along the others alone changes the same cells."""
        box = self._obox                         # every obstacle cell lies in it
        if box is None:
            return None
        r0, r1 = max(win[0].start, box[0]), min(win[0].stop, box[1])
        c0, c1 = max(win[1].start, box[2]), min(win[1].stop, box[3])
        if r0 >= r1 or c0 >= c1:
            return None
        rr, cc = np.nonzero(self.obstacles[r0:r1, c0:c1])
        if rr.size == 0:
            return None
        res = self.resolution
        dx = self.origin[0] + (cc + c0 + 0.5) * res - x
        dy = self.origin[1] + (rr + r0 + 0.5) * res - y
        dist = np.hypot(dx, dy)
        half = res * math.sqrt(0.5)
        near = dist - half <= self.params.raytrace_range
        dist, dx, dy = dist[near], dx[near], dy[near]
        if dist.size == 0:
            return np.zeros(world_angles.shape, dtype=bool)
        if dist.min() <= 2.0 * half:                 # a cell at the sensor: every beam
            return np.ones(world_angles.shape, dtype=bool)
        mid = np.arctan2(dy, dx)
        spread = np.arcsin(half / dist) + 1e-6
        beam = np.mod(world_angles + math.pi, 2 * math.pi) - math.pi
        order = np.argsort(beam, kind="stable")
        sorted_beams = beam[order]
        lo = np.mod(mid - spread + math.pi, 2 * math.pi) - math.pi
        hi = lo + 2.0 * spread
        wrap = hi > math.pi                           # the interval runs past +pi
        lo = np.concatenate([lo, np.full(int(wrap.sum()), -math.pi)])
        hi = np.concatenate([np.minimum(hi, math.pi), hi[wrap] - 2 * math.pi])
        i0 = np.searchsorted(sorted_beams, lo, side="left")
        i1 = np.searchsorted(sorted_beams, hi, side="right")
        mark = np.zeros(beam.size + 1, dtype=np.int64)
        np.add.at(mark, i0, 1)
        np.add.at(mark, i1, -1)
        out = np.zeros(beam.size, dtype=bool)
        out[order] = np.cumsum(mark[:-1]) > 0
        return out

    def _grow_box(self, r: np.ndarray, c: np.ndarray) -> None:
        r0, r1, c0, c1 = int(r.min()), int(r.max()) + 1, int(c.min()), int(c.max()) + 1
        b = self._obox
        self._obox = (r0, r1, c0, c1) if b is None else \
            (min(b[0], r0), max(b[1], r1), min(b[2], c0), max(b[3], c1))

    def _in_grid(self, r: np.ndarray, c: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        ok = (r >= 0) & (r < self.shape[0]) & (c >= 0) & (c < self.shape[1])
        return r[ok], c[ok]

    def _reinflate(self, win: Tuple[slice, slice]) -> None:
        m = self._margin
        outer = (slice(max(win[0].start - m, 0), min(win[0].stop + m, self.shape[0])),
                 slice(max(win[1].start - m, 0), min(win[1].stop + m, self.shape[1])))
        obst = inflate(self.obstacles[outer], self.resolution, self.params)
        inner = (slice(win[0].start - outer[0].start, win[0].stop - outer[0].start),
                 slice(win[1].start - outer[1].start, win[1].stop - outer[1].start))
        merged = np.maximum(self.static_cost[win], obst[inner])
        merged[self.static_cost[win] == NO_INFORMATION] = NO_INFORMATION
        self.costs[win] = merged
        self._costs_changed(win)

    def clear_obstacles(self, x: Optional[float] = None, y: Optional[float] = None,
                        keep_within: float = 0.0) -> None:
        """Forget the obstacle layer, all of it or beyond ``keep_within`` m of (x, y)."""
        keep = np.zeros(self.shape, dtype=bool)
        box = self._obox
        if x is not None and y is not None and keep_within > 0.0 and box is not None:
            rr, cc = np.nonzero(self.obstacles[box[0]:box[1], box[2]:box[3]])
            rr, cc = rr + box[0], cc + box[2]
            pts = self.to_world(rr, cc)
            near = np.hypot(pts[:, 0] - x, pts[:, 1] - y) <= keep_within
            keep[rr[near], cc[near]] = True
            if near.any():
                self._set_obstacles(keep, box)
                return
        self._set_obstacles(keep, None)

    def set_obstacles(self, mask: np.ndarray) -> None:
        """Replace the obstacle layer (same shape) and re-inflate where it has cells."""
        rows = np.nonzero(mask.any(axis=1))[0]
        if rows.size == 0:
            self._set_obstacles(mask, None)
            return
        cols = np.nonzero(mask[rows[0]:rows[-1] + 1].any(axis=0))[0]
        self._set_obstacles(mask, (int(rows[0]), int(rows[-1]) + 1, int(cols[0]),
                                   int(cols[-1]) + 1))

    def _set_obstacles(self, mask: np.ndarray, box: Optional[Box]) -> None:
        """``set_obstacles`` knowing a box that holds every cell of ``mask`` (None: none)."""
        self.obstacles = mask.copy()
        self.costs = self.static_cost.copy()
        self._trav = None                            # rebuilt on the next plan
        self._blocks = None
        self._obox = box
        if box is None:
            return
        rr, cc = np.nonzero(self.obstacles[box[0]:box[1], box[2]:box[3]])
        if rr.size:
            rr, cc = rr + box[0], cc + box[2]
            m = self._margin
            self._reinflate((slice(max(rr.min() - m, 0), min(rr.max() + m + 1, self.shape[0])),
                             slice(max(cc.min() - m, 0), min(cc.max() + m + 1, self.shape[1]))))

    @property
    def obstacle_count(self) -> int:
        return int(self.obstacles.sum())


__all__ = ["FREE_SPACE", "INSCRIBED", "LETHAL", "NO_INFORMATION", "Costmap", "CostmapParams",
           "block_min", "inflate", "update_block_min"]
