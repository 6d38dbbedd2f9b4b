"""The cells inside FOR(P) of flown segments (eq 17, 2.5), compiled by numba.

:func:`segment_cells` is ``forsets._segment_cells``' numpy join on the segments it has not
seen: each segment cut into the pieces of ``forsets._pieces`` (k = ceil(|q - p| / r) pieces,
ends p + (m / k)(q - p)), the cell centres ``(i + 0.5) d`` in each piece's box grown by r + TOL
(``forsets._box_cells``' window), tested with ``forsets._near_pieces``' point-to-piece distance;
the same doubles in the same order, so the same cells (tests/test_forpath.py).
"""

from __future__ import annotations

import math

import numba
import numpy as np

Array = np.ndarray


@numba.njit(cache=True)
def segment_cells(
    ends: Array, r: float, thr: float, tol: float, nx: int, ny: int, dx: float, dy: float
) -> tuple[Array, Array]:
    """CSR (ptr, cells) of the cells whose centres lie within FOR(P) of each segment
    ends[i] = (x0, y0, x1, y1), each segment's cells ascending; thr = (r + tol)^2."""
    ptr = np.zeros(len(ends) + 1, np.int64)
    out = np.empty(256, np.int64)
    stamp = np.full(nx * ny, -1, np.int64)
    hit = np.empty(nx * ny, np.int64)
    m = 0
    for i in range(len(ends)):
        p0x, p0y, q0x, q0y = ends[i, 0], ends[i, 1], ends[i, 2], ends[i, 3]
        vx, vy = q0x - p0x, q0y - p0y
        k = max(1, int(math.ceil(np.sqrt(vx * vx + vy * vy) / r)))
        n_hit = 0
        for piece in range(k):
            ax, ay = p0x + (piece / k) * vx, p0y + (piece / k) * vy
            bx, by = p0x + ((piece + 1) / k) * vx, p0y + ((piece + 1) / k) * vy
            gx, gy = bx - ax, by - ay
            dd = max(gx * gx + gy * gy, 1e-18)
            lo_x, lo_y = min(ax, bx) - r - tol, min(ay, by) - r - tol
            hi_x, hi_y = max(ax, bx) + r + tol, max(ay, by) + r + tol
            ix0 = max(int(math.ceil(lo_x / dx - 0.5)), 0)
            iy0 = max(int(math.ceil(lo_y / dy - 0.5)), 0)
            ix1 = min(int(math.floor(hi_x / dx - 0.5)), nx - 1)
            iy1 = min(int(math.floor(hi_y / dy - 0.5)), ny - 1)
            for iy in range(iy0, iy1 + 1):
                cy = (iy + 0.5) * dy
                for ix in range(ix0, ix1 + 1):
                    c = iy * nx + ix
                    if stamp[c] == i:
                        continue
                    ex, ey = (ix + 0.5) * dx - ax, cy - ay
                    t = min(max((ex * gx + ey * gy) / dd, 0.0), 1.0)
                    ex -= t * gx
                    ey -= t * gy
                    if ex * ex + ey * ey <= thr:
                        stamp[c] = i
                        hit[n_hit] = c
                        n_hit += 1
        if m + n_hit > len(out):
            grown = np.empty(2 * (m + n_hit), np.int64)
            grown[:m] = out[:m]
            out = grown
        out[m : m + n_hit] = np.sort(hit[:n_hit])
        m += n_hit
        ptr[i + 1] = m
    return ptr, out[:m].copy()
