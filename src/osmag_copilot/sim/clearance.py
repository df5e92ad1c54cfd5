"""Distance to the nearest solid cell, capped, computed tile by tile.

scipy's exact EDT needs several times the grid's size in temporaries; on a 10-million-cell
floor that alone passes the simulator's memory budget. Distances up to ``cap`` only need
``cap`` of context around a tile, so tiles with that overlap give the same values.
"""
from __future__ import annotations

import math
from typing import Optional, Tuple

import numpy as np
from scipy.ndimage import distance_transform_edt


def clearance(solid: np.ndarray, resolution: float, cap: float, tile: int = 1024,
              need: Optional[np.ndarray] = None) -> np.ndarray:
    """float32 metres to the nearest True cell of ``solid``, clipped at ``cap``.

    Where no solid cell lies within ``cap`` the value is ``cap``. An all-free grid
    gives ``cap`` everywhere. With ``need`` (a mask of the grid's shape), only the cells
    it marks are computed (exactly as without it, each tile cropped to its needed cells);
    the others hold ``cap``.
    """
    rows, cols = solid.shape
    out = np.empty(solid.shape, dtype=np.float32)
    pad = int(math.ceil(cap / resolution)) + 1
    for t0 in range(0, rows, tile):
        for u0 in range(0, cols, tile):
            r0, c0, r1, c1 = t0, u0, min(t0 + tile, rows), min(u0 + tile, cols)
            out[r0:r1, c0:c1] = cap
            if need is not None:
                box = _needed(need[r0:r1, c0:c1])
                if box is None:
                    continue
                r0, r1, c0, c1 = t0 + box[0], t0 + box[1], u0 + box[2], u0 + box[3]
            R0, C0 = max(r0 - pad, 0), max(c0 - pad, 0)
            R1, C1 = min(r1 + pad, rows), min(c1 + pad, cols)
            block = solid[R0:R1, C0:C1]
            if not block.any():
                continue
            d = distance_transform_edt(~block).astype(np.float32)
            d *= resolution
            out[r0:r1, c0:c1] = np.minimum(d[r0 - R0:r1 - R0, c0 - C0:c1 - C0], cap)
    return out


def _needed(mask: np.ndarray) -> Optional[Tuple[int, int, int, int]]:
    """Row and column bounds (end exclusive) of a mask's True cells, or None."""
    rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if rows.size == 0:
        return None
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
