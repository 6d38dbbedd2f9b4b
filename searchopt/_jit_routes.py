"""An agent's route tree (paper 3.1 step 5) compiled by numba: :func:`searchopt.routes.route_tree`.

:func:`tree` enumerates the candidate paths as ``routes.candidate_paths`` does (level by level,
neighbours in CSR order, no U-turn but at a dead end) and numbers the tree's nodes as
route_tree does, by first appearance along the paths in that order: the paths are listed
lexicographically by branch, so a path shares a prefix with an earlier one exactly when it
shares it with the path before it. Per new node it takes the same doubles in the same order:
end = start + |edge| (the edge lengths are route_tree's own, handed in per CSR entry), the
epochs of ``routes._epochs_in`` and the positions p + f (q - p), f = (k step - start) / den.
The root (the committed stretch) stays in Python. tests/test_routes.py compares both trees.
"""

from __future__ import annotations

import math
from typing import Any

import numba
import numpy as np

Array = np.ndarray
EPOCH_EPS = 1e-9  # routes.EPOCH_EPS


@numba.njit(cache=True)
def _epoch_range(s: float, e: float, step: float) -> tuple[int, int]:
    """(first epoch, count) of routes._epochs_in(s, e, step), step > 0."""
    first = math.ceil(s / step - EPOCH_EPS)
    last = math.ceil(e / step - EPOCH_EPS)
    while last > first and (last - 1) * step >= e:
        last -= 1
    return first, max(last - first, 0)


@numba.njit(cache=True)
def _n_forward(indptr: Array, indices: Array, v: int, prev: int) -> int:
    """Neighbours of v other than prev (candidate_paths' no-U-turn step; 0 at a dead end)."""
    fwd = 0
    for t in range(indptr[v], indptr[v + 1]):
        if indices[t] != prev:
            fwd += 1
    return fwd


@numba.njit(cache=True)
def along(pts: Array, dist: Array) -> Array:
    """``routes.along(pts, dist)``: the polyline's arc lengths as ``routes.polyline`` sums
    them (|d| = sqrt(dx^2 + dy^2), repeated points dropped, a running sum), then numba's
    np.interp (a facsimile of numpy's, slopes and end cases included) on x and on y."""
    n = len(pts)
    keep = np.ones(n, np.bool_)
    seg = np.zeros(n)
    for i in range(1, n):
        ex, ey = pts[i, 0] - pts[i - 1, 0], pts[i, 1] - pts[i - 1, 1]
        seg[i] = math.sqrt(ex * ex + ey * ey)
        keep[i] = seg[i] > 0
    m = 0
    for i in range(n):
        m += keep[i]
    cum, xs, ys = np.empty(m), np.empty(m), np.empty(m)
    k, run = 0, 0.0
    for i in range(n):
        if keep[i]:
            if k > 0:
                run = run + seg[i]
            cum[k], xs[k], ys[k] = run, pts[i, 0], pts[i, 1]
            k += 1
    out = np.empty((len(dist), 2))
    if len(dist):
        out[:, 0] = np.interp(dist, cum, xs)
        out[:, 1] = np.interp(dist, cum, ys)
    return out


