"""FOR(P) rewards (eq 17) compiled by numba (see :mod:`.forpath`, which calls these).

The particles inside FOR(P) of a segment are those within r_for of one of its pieces, tested
with the point-to-piece distance of ``forsets._near_pieces`` on the pieces of ``forsets._pieces``
(the same doubles in the same order); buckets of side r_for / 2 only choose which pairs get the
test. (A route's reward, from these sets, is ``_jit.route_rewards``: beside the pairwise sum.)
"""

from __future__ import annotations

import math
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


@_compiled
def _slot(table: Array, ends: Array, x0: float, y0: float, x1: float, y1: float) -> int:
    """The table slot of the end points (x0, y0, x1, y1): the one holding equal floats (==, as
    a tuple of Python floats compares), else the empty one (-1) where they go."""
    mask = len(table) - 1
    h = 0
    for c in (x0, y0, x1, y1):  # equal floats (-0.0 and 0.0 too) hash alike; km / 4096 bins
        h = h * 1000003 + int(math.floor(c * 4096.0))
    i = (h ^ (h >> 17)) & mask
    while True:
        s = table[i]
        if s < 0 or (
            ends[s, 0] == x0 and ends[s, 1] == y0 and ends[s, 2] == x1 and ends[s, 3] == y1
        ):
            return i
        i = (i + 1) & mask


@_compiled
def _intern(
    table: Array, ends: Array, n_seg: int, x0: float, y0: float, x1: float, y1: float
) -> tuple[int, int]:
    """(segment id of the end points (x0, y0, x1, y1), segment count): a new id, its ends
    written at ends[n_seg], when no equal floats are in the table yet."""
    i = _slot(table, ends, x0, y0, x1, y1)
    if table[i] < 0:
        table[i] = n_seg
        ends[n_seg, 0], ends[n_seg, 1], ends[n_seg, 2], ends[n_seg, 3] = x0, y0, x1, y1
        n_seg += 1
    return table[i], n_seg


@_compiled
def flown(
    pos: Array, at: Array, com_ptr: Array, com: Array, edges: Array, first: Array
) -> tuple[Array, Array, Array]:
    """``forsets.flown_segments`` with the nodes' CSR of ``forpath._segments``: (ends of the
    distinct segments in order of first flight, (n, 4); node -> segments CSR (ptr, segment)).
    Agent a flies from at[a] through its committed vertices com[com_ptr[a]:com_ptr[a + 1]]
    (node first[a]), then node first[a] + n its last edge edges[first[a] + n] (pos: the
    vertices' positions). Segments are the same when their end points are equal floats."""
    n_occ = len(edges) - (len(first) - 1) + len(com)  # each agent: its nodes but the root,
    ends = np.empty((n_occ, 4))  # and one segment per committed vertex
    seg = np.empty(n_occ, np.int64)
    ptr = np.zeros(len(edges) + 1, np.int64)
    size = 16
    while size < 4 * n_occ:
        size *= 2
    table = np.full(size, -1, np.int64)
    n_seg, m = 0, 0
    for a in range(len(first) - 1):
        px, py = at[a, 0], at[a, 1]
        for t in range(com_ptr[a], com_ptr[a + 1]):
            qx, qy = pos[com[t], 0], pos[com[t], 1]
            seg[m], n_seg = _intern(table, ends, n_seg, px, py, qx, qy)
            m += 1
            px, py = qx, qy
        ptr[first[a] + 1] = m
        for g in range(first[a] + 1, first[a + 1]):
            u, v = edges[g, 0], edges[g, 1]
            seg[m], n_seg = _intern(table, ends, n_seg, pos[u, 0], pos[u, 1], pos[v, 0], pos[v, 1])
            m += 1
            ptr[g + 1] = m
    return ends[:n_seg].copy(), ptr, seg[:m].copy()
