"""Local controller: follow the global plan, avoiding what the costmap shows (DWA-like).

Samples (v, w) pairs reachable within the acceleration limits, rolls each out for
``sim_time`` and scores the end against a look-ahead point on the plan, the distance to
the plan and the costs crossed; trajectories that touch a lethal or inscribed cell are
dropped. Large heading errors are first turned away on the spot.

With numba (``sim/jit.py``) the costs crossed and the distances to the plan are found in
compiled loops; the sines, cosines and ``hypot`` that make the scores stay numpy's, so the
command is the same to the bit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from .costmap import INSCRIBED, LETHAL, NO_INFORMATION, Costmap
from .jit import compiled
from .robot import wrap

NEAR_TIE = 1e-9     # relative margin on squared distances: far beyond hypot's rounding


def linspace(lo: float, hi: float, n: int) -> np.ndarray:
    """``np.linspace(lo, hi, n)`` for floats, by numpy's own steps (the same values to
    the bit) without its per-call checks, which cost more than the samples."""
    y = np.arange(float(n))
    if n < 2:
        return y * (hi - lo) + lo
    delta = hi - lo
    step = delta / (n - 1)
    if step == 0:
        y /= n - 1
        y *= delta
    else:
        y *= step
    y += lo
    y[-1] = hi
    return y


@dataclass(frozen=True)
class ControllerParams:
    """Parameters under their base_local_planner / dwa_local_planner names."""

    max_vel_x: float = 0.8
    min_vel_x: float = 0.0
    max_vel_theta: float = 1.5
    acc_lim_x: float = 1.0
    acc_lim_theta: float = 2.5
    sim_time: float = 1.5
    sim_granularity: float = 0.1
    vx_samples: int = 6
    vtheta_samples: int = 15
    path_distance_bias: float = 1.0
    goal_distance_bias: float = 1.5
    occdist_scale: float = 0.4
    lookahead: float = 1.0
    rotate_threshold: float = 1.0
    xy_goal_tolerance: float = 0.2
    yaw_goal_tolerance: float = 0.3


@dataclass(frozen=True)
class Command:
    """A velocity command; ``ok`` False when no admissible trajectory existed."""

    v: float
    w: float
    ok: bool = True
    reached: bool = False


class LocalController:
    """Tracks one global plan; :meth:`compute` is called at controller_frequency."""

    def __init__(self, params: ControllerParams) -> None:
        self.p = params
        self.path = np.zeros((0, 2))
        self.goal_yaw: Optional[float] = None
        self._index = 0
        steps = int(round(params.sim_time / params.sim_granularity))
        self._times = np.arange(1, steps + 1) * params.sim_granularity

    def set_plan(self, path: np.ndarray, goal_yaw: Optional[float]) -> None:
        self.path, self.goal_yaw, self._index = np.asarray(path, dtype=float), goal_yaw, 0

    def progress_index(self, x: float, y: float) -> int:
        """Index of the plan point nearest the robot, searched forward from the last one."""
        window = self.path[self._index:self._index + 80]
        if len(window):
            d = np.hypot(window[:, 0] - x, window[:, 1] - y)
            self._index += int(np.argmin(d))
        return self._index

    def _target(self, x: float, y: float) -> np.ndarray:
        i = self.progress_index(x, y)
        for j in range(i, len(self.path), 64):         # the first point beyond lookahead
            rest = self.path[j:j + 64]
            ahead = np.flatnonzero(np.hypot(rest[:, 0] - x, rest[:, 1] - y) >=
                                   self.p.lookahead)
            if ahead.size:
                return rest[ahead[0]]
        return self.path[-1]

    def compute(self, x: float, y: float, yaw: float, v: float, w: float,
                costmap: Costmap, dt: float) -> Command:
        """The next velocity command towards the plan's end."""
        p = self.p
        if len(self.path) == 0:
            return Command(0.0, 0.0, ok=False)
        gx, gy = self.path[-1]
        if math.hypot(gx - x, gy - y) <= p.xy_goal_tolerance:
            if self.goal_yaw is None:
                return Command(0.0, 0.0, reached=True)
            err = wrap(self.goal_yaw - yaw)
            if abs(err) <= p.yaw_goal_tolerance:
                return Command(0.0, 0.0, reached=True)
            return Command(0.0, self._turn(err, w, dt))
        tx, ty = self._target(x, y)
        err = wrap(math.atan2(ty - y, tx - x) - yaw)
        if abs(err) > p.rotate_threshold:
            return Command(0.0, self._turn(err, w, dt))
        # Never faster than can stop at the goal: the robot halts there, not beyond.
        v_stop = math.sqrt(2.0 * p.acc_lim_x * math.hypot(gx - x, gy - y))
        return self._sample(x, y, yaw, v, w, costmap, dt, (tx, ty), v_stop)

    def _escape(self, x: float, y: float, yaw: float, costmap: Costmap) -> Command:
        """Boxed in going forward: back off slowly if the way behind is clear."""
        back = np.arange(1, 6) * 0.05
        bx, by = x - back * math.cos(yaw), y - back * math.sin(yaw)
        if (costmap.cost_at(bx, by) < LETHAL).all():
            return Command(-0.1, 0.0)
        return Command(0.0, 0.0, ok=False)

    def _turn(self, err: float, w: float, dt: float) -> float:
        p = self.p
        target = max(-p.max_vel_theta, min(p.max_vel_theta, 2.0 * err))
        return w + max(-p.acc_lim_theta * dt, min(p.acc_lim_theta * dt, target - w))

    def _sample(self, x: float, y: float, yaw: float, v: float, w: float,
                costmap: Costmap, dt: float, target, v_stop: float) -> Command:
        p = self.p
        window = max(dt, 0.1)
        hi = min(p.max_vel_x, v + p.acc_lim_x * window, v_stop)
        lo = min(max(p.min_vel_x, v - p.acc_lim_x * window), hi)
        vs = linspace(lo, hi, p.vx_samples)
        ws = linspace(max(-p.max_vel_theta, w - p.acc_lim_theta * window),
                      min(p.max_vel_theta, w + p.acc_lim_theta * window), p.vtheta_samples)
        V, W = np.tile(vs, ws.size), np.repeat(ws, vs.size)      # every (v, w) pair
        px, py = self._rollout(x, y, yaw, V, W)
        here = costmap.point_cost(x, y)
        limit = LETHAL if here >= INSCRIBED else INSCRIBED
        worst = _worst_costs(costmap, px, py, limit)
        valid = worst < limit
        if not valid.any():
            return self._escape(x, y, yaw, costmap)
        ex, ey = px[valid, -1], py[valid, -1]
        dgoal = np.hypot(ex - target[0], ey - target[1])
        occ = worst[valid].astype(float) / 252.0
        score = p.path_distance_bias * self._path_distance(x, y, ex, ey) + \
            p.goal_distance_bias * dgoal + p.occdist_scale * occ
        best = int(np.flatnonzero(valid)[np.argmin(score)])
        return Command(float(V[best]), float(W[best]))

    def _rollout(self, x: float, y: float, yaw: float, V: np.ndarray, W: np.ndarray
                 ) -> Tuple[np.ndarray, np.ndarray]:
        """Positions along each (v, w) arc at every ``sim_granularity`` step."""
        t = self._times
        straight = np.abs(W) < 1e-6
        some_straight = bool(straight.any())
        if some_straight:
            W = np.where(straight, 1.0, W)
        th = yaw + W[:, None] * t[None, :]
        r = V[:, None] / W[:, None]
        px = x + r * (np.sin(th) - math.sin(yaw))
        py = y - r * (np.cos(th) - math.cos(yaw))
        if some_straight:                  # straight arcs: v t along the heading
            Vt = V[straight, None] * t
            px[straight] = x + Vt * math.cos(yaw)
            py[straight] = y + Vt * math.sin(yaw)
        return px, py

    def _path_distance(self, x: float, y: float, ex: np.ndarray, ey: np.ndarray
                       ) -> np.ndarray:
        """Each end point's distance to the plan's next 200 points. Points farther from
        the robot than any end point's reach plus its distance to the nearest plan point
        cannot be the nearest (triangle inequality): they are left out, the minimum is
        the same to the bit."""
        seg = self.path[self._index:self._index + 200]
        if _NEAR_CANDIDATES is not None:
            dx, dy, starts = _NEAR_CANDIDATES(x, y, ex, ey, seg)
            return np.minimum.reduceat(np.hypot(dx, dy), starts)
        reach = float(np.hypot(ex - x, ey - y).max())
        bound = float(np.hypot(ex - seg[0, 0], ey - seg[0, 1]).max())
        near = np.hypot(seg[:, 0] - x, seg[:, 1] - y) <= reach + bound + 1e-6
        seg = seg[near]
        return np.min(np.hypot(ex[:, None] - seg[None, :, 0], ey[:, None] - seg[None, :, 1]),
                      axis=1)


