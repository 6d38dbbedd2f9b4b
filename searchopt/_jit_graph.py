"""The dynamic graph G_k's loops (paper 2.7, :mod:`searchopt.pruning`) compiled by numba.

* :func:`vertex_pairs`: ``pruning._VertexBins.pairs``, the (vertex, particle) pairs within r of
  the binned vertices, in its order (particle by particle, each bin's vertices in the bin's
  order), tested on the same d^2 = dx^2 + dy^2 against r^2 and the same margin;
* :func:`survivors`: ``pruning._surviving`` up to the join, the surviving edges and the
  components (``graph._n_components``' labels: in the order of their smallest vertex), and the
  join on all pairs of ``pruning._join(..., only_unique=True)``: per pair of components its
  shortest pair (ties: the first in pair order), Prim's tree on those from component 0 (ties:
  the lowest component), kept only when it is the one minimum spanning tree by more than the
  margin and its tied pairs are Gabriel, the same comparisons on the same doubles (np.hypot
  and numba's math.hypot are both the C library's hypot);
* :func:`order_free`: ``pruning._order_free``, the test that a vertex mass the bound cannot
  decide is vertex_mass's bit for bit (its terms all one float of one kind).
* :func:`csr`: ``Graph._csr``, the adjacency with each row's neighbours ascending.

tests/test_graph_kernels.py compares each with the numpy code.
"""

from __future__ import annotations

import math

import numba
import numpy as np

Array = np.ndarray


@numba.njit(cache=True)
def vertex_pairs(
    pts: Array,
    lo_x: float,
    lo_y: float,
    side: float,
    nbx: int,
    nby: int,
    ptr: Array,
    vert: Array,
    vx: Array,
    vy: Array,
    rr: float,
    margin: float,
) -> tuple[bool, Array, Array]:
    """(decided, vertex, point) of the points ``pts`` (n, 2) within r (rr = r * r) of the vertices
    (vx, vy) listed in bins ``ptr``/``vert``; decided False when some pair is within
    ``margin`` of rr (then the caller asks the kd-tree)."""
    n = len(pts)
    b = np.empty(n, np.int64)
    total = 0
    for j in range(n):
        cx = (pts[j, 0] - lo_x) / side
        cy = (pts[j, 1] - lo_y) / side
        cx = min(max(cx, 0.0), nbx - 1.0)  # np.clip, then the cast truncates
        cy = min(max(cy, 0.0), nby - 1.0)
        b[j] = np.int64(cy) * nbx + np.int64(cx)
        total += ptr[b[j] + 1] - ptr[b[j]]
    vi = np.empty(total, np.int64)
    pj = np.empty(total, np.int64)
    m = 0
    for j in range(n):
        for t in range(ptr[b[j]], ptr[b[j] + 1]):
            v = vert[t]
            dx = vx[v] - pts[j, 0]
            dy = vy[v] - pts[j, 1]
            d2 = dx * dx + dy * dy
            if abs(d2 - rr) <= margin:
                return False, vi[:0], pj[:0]
            if d2 <= rr:
                vi[m] = v
                pj[m] = j
                m += 1
    return True, vi[:m], pj[:m]


@numba.njit(cache=True)
def components(n: int, u: Array, v: Array) -> tuple[int, Array]:
    """(count, labels) of graph._n_components: labels in the order of the smallest vertex."""
    p = np.arange(n)
    for e in range(len(u)):
        a, b = u[e], v[e]
        while p[a] != a:
            a = p[a]
        while p[b] != b:
            b = p[b]
        if a < b:
            p[b] = a
        elif b < a:
            p[a] = b
    labels = np.empty(n, np.int64)
    count = 0
    for x in range(n):  # a root is its component's smallest vertex: met first, numbered first
        r = x
        while p[r] != r:
            r = p[r]
        p[x] = r
        if r == x:
            labels[x] = count
            count += 1
        else:
            labels[x] = labels[r]
    return count, labels


