"""Dynamic path-planning graphs G_k (Collins, Riehl & Vegdahl, SPIE 2007, Section 2.7).

G_k is the base lattice (:mod:`searchopt.graph`) without the vertices whose nearby target-state
mass (:func:`vertex_mass`, computed cheaply for the decision by :func:`pruning_mass`) is below
a threshold, its components joined by the shortest edges between them (:func:`dynamic_graph`).
Positions stay the base's, so vertex indices are stable and only ``active`` changes.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.sparse import coo_matrix, csr_matrix
from scipy.sparse.csgraph import minimum_spanning_tree
from scipy.spatial import Delaunay, QhullError, cKDTree

from . import jit
from .graph import SUBGRAPH_OF, BoolArray, FloatArray, Graph, IntArray, _n_components


def vertex_mass(
    graph: Graph, points: npt.ArrayLike, weights: npt.ArrayLike, r_for: float
) -> FloatArray:
    """Target-state mass within ``r_for`` (inclusive) of each vertex; 0 for inactive vertices.

    This is the reward near a candidate waypoint used to prune vertices in Section 2.7.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    mass = np.zeros(graph.positions.shape[0])
    act = np.flatnonzero(graph.active)
    if act.size == 0 or pts.shape[0] == 0:
        return mass
    sdm = cKDTree(graph.positions[act]).sparse_distance_matrix(
        cKDTree(pts), r_for, output_type="ndarray"
    )
    mass[act] = np.bincount(sdm["i"], weights=w[sdm["j"]], minlength=act.size)
    return mass


def pruning_mass(
    graph: Graph,
    cells: FloatArray,
    cell_w: FloatArray,
    parts: FloatArray,
    part_w: FloatArray,
    r_for: float,
    threshold: float,
    keep: Sequence[int],
    min_vertices: int,
) -> FloatArray:
    """A vertex mass with which :func:`dynamic_graph` keeps exactly the vertices it keeps with
    ``vertex_mass(graph, [cells, parts], [cell_w, part_w], r_for)``, and cheaply.

    The cell part is one sparse product with the (vertex, cell) pairs within r_for, found once
    per graph and grid by the same kd-tree test; the particles are joined afresh, by a bin table
    of the vertices (:class:`_VertexBins`: the kd-tree's pairs, or vertex_mass when a pair is
    within rounding of r_for). The sum then
    runs in another order than vertex_mass's, so it may differ in the last bits: by at most
    ``4 n u`` of itself for n non-negative terms (u = 2^-53, a bound for any summation order).
    Every decision dynamic_graph takes (mass >= threshold; the min_vertices largest) is checked
    to hold for every mass within that bound; when one does not, vertex_mass itself is returned.
    """
    act = np.flatnonzero(graph.active)

    def exact() -> FloatArray:
        pts, w = np.concatenate([cells, parts]), np.concatenate([cell_w, part_w])
        return vertex_mass(graph, pts, w, r_for)

    if act.size == 0 or r_for <= 0:
        return exact()
    if jit.started():  # the same doubles and decisions in one pass (searchopt._jit_graph)
        args = (cells, cell_w, parts, part_w, r_for, threshold, keep, min_vertices)
        return _compiled_mass(graph, act, *args, exact)
    if (cell_w < 0).any() or (part_w < 0).any():
        return exact()
    inc, bins = _cell_incidence(graph, cells, r_for)
    mass = np.zeros(graph.positions.shape[0])
    terms = np.zeros(graph.positions.shape[0])
    terms[act] = bins.cell_terms
    if cell_w.any():  # else 0.0, the product's every sum (grid_mass = 0: no mass on the grid)
        mass[act] = inc @ cell_w
    if len(parts):
        near = bins.pairs(parts)
        if near is None:  # a particle within rounding of some vertex's r_for
            return exact()
        vi, pj = near
        mass[act] += np.bincount(vi, weights=part_w[pj], minlength=act.size)
        terms[act] += np.bincount(vi, minlength=act.size)
    else:
        vi, pj = np.zeros(0, np.int64), np.zeros(0, np.int64)
    slack = 4.0 * terms * 2.0**-53 * mass
    free = graph.active.copy()
    free[np.asarray(keep, np.int64)] = False  # kept whatever their mass
    sure = (mass - slack >= threshold) | (mass + slack < threshold)
    if not sure[free].all():
        unsure = np.flatnonzero(~sure[act] & free[act])  # local (act) indices
        if not _order_free(inc, cell_w, vi, part_w[pj], unsure):
            return exact()
    alive = graph.active & (mass >= threshold)
    alive[np.asarray(keep, np.int64)] = True
    if alive.sum() < min_vertices and act.size > min_vertices:
        return _largest_clear(act, mass, slack, min_vertices, exact)
    return mass


