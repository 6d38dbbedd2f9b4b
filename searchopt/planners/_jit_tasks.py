"""The sensor tasks of one route, compiled by numba (see :mod:`.pathtasks`, which calls it).

Every test is the one :func:`searchopt.looks.build_looks` makes, on the same doubles in the same
order, so the candidates, their order and their coverage are the same:

* cells in a disc: ``GridSpec.cells_within`` (window of centres ``(i + 0.5) * d``, squared
  offsets summed x then y, ``d2 <= (r + TOL)^2``, rows then columns);
* cloud centres in the FOR: ``SensorModel.in_for``;
* particles in a FOV: ``(p - q)_x^2 + (p - q)_y^2 <= (r + TOL)^2`` at the slot's epoch, live
  particles only (the bin indices of looks.py only choose which pairs get that test; here the
  particles near the UAV and, among them, the cell centres about each one do; which particles
  are near is narrowed first by each particle's box over all epochs, a wider net still).

:func:`cloud_sums` gives the decoupled planner the sums of ``HorizonProblem.cloud_centres``
(einsum's running sum over a track's particles, in particle order) and, from the same reads,
the particles' boxes.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

Array = np.ndarray


def _compiled(f: Any) -> Any:
    return numba.njit(cache=True)(f)


@_compiled
def _grow_i(a: Array, n: int) -> Array:
    if n <= len(a):
        return a
    out = np.empty(max(n, 2 * len(a)), a.dtype)
    out[: len(a)] = a
    return out


@_compiled
def _grow_f(a: Array, n: int) -> Array:
    if n <= len(a):
        return a
    out = np.empty((max(n, 2 * len(a)), 2), a.dtype)
    out[: len(a)] = a
    return out


@_compiled
def _disc_cells(
    qx: float,
    qy: float,
    reach: float,
    thr: float,
    nx: int,
    ny: int,
    dx: float,
    dy: float,
    out: Array,
) -> int:
    """``GridSpec.cells_within`` of one point (reach = r + TOL, thr = (r + TOL)^2): the cells
    into out[0:n], in its order; returns n."""
    kx, ky = int(2 * reach / dx) + 2, int(2 * reach / dy) + 2
    ix0 = int(np.ceil((qx - reach) / dx - 0.5))
    iy0 = int(np.ceil((qy - reach) / dy - 0.5))
    n = 0
    for b in range(ky):
        iy = iy0 + b
        ey = (iy + 0.5) * dy - qy
        for c in range(kx):
            ix = ix0 + c
            ex = (ix + 0.5) * dx - qx
            if ex * ex + ey * ey <= thr and ix >= 0 and ix < nx and iy >= 0 and iy < ny:
                out[n] = iy * nx + ix
                n += 1
    return n


CHUNK = 4  # slots per run whose box narrows the route's particles again


@_compiled
def _meeting(
    box: Array, ids: Array, n: int, uav: Array, s0: int, s1: int, reach: float, out: Array
) -> int:
    """The ids[0:n] (ascending) whose particles' boxes come within reach (+ 1e-6) of the box of
    the UAV positions s0..s1-1, into out (ascending); returns their count. Every particle
    within ``reach`` of one of those positions at some epoch is among them: its position then
    lies in its box and in the positions' box grown by reach."""
    x0, y0 = uav[s0, 0], uav[s0, 1]
    x1, y1 = x0, y0
    for s in range(s0 + 1, s1):
        x0, x1 = min(x0, uav[s, 0]), max(x1, uav[s, 0])
        y0, y1 = min(y0, uav[s, 1]), max(y1, uav[s, 1])
    wide = reach + 1e-6
    x0, y0, x1, y1 = x0 - wide, y0 - wide, x1 + wide, y1 + wide
    m = 0
    for i in range(n):  # without a branch, as the scan of path_tasks
        j = ids[i]
        out[m] = j
        m += (
            (box[1, j, 0] >= x0)
            & (box[0, j, 0] <= x1)
            & (box[1, j, 1] >= y0)
            & (box[0, j, 1] <= y1)
        )
    return m


