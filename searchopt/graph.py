"""Path-planning graphs for GBMPS (Collins, Riehl & Vegdahl, SPIE 2007), lengths in km.

Sections 2.6 / 3.1 step 1: base graphs with every point of ``R`` within ``r_for`` of an edge
(:func:`hex_lattice`; :func:`square_lattice`, the Table 2 row 1 baseline).  The dynamic graphs
``G_k`` of Section 2.7, which keep the base ``positions`` so vertex indices are stable and only
``active`` changes, are built in :mod:`searchopt.pruning`.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from . import jit

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True, eq=False)
class Graph:
    """Undirected planar path-planning graph (Section 2.6); vertices are candidate waypoints.

    ``positions`` holds *all* base-graph vertices; ``active`` marks those present in this graph
    and ``edges`` (rows ``i < j``, unique, between active vertices) its edge set.  Arrays are
    copied, canonicalised and made read-only on construction.  Equality/hash are by identity.
    """

    positions: FloatArray
    edges: IntArray
    active: BoolArray
    kind: str

    def __post_init__(self) -> None:
        pos = np.array(self.positions, dtype=np.float64).reshape(-1, 2)
        act = np.array(self.active, dtype=bool).reshape(-1)
        e = np.sort(np.array(self.edges, dtype=np.int64).reshape(-1, 2), axis=1)
        if act.shape[0] != pos.shape[0] or not np.isfinite(pos).all():
            raise ValueError("positions must be finite (V, 2) and active must be (V,)")
        if e.size and ((e[:, 0] == e[:, 1]).any() or e.min() < 0 or e.max() >= len(pos)):
            raise ValueError("edges must join two distinct existing vertices")
        # unique rows in lexicographic order, as np.unique(axis=0) (5x its speed on G_k)
        key = np.unique(e[:, 0] * len(pos) + e[:, 1])
        e = np.column_stack([key // len(pos), key % len(pos)]).reshape(-1, 2)
        if not act[e].all():
            raise ValueError("edges must join active vertices")
        for name, arr in (("positions", pos), ("edges", e), ("active", act)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def _canonical(
        cls, positions: FloatArray, edges: IntArray, active: BoolArray, kind: str
    ) -> Graph:
        """A graph from arrays that already are what construction makes of them (finite (V, 2)
        float64 positions, a (V,) bool mask, int64 edge rows i < j, unique, in lexicographic
        order, between active vertices), neither copied nor checked: a G_k with a subset of
        its validated base's edges (``pruning._graph``; tests/test_graph_kernels.py compares
        it with the checked construction). The arrays are made read-only."""
        g = object.__new__(cls)
        for name, arr in (("positions", positions), ("edges", edges), ("active", active)):
            arr.setflags(write=False)
            object.__setattr__(g, name, arr)
        object.__setattr__(g, "kind", kind)
        return g

    @cached_property
    def _csr(self) -> tuple[IntArray, IntArray]:
        """CSR adjacency ``(indptr, indices)`` with each row's neighbours sorted."""
        if jit.started():  # the same arrays by one compiled pass (searchopt._jit_graph)
            out: tuple[IntArray, IntArray] = jit.compiled_graph().csr(
                self.edges, self.positions.shape[0]
            )
            return out
        src = np.concatenate([self.edges[:, 0], self.edges[:, 1]])
        dst = np.concatenate([self.edges[:, 1], self.edges[:, 0]])
        order = np.lexsort((dst, src))
        counts = np.bincount(src, minlength=self.positions.shape[0])
        indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        return indptr, dst[order]

    @cached_property
    def adjacency(self) -> tuple[list[int], list[int]]:
        """The CSR adjacency as Python lists (row starts, neighbours): vertex v's sorted
        neighbours are ``nb[start[v] : start[v + 1]]`` (for walks built in Python)."""
        indptr, indices = self._csr
        return indptr.tolist(), indices.tolist()

    @cached_property
    def xy(self) -> list[list[float]]:
        """``positions`` as a list of [x, y] floats (for arithmetic in Python)."""
        out: list[list[float]] = self.positions.tolist()
        return out

    def neighbors(self, v: int) -> IntArray:
        """Sorted indices of the vertices adjacent to ``v``."""
        indptr, indices = self._csr
        return indices[indptr[v] : indptr[v + 1]]

    def has_edge(self, u: int, v: int) -> bool:
        """Whether ``(u, v)`` is an edge of this graph."""
        nb = self.neighbors(u)
        k = int(np.searchsorted(nb, v))
        return k < nb.size and int(nb[k]) == v

    def edge_length(self, u: int, v: int) -> float:
        """Euclidean distance between vertices ``u`` and ``v`` (need not be an edge)."""
        return float(np.hypot(*(self.positions[u] - self.positions[v])))

    def is_connected(self) -> bool:
        """Whether the active vertices form one connected component (vacuously true if <= 1)."""
        idx = np.flatnonzero(self.active)
        return idx.size <= 1 or _n_components(idx.size, np.searchsorted(idx, self.edges))[0] == 1

    def to_dict(self) -> dict[str, Any]:
        """JSON-able representation (nested lists); :meth:`from_dict` inverts it exactly."""
        arrays = {k: getattr(self, k).tolist() for k in ("positions", "edges", "active")}
        return {"kind": self.kind, **arrays}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Graph:
        """Rebuild a graph from :meth:`to_dict` output."""
        pos = np.array(d["positions"], dtype=np.float64).reshape(-1, 2)
        return cls(pos, np.array(d["edges"], dtype=np.int64), np.array(d["active"]), d["kind"])