def _worst_costs(costmap: Costmap, px: np.ndarray, py: np.ndarray, limit: int) -> np.ndarray:
    """Per trajectory (row), the highest cost its points cross (``NO_INFORMATION`` off the
    grid); exact where below ``limit``, at least ``limit`` where the row is inadmissible."""
    if _WORST_COSTS is not None:
        out = np.empty(px.shape[0], dtype=np.int64)
        _WORST_COSTS(px, py, costmap.costs, costmap.origin[0], costmap.origin[1],
                     costmap.resolution, limit, out)
        return out
    return costmap.cost_at(px.ravel(), py.ravel()).reshape(px.shape).max(axis=1)


def worst_costs(px: np.ndarray, py: np.ndarray, costs: np.ndarray, ox: float, oy: float,
                res: float, limit: int, out: np.ndarray) -> None:
    """``_worst_costs``'s loop (compiled by numba): the cells as ``Costmap.cells`` finds
    them; a row's scan stops once it reaches ``limit``."""
    rows, cols = costs.shape
    for i in range(px.shape[0]):
        worst = 0
        for j in range(px.shape[1]):
            r = math.floor((py[i, j] - oy) / res)
            c = math.floor((px[i, j] - ox) / res)
            v = NO_INFORMATION
            if 0 <= r < rows and 0 <= c < cols:
                v = int(costs[r, c])
            if v > worst:
                worst = v
                if worst >= limit:
                    break
        out[i] = worst


