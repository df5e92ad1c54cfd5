"""Global planner on a costmap: compiled geodesic grid search (skimage.graph.MCP_Geometric).

Coarse to fine, exact in what it admits: the coarse grid keeps the cheapest cell of each
block, so it is a relaxation (no coarse path means no path at all); the fine path is then
searched segment by segment inside a band around the coarse one, and the whole fine grid
is searched only if a band is too tight.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable, List, Optional, Tuple

import numpy as np
from scipy.ndimage import binary_dilation
from skimage.graph import MCP_Geometric

from .costmap import Costmap, update_block_min

Cell = Tuple[int, int]
Window = Tuple[slice, slice]


@dataclass(frozen=True)
class PlannerParams:
    """Parameters; names follow navfn / global_planner where they exist."""

    cost_factor: float = 3.0
    default_tolerance: float = 0.0
    coarse_factor: int = 4
    segment_cells: int = 20
    allow_unknown: bool = False


@dataclass(frozen=True)
class PlanOutcome:
    """A global plan: (N, 2) map-frame points from start to goal, or why there is none."""

    ok: bool
    path: np.ndarray
    reason: str = ""
    length_m: float = 0.0
    ms: float = 0.0


def traversal_costs(costmap: Costmap, start: Cell, radius_cells: int,
                    p: PlannerParams) -> Tuple[np.ndarray, Callable[[], None], Window]:
    """Per-cell cost for the search: inf where the robot cannot stand, a function that
    undoes the footprint patch (the array is the costmap's, kept between plans), and the
    patched window.

    Cells under the robot's own footprint are admitted, as navfn clears the robot cell,
    so a robot pressed against an obstacle can still plan away from it.
    """
    cost = costmap.traversal(p.cost_factor, p.allow_unknown)
    r0, c0 = start
    n = radius_cells
    sl = (slice(max(r0 - n, 0), r0 + n + 1), slice(max(c0 - n, 0), c0 + n + 1))
    saved = cost[sl].copy()
    sub = cost[sl]
    sub[~np.isfinite(sub)] = 1.0 + p.cost_factor

    def restore() -> None:
        cost[sl] = saved
    return cost, restore, sl


def _search(cost: np.ndarray, start: Cell, goal: Cell) -> Optional[List[Cell]]:
    if not (np.isfinite(cost[start]) and np.isfinite(cost[goal])):
        return None
    # MCP works on Fortran-order flat indices: handing it that layout halves its set-up
    # (the same search, the same path).
    mcp = MCP_Geometric(np.asfortranarray(cost), fully_connected=True)
    acc, _ = mcp.find_costs([start], [goal])
    if not np.isfinite(acc[goal]):
        return None
    return [(int(x[0]), int(x[1])) for x in mcp.traceback(goal)]


def _coarse(costmap: Costmap, cost: np.ndarray, k: int, patched: Window) -> np.ndarray:
    """The coarse grid: the costmap's kept block minima, those under the footprint patch
    recomputed from the patched costs (the same values as a fresh block minimum)."""
    blocks = costmap.block_minimum(k).copy()
    update_block_min(blocks, cost, k, patched)
    return blocks


def _best_in_block(cost: np.ndarray, block: Cell, k: int) -> Cell:
    r0, c0 = block[0] * k, block[1] * k
    sub = cost[r0:r0 + k, c0:c0 + k]
    i = int(np.argmin(sub))
    return (r0 + i // sub.shape[1], c0 + i % sub.shape[1])


def _refine(cost: np.ndarray, coarse_path: List[Cell], start: Cell, goal: Cell,
            p: PlannerParams) -> Optional[List[Cell]]:
    k, seg = p.coarse_factor, max(2, p.segment_cells)
    marks = list(range(0, len(coarse_path), seg))
    if len(marks) == 1 or marks[-1] != len(coarse_path) - 1:
        marks.append(len(coarse_path) - 1)          # start and goal in one block: [0, 0]
    points = [start] + [_best_in_block(cost, coarse_path[i], k) for i in marks[1:-1]] + [goal]
    out: List[Cell] = []
    for i in range(len(points) - 1):
        blocks = np.array(coarse_path[marks[i]:marks[i + 1] + 1])
        piece = None
        for grow in (1, 3):
            piece = _band_search(cost, blocks, points[i], points[i + 1], k, grow)
            if piece is not None:
                break
        if piece is None:
            return None
        out.extend(piece if not out else piece[1:])
    return out


def _band_search(cost: np.ndarray, blocks: np.ndarray, a: Cell, b: Cell, k: int,
                 grow: int) -> Optional[List[Cell]]:
    lo = np.maximum(blocks.min(axis=0) - grow, 0)
    hi = blocks.max(axis=0) + grow + 1
    band = np.zeros(tuple(hi - lo), dtype=bool)
    band[blocks[:, 0] - lo[0], blocks[:, 1] - lo[1]] = True
    band = binary_dilation(band, iterations=grow)
    fine = np.kron(band, np.ones((k, k), dtype=bool))
    r0, c0 = int(lo[0]) * k, int(lo[1]) * k
    sub = cost[r0:r0 + fine.shape[0], c0:c0 + fine.shape[1]]
    local = np.where(fine[:sub.shape[0], :sub.shape[1]], sub, np.inf)
    la, lb = (a[0] - r0, a[1] - c0), (b[0] - r0, b[1] - c0)
    if not (0 <= la[0] < local.shape[0] and 0 <= la[1] < local.shape[1] and
            0 <= lb[0] < local.shape[0] and 0 <= lb[1] < local.shape[1]):
        return None
    found = _search(local, la, lb)
    if found is None:
        return None
    return [(r + r0, c + c0) for r, c in found]


def _nearest_admissible(cost: np.ndarray, cell: Cell, tol_cells: int) -> Optional[Cell]:
    if np.isfinite(cost[cell]):
        return cell
    if tol_cells <= 0:
        return None
    r, c = cell
    sl = (slice(max(r - tol_cells, 0), r + tol_cells + 1),
          slice(max(c - tol_cells, 0), c + tol_cells + 1))
    rr, cc = np.nonzero(np.isfinite(cost[sl]))
    if rr.size == 0:
        return None
    rr, cc = rr + sl[0].start, cc + sl[1].start
    d = np.hypot(rr - r, cc - c)
    i = int(np.argmin(d))
    return (int(rr[i]), int(cc[i])) if d[i] <= tol_cells else None


def make_plan(costmap: Costmap, start_xy: Tuple[float, float], goal_xy: Tuple[float, float],
              radius: float, p: PlannerParams = PlannerParams(),
              coarse: bool = True) -> PlanOutcome:
    """Plan from ``start_xy`` to ``goal_xy`` (``coarse`` False: the plain fine search)."""
    t0 = time.perf_counter()
    rows, cols = costmap.shape
    (sr,), (sc,) = costmap.cells(np.array([start_xy[0]]), np.array([start_xy[1]]))
    (gr,), (gc,) = costmap.cells(np.array([goal_xy[0]]), np.array([goal_xy[1]]))

    def fail(reason: str) -> PlanOutcome:
        return PlanOutcome(False, np.zeros((0, 2)), reason,
                           ms=(time.perf_counter() - t0) * 1e3)

    for name, (r, c) in (("start", (sr, sc)), ("goal", (gr, gc))):
        if not (0 <= r < rows and 0 <= c < cols):
            return fail(f"the {name} is off the map of level {costmap.level}")
    start, goal0 = (int(sr), int(sc)), (int(gr), int(gc))
    if coarse and p.coarse_factor > 1:            # block minima of the unpatched costs
        costmap.traversal(p.cost_factor, p.allow_unknown)
        costmap.block_minimum(p.coarse_factor)
    cost, restore, patched = traversal_costs(costmap, start,
                                             int(math.ceil(radius / costmap.resolution)), p)
    try:
        return _plan_on(cost, costmap, start, goal0, start_xy, goal_xy, p, coarse, fail, t0,
                        patched)
    finally:
        restore()


def _plan_on(cost: np.ndarray, costmap: Costmap, start: Cell, goal0: Cell,
             start_xy: Tuple[float, float], goal_xy: Tuple[float, float], p: PlannerParams,
             coarse: bool, fail: Callable[[str], PlanOutcome], t0: float,
             patched: Window) -> PlanOutcome:
    goal = _nearest_admissible(cost, goal0,
                               int(math.floor(p.default_tolerance / costmap.resolution)))
    if goal is None:
        return fail(f"the goal ({goal_xy[0]:.2f}, {goal_xy[1]:.2f}) lies in an obstacle or "
                    "its inflation (default_tolerance "
                    f"{p.default_tolerance:.2f} m)")
    cells: Optional[List[Cell]] = None
    k = p.coarse_factor
    if coarse and k > 1:
        ccost = _coarse(costmap, cost, k, patched)
        cpath = _search(ccost, (start[0] // k, start[1] // k), (goal[0] // k, goal[1] // k))
        if cpath is None:
            return fail("no path: the goal is not connected to the robot on the costmap")
        cells = _refine(cost, cpath, start, goal, p)
    if cells is None:
        cells = _search(cost, start, goal)
        if cells is None:
            return fail("no path: the goal is not connected to the robot on the costmap")
    rc = np.array(cells)
    path = costmap.to_world(rc[:, 0], rc[:, 1])
    path[0] = start_xy
    if goal == goal0:
        path[-1] = goal_xy
    length = float(np.hypot(*np.diff(path, axis=0).T).sum()) if len(path) > 1 else 0.0
    return PlanOutcome(True, path, "", length, (time.perf_counter() - t0) * 1e3)