@_compiled
def path_tasks(
    uav: Array,
    epoch: Array,
    grid: Array,
    radii: Array,
    disc_ptr: Array,
    disc: Array,
    cc: Array,
    pos: Array,
    live: Array,
    w: Array,
    box: Array,
) -> tuple[Array, Array, Array, Array, Array]:
    """Candidates and coverage of the slots (uav, epoch) of one route (build_looks, 2.4).

    grid = (nx, ny, dx, dy); radii = (r_for + TOL, (r_for + TOL)^2, r_fov + TOL,
    (r_fov + TOL)^2) as looks.py computes them; disc_ptr, disc: the cells within r_fov of each
    cell centre; cc: cloud centres (epoch, track, 2); pos: particle positions (epoch, particle,
    2); live: the particles of positive weight, ascending; w: element weights; box: the least
    (box[0]) and greatest (box[1]) position of each particle over the epochs.
    Returns (slot_ptr, aims, cand_cell (-1: a cloud centre), cov_ptr, cov_el); a task covering
    no weight is dropped.

    The particles a cell-centre aim covers are found from the particles' side: each live
    particle near the UAV tests the few cell centres of the window about it, so that the work
    is one pass over the nearby particles per slot, not one per aim.
    """
    nx, ny, dx, dy = int(grid[0]), int(grid[1]), grid[2], grid[3]
    reach_for, thr_for, reach_fov, thr_fov = radii[0], radii[1], radii[2], radii[3]
    n_cells = nx * ny
    big = reach_for + reach_fov + 1e-6  # a particle a task of this slot can cover is this close
    slot_ptr = np.zeros(len(epoch) + 1, np.int64)
    aims = np.empty((256, 2))
    cand_cell = np.empty(256, np.int64)
    cov_ptr = np.zeros(257, np.int64)
    cov_el = np.empty(4096, np.int64)
    fcells = np.empty(64 + 4 * int((reach_for / dx + 2) * (reach_for / dy + 2)), np.int64)
    cells = np.empty(64 + 4 * int((reach_fov / dx + 2) * (reach_fov / dy + 2)), np.int64)
    at_cell = np.full(n_cells, -1, np.int64)  # FOR cell -> its index among the slot's aims
    near = np.empty(len(live) + 1, np.int64)  # + 1: the branchless fill writes one ahead
    big2 = big * big
    inv_dx, inv_dy = 1.0 / dx, 1.0 / dy  # the window's bounds: products, not divisions
    window = (int(2 * reach_fov / dx) + 2) * (int(2 * reach_fov / dy) + 2)  # cells per particle
    pair_k = np.empty(1024, np.int64)
    pair_j = np.empty(1024, np.int64)
    n_t = cc.shape[1]
    cnt = np.zeros(len(fcells) + 1, np.int64)
    fill = np.zeros(len(fcells) + 1, np.int64)
    by_aim = np.empty(1024, np.int64)
    found = np.empty(len(live) + 1, np.int64)
    n_c, n_el = 0, 0
    # the live particles whose boxes meet the route's reach, then those of each run of slots
    cand = np.empty(len(live) + 1, np.int64)
    run = np.empty(len(live) + 1, np.int64)
    n_cand = _meeting(box, live, len(live), uav, 0, len(epoch), big, cand) if len(epoch) else 0
    n_run = 0
    for s in range(len(epoch)):
        ux, uy = uav[s, 0], uav[s, 1]
        p = pos[epoch[s]]
        n_f = _disc_cells(ux, uy, reach_for, thr_for, nx, ny, dx, dy, fcells)
        for k in range(n_f):
            at_cell[fcells[k]] = k
        if s % CHUNK == 0:
            n_run = _meeting(box, cand, n_cand, uav, s, min(s + CHUNK, len(epoch)), big, run)
        m = 0  # the live particles within reach of the slot, ascending (without a branch)
        for i in range(n_run):
            j = run[i]
            ex, ey = p[j, 0] - ux, p[j, 1] - uy
            near[m] = j
            m += ex * ex + ey * ey <= big2
        # (aim, particle) pairs of the cell-centre aims, particle by particle
        n_pair = 0
        cnt[: n_f + 1] = 0
        pair_k = _grow_i(pair_k, m * window)
        pair_j = _grow_i(pair_j, m * window)
        for i in range(m):
            j = near[i]
            qx, qy = p[j, 0], p[j, 1]
            # the columns and rows whose centres can lie within reach (a hair wider: the
            # exact test below decides; the reciprocal's few ulps are far inside the hair)
            x0 = max(int(np.ceil((qx - reach_fov) * inv_dx - 0.5 - 1e-9)), 0)
            x1 = min(int(np.floor((qx + reach_fov) * inv_dx - 0.5 + 1e-9)), nx - 1)
            y0 = max(int(np.ceil((qy - reach_fov) * inv_dy - 0.5 - 1e-9)), 0)
            y1 = min(int(np.floor((qy + reach_fov) * inv_dy - 0.5 + 1e-9)), ny - 1)
            for iy in range(y0, y1 + 1):
                for ix in range(x0, x1 + 1):
                    k = at_cell[iy * nx + ix]
                    if k < 0:
                        continue
                    ex, ey = qx - (ix + 0.5) * dx, qy - (iy + 0.5) * dy
                    if ex * ex + ey * ey <= thr_fov:
                        pair_k[n_pair] = k
                        pair_j[n_pair] = j
                        n_pair += 1
                        cnt[k + 1] += 1
        for k in range(n_f):
            cnt[k + 1] += cnt[k]
        by_aim = _grow_i(by_aim, n_pair)  # the pairs by aim, particles ascending in each
        fill[:n_f] = cnt[:n_f]
        for i in range(n_pair):
            by_aim[fill[pair_k[i]]] = pair_j[i]
            fill[pair_k[i]] += 1
        for k in range(n_f):
            at_cell[fcells[k]] = -1
        # candidates: the cells in the FOR (cells_within's order), then the cloud centres;
        # room for all the cells' first (their coverage is known), the clouds' grow below
        aims = _grow_f(aims, n_c + n_f + n_t)
        cand_cell = _grow_i(cand_cell, n_c + n_f + n_t)
        cov_ptr = _grow_i(cov_ptr, n_c + n_f + n_t + 1)
        need = n_el + n_pair
        for k in range(n_f):
            need += disc_ptr[fcells[k] + 1] - disc_ptr[fcells[k]]
        cov_el = _grow_i(cov_el, need)
        for k in range(n_f):
            cell = fcells[k]
            lo, hi = disc_ptr[cell], disc_ptr[cell + 1]
            p0, p1 = cnt[k], cnt[k + 1]
            weight = False
            for i in range(lo, hi):
                weight |= w[disc[i]] > 0
            for i in range(p0, p1):
                weight |= w[n_cells + by_aim[i]] > 0
            if not weight:  # covers no weight: it can only tie with staying idle
                continue
            aims[n_c, 0], aims[n_c, 1] = ((cell % nx) + 0.5) * dx, ((cell // nx) + 0.5) * dy
            cand_cell[n_c] = cell
            for i in range(lo, hi):  # rows then columns: ascending
                cov_el[n_el] = disc[i]
                n_el += 1
            for i in range(p0, p1):
                cov_el[n_el] = n_cells + by_aim[i]
                n_el += 1
            n_c += 1
            cov_ptr[n_c] = n_el
        for t in range(n_t):
            qx, qy = cc[epoch[s], t, 0], cc[epoch[s], t, 1]
            ex, ey = qx - ux, qy - uy
            if not ex * ex + ey * ey <= thr_for:
                continue
            n_cov = _disc_cells(qx, qy, reach_fov, thr_fov, nx, ny, dx, dy, cells)
            n_p = 0
            for i in range(m):
                j = near[i]
                ex, ey = p[j, 0] - qx, p[j, 1] - qy
                if ex * ex + ey * ey <= thr_fov:
                    found[n_p] = j
                    n_p += 1
            weight = False
            for i in range(n_cov):
                weight |= w[cells[i]] > 0
            for i in range(n_p):
                weight |= w[n_cells + found[i]] > 0
            if not weight:
                continue
            cov_el = _grow_i(cov_el, n_el + n_cov + n_p)
            aims[n_c, 0], aims[n_c, 1] = qx, qy
            cand_cell[n_c] = -1
            for i in range(n_cov):
                cov_el[n_el + i] = cells[i]
            for i in range(n_p):
                cov_el[n_el + n_cov + i] = n_cells + found[i]
            n_el += n_cov + n_p
            n_c += 1
            cov_ptr[n_c] = n_el
        slot_ptr[s + 1] = n_c
    out = (aims[:n_c].copy(), cand_cell[:n_c].copy(), cov_ptr[: n_c + 1].copy())
    return slot_ptr, out[0], out[1], out[2], cov_el[:n_el].copy()


@_compiled
def cloud_sums(pos: Array, w: Array, lo: int, hi: int, box: Array) -> Array:
    """(epoch, xy) sums of pos[e, p] w[p] over the particles p = lo..hi-1, added in particle
    order from 0.0: ``np.einsum("epk,p->ek", pos[:, lo:hi], w[lo:hi])`` bit for bit (einsum's
    loop over p is a plain running sum; tests/test_cloud_centres.py). From the same reads,
    box[0, p] and box[1, p] become the least and greatest position of particle p over the
    epochs (``pos.min(0)``, ``pos.max(0)``)."""
    out = np.zeros((pos.shape[0], 2))
    for p in range(lo, hi):
        wp = w[p]
        x0, y0 = pos[0, p, 0], pos[0, p, 1]
        x1, y1 = x0, y0
        for e in range(pos.shape[0]):  # every (e, xy) its own running sum
            x, y = pos[e, p, 0], pos[e, p, 1]
            out[e, 0] += x * wp
            out[e, 1] += y * wp
            x0, x1 = min(x0, x), max(x1, x)
            y0, y1 = min(y0, y), max(y1, y)
        box[0, p, 0], box[0, p, 1], box[1, p, 0], box[1, p, 1] = x0, y0, x1, y1
    return out
