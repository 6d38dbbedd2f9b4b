"""The particles' random-walk prediction over the horizon (eq 6), compiled by numba.

:meth:`searchopt.belief.Motion.paths` draws ``standard_normal((epochs, particles, 2))`` from the
plan stream, scales epoch e by sd_e = noise sqrt(dt_e), sums the increments over the epochs and
adds the start positions. :func:`walk` does the same in one pass: numba's
``Generator.standard_normal`` is numpy's ziggurat on the same bit generator (the same doubles,
and the stream left in the same state), drawn in the array's C order (epoch, particle,
coordinate); each value is the same product n sd_e, the same running sum and the same final
addition, so the prediction is the same bit for bit (tests/test_walk.py). It is about twice as fast
as numpy's fill, which calls the bit generator through a function pointer per double
(``benchmarks/bench_replan.py``'s ``draw_ms_cpu``).
It also folds each position into R as ``belief._fold_into`` does, in the same pass (the
running sums stay those of the free walk).
"""

from __future__ import annotations

import math

import numba
import numpy as np

Array = np.ndarray


@numba.njit(cache=True)
def _fold(v: float, t: float) -> float:
    """``belief._fold_into`` of one coordinate outside (0, t]: numpy's mod(v, 2 t) (fmod, then
    the divisor's sign; a zero is +0.0), reflected, at most t."""
    t2 = 2 * t
    y = np.fmod(v, t2)  # exact (either libm or LLVM frem: fmod is always representable)
    if y != 0.0:
        if (t2 < 0) != (y < 0):
            y += t2
    else:
        y = math.copysign(0.0, t2)
    return min(t2 - y if y > t else y, t)


@numba.njit(cache=True)
def walk(rng: np.random.Generator, sd: Array, pos: Array, hi: Array) -> Array:
    """(len(sd), n, 2) positions pos + sum_{e' <= e} sd_e' n_e', each folded into [0, hi]
    (hi = (width, height)) as ``belief._fold_into`` folds the whole array: the coordinates in
    (0, hi] as they are."""
    n = pos.shape[0]
    out = np.empty((len(sd), n, 2))
    acc = np.empty((n, 2))  # the cumulated increments (numpy's z[e] += z[e - 1])
    for e in range(len(sd)):
        s = sd[e]
        for j in range(n):
            for c in range(2):
                v = rng.standard_normal() * s
                if e > 0:
                    v = v + acc[j, c]
                acc[j, c] = v
                x = v + pos[j, c]
                out[e, j, c] = x if x > 0.0 and x <= hi[c] else _fold(x, hi[c])
    return out