def _largest_clear(
    act: IntArray,
    mass: FloatArray,
    slack: FloatArray,
    min_vertices: int,
    exact: Callable[[], FloatArray],
) -> FloatArray:
    """mass when its min_vertices largest are a clear cut whatever the rounding, else exact()."""
    order = act[np.argsort(-mass[act], kind="stable")]
    top, rest = order[:min_vertices], order[min_vertices:]
    if not (mass - slack)[top].min() > (mass + slack)[rest].max():
        return exact()
    return mass


def _compiled_mass(
    graph: Graph,
    act: IntArray,
    cells: FloatArray,
    cell_w: FloatArray,
    parts: FloatArray,
    part_w: FloatArray,
    r_for: float,
    threshold: float,
    keep: Sequence[int],
    min_vertices: int,
    exact: Callable[[], FloatArray],
) -> FloatArray:
    """pruning_mass's numpy steps after the bin table in one compiled call (``prune_mass``;
    act: the active vertices): the same product, sums, bound and decisions, so the same mass
    or the same fallback."""
    inc, bins = _cell_incidence(graph, cells, r_for)
    status, mass, slack = jit.compiled_graph().prune_mass(
        np.ascontiguousarray(parts, float).reshape(-1, 2),
        np.ascontiguousarray(part_w, float),
        *bins.kernel_args(),
        inc.indptr,
        inc.indices,
        inc.data,
        np.ascontiguousarray(cell_w, float),
        bins.cell_terms,
        act,
        graph.active,
        np.asarray(keep, np.int64),
        threshold,
        min_vertices,
    )
    if status == 1:
        return exact()
    if status == 2:
        return _largest_clear(act, mass, slack, min_vertices, exact)
    out: FloatArray = mass
    return out


def _order_free(inc: Any, cell_w: FloatArray, vi: IntArray, pw: FloatArray, u: IntArray) -> bool:
    """Whether the masses of the (local) vertices ``u`` are vertex_mass's bit for bit.

    They are when each one's non-zero terms are all the same float and all cells' or all
    particles': a sum of k equal terms is the same in every order, and zeros (of either sign,
    added to a non-negative partial sum from +0.0) change no partial sum. That is the usual tie
    at the threshold: k untouched particles of weight 1/N_p whose sum is the threshold
    (15 x 1/1500 = 0.01 on the paper scenario), where the bound alone cannot decide.
    """
    if jit.started():  # the same test (searchopt._jit_graph), without scipy's row slicing
        ok: bool = jit.compiled_graph().order_free(
            inc.indptr, inc.indices, cell_w, vi, pw, u, inc.shape[0]
        )
        return ok
    sub = inc[u]  # CSR rows of u: their cells
    cw = cell_w[sub.indices]
    c_own = np.repeat(np.arange(u.size), np.diff(sub.indptr))
    local = np.full(inc.shape[0], -1, np.int64)
    local[u] = np.arange(u.size)
    p_own = local[vi]
    p_own, p_w = p_own[p_own >= 0], pw[p_own >= 0]
    own = np.concatenate([c_own[cw != 0], p_own[p_w != 0]])
    val = np.concatenate([cw[cw != 0], p_w[p_w != 0]])
    lo, hi = np.full(u.size, np.inf), np.full(u.size, -np.inf)
    np.minimum.at(lo, own, val)
    np.maximum.at(hi, own, val)
    n_cells = np.bincount(c_own[cw != 0], minlength=u.size)
    n_parts = np.bincount(p_own[p_w != 0], minlength=u.size)
    one_kind = (n_cells == 0) | (n_parts == 0)
    return bool(((lo == hi) & one_kind).all())