@numba.njit(cache=True)
def tree(
    indptr: Array,
    indices: Array,
    km: Array,
    xy: Array,
    root: int,
    prev: int,
    horizon: int,
    step: float,
    lc: float,
    n0: int,
) -> tuple[Array, ...]:
    """The tree below the root of an agent whose last committed waypoint is ``root`` (``prev``
    the vertex it came from, -1: none), |committed stretch| = ``lc`` with ``n0`` epochs.

    Returns (paths (P, horizon + 1), chains (P, horizon + 1) node ids, then per node after the
    root (parent, first path with the node, depth (prefix = path[1 : depth + 1]), first
    epoch, epoch count, first row of its positions) and (start km, end km); the nodes'
    positions (rows, 2) and epochs in node order; the routes' rows of the positions, root
    first (root rows 0..n0, then n0 + the nodes' rows), and the CSR cut of those rows per
    path).
    """
    paths = np.empty((1, horizon + 1), np.int64)
    edge = np.empty((1, horizon), np.int64)  # CSR entry of each step
    paths[0, 0] = root
    prevs = np.full(1, prev, np.int64)
    for lev in range(horizon):
        cnt = 0
        for p in range(len(paths)):
            v = paths[p, lev]
            fwd = _n_forward(indptr, indices, v, prevs[p])
            cnt += fwd if fwd else indptr[v + 1] - indptr[v]
        nxt = np.empty((cnt, horizon + 1), np.int64)
        ned = np.empty((cnt, horizon), np.int64)
        npv = np.empty(cnt, np.int64)
        i = 0
        for p in range(len(paths)):
            v = paths[p, lev]
            fwd = _n_forward(indptr, indices, v, prevs[p])
            for t in range(indptr[v], indptr[v + 1]):
                if fwd == 0 or indices[t] != prevs[p]:
                    nxt[i, : lev + 1] = paths[p, : lev + 1]
                    nxt[i, lev + 1] = indices[t]
                    ned[i, :lev] = edge[p, :lev]
                    ned[i, lev] = t
                    npv[i] = v
                    i += 1
        paths, edge, prevs = nxt, ned, npv
    n_paths = len(paths)
    cap = n_paths * horizon
    chains = np.zeros((n_paths, horizon + 1), np.int64)
    parent = np.empty(cap, np.int64)
    first_path = np.empty(cap, np.int64)
    depth = np.empty(cap, np.int64)
    ep_first = np.empty(cap, np.int64)
    ep_count = np.empty(cap, np.int64)
    start_km = np.empty(cap)
    end_km = np.empty(cap)
    row = np.empty(cap + 1, np.int64)  # first row of each node after the root, in node order
    row[0] = 0
    n = 0
    for p in range(n_paths):
        same = p > 0
        for j in range(1, horizon + 1):
            same = same and paths[p, j] == paths[p - 1, j]
            if same:
                chains[p, j] = chains[p - 1, j]
                continue
            par = chains[p, j - 1]
            s = lc if par == 0 else end_km[par - 1]
            e = s + km[edge[p, j - 1]]
            f0, c = _epoch_range(s, e, step)
            parent[n], first_path[n], depth[n] = par, p, j
            ep_first[n], ep_count[n], start_km[n], end_km[n] = f0, c, s, e
            row[n + 1] = row[n] + c
            n += 1
            chains[p, j] = n
    uav = np.empty((row[n], 2))
    k_flat = np.empty(row[n], np.int64)
    for i in range(n):
        p, j = first_path[i], depth[i]
        px, py = xy[paths[p, j - 1], 0], xy[paths[p, j - 1], 1]
        qx, qy = xy[paths[p, j], 0], xy[paths[p, j], 1]
        s, e = start_km[i], end_km[i]
        den = max(e - s, 1e-12)
        for m in range(ep_count[i]):
            k = ep_first[i] + m
            k_flat[row[i] + m] = k
            f = (k * step - s) / den
            uav[row[i] + m, 0] = px + f * (qx - px)
            uav[row[i] + m, 1] = py + f * (qy - py)
    cut = np.zeros(n_paths + 1, np.int64)
    for p in range(n_paths):
        size = n0
        for j in range(1, horizon + 1):
            size += ep_count[chains[p, j] - 1]
        cut[p + 1] = cut[p] + size
    rows = np.empty(cut[n_paths], np.int64)
    for p in range(n_paths):
        at = cut[p]
        for k in range(n0):
            rows[at + k] = k
        at += n0
        for j in range(1, horizon + 1):
            i = chains[p, j] - 1
            for k in range(ep_count[i]):
                rows[at + k] = n0 + row[i] + k
            at += ep_count[i]
    node_i = np.empty((n, 6), np.int64)  # one array of each type: boxing is per array
    node_f = np.empty((n, 2))
    for i in range(n):
        node_i[i, 0], node_i[i, 1], node_i[i, 2] = parent[i], first_path[i], depth[i]
        node_i[i, 3], node_i[i, 4], node_i[i, 5] = ep_first[i], ep_count[i], row[i]
        node_f[i, 0], node_f[i, 1] = start_km[i], end_km[i]
    return paths, chains, node_i, node_f, uav, k_flat, rows, cut


@numba.njit(cache=True)
def tree_rows(
    indptr: Array,
    indices: Array,
    km: Array,
    xy: Array,
    root: int,
    prev: int,
    horizon: int,
    step: float,
    lc: float,
    pts: Array,
    ep0: Array,
) -> tuple[Any, ...]:
    """:func:`tree` and :func:`along` of the committed stretch ``pts`` at the root's epochs
    ``ep0``, with what ``routes._compiled_tree`` made of them in numpy: the same arrays in one
    call (the numpy glue was most of a tree's time).

    Returns (paths, chains, node_i, node_f as :func:`tree`; every node's positions, root
    first; the routes' CSR cut, epochs, positions and lengths (``RouteRows``); each node's
    last edge (u, v), row 0 (-1, -1); the tree's epoch count).
    """
    n0 = len(ep0)
    paths, chains, node_i, node_f, flat, k_flat, rows, cut = tree(
        indptr, indices, km, xy, root, prev, horizon, step, lc, n0
    )
    d0 = np.empty(n0)
    for i in range(n0):
        d0[i] = ep0[i] * step  # numpy's int64 * float: the int as a double, times step
    uav_root = along(pts, d0)
    n_nodes = len(node_i)
    uav_nodes = np.empty((n0 + len(flat), 2))
    k_nodes = np.empty(n0 + len(flat), np.int64)
    for i in range(n0):
        uav_nodes[i, 0], uav_nodes[i, 1], k_nodes[i] = uav_root[i, 0], uav_root[i, 1], ep0[i]
    for i in range(len(flat)):
        uav_nodes[n0 + i, 0], uav_nodes[n0 + i, 1] = flat[i, 0], flat[i, 1]
        k_nodes[n0 + i] = k_flat[i]
    r_epochs = np.empty(len(rows), np.int64)
    r_uav = np.empty((len(rows), 2))
    for t in range(len(rows)):
        r_epochs[t] = k_nodes[rows[t]]
        r_uav[t, 0], r_uav[t, 1] = uav_nodes[rows[t], 0], uav_nodes[rows[t], 1]
    n_paths = len(paths)
    r_km = np.empty(n_paths)
    for p in range(n_paths):
        last = chains[p, -1]
        r_km[p] = lc if last == 0 else node_f[last - 1, 1]
    edges = np.full((n_nodes + 1, 2), -1, np.int64)
    for i in range(n_nodes):
        p, j = node_i[i, 1], node_i[i, 2]
        edges[i + 1, 0], edges[i + 1, 1] = paths[p, j - 1], paths[p, j]
    n_ep = 0
    if n_paths:
        for i in range(len(k_nodes)):
            if k_nodes[i] + 1 > n_ep:
                n_ep = k_nodes[i] + 1
    return paths, chains, node_i, node_f, uav_nodes, cut, r_epochs, r_uav, r_km, edges, n_ep
