"""One agent's decoupled GBMPS step in one compiled call (see :func:`.gbmps.plan_gbmps`).

:func:`agent_step` runs, for one agent, what the decoupled planner otherwise calls kernel by
kernel from Python: the FOR(P) reward of every route (``_jit.route_rewards`` on the segments of
``forpath._routes``, eq 17), the choice of eq 18 (``gbmps._pick``: r / max(c / speed, 1e-9),
numpy's argmax), the tasks of the chosen route (``_jit_tasks.path_tasks``), its schedule
(``_jit.greedy_into`` then ``_jit.improve_from``, as ``gbmps.best_schedule``) and update (12)
of the remaining mass (``_jit.apply_all``). The same functions on the same arrays: the same
doubles, so the same plans (tests/test_plan_kernel.py compares it with the step by step planner
and the numpy one).

numba's disk cache checks only the source file of the function it caches, not those of the
functions compiled into it, so :func:`_drop_stale` empties this module's cache when the
sources of :mod:`._jit` or :mod:`._jit_tasks` change.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import numba
import numpy as np

from ._jit import _pairwise, apply_all, greedy_into, improve_from, route_rewards
from ._jit_tasks import cloud_sums, path_tasks

Array = np.ndarray


@numba.njit(cache=True)
def _argmax(x: Array) -> int:
    """np.argmax: the first maximum, a NaN counting as the maximum (its first)."""
    best = 0
    for i in range(1, len(x)):
        if np.isnan(x[best]):
            break
        if x[i] > x[best] or np.isnan(x[i]):
            best = i
    return best


@numba.njit(cache=True)
def _route_segments(
    node_ptr: Array, node_seg: Array, chains: Array, own: int
) -> tuple[Array, Array]:
    """route -> the segments of its nodes chains[r, own:] (CSR), as ``forpath._routes``; node n's
    segments are node_seg[node_ptr[n]:node_ptr[n + 1]]."""
    n_r, depth = chains.shape
    route_ptr = np.zeros(n_r + 1, np.int64)
    for r in range(n_r):
        size = 0
        for j in range(own, depth):
            size += node_ptr[chains[r, j] + 1] - node_ptr[chains[r, j]]
        route_ptr[r + 1] = route_ptr[r] + size
    route_seg = np.empty(route_ptr[n_r], np.int64)
    at = 0
    for r in range(n_r):
        for j in range(own, depth):
            for t in range(node_ptr[chains[r, j]], node_ptr[chains[r, j] + 1]):
                route_seg[at] = node_seg[t]
                at += 1
    return route_ptr, route_seg


@numba.njit(cache=True)
def agent_step(
    node_ptr: Array,
    node_seg: Array,
    chains: Array,
    own: int,
    cell_ptr: Array,
    cell_el: Array,
    part_ptr: Array,
    part_el: Array,
    u: Array,
    p: float,
    rate: bool,
    km: Array,
    km0: float,
    speed: float,
    cut: Array,
    epochs: Array,
    uav: Array,
    grid: Array,
    radii: Array,
    disc_ptr: Array,
    disc: Array,
    cc: Array,
    pos: Array,
    live: Array,
    w: Array,
    box: Array,
) -> tuple[int, bool, Array, Array]:
    """Route, tasks and schedule of one agent on the mass u (updated in place by eq 12).

    node_ptr, node_seg: the segments of the agent's nodes, chains its routes' nodes (rows of
    ``RouteTree.rows``), own: 1 for eq 18 as written (the committed stretch's segments left
    out), else 0; the cell / particle CSRs: ``forpath.for_rewards``' arguments; rate:
    the objective is "rate", the route lengths km (minus km0: eq 18 as written) over speed
    the flight times; cut, epochs, uav: the routes' slots (``RouteTree.rows``); then
    ``path_tasks``' per-problem arguments (``pathtasks._per_problem``), p the constant P_D.

    Returns (route, one_each, aims, choice): only what the caller reads (numba boxes each
    returned array at about 1 us). ``one_each``: every task covers one element, so the exact
    assignment applies (``schedule.assignment_applies``): then nothing is scheduled or updated
    here and the caller schedules the route (choice empty).
    """
    route_ptr, route_seg = _route_segments(node_ptr, node_seg, chains, own)
    scores = route_rewards(route_ptr, route_seg, cell_ptr, cell_el, part_ptr, part_el, u, p)
    if rate:
        for i in range(len(scores)):
            c = (km[i] - km0) / speed
            if c < 1e-9:  # np.maximum(c, 1e-9), a NaN kept
                c = 1e-9
            scores[i] = scores[i] / c
    r = _argmax(scores)
    a0, a1 = cut[r], cut[r + 1]
    slot_ptr, aims, _, cov_ptr, cov_el = path_tasks(
        uav[a0:a1], epochs[a0:a1], grid, radii, disc_ptr, disc, cc, pos, live, w, box
    )
    n_c = len(aims)
    one_each = n_c > 0
    for c in range(n_c):
        one_each = one_each and cov_ptr[c + 1] - cov_ptr[c] == 1
    if one_each:
        return r, True, aims, np.zeros(0, np.int64)
    pd = np.full(n_c, p)
    miss = 1.0 - pd
    lo, hi = slot_ptr[:-1], slot_ptr[1:]
    v = u.copy()  # greedy's mass after its choice is where the ascent starts
    start = greedy_into(lo, hi, cov_ptr, cov_el, pd, miss, v)
    choice = improve_from(lo, hi, cov_ptr, cov_el, pd, miss, start, u, v, 4)
    apply_all(u, choice, cov_ptr, cov_el, miss)
    return r, False, aims, choice


@numba.njit(cache=True)
def cloud_runs(pos: Array, w: Array, track: Array, box: Array) -> tuple[bool, Array]:
    """``pathtasks.centres_and_boxes``' loop over the tracks in one call: (the tracks are runs
    of particles, the cloud centres (epoch, track, 2)), box filled (``cloud_sums``). Each
    track's sums over its weight total, numpy's ``w[lo:hi].sum()``: its pairwise sum
    (``_jit._pairwise``); a track of total 0 keeps zeros. Not runs (a track id below the one
    before): (False, nothing computed)."""
    n = len(track)
    n_t = 1 if n else 0
    for i in range(1, n):
        if track[i] < track[i - 1]:
            return False, np.zeros((pos.shape[0], 0, 2))
        n_t += track[i] != track[i - 1]
    out = np.zeros((pos.shape[0], n_t, 2))
    ids = np.arange(n)
    lo, j = 0, 0
    for i in range(1, n + 1):
        if i < n and track[i] == track[i - 1]:
            continue
        total = _pairwise(w, ids, lo, i - lo)
        sums = cloud_sums(pos, w, lo, i, box)
        if total > 0:
            for e in range(pos.shape[0]):
                out[e, j, 0] = sums[e, 0] / total
                out[e, j, 1] = sums[e, 1] / total
        lo, j = i, j + 1
    return True, out


def _drop_stale(kernels: tuple[Any, ...]) -> None:
    """Empty the disk cache of ``kernels`` when the sources compiled into them changed."""
    here = Path(__file__)
    deps = b"".join(here.with_name(f).read_bytes() for f in ("_jit.py", "_jit_tasks.py"))
    digest = hashlib.sha256(deps).hexdigest()
    for k in kernels:
        stamp = Path(k.stats.cache_path) / f"{here.stem}.{k.py_func.__name__}.deps"
        try:
            if stamp.exists() and stamp.read_text() == digest:
                continue
            k._cache.flush()  # numba's own index reset: the next call compiles afresh
            stamp.write_text(digest)
        except OSError:  # a read-only cache: numba does not save there either
            pass


_drop_stale((agent_step, cloud_runs))