_INCIDENCE: weakref.WeakKeyDictionary[Graph, dict[Any, Any]] = weakref.WeakKeyDictionary()


def _cell_incidence(graph: Graph, cells: FloatArray, r_for: float) -> tuple[Any, _VertexBins]:
    """The CSR (vertex, cell) pairs within r_for (kd-tree test) and the vertices' bin table."""
    memo = _INCIDENCE.setdefault(graph, {})
    last = memo.get("last")  # the belief's own read-only centres: no need to read them again
    if last is not None and last[0] is cells and last[1] == r_for and not cells.flags.writeable:
        hit: tuple[Any, _VertexBins] = last[2]
        return hit
    key = (cells.tobytes(), r_for)
    if key not in memo:
        memo.clear()
        act = np.flatnonzero(graph.active)
        tree = cKDTree(graph.positions[act])
        sdm = tree.sparse_distance_matrix(cKDTree(cells), r_for, output_type="ndarray")
        inc = csr_matrix(
            (np.ones(len(sdm)), (sdm["i"], sdm["j"])), shape=(act.size, cells.shape[0])
        )
        bins = _VertexBins(graph.positions[act], r_for, np.diff(inc.indptr).astype(float))
        memo[key] = (inc, bins)
    out: tuple[Any, _VertexBins] = memo[key]
    memo["last"] = (cells, r_for, out)
    return out


class _VertexBins:
    """The (vertex, point) pairs within ``r`` (inclusive) of fixed vertices (one or more), binned.

    Square bins of side r / 2; each vertex is listed in every bin its disc's bounding square
    (widened by ``slack``, far above rounding) touches, so a point's own bin lists every vertex
    within r of it. Pairs are decided on d^2 = dx^2 + dy^2 against r^2, the kd-tree's test;
    a pair within ``margin`` of r^2 (far above either test's rounding) is not decided: then
    :meth:`pairs` returns None and the caller asks the kd-tree. Building a kd-tree of the
    particles and joining two trees was 4x the time of this for the paper's 1500 particles.
    """

    def __init__(self, pos: FloatArray, r: float, cell_terms: FloatArray) -> None:
        self.r, self.cell_terms = r, cell_terms
        self.x, self.y = pos[:, 0].copy(), pos[:, 1].copy()  # contiguous for the gathers
        span = float(np.abs(pos).max()) + r
        self.margin = 1e-12 * span * span
        self.slack = 1e-6 * span + self.margin / r  # beyond any point a margin within reach
        extent = float((pos.max(axis=0) - pos.min(axis=0)).max()) + 2 * r
        self.side = max(r / 2.0, extent / 512)  # at most 512 x 512 bins, whatever r
        self.lo = pos.min(axis=0) - r - self.slack
        first = np.floor((pos - r - self.slack - self.lo) / self.side).astype(np.int64)
        last = np.floor((pos + r + self.slack - self.lo) / self.side).astype(np.int64)
        self.shape = last.max(axis=0, initial=0) + 1  # bins per axis (x, y)
        span_x, span_y = (last - first + 1).T
        count = span_x * span_y
        v = np.repeat(np.arange(len(pos)), count)
        k = np.arange(v.size) - np.repeat(np.cumsum(count) - count, count)  # rank in its block
        bx = first[v, 0] + k % span_x[v]
        by = first[v, 1] + k // span_x[v]
        bid = by * self.shape[0] + bx
        order = np.argsort(bid, kind="stable")
        n_bins = int(self.shape[0] * self.shape[1])
        self.ptr = np.concatenate([[0], np.cumsum(np.bincount(bid, minlength=n_bins))])
        self.vert = v[order]

    def kernel_args(self) -> tuple[Any, ...]:
        """The bin table as the compiled kernels take it (``vertex_pairs``, ``prune_mass``):
        lower corner, side, bins per axis, CSR of vertices per bin, their x / y, r^2, margin."""
        sx, sy = int(self.shape[0]), int(self.shape[1])
        rr = self.r * self.r
        return (
            self.lo[0],
            self.lo[1],
            self.side,
            sx,
            sy,
            self.ptr,
            self.vert,
            self.x,
            self.y,
            rr,
            self.margin,
        )

    def pairs(self, pts: FloatArray) -> tuple[IntArray, IntArray] | None:
        """(vertex, point) index pairs with the point within r of the vertex, or None."""
        if jit.started():  # the same pairs in the same order (searchopt._jit_graph)
            ok, vi, pj = jit.compiled_graph().vertex_pairs(
                np.ascontiguousarray(pts, float), *self.kernel_args()
            )
            return (vi, pj) if ok else None
        cell = (pts - self.lo) / self.side  # clipped to >= 0 before the cast: a floor
        ix = np.clip(cell[:, 0], 0, self.shape[0] - 1).astype(np.int64)
        iy = np.clip(cell[:, 1], 0, self.shape[1] - 1).astype(np.int64)
        b = iy * self.shape[0] + ix
        start = self.ptr[b]
        count = self.ptr[b + 1] - start
        pj = np.repeat(np.arange(len(pts)), count)
        vi = self.vert[np.arange(pj.size) + np.repeat(start + count - np.cumsum(count), count)]
        dx = self.x[vi] - pts[:, 0][pj]
        dy = self.y[vi] - pts[:, 1][pj]
        d2 = dx * dx + dy * dy
        rr = self.r * self.r
        if (np.abs(d2 - rr) <= self.margin).any():
            return None
        ok = d2 <= rr
        return vi[ok], pj[ok]


