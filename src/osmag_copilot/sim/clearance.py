"""Distance to the nearest solid cell, capped, computed tile by tile.

scipy's exact EDT needs several times the grid's size in temporaries; on a 10-million-cell
floor that alone passes the simulator's memory budget. Distances up to ``cap`` only need
``cap`` of context around a tile, so tiles with that overlap give the same values.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np
from scipy.ndimage import distance_transform_edt


def clearance(solid: np.ndarray, resolution: float, cap: float, tile: int = 1024
              ) -> np.ndarray:
    """float32 metres to the nearest True cell of ``solid``, clipped at ``cap``.

    Where no solid cell lies within ``cap`` the value is ``cap``. An all-free grid
    gives ``cap`` everywhere.
    """
    rows, cols = solid.shape
    out = np.empty(solid.shape, dtype=np.float32)
    pad = int(math.ceil(cap / resolution)) + 1
    for r0 in range(0, rows, tile):
        for c0 in range(0, cols, tile):
            r1, c1 = min(r0 + tile, rows), min(c0 + tile, cols)
            R0, C0 = max(r0 - pad, 0), max(c0 - pad, 0)
            R1, C1 = min(r1 + pad, rows), min(c1 + pad, cols)
            block = solid[R0:R1, C0:C1]
            if not block.any():
                out[r0:r1, c0:c1] = cap
                continue
            d = distance_transform_edt(~block).astype(np.float32)
            d *= resolution
            out[r0:r1, c0:c1] = np.minimum(d[r0 - R0:r1 - R0, c0 - C0:c1 - C0], cap)
    return out


STAMP_MAX = 400        # up to this many solid cells, distances are stamped, not transformed
_KERNELS: dict = {}


def sparse_clearance(solid: np.ndarray, resolution: float, cap: float
                     ) -> Tuple[np.ndarray, Optional[Tuple[slice, slice]]]:
    """``clearance(solid, resolution, cap)`` for a mask with few solid cells, and the box
    outside which every value is ``cap`` (None: anywhere).

    Each solid cell stamps a disc of its cell-centre distances, computed as the EDT
    computes them (the root of the squared cell offsets, in float32 metres), and the
    minimum is kept: the same values to the bit, without transforming the whole grid.
    """
    rr, cc = np.nonzero(solid)
    if rr.size == 0 or rr.size > STAMP_MAX:
        return clearance(solid, resolution, cap), None
    kernel = _kernel(resolution, cap)
    k = kernel.shape[0] // 2
    rows, cols = solid.shape
    out = np.full(solid.shape, cap, dtype=np.float32)
    for r, c in zip(rr.tolist(), cc.tolist()):
        r0, r1, c0, c1 = max(r - k, 0), min(r + k + 1, rows), max(c - k, 0), min(c + k + 1, cols)
        view = out[r0:r1, c0:c1]
        np.minimum(view, kernel[r0 - r + k:r1 - r + k, c0 - c + k:c1 - c + k], out=view)
    box = (slice(max(int(rr.min()) - k, 0), min(int(rr.max()) + k + 1, rows)),
           slice(max(int(cc.min()) - k, 0), min(int(cc.max()) + k + 1, cols)))
    return out, box


def _kernel(resolution: float, cap: float) -> np.ndarray:
    """Capped float32 distances (m) from a centre cell to its neighbours within ``cap``."""
    key = (resolution, cap)
    if key not in _KERNELS:
        k = int(math.ceil(cap / resolution)) + 1
        off = np.arange(-k, k + 1, dtype=np.float64)
        d = np.sqrt(off[:, None] ** 2 + off[None, :] ** 2).astype(np.float32)
        d *= resolution
        _KERNELS[key] = np.minimum(d, cap)
    return _KERNELS[key]


@dataclass
class _Previous:
    lethal: np.ndarray
    valid: np.ndarray
    dist: np.ndarray


class DistanceMemory:
    """Capped distances of successive static maps of one frame (a floor's grid), each
    computed where its mask ``need`` says, re-using the previous map's values in every
    tile where no solid cell changed within ``cap`` and all needed cells were known.

    A restricted map differs from the one before it (the last replan) by a few areas,
    so most tiles are copied. At every needed cell the value equals
    ``clearance(solid, ...)``; elsewhere it is ``cap``.
    """

    def __init__(self, resolution: float, cap: float, tile: int) -> None:
        self.resolution, self.cap, self.tile = resolution, cap, tile
        self.pad = int(math.ceil(cap / resolution)) + 1
        self.prev: Optional[_Previous] = None
        self.reused = self.computed = 0             # tiles, for benchmarks and tests

    def distances(self, solid: np.ndarray, need: np.ndarray) -> np.ndarray:
        prev = self.prev if self.prev is not None and \
            self.prev.lethal.shape == solid.shape else None
        changed = solid ^ prev.lethal if prev is not None else None
        rows, cols = solid.shape
        out = np.full(solid.shape, self.cap, dtype=np.float32)
        for t0 in range(0, rows, self.tile):
            for u0 in range(0, cols, self.tile):
                box = _needed(need[t0:t0 + self.tile, u0:u0 + self.tile])
                if box is None:
                    continue
                win = (slice(t0 + box[0], t0 + box[1]), slice(u0 + box[2], u0 + box[3]))
                if prev is not None and self._reusable(prev, changed, need, win):
                    out[win] = prev.dist[win]
                    self.reused += 1
                    continue
                self.computed += 1
                out[win] = clearance(solid[self._padded(win, solid.shape)], self.resolution,
                                     self.cap, tile=1 << 30)[self._inner(win)]
        self.prev = _Previous(solid, need, out)
        return out

    def _padded(self, win: Tuple[slice, slice], shape: Tuple[int, ...]) -> Tuple[slice, slice]:
        p = self.pad
        return (slice(max(win[0].start - p, 0), min(win[0].stop + p, shape[0])),
                slice(max(win[1].start - p, 0), min(win[1].stop + p, shape[1])))

    def _inner(self, win: Tuple[slice, slice]) -> Tuple[slice, slice]:
        r, c = win[0].start - max(win[0].start - self.pad, 0), \
            win[1].start - max(win[1].start - self.pad, 0)
        return (slice(r, r + win[0].stop - win[0].start),
                slice(c, c + win[1].stop - win[1].start))

    def _reusable(self, prev: _Previous, changed: np.ndarray, need: np.ndarray,
                  win: Tuple[slice, slice]) -> bool:
        if changed[self._padded(win, changed.shape)].any():
            return False
        return bool((prev.valid[win] | ~need[win]).all())


def _needed(mask: np.ndarray) -> Optional[Tuple[int, int, int, int]]:
    """Row and column bounds (end exclusive) of a mask's True cells, or None."""
    rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if rows.size == 0:
        return None
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