@numba.njit(cache=True)
def survivors(
    edges: Array, alive: Array, positions: Array, small: int, prim: int
) -> tuple[Array, int, Array, int]:
    """(surviving base edges, component count, the join's vertex pairs, status) of
    ``pruning._surviving``: status 1 with the join found on all pairs (or none needed), 0 when
    the numpy code's other joins decide (more than ``small`` survivors or ``prim`` components,
    or a tree not unique)."""
    nv = len(alive)
    local = np.full(nv, -1, np.int64)
    n = 0
    for x in range(nv):
        if alive[x]:
            local[x] = n
            n += 1
    idx = np.empty(n, np.int64)
    for x in range(nv):
        if alive[x]:
            idx[local[x]] = x
    keep = np.zeros(len(edges), np.bool_)
    k = 0
    for e in range(len(edges)):
        if alive[edges[e, 0]] and alive[edges[e, 1]]:
            keep[e] = True
            k += 1
    sub = np.empty((k, 2), np.int64)
    lu = np.empty(k, np.int64)
    lv = np.empty(k, np.int64)
    k = 0
    for e in range(len(edges)):
        if keep[e]:
            sub[k, 0], sub[k, 1] = edges[e, 0], edges[e, 1]
            lu[k], lv[k] = local[edges[e, 0]], local[edges[e, 1]]
            k += 1
    ncomp, labels = components(n, lu, lv)
    none = np.zeros((0, 2), np.int64)
    if ncomp <= 1:
        return sub, ncomp, none, 1
    if n > small or ncomp > prim:
        return sub, ncomp, none, 0
    pts = np.empty((n, 2))
    big = 0.0
    for i in range(n):
        pts[i, 0], pts[i, 1] = positions[idx[i], 0], positions[idx[i], 1]
        big = max(big, abs(pts[i, 0]), abs(pts[i, 1]))
    margin = 1e-9 * (1.0 + big)
    # per component pair (key = min * ncomp + max) its shortest pair, the first in pair order
    nk = ncomp * ncomp
    best_i = np.full(nk, -1, np.int64)
    best_j = np.full(nk, -1, np.int64)
    best_w = np.full(nk, np.inf)
    for i in range(n):
        for j in range(i + 1, n):
            a, b = labels[i], labels[j]
            if a == b:
                continue
            key = min(a, b) * ncomp + max(a, b)
            d = math.hypot(pts[i, 0] - pts[j, 0], pts[i, 1] - pts[j, 1])
            if d < best_w[key]:
                best_w[key], best_i[key], best_j[key] = d, i, j
    # Prim from component 0 on the dense matrix of w = length + 1 (pruning._prim)
    dist = np.full((ncomp, ncomp), np.inf)
    for key in range(nk):
        if best_i[key] >= 0:
            a, b = labels[best_i[key]], labels[best_j[key]]
            dist[a, b] = dist[b, a] = best_w[key] + 1.0
    path_max = np.zeros((ncomp, ncomp))
    done = np.zeros(ncomp, np.bool_)
    done[0] = True
    near = dist[0].copy()
    src = np.zeros(ncomp, np.int64)  # the tree end of near[c]'s edge
    tree_key = np.empty(ncomp - 1, np.int64)
    for step in range(ncomp - 1):
        c, cw = -1, np.inf
        for x in range(ncomp):
            if not done[x] and near[x] < cw:
                c, cw = x, near[x]
        if c < 0:  # the candidate pairs do not connect the components
            return sub, ncomp, none, 0
        par = src[c]
        for x in range(ncomp):
            if done[x]:
                path_max[c, x] = path_max[x, c] = max(path_max[par, x], cw)
        tree_key[step] = min(par, c) * ncomp + max(par, c)
        done[c] = True
        for x in range(ncomp):
            if dist[c, x] < near[x]:
                near[x], src[x] = dist[c, x], c
    in_tree = np.zeros(nk, np.bool_)
    for step in range(ncomp - 1):
        in_tree[tree_key[step]] = True
    for key in range(nk):  # every other component pair longer than the tree path it closes
        if best_i[key] >= 0 and not in_tree[key]:
            a, b = key // ncomp, key % ncomp
            if not dist[a, b] > path_max[a, b] + margin:
                return sub, ncomp, none, 0
    # every pair within the margin of its tree edge's length must be Gabriel
    for i in range(n):
        for j in range(i + 1, n):
            a, b = labels[i], labels[j]
            if a == b:
                continue
            key = min(a, b) * ncomp + max(a, b)
            if not in_tree[key]:
                continue
            d = math.hypot(pts[i, 0] - pts[j, 0], pts[i, 1] - pts[j, 1])
            if not d <= best_w[key] + margin:
                continue
            mx, my = 0.5 * (pts[i, 0] + pts[j, 0]), 0.5 * (pts[i, 1] + pts[j, 1])
            rad = 0.5 * d + margin
            for x in range(n):
                if x != i and x != j and math.hypot(pts[x, 0] - mx, pts[x, 1] - my) <= rad:
                    return sub, ncomp, none, 0
    extra = np.empty((ncomp - 1, 2), np.int64)
    for step in range(ncomp - 1):
        key = tree_key[step]
        extra[step, 0], extra[step, 1] = best_i[key], best_j[key]
    return sub, ncomp, extra, 1


