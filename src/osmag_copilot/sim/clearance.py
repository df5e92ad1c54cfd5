"""Distance to the nearest solid cell, capped, computed tile by tile.

scipy's exact EDT needs several times the grid's size in temporaries; on a 10-million-cell
floor that alone passes the simulator's memory budget. Distances up to ``cap`` only need
``cap`` of context around a tile, so tiles with that overlap give the same values.
"""
from __future__ import annotations

import math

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