# a G_k -> its base lattice (weakly both ways: G_k's edges are the base's between survivors,
# plus the join's; routes._adjacency_km reads the base's edge lengths)
SUBGRAPH_OF: weakref.WeakKeyDictionary[Graph, weakref.ref[Graph]] = weakref.WeakKeyDictionary()


def _n_components(n: int, edges: IntArray) -> tuple[int, IntArray]:
    """Connected components of the graph on ``0..n-1`` with the given edge rows, labelled in
    the order of their smallest vertex (scipy's connected_components labels, whose MST tie
    order _join_components inherits): hooking to the smaller root, then pointer jumping, until
    every edge has one root (vectorised; scipy's input checks were 3x the work on G_k)."""
    p = np.arange(n)
    u, v = edges[:, 0], edges[:, 1]
    while True:
        pu, pv = p[u], p[v]
        if (pu == pv).all():
            break
        m = np.minimum(pu, pv)  # p[x] <= x throughout, so each component's root is its minimum
        np.minimum.at(p, pu, m)
        np.minimum.at(p, pv, m)
        while True:
            pp = p[p]
            if (pp == p).all():
                break
            p = pp
    root = p == np.arange(n)
    rank = np.cumsum(root) - 1
    return int(root.sum()), rank[p].astype(np.int64)


def _box(width: float, height: float, r_for: float, origin: Sequence[float]) -> FloatArray:
    if width <= 0 or height <= 0 or r_for <= 0:
        raise ValueError("width, height and r_for must be positive")
    return np.array([[origin[0], origin[1]], [origin[0] + width, origin[1] + height]], float)