def near_candidates(x: float, y: float, ex: np.ndarray, ey: np.ndarray, seg: np.ndarray
                    ) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each end point, the offsets (dx, dy) to the plan points that may be its nearest,
    grouped by end point (``starts``). A point is kept when its squared distance is within
    ``NEAR_TIE`` of the least: squared distances carry a few ulps of error, ``hypot`` one,
    so a point left out has a larger ``hypot`` than the one kept. Plan points farther than
    reach + bound from the robot are skipped first (the triangle inequality, as in
    ``_path_distance``). Compiled by numba; the caller takes ``hypot`` and the minima."""
    n, m = ex.shape[0], seg.shape[0]
    reach = bound = 0.0
    for i in range(n):
        reach = max(reach, math.sqrt((ex[i] - x) ** 2 + (ey[i] - y) ** 2))
        bound = max(bound, math.sqrt((ex[i] - seg[0, 0]) ** 2 + (ey[i] - seg[0, 1]) ** 2))
    lim = reach + bound + 1e-6
    near = np.empty(m, dtype=np.intp)
    k = 0
    for j in range(m):
        if math.sqrt((seg[j, 0] - x) ** 2 + (seg[j, 1] - y) ** 2) <= lim:
            near[k] = j
            k += 1
    sq = np.empty(k)
    dx_out, dy_out = np.empty(n * k), np.empty(n * k)
    starts = np.empty(n, dtype=np.intp)
    count = 0
    for i in range(n):
        best = np.inf
        for q in range(k):
            dx, dy = ex[i] - seg[near[q], 0], ey[i] - seg[near[q], 1]
            sq[q] = dx * dx + dy * dy
            best = min(best, sq[q])
        cut = best * (1.0 + NEAR_TIE)
        starts[i] = count
        for q in range(k):
            if sq[q] <= cut:
                dx_out[count] = ex[i] - seg[near[q], 0]
                dy_out[count] = ey[i] - seg[near[q], 1]
                count += 1
    return dx_out[:count], dy_out[:count], starts


_WORST_COSTS = compiled(worst_costs)
_NEAR_CANDIDATES = compiled(near_candidates)