def dynamic_graph(
    base: Graph,
    mass: npt.ArrayLike,
    threshold: float,
    keep: Sequence[int],
    min_vertices: int = 12,
) -> Graph:
    """Dynamic path-planning graph ``G_k`` (Section 2.7; Section 3.1 step 3).

    Deletes active base vertices with ``mass[v] < threshold`` except ``keep`` (agents' current
    and committed waypoints); if fewer than ``min_vertices`` survive, the ``min_vertices``
    highest-mass active vertices (ties: lower index) are kept too.  Survivors keep their base
    edges and the components are joined Kruskal-style by the shortest Delaunay edges between
    different components (an MST of the component graph; all survivor pairs are candidates when
    there are < 3 survivors or Qhull fails).  Shortest cut edges are Gabriel, hence Delaunay,
    edges, so this equals Kruskal over all pairs.
    """
    m = np.asarray(mass, dtype=np.float64).reshape(-1)
    keep_idx = np.asarray(keep, dtype=np.int64).reshape(-1)
    if m.shape[0] != base.positions.shape[0]:
        raise ValueError("mass must have one entry per base vertex")
    if keep_idx.size and (keep_idx.min() < 0 or keep_idx.max() >= m.size):
        raise ValueError("keep vertex out of range")
    if not base.active[keep_idx].all():
        raise ValueError("keep vertices must be active in the base graph")
    alive = base.active & (m >= threshold)
    alive[keep_idx] = True
    if alive.sum() < min_vertices:
        cand = np.flatnonzero(base.active)
        alive[cand[np.argsort(-m[cand], kind="stable")[:min_vertices]]] = True
    # G_k is a function of the surviving vertices alone: a replan that keeps the same ones
    # (a third of them on the paper scenario) gets the same graph without the join
    key = alive.tobytes()
    last = _LAST.get(base)
    if last is not None and last[0] == key:
        return last[1]
    g = _surviving(base, alive)
    _LAST[base] = (key, g)
    return g


_LAST: weakref.WeakKeyDictionary[Graph, tuple[bytes, Graph]] = weakref.WeakKeyDictionary()


SMALL = 256  # survivors up to which every pair is a candidate join (a 2 ms Delaunay otherwise)
PRIM = 64  # components up to which the join's spanning tree is found here (not by scipy)


