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
def _pairwise(u: Array, el: Array, lo: int, n: int) -> float:
    """numpy's pairwise sum of u[el[lo]], ..., u[el[lo + n - 1]]."""
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += u[el[i]]
        return res
    if n <= 128:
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
    n2 = n // 2
    n2 -= n2 % 8
    return _pairwise(u, el, lo, n2) + _pairwise(u, el, lo + n2, n - n2)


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
    u = u0.copy()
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
    choice = start.copy()
    u = u0.copy()
    apply_all(u, choice, cov_ptr, cov_el, miss)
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