@numba.njit(cache=True)
def _fold_min_max(lo: Array, hi: Array, k: int, x: float) -> None:
    """lo[k], hi[k] = np.minimum(lo[k], x), np.maximum(hi[k], x): a NaN on either side wins."""
    if lo[k] == lo[k] and (x < lo[k] or x != x):
        lo[k] = x
    if hi[k] == hi[k] and (x > hi[k] or x != x):
        hi[k] = x


@numba.njit(cache=True)
def order_free(
    indptr: Array, indices: Array, cell_w: Array, vi: Array, pw: Array, u: Array, n_rows: int
) -> bool:
    """``pruning._order_free``: whether each vertex u[k] (a row of the CSR indptr / indices of
    its cells; its particles' weights pw[t] where vi[t] == u[k]) has non-zero terms that are
    all the same float and all cells' or all particles' (no term at all: False, as there)."""
    m = len(u)
    local = np.full(n_rows, -1, np.int64)
    for k in range(m):
        local[u[k]] = k
    lo, hi = np.full(m, np.inf), np.full(m, -np.inf)
    n_cells, n_parts = np.zeros(m, np.int64), np.zeros(m, np.int64)
    for k in range(m):
        for t in range(indptr[u[k]], indptr[u[k] + 1]):
            x = cell_w[indices[t]]
            if x != 0:
                _fold_min_max(lo, hi, k, x)
                n_cells[k] += 1
    for t in range(len(vi)):
        k = local[vi[t]]
        if k >= 0 and pw[t] != 0:
            _fold_min_max(lo, hi, k, pw[t])
            n_parts[k] += 1
    for k in range(m):
        if not (lo[k] == hi[k] and (n_cells[k] == 0 or n_parts[k] == 0)):
            return False
    return True


@numba.njit(cache=True)
def csr(edges: Array, n: int) -> tuple[Array, Array]:
    """``Graph._csr``: (indptr, indices) of the edges both ways, each row's neighbours
    ascending (np.lexsort((dst, src)) on unique pairs: the same arrays)."""
    indptr = np.zeros(n + 1, np.int64)
    for k in range(len(edges)):
        indptr[edges[k, 0] + 1] += 1
        indptr[edges[k, 1] + 1] += 1
    for v in range(n):
        indptr[v + 1] += indptr[v]
    fill = indptr[:-1].copy()
    indices = np.empty(2 * len(edges), np.int64)
    for k in range(len(edges)):
        a, b = edges[k, 0], edges[k, 1]
        indices[fill[a]] = b
        fill[a] += 1
        indices[fill[b]] = a
        fill[b] += 1
    for v in range(n):  # a row's few neighbours: insertion sort
        for i in range(indptr[v] + 1, indptr[v + 1]):
            x = indices[i]
            j = i - 1
            while j >= indptr[v] and indices[j] > x:
                indices[j + 1] = indices[j]
                j -= 1
            indices[j + 1] = x
    return indptr, indices


@numba.njit(cache=True)
def joined(sub: Array, extra: Array) -> Array:
    """The edge rows ``Graph`` makes of sub (unique rows i < j in lexicographic order: a base's
    edges between survivors) and the join's vertex pairs ``extra`` (one per component pair, so
    none is an edge of sub): each row sorted, then all rows merged in order, as np.unique of
    the keys i * V + j would order them; a repeated pair is kept once."""
    k = len(extra)
    ex = np.empty((k, 2), np.int64)
    for t in range(k):
        a, b = extra[t, 0], extra[t, 1]
        ex[t, 0], ex[t, 1] = min(a, b), max(a, b)
    for t in range(1, k):  # the join's few pairs: insertion sort, lexicographic
        x0, x1 = ex[t, 0], ex[t, 1]
        j = t - 1
        while j >= 0 and (ex[j, 0] > x0 or (ex[j, 0] == x0 and ex[j, 1] > x1)):
            ex[j + 1, 0], ex[j + 1, 1] = ex[j, 0], ex[j, 1]
            j -= 1
        ex[j + 1, 0], ex[j + 1, 1] = x0, x1
    out = np.empty((len(sub) + k, 2), np.int64)
    i = j = m = 0
    while i < len(sub) or j < k:
        if j >= k or (
            i < len(sub)
            and (sub[i, 0] < ex[j, 0] or (sub[i, 0] == ex[j, 0] and sub[i, 1] <= ex[j, 1]))
        ):
            a, b = sub[i, 0], sub[i, 1]
            i += 1
        else:
            a, b = ex[j, 0], ex[j, 1]
            j += 1
        if m == 0 or out[m - 1, 0] != a or out[m - 1, 1] != b:
            out[m, 0], out[m, 1] = a, b
            m += 1
    return out[:m].copy()


