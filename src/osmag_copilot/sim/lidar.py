"""LiDAR ray casting against a true floor, by sphere tracing its clearance map.

Each ray jumps by the clearance at its tip (less a cell, so it never skips a wall; at
least half a cell), all rays at once in numpy, until it stands in a solid cell or passes
``range_max``. The steps are tabulated per floor (``TrueLevel.ray_steps``). The last
few rays (grazing a wall, they take many short steps) are traced one by one in plain
Python, with the same arithmetic: numpy's fixed cost per call would dominate them.
With numba (``sim/jit.py``) every ray is traced one by one in compiled code, the same
steps in the same arithmetic, so the ranges are the same to the bit.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from .jit import compiled
from .world import LidarSpec, TrueLevel

VECTOR_RAYS = 64       # fewer live rays than this are traced one by one
SORT_EVERY = 3         # vector steps between sorting out the rays that are done


def cast(level: TrueLevel, x: float, y: float, yaw: float, spec: LidarSpec,
         rng: Optional[np.random.Generator] = None, compiled: bool = True) -> np.ndarray:
    """Ranges (m) of every beam from (x, y, yaw); ``inf`` where nothing is in range.
    ``compiled`` False traces in numpy even with numba (the same ranges; benchmarks)."""
    angles = spec.angles + yaw
    inv = 1.0 / level.resolution
    rows, cols = level.solid.shape
    fx, fy = (x - level.origin[0]) * inv, (y - level.origin[1]) * inv
    ddx, ddy = np.cos(angles), np.sin(angles)
    limit = spec.range_max * inv
    out = np.full(angles.shape[0], np.inf)
    r0, c0 = int(fy), int(fx)
    if not (0 <= r0 < rows and 0 <= c0 < cols):
        return out
    # The grid's margin (1 m) is unknown, hence solid, and a step never overshoots a
    # solid cell by more than one cell: no ray leaves the grid, no index needs clipping.
    if compiled and _SPHERE_TRACE is not None:
        _SPHERE_TRACE(level.clearance.ravel(), cols, fx, fy, limit, level.resolution,
                      np.float32(inv), ddx, ddy, out)
    else:
        steps = level.ray_steps()                # the step at each cell, 0 where solid
        # Every ray's first step is the sensor cell's (fy + 0 * ddy is fy): taken at once.
        _trace_vector(steps, cols, fx, fy, limit, level.resolution,
                      float(steps[r0 * cols + c0]), ddx, ddy, out)
    out[out < spec.range_min] = spec.range_min
    out[out > spec.range_max] = np.inf
    return add_noise(out, spec, rng)


def _trace_vector(steps: np.ndarray, cols: int, fx: float, fy: float, limit: float,
                  res: float, t0: float, ddx: np.ndarray, ddy: np.ndarray,
                  out: np.ndarray) -> None:
    """All rays at once in numpy while many are live, the rest by ``_trace_each``. A ray
    in a solid cell steps by 0, so it stays where it stopped; rays that stopped or passed
    range_max are only sorted out every few steps."""
    idx = np.arange(ddx.shape[0])
    t = np.full(ddx.shape[0], t0)                   # along each ray, cells
    n = 0
    while idx.size > VECTOR_RAYS:
        cell = (fy + t * ddy).astype(np.intp)
        cell *= cols
        cell += (fx + t * ddx).astype(np.intp)
        d = steps[cell]
        t += d
        n += 1
        if n % SORT_EVERY == 0:
            stopped = d == 0.0
            done = stopped | (t > limit)
            if done.any():
                hit = stopped & (t <= limit)
                out[idx[hit]] = t[hit] * res
                keep = ~done
                idx, t, ddx, ddy = idx[keep], t[keep], ddx[keep], ddy[keep]
    if idx.size:
        _trace_each(steps.data, cols, fx, fy, limit, res, idx, t, ddx, ddy, out)


def sphere_trace(clearance: np.ndarray, cols: int, fx: float, fy: float, limit: float,
                 res: float, inv: np.float32, ddx: np.ndarray, ddy: np.ndarray,
                 out: np.ndarray) -> None:
    """Every ray one by one from the sensor: the steps of the vector loop, hits written
    into ``out`` (compiled by numba; plain Python it is the reference).
    Each step is ``TrueLevel.ray_steps``'s, worked out from the flat float32 clearance in
    the same float32 operations, so no step table is kept beside it."""
    one, half = np.float32(1.0), np.float32(0.5)
    for i in range(ddx.shape[0]):
        t = 0.0
        dx, dy = ddx[i], ddy[i]
        while t <= limit:
            c = clearance[int(fy + t * dy) * cols + int(fx + t * dx)]
            if c <= 0.0:
                out[i] = t * res
                break
            t += max(c * inv - one, half)


_SPHERE_TRACE = compiled(sphere_trace)


def _trace_each(steps: memoryview, cols: int, fx: float, fy: float, limit: float,
                res: float, idx: np.ndarray, t: np.ndarray, ddx: np.ndarray,
                ddy: np.ndarray, out: np.ndarray) -> None:
    """Finish rays one by one: the vector loop's steps in Python floats (the same IEEE
    doubles, ``int`` truncates like ``astype``), hits written into ``out``."""
    for i, ti, dx, dy in zip(idx.tolist(), t.tolist(), ddx.tolist(), ddy.tolist()):
        if ti > limit:
            continue
        while True:
            d = steps[int(fy + ti * dy) * cols + int(fx + ti * dx)]
            if d <= 0.0:
                out[i] = ti * res
                break
            ti += d
            if ti > limit:
                break


def add_noise(ranges: np.ndarray, spec: LidarSpec, rng: Optional[np.random.Generator]
              ) -> np.ndarray:
    """Gaussian range noise on the finite beams, in place (none without ``rng``)."""
    if rng is not None and spec.noise_std > 0:
        finite = np.isfinite(ranges)
        ranges[finite] += rng.normal(0.0, spec.noise_std, int(finite.sum()))
        np.clip(ranges, spec.range_min, spec.range_max, out=ranges, where=finite)
    return ranges


def cast_marching(level: TrueLevel, x: float, y: float, yaw: float,
                  spec: LidarSpec) -> np.ndarray:
    """The baseline: every ray sampled every half cell to ``range_max`` (no noise)."""
    angles = spec.angles + yaw
    res = level.resolution
    t = np.arange(0.0, spec.range_max + 1e-9, 0.5 * res)
    px = x + np.outer(np.cos(angles), t)
    py = y + np.outer(np.sin(angles), t)
    r = np.floor((py - level.origin[1]) / res).astype(np.intp)
    c = np.floor((px - level.origin[0]) / res).astype(np.intp)
    rows, cols = level.solid.shape
    inside = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
    solid = np.ones(r.shape, dtype=bool)
    solid[inside] = level.solid[r[inside], c[inside]]
    first = np.argmax(solid, axis=1)
    out = np.where(solid.any(axis=1), t[first], np.inf)
    out[out < spec.range_min] = spec.range_min
    return out
