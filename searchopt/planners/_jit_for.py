"""FOR(P) rewards (eq 17) compiled by numba (see :mod:`.forpath`, which calls these).

The particles inside FOR(P) of a segment are those within r_for of one of its pieces, tested
with the point-to-piece distance of ``forsets._near_pieces`` on the pieces of ``forsets._pieces``
(the same doubles in the same order); buckets of side r_for / 2 only choose which pairs get the
test. (A route's reward, from these sets, is ``_jit.route_rewards``: beside the pairwise sum.)
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

Array = np.ndarray


def _compiled(f: Any) -> Any:
    return numba.njit(cache=True)(f)


@_compiled
def segment_particles(
    ends: Array, r: float, thr: float, pos: Array, part_w: Array, offset: int
) -> tuple[Array, Array]:
    """CSR (ptr, ids) of the live particles (part_w > 0; at positions pos, (n, 2)) within FOR(P)
    of each segment ends[i] = (x0, y0, x1, y1), ids ascending (offset + particle index: the
    element ids); thr = (r + TOL)^2."""
    n = 0
    for j in range(len(part_w)):
        n += part_w[j] > 0
    x, y, ids = np.empty(n), np.empty(n), np.empty(n, np.int64)
    n = 0
    for j in range(len(part_w)):
        if part_w[j] > 0:
            x[n], y[n], ids[n] = pos[j, 0], pos[j, 1], offset + j
            n += 1
    ptr = np.zeros(len(ends) + 1, np.int64)
    out = np.empty(max(16, 4 * n), np.int64)
    if n == 0:
        return ptr, out[:0]
    side = max(r / 2, 1e-6)  # r / 2: a piece's window of bins is a closer fit (r: 1.3x the tests)
    ox, oy = x.min() - side, y.min() - side
    nbx = int((x.max() - ox) / side) + 2
    nby = int((y.max() - oy) / side) + 2
    cnt = np.zeros(nbx * nby + 1, np.int64)
    b = np.empty(n, np.int64)
    for j in range(n):
        b[j] = int((y[j] - oy) / side) * nbx + int((x[j] - ox) / side)
        cnt[b[j] + 1] += 1
    for i in range(nbx * nby):
        cnt[i + 1] += cnt[i]
    order = np.empty(n, np.int64)
    fill = cnt[:-1].copy()
    for j in range(n):
        order[fill[b[j]]] = j
        fill[b[j]] += 1
    stamp = np.full(n, -1, np.int64)
    hit = np.empty(n, np.int64)
    m = 0
    for i in range(len(ends)):
        p0x, p0y, q0x, q0y = ends[i, 0], ends[i, 1], ends[i, 2], ends[i, 3]
        vx, vy = q0x - p0x, q0y - p0y
        k = max(1, int(np.ceil(np.sqrt(vx * vx + vy * vy) / r)))
        n_hit = 0
        for piece in range(k):
            ax, ay = p0x + (piece / k) * vx, p0y + (piece / k) * vy
            bx, by = p0x + ((piece + 1) / k) * vx, p0y + ((piece + 1) / k) * vy
            dx, dy = bx - ax, by - ay
            dd = max(dx * dx + dy * dy, 1e-18)
            lo_x = int(max((min(ax, bx) - r - 1e-6 - ox) / side, 0.0))
            hi_x = int(min(max((max(ax, bx) + r + 1e-6 - ox) / side, 0.0), nbx - 1.0))
            lo_y = int(max((min(ay, by) - r - 1e-6 - oy) / side, 0.0))
            hi_y = int(min(max((max(ay, by) + r + 1e-6 - oy) / side, 0.0), nby - 1.0))
            for row in range(lo_y, hi_y + 1):
                for t in range(cnt[row * nbx + lo_x], cnt[row * nbx + hi_x + 1]):
                    j = order[t]
                    if stamp[j] == i:
                        continue
                    ex, ey = x[j] - ax, y[j] - ay
                    s = min(max((ex * dx + ey * dy) / dd, 0.0), 1.0)
                    ex -= s * dx
                    ey -= s * dy
                    if ex * ex + ey * ey <= thr:
                        stamp[j] = i
                        hit[n_hit] = ids[j]
                        n_hit += 1
        if m + n_hit > len(out):
            grown = np.empty(2 * (m + n_hit), np.int64)
            grown[:m] = out[:m]
            out = grown
        if n_hit * 64 < n:
            out[m : m + n_hit] = np.sort(hit[:n_hit])
        else:  # the stamps in point order: ids ascending without a sort (a third of the time)
            w = m
            for j in range(n):
                if stamp[j] == i:
                    out[w] = ids[j]
                    w += 1
        m += n_hit
        ptr[i + 1] = m
    return ptr, out[:m]