@numba.njit(cache=True)
def prune_mass(
    pts: Array,
    part_w: Array,
    lo_x: float,
    lo_y: float,
    side: float,
    nbx: int,
    nby: int,
    ptr: Array,
    vert: Array,
    vx: Array,
    vy: Array,
    rr: float,
    margin: float,
    inc_ptr: Array,
    inc_idx: Array,
    inc_data: Array,
    cell_w: Array,
    cell_terms: Array,
    act: Array,
    active: Array,
    keep: Array,
    threshold: float,
    min_vertices: int,
) -> tuple[int, Array, Array]:
    """``pruning.pruning_mass`` after its bin table: (status, mass, slack); status 0: mass is
    the answer; 1: vertex_mass is (a negative weight, a pair within the margin, a mass the
    bound cannot decide that is not order free); 2: the min_vertices largest must be checked
    on (mass, slack). The same doubles in the same order: scipy's CSR product (a running sum
    from 0.0 per row, the stored order), bincount's running sums, then mass + particles."""
    nv = len(active)
    mass = np.zeros(nv)
    terms = np.zeros(nv)
    none = np.zeros(0)
    for i in range(len(cell_w)):
        if cell_w[i] < 0:
            return 1, none, none
    for i in range(len(part_w)):
        if part_w[i] < 0:
            return 1, none, none
    for i in range(len(act)):
        terms[act[i]] = cell_terms[i]
    nonzero = False
    for i in range(len(cell_w)):
        nonzero = nonzero or cell_w[i] != 0
    if nonzero:  # else 0.0, the product's every sum
        for i in range(len(act)):
            s = 0.0
            for t in range(inc_ptr[i], inc_ptr[i + 1]):
                s += inc_data[t] * cell_w[inc_idx[t]]
            mass[act[i]] = s
    vi, pj = np.zeros(0, np.int64), np.zeros(0, np.int64)
    if len(pts):
        ok, vi, pj = vertex_pairs(pts, lo_x, lo_y, side, nbx, nby, ptr, vert, vx, vy, rr, margin)
        if not ok:
            return 1, none, none
        b = np.zeros(len(act))
        c = np.zeros(len(act), np.int64)
        for t in range(len(vi)):
            b[vi[t]] += part_w[pj[t]]
            c[vi[t]] += 1
        for i in range(len(act)):
            mass[act[i]] = mass[act[i]] + b[i]
            terms[act[i]] = terms[act[i]] + c[i]
    slack = np.empty(nv)
    for v in range(nv):
        slack[v] = 4.0 * terms[v] * 2.0**-53 * mass[v]
    free = active.copy()
    for i in range(len(keep)):
        free[keep[i]] = False
    n_unsure = 0
    unsure = np.empty(len(act), np.int64)
    for i in range(len(act)):
        v = act[i]
        sure = (mass[v] - slack[v] >= threshold) or (mass[v] + slack[v] < threshold)
        if free[v] and not sure:
            unsure[n_unsure] = i
            n_unsure += 1
    if n_unsure:
        pw = np.empty(len(pj))
        for t in range(len(pj)):
            pw[t] = part_w[pj[t]]
        if not order_free(inc_ptr, inc_idx, cell_w, vi, pw, unsure[:n_unsure], len(act)):
            return 1, none, none
    alive = np.empty(nv, np.bool_)
    for v in range(nv):
        alive[v] = active[v] and mass[v] >= threshold
    for i in range(len(keep)):  # kept whatever their mass
        alive[keep[i]] = True
    if alive.sum() < min_vertices and len(act) > min_vertices:
        return 2, mass, slack
    return 0, mass, slack


@numba.njit(cache=True)
def sub_km(
    indptr: Array, indices: Array, b_indptr: Array, b_indices: Array, b_km: Array
) -> tuple[Array, Array]:
    """Per CSR entry v -> u of a subgraph, the value of the same entry of the base's CSR (a
    row's few neighbours scanned), NaN where the base has no such edge (a join); and those
    entries' rows (entry, v, u)."""
    km = np.empty(len(indices))
    miss = np.empty((len(indices), 3), np.int64)
    m = 0
    for v in range(len(indptr) - 1):
        for t in range(indptr[v], indptr[v + 1]):
            u = indices[t]
            km[t] = np.nan
            for s in range(b_indptr[v], b_indptr[v + 1]):
                if b_indices[s] == u:
                    km[t] = b_km[s]
                    break
            if km[t] != km[t]:
                miss[m, 0], miss[m, 1], miss[m, 2] = t, v, u
                m += 1
    return km, miss[:m]
