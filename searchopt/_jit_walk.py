"""The particles' random-walk prediction over the horizon (eq 6), compiled by numba.

:meth:`searchopt.belief.Motion.paths` draws ``standard_normal((epochs, particles, 2))`` from the
plan stream, scales epoch e by sd_e = noise sqrt(dt_e), sums the increments over the epochs and
adds the start positions. :func:`walk` does the same in one pass: numba's
``Generator.standard_normal`` is numpy's ziggurat on the same bit generator (the same doubles,
and the stream left in the same state), drawn in the array's C order (epoch, particle,
coordinate); each value is the same product n sd_e, the same running sum and the same final
addition, so the prediction is the same bit for bit (tests/test_walk.py). It is 3-4x faster
than numpy's fill: numpy calls the bit generator through a function pointer per double.
"""

from __future__ import annotations

import numba
import numpy as np

Array = np.ndarray


@numba.njit(cache=True)
def walk(rng: np.random.Generator, sd: Array, pos: Array) -> Array:
    """(len(sd), n, 2) free positions pos + sum_{e' <= e} sd_e' n_e' (before the fold into R)."""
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
                out[e, j, c] = v + pos[j, c]
    return out