def _surviving(base: Graph, alive: BoolArray) -> Graph:
    """The graph on the ``alive`` vertices of ``base``, components joined (see dynamic_graph).

    Up to SMALL survivors the join is tried on all pairs: when the components' spanning tree
    on them is unique, it is the one on the Delaunay edges too (each of its edges is the one
    shortest across a cut, so every shortest pair of its two components is Gabriel, hence
    Delaunay; every other pair is strictly the longest of a cycle either way), so the Delaunay
    step (and scipy's tie order) is skipped.
    """
    if jit.started():  # the same edges, components and join (searchopt._jit_graph)
        sub, ncomp, extra, done = jit.compiled_graph().survivors(
            base.edges, alive, base.positions, SMALL, PRIM
        )
        if done:
            if ncomp > 1:  # the rows Graph() would make of sub and the join's pairs
                sub = jit.compiled_graph().joined(sub, np.flatnonzero(alive)[extra])
            return _graph(base, sub, alive, True)
    idx = np.flatnonzero(alive)
    sub = base.edges[alive[base.edges].all(axis=1)]
    local = np.searchsorted(idx, sub)
    ncomp, labels = _n_components(idx.size, local)
    if ncomp > 1:
        pts = base.positions[idx]
        extra = None
        if idx.size <= SMALL and ncomp <= PRIM:
            extra = _join(pts, labels, ncomp, _all_pairs(idx.size), only_unique=True)
        if extra is None:
            extra = _join_components(pts, labels, ncomp, _delaunay_pairs(pts))
        if extra.shape[0] != ncomp - 1:  # points dropped by Qhull (duplicates): use all pairs
            extra = _join_components(pts, labels, ncomp, _all_pairs(idx.size))
        sub = np.concatenate([sub, idx[extra]])
    return _graph(base, sub, alive, ncomp <= 1)


def _graph(base: Graph, edges: IntArray, alive: BoolArray, kept: bool) -> Graph:
    """G_k on ``alive`` with ``edges``; ``kept``: they already are what Graph() would make
    of them (the base's own edges between survivors, in the base's order, which are unique
    rows i < j in lexicographic order, with the join's pairs merged in by ``joined``), so the
    checks and copies are skipped."""
    if kept and edges.dtype == np.int64 and alive.dtype == np.bool_:
        g = Graph._canonical(base.positions, edges, alive, "dynamic")
    else:
        g = Graph(base.positions, edges, alive, "dynamic")
    g.__dict__["xy"] = base.xy  # a copy of the base's positions: the same list of them
    SUBGRAPH_OF[g] = weakref.ref(base)  # its edge lengths are the base's (routes.py)
    return g


def _all_pairs(n: int) -> IntArray:
    return np.column_stack(np.triu_indices(n, k=1)).astype(np.int64)


