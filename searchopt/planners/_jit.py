"""The scheduler loops of :mod:`.kernels`, compiled by numba (imported on first use only:
numba's own import takes most of a second). See :mod:`.kernels` for what they compute."""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

Array = np.ndarray


def _compiled(f: Any) -> Any:
    """``f`` compiled in nopython mode (machine code cached on disk beside this module)."""
    return numba.njit(cache=True)(f)


@_compiled
def _block(u: Array, el: Array, lo: int, n: int) -> float:
    """numpy's pairwise sum of u[el[lo]], ..., u[el[lo + n - 1]] for n <= 128."""
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += u[el[i]]
        return res
    r0, r1, r2, r3 = u[el[lo]], u[el[lo + 1]], u[el[lo + 2]], u[el[lo + 3]]
    r4, r5, r6, r7 = u[el[lo + 4]], u[el[lo + 5]], u[el[lo + 6]], u[el[lo + 7]]
    m = n - n % 8
    for i in range(lo + 8, lo + m, 8):
        r0 += u[el[i]]
        r1 += u[el[i + 1]]
        r2 += u[el[i + 2]]
        r3 += u[el[i + 3]]
        r4 += u[el[i + 4]]
        r5 += u[el[i + 5]]
        r6 += u[el[i + 6]]
        r7 += u[el[i + 7]]
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    for i in range(lo + m, lo + n):
        res += u[el[i]]
    return res


@_compiled
def _pairwise(u: Array, el: Array, lo: int, n: int) -> float:
    """numpy's pairwise sum of u[el[lo]], ..., u[el[lo + n - 1]]: blocks of at most 128, above
    that the sum of the halves (the first a multiple of 8). The halving runs on an explicit
    stack, not by recursion (numba's disk cache loads recursive functions badly)."""
    if n <= 128:
        return _block(u, el, lo, n)
    f_lo = np.empty(64, np.int64)  # frames (lo, n, combine?); depth ~ 2 log2(n / 128) + 1
    f_n = np.empty(64, np.int64)
    f_c = np.empty(64, np.bool_)
    vals = np.empty(64)
    f_lo[0], f_n[0], f_c[0] = lo, n, False
    top, nv = 1, 0
    while top:
        top -= 1
        a, k, combine = f_lo[top], f_n[top], f_c[top]
        if combine:  # both halves are done: left + right
            nv -= 1
            vals[nv - 1] = vals[nv - 1] + vals[nv]
        elif k <= 128:
            vals[nv] = _block(u, el, a, k)
            nv += 1
        else:
            k2 = k // 2
            k2 -= k2 % 8
            f_lo[top], f_n[top], f_c[top] = a, k, True
            f_lo[top + 1], f_n[top + 1], f_c[top + 1] = a + k2, k - k2, False
            f_lo[top + 2], f_n[top + 2], f_c[top + 2] = a, k2, False
            top += 3
    return vals[0]


@_compiled
def _gain(u: Array, cov_ptr: Array, cov_el: Array, pd: Array, c: int) -> float:
    """Reward (11) of task c: P_D * sum of u over what it covers (as ``LookTable.gains``)."""
    a, b = cov_ptr[c], cov_ptr[c + 1]
    if b - a == 1:
        return pd[c] * u[cov_el[a]]
    return pd[c] * (u[cov_el[a]] + _pairwise(u, cov_el, a + 1, b - a - 1))


@_compiled
def _apply(u: Array, cov_ptr: Array, cov_el: Array, miss: Array, c: int) -> None:
    """Update (12): the mass task c covers times 1 - P_D."""
    for i in range(cov_ptr[c], cov_ptr[c + 1]):
        u[cov_el[i]] *= miss[c]


@_compiled
def apply_all(u: Array, choice: Array, cov_ptr: Array, cov_el: Array, miss: Array) -> None:
    """Update (12) of every chosen task in order (-1: an idle epoch), u in place."""
    for c in choice:
        if c >= 0:
            _apply(u, cov_ptr, cov_el, miss, c)


@_compiled
def greedy(
    lo: Array, hi: Array, cov_ptr: Array, cov_el: Array, pd: Array, miss: Array, u0: Array
) -> Array:
    """Chronological greedy without a slew limit (``schedule.greedy_slots``): per epoch the
    best task if its reward is positive. The candidates of epoch k are lo[k]..hi[k]-1; miss
    is 1 - pd."""
    return greedy_into(lo, hi, cov_ptr, cov_el, pd, miss, u0.copy())