def hex_lattice(
    width: float, height: float, r_for: float, origin: Sequence[float] = (0.0, 0.0)
) -> Graph:
    """Degree-3 hexagonal lattice base graph covering ``R`` (Sections 2.6, 2.7, 3.1 step 1).

    Pointy-top honeycomb, edge ``a = 2 r_for / sqrt(3)``: hexagons are ``2 r_for`` (the FOR
    diameter) across flats, inradius ``r_for``; a hexagon centre is at the centre of ``R``.
    Boundary (documented deviation): lattice edges are clipped to ``R`` (stubs < ``a`` ending in
    new vertices on ``dR``) and consecutive vertices along each side, plus the 4 corners, are
    joined by perimeter edges (<= ``2a``).  Every cell ``hexagon ∩ R`` is then bounded by edges,
    so the coverage condition holds exactly up to ``dR``.  Interior vertices have degree 3,
    boundary ones 3 too (stub + 2 perimeter) except corners and lattice vertices on ``dR``.
    """
    box = _box(width, height, r_for, origin)
    lo, hi = box
    tol = 1e-9 * max(width, height, r_for)
    a = 2.0 * r_for / np.sqrt(3.0)
    centre = box.mean(axis=0)
    # Vertex rows y = c_y + 1.5 a j -/+ a/2 at x = c_x + r_for k with k + j odd.
    nj = int(np.ceil(height / (1.5 * a))) + 2
    nk = int(np.ceil(width / r_for)) + 2
    grid = np.meshgrid(np.arange(-nj, nj + 1), np.arange(-nk, nk + 1), [-0.5, 0.5])
    j, k, half = (g.ravel() for g in grid)
    pts = (centre + np.column_stack([r_for * k, a * (1.5 * j + half)]))[(j + k) % 2 == 1]
    pairs = cKDTree(pts).query_pairs(1.01 * a, output_type="ndarray").astype(np.int64)
    pts = _snap(pts, box, tol)
    inside = ((pts >= lo) & (pts <= hi)).all(axis=1)
    # Liang-Barsky clipping of every lattice segment u + t (v - u), t in [t0, t1].
    u, d = pts[pairs[:, 0]], pts[pairs[:, 1]] - pts[pairs[:, 0]]
    p = np.concatenate([-d, d], axis=1)
    q = np.concatenate([u - lo, hi - u], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = q / p
    t0 = np.where(p < 0, ratio, 0.0).max(axis=1, initial=0.0)
    t1 = np.where(p > 0, ratio, 1.0).min(axis=1, initial=1.0)
    ok = ((p != 0) | (q >= 0)).all(axis=1) & ((t1 - t0) * a > tol)
    pairs, u, d, t0, t1 = pairs[ok], u[ok], d[ok], t0[ok], t1[ok]
    new_pts = _snap(np.concatenate([u + t0[:, None] * d, u + t1[:, None] * d]), box, tol)
    keep_new = ~inside[pairs.T.reshape(-1)]
    ids = np.cumsum(keep_new) - 1 + len(pts)
    ends = np.where(keep_new, ids, pairs.T.reshape(-1)).reshape(2, -1).T
    corners = np.array([lo, [hi[0], lo[1]], [lo[0], hi[1]], hi])
    all_pts = np.concatenate([pts, new_pts[keep_new]])
    near = cKDTree(all_pts).query(corners)[0] <= tol
    all_pts = np.concatenate([all_pts, corners[~near]])
    used = np.concatenate([inside, np.ones(len(all_pts) - len(pts), bool)])
    order = np.flatnonzero(used)[np.lexsort(all_pts[used].T)]  # row-major (by y, then x)
    remap = np.full(len(all_pts), -1, np.int64)
    remap[order] = np.arange(order.size)
    final = all_pts[order]
    edges = np.concatenate([remap[ends], _perimeter(final, box)])
    return Graph(final, edges, np.ones(len(final), bool), "hex")


def _snap(pts: FloatArray, box: FloatArray, tol: float) -> FloatArray:
    """Put coordinates within ``tol`` of a side of ``box`` exactly on that side."""
    out = pts.copy()
    for b in box:
        out = np.where(np.abs(out - b) <= tol, b, out)
    return out


def _perimeter(pts: FloatArray, box: FloatArray) -> IntArray:
    """Edges joining consecutive vertices along each side of the rectangle ``box``."""
    rows = []
    for axis in (0, 1):
        for side in box[:, axis]:
            idx = np.flatnonzero(pts[:, axis] == side)
            idx = idx[np.argsort(pts[idx, 1 - axis], kind="stable")]
            rows.append(np.column_stack([idx[:-1], idx[1:]]))
    return np.concatenate(rows).astype(np.int64)


def square_lattice(
    width: float, height: float, r_for: float, origin: Sequence[float] = (0.0, 0.0)
) -> Graph:
    """Static square-lattice baseline (Table 2, row 1), spacing ``2 r_for``, degree <= 4.

    Grid lines every ``2 r_for`` from the origin, plus a closing line on the far side of ``R``
    when the size is not a multiple (last spacing smaller): cells have sides <= ``2 r_for``, so
    every point is within ``r_for`` of an edge (Section 3.1 step 1).
    """
    box = _box(width, height, r_for, origin)
    s, tol = 2.0 * r_for, 1e-9 * max(width, height, r_for)
    axes = []
    for lo, hi in box.T:
        ticks = np.minimum(lo + s * np.arange(int(np.floor((hi - lo) / s + 1e-9)) + 1), hi)
        axes.append(np.append(ticks, hi) if hi - ticks[-1] > tol else ticks)
    nx_, ny_ = len(axes[0]), len(axes[1])
    gx, gy = np.meshgrid(axes[0], axes[1])  # vertex id = iy * nx_ + ix (row-major)
    ids = np.arange(nx_ * ny_).reshape(ny_, nx_)
    horiz = np.column_stack([ids[:, :-1].ravel(), ids[:, 1:].ravel()])
    vert = np.column_stack([ids[:-1, :].ravel(), ids[1:, :].ravel()])
    pos = np.column_stack([gx.ravel(), gy.ravel()])
    return Graph(pos, np.concatenate([horiz, vert]), np.ones(len(pos), bool), "square")


def coverage_radius(
    graph: Graph,
    width: float,
    height: float,
    origin: Sequence[float] = (0.0, 0.0),
    resolution: float = 0.25,
) -> float:
    """Max over a ``resolution``-spaced sample grid of ``R`` of the distance to the nearest edge.

    Checks the coverage condition of Sections 2.6 / 3.1 step 1 (``<= r_for``).  Isolated active
    vertices count as points; ``inf`` if nothing is active.  Exact: the 12 segments with nearest
    midpoints are tested, samples a farther segment could beat are re-checked against all.
    """
    lo, hi = _box(width, height, resolution, origin)
    n = np.ceil((hi - lo) / resolution).astype(int) + 1
    axes = [np.linspace(lo[i], hi[i], n[i]) for i in (0, 1)]
    samples = np.stack(np.meshgrid(*axes), axis=-1).reshape(-1, 2)
    isolated = graph.active & (np.diff(graph._csr[0]) == 0)
    segs = np.concatenate([graph.edges, np.repeat(np.flatnonzero(isolated), 2).reshape(-1, 2)])
    if segs.shape[0] == 0:
        return float("inf")
    a = graph.positions[segs[:, 0]]
    d = graph.positions[segs[:, 1]] - a
    k = min(12, segs.shape[0])
    dmid, near = (x.reshape(len(samples), k) for x in cKDTree(a + 0.5 * d).query(samples, k))
    best = _seg_dist2(samples, a, d, near).min(axis=1)
    redo = np.flatnonzero(dmid[:, -1] - 0.5 * np.hypot(*d.T).max() < np.sqrt(best))
    if k < segs.shape[0] and redo.size:  # rare: fall back to all segments, in chunks
        step = max(1, 2_000_000 // segs.shape[0])
        for s in range(0, redo.size, step):
            ids = redo[s : s + step]
            every = np.broadcast_to(np.arange(segs.shape[0]), (ids.size, segs.shape[0]))
            best[ids] = _seg_dist2(samples[ids], a, d, every).min(axis=1)
    return float(np.sqrt(best.max()))


def _seg_dist2(p: FloatArray, a: FloatArray, d: FloatArray, sel: npt.ArrayLike) -> FloatArray:
    """Squared distances from points ``p`` (N, 2) to segments ``a + t d`` selected by ``sel``."""
    idx = np.asarray(sel)
    rel = p[:, None, :] - a[idx]
    dk = d[idx]
    dd = np.einsum("nkj,nkj->nk", dk, dk)
    t = np.clip(np.einsum("nkj,nkj->nk", rel, dk) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    rel -= t[..., None] * dk
    return np.asarray(np.einsum("nkj,nkj->nk", rel, rel), dtype=np.float64)