def _delaunay_pairs(pts: FloatArray) -> IntArray:
    """Unique edges of the Delaunay triangulation of ``pts`` (all pairs if Qhull fails)."""
    if pts.shape[0] < 3:
        return _all_pairs(pts.shape[0])
    try:
        simp = Delaunay(pts).simplices
    except QhullError:
        return _all_pairs(pts.shape[0])
    tri = np.sort(np.concatenate([simp[:, [0, 1]], simp[:, [1, 2]], simp[:, [0, 2]]]), axis=1)
    key = np.unique(tri[:, 0].astype(np.int64) * pts.shape[0] + tri[:, 1])  # lexicographic
    return np.column_stack([key // pts.shape[0], key % pts.shape[0]])


def _join_components(pts: FloatArray, labels: IntArray, ncomp: int, cand: IntArray) -> IntArray:
    """Shortest candidate edges forming a spanning tree over the components (Kruskal)."""
    out = _join(pts, labels, ncomp, cand)
    assert out is not None  # only only_unique refuses
    return out


def _join(
    pts: FloatArray, labels: IntArray, ncomp: int, cand: IntArray, only_unique: bool = False
) -> IntArray | None:
    """Shortest candidate edges forming a spanning tree over the components (Kruskal).

    Per pair of components its shortest candidate (ties: the first in ``cand``'s order); with
    at most PRIM components the tree is found by Prim on the dense component matrix, and kept
    when it is the only minimum spanning tree; else scipy's minimum_spanning_tree finds one
    (ties broken its way). ``only_unique``: None instead of scipy's tree.
    """
    la, lb = labels[cand[:, 0]], labels[cand[:, 1]]
    cross = la != lb
    cand, la, lb = cand[cross], la[cross], lb[cross]
    length = np.hypot(*(pts[cand[:, 0]] - pts[cand[:, 1]]).T)
    order = np.argsort(length, kind="stable")
    key = np.minimum(la, lb) * ncomp + np.maximum(la, lb)
    _, first = np.unique(key[order], return_index=True)
    best = order[first]  # shortest candidate per component pair, sorted by key
    wt = length[best]
    if ncomp <= PRIM:
        # only_unique: the tree must be the only one by more than rounding, and every pair
        # within rounding of the shortest of its two components' must be Gabriel (lattices
        # have exact ties that rounding breaks: Delaunay holds all of them, or the choice
        # among them could differ)
        margin = 1e-9 * (1.0 + float(np.abs(pts).max())) if only_unique else 0.0
        rows, unique = _prim(ncomp, la[best], lb[best], wt + 1.0, margin)  # scipy's weights
        if unique and only_unique:
            tied = length <= wt[np.searchsorted(key[best], key)] + margin
            in_tree = np.zeros(ncomp * ncomp, bool)
            in_tree[key[best[rows]]] = True
            tied &= in_tree[key]
            unique = _gabriel(pts, cand[tied], margin)
        if unique:  # then any algorithm finds this tree, whatever its tie order
            return np.asarray(cand[best[rows]], dtype=np.int64)
    if only_unique:
        return None
    # +1: csgraph ignores zero weights; a constant shift leaves every spanning tree's rank order.
    w = coo_matrix((wt + 1.0, (la[best], lb[best])), shape=(ncomp, ncomp))
    tree = minimum_spanning_tree(w).tocoo()
    row, col = tree.row.astype(np.int64), tree.col.astype(np.int64)
    tkey = np.minimum(row, col) * ncomp + np.maximum(row, col)
    return np.asarray(cand[best[np.searchsorted(key[best], tkey)]], dtype=np.int64)


def _gabriel(pts: FloatArray, pairs: IntArray, margin: float) -> bool:
    """Whether every pair's diametral disc, widened by ``margin``, holds no other point (then
    the pair is an edge of every Delaunay triangulation of ``pts``)."""
    mid = 0.5 * (pts[pairs[:, 0]] + pts[pairs[:, 1]])
    rad = 0.5 * np.hypot(*(pts[pairs[:, 0]] - pts[pairs[:, 1]]).T)
    d = np.hypot(pts[None, :, 0] - mid[:, None, 0], pts[None, :, 1] - mid[:, None, 1])
    inside = d <= (rad + margin)[:, None]
    inside[np.arange(len(pairs)), pairs[:, 0]] = False
    inside[np.arange(len(pairs)), pairs[:, 1]] = False
    return not inside.any()


def _prim(
    n: int, a: IntArray, b: IntArray, w: FloatArray, margin: float = 0.0
) -> tuple[IntArray, bool]:
    """Rows of the edges ``(a, b, w)`` forming a minimum spanning tree of nodes 0..n-1, grown
    from node 0 (fewer than n - 1 when the edges do not connect them), and whether it is the
    only one: every other edge longer by more than ``margin`` than each tree edge on the tree
    path it closes.
    """
    dist = np.full((n, n), np.inf)
    via = np.full((n, n), -1, np.int64)
    dist[a, b] = dist[b, a] = w
    via[a, b] = via[b, a] = np.arange(len(w))
    path_max = np.zeros((n, n))  # longest tree edge on the tree path between two tree nodes
    done = np.zeros(n, bool)
    done[0] = True
    near, edge = dist[0].copy(), via[0].copy()
    out = []
    for _ in range(n - 1):  # n components (a few): each step is vectorised over them
        c = int(np.argmin(np.where(done, np.inf, near)))
        if done[c] or not np.isfinite(near[c]):
            break
        e = int(edge[c])
        parent = int(a[e]) if int(b[e]) == c else int(b[e])
        path_max[c, done] = path_max[done, c] = np.maximum(path_max[parent, done], w[e])
        out.append(e)
        done[c] = True
        closer = dist[c] < near
        near[closer], edge[closer] = dist[c][closer], via[c][closer]
    rows = np.asarray(out, dtype=np.int64)
    other = np.ones(len(w), bool)
    other[rows] = False
    unique = len(rows) == n - 1 and bool((w[other] > path_max[a[other], b[other]] + margin).all())
    return rows, unique