@_compiled
def greedy_into(
    lo: Array, hi: Array, cov_ptr: Array, cov_el: Array, pd: Array, miss: Array, u: Array
) -> Array:
    """:func:`greedy` on u itself: u ends as the mass after (12) of the choice, each task in
    epoch order (what :func:`improve` starts from)."""
    choice = np.full(len(lo), -1, np.int64)
    for k in range(len(lo)):
        best, bg = -1, -np.inf
        for c in range(lo[k], hi[k]):
            g = _gain(u, cov_ptr, cov_el, pd, c)
            if g > bg:  # the first of equal maxima, as argmax
                best, bg = c, g
        if best >= 0 and bg > 0:
            choice[k] = best
            _apply(u, cov_ptr, cov_el, miss, best)
    return choice


@_compiled
def improve(
    lo: Array,
    hi: Array,
    cov_ptr: Array,
    cov_el: Array,
    pd: Array,
    miss: Array,
    start: Array,
    u0: Array,
    max_passes: int,
) -> Array:
    """Coordinate ascent over the epochs of one route without a slew limit
    (``schedule.improve``): re-choose each epoch's task given all the others, up to
    ``max_passes`` sweeps or until a sweep changes nothing."""
    u = u0.copy()
    apply_all(u, start, cov_ptr, cov_el, miss)
    return improve_from(lo, hi, cov_ptr, cov_el, pd, miss, start, u0, u, max_passes)


@_compiled
def improve_from(
    lo: Array,
    hi: Array,
    cov_ptr: Array,
    cov_el: Array,
    pd: Array,
    miss: Array,
    start: Array,
    u0: Array,
    u: Array,
    max_passes: int,
) -> Array:
    """:func:`improve` from u = u0 after (12) of ``start`` in epoch order, as
    :func:`greedy_into` leaves it (the same products in the same order as improve's own
    apply_all, so the same doubles); u is changed."""
    choice = start.copy()
    for _ in range(max_passes):
        changed = False
        for k in range(len(lo)):
            if hi[k] == lo[k]:
                continue
            old = choice[k]
            if old >= 0:  # take the task out: undo (12) on what it covers
                if pd[old] >= 1.0:
                    u = u0.copy()
                    for j in range(len(choice)):
                        if choice[j] >= 0 and j != k:
                            _apply(u, cov_ptr, cov_el, miss, choice[j])
                else:
                    for i in range(cov_ptr[old], cov_ptr[old + 1]):
                        u[cov_el[i]] /= miss[old]
            best, bg, cur = -1, -np.inf, 0.0
            for c in range(lo[k], hi[k]):
                g = _gain(u, cov_ptr, cov_el, pd, c)
                if g > bg:
                    best, bg = c, g
                if c == old:
                    cur = g
            new = best if bg > cur + 1e-12 else old
            if new != old:
                changed = True
            choice[k] = new
            if new >= 0:
                _apply(u, cov_ptr, cov_el, miss, new)
        if not changed:
            break
    return choice


@_compiled
def route_rewards(
    route_ptr: Array,
    route_seg: Array,
    cell_ptr: Array,
    cell_el: Array,
    part_ptr: Array,
    part_el: Array,
    u: Array,
    p: float,
) -> Array:
    """FOR(P) reward (17) of each route: p * sum of u over the distinct elements of its
    segments (route r: route_seg[route_ptr[r]:route_ptr[r + 1]]), summed ascending as
    ``u[mark].sum()``. Each segment's cells and particles are ascending, cells below particles:
    the marks are read over the span of the cells, then over that of the particles (not the
    cell ids between the last cell and the first particle)."""
    n_r = len(route_ptr) - 1
    out = np.empty(n_r)
    mark = np.zeros(len(u), np.bool_)
    el = np.empty(len(u), np.int64)
    for r in range(n_r):
        lo_c, hi_c, lo_p, hi_p = len(u), 0, len(u), 0
        for t in range(route_ptr[r], route_ptr[r + 1]):
            s = route_seg[t]
            a, b = cell_ptr[s], cell_ptr[s + 1]
            if b > a:
                lo_c, hi_c = min(lo_c, cell_el[a]), max(hi_c, cell_el[b - 1] + 1)
            for i in range(a, b):
                mark[cell_el[i]] = True
            a, b = part_ptr[s], part_ptr[s + 1]
            if b > a:
                lo_p, hi_p = min(lo_p, part_el[a]), max(hi_p, part_el[b - 1] + 1)
            for i in range(a, b):
                mark[part_el[i]] = True
        if lo_p < hi_c:  # the spans meet: read them as one
            lo_c, hi_c, lo_p = min(lo_c, lo_p), max(hi_c, hi_p), hi_p
        n = 0
        for lo, hi in ((lo_c, hi_c), (lo_p, hi_p)):
            for e in range(lo, hi):
                if mark[e]:
                    el[n] = e
                    n += 1
                    mark[e] = False
        out[r] = p * _pairwise(u, el, 0, n)
    return out
