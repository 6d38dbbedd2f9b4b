"""G_k's compiled loops (searchopt._jit_graph) against pruning.py's numpy code: the same pairs in
the same order, the same components and the same graph, edge for edge, on random lattices,
the paper's included (exact ties on the square lattice, ties rounding breaks on the hex one)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from searchopt import jit
from searchopt import pruning as pruning
from searchopt.graph import Graph, _n_components, hex_lattice, square_lattice
from searchopt.pruning import _VertexBins, dynamic_graph, pruning_mass

from .helpers import mass_inputs

pytestmark = pytest.mark.skipif(not jit.AVAILABLE, reason="numba is not installed")
if jit.AVAILABLE:
    K = jit.compiled_graph()  # imports numba: jit.started()

R_FOR = 3.0
BASES = {
    "hex": hex_lattice(30.0, 24.0, R_FOR),
    "square": square_lattice(30.0, 24.0, R_FOR),
    "paper-hex": hex_lattice(75.0, 75.0, R_FOR),
    "paper-sq": square_lattice(75.0, 75.0, R_FOR),
}


def _both(monkeypatch: pytest.MonkeyPatch, f, *args):  # type: ignore[no-untyped-def]
    """f(*args) with the compiled loops, then with numpy's."""
    out = []
    for on in (True, False):
        monkeypatch.setattr(jit, "started", lambda on=on: on)
        pruning._LAST.clear()  # dynamic_graph would hand back the graph it just made
        out.append(f(*args))
    return out


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from([0.7, 3.0, 0.02]))
def test_vertex_pairs_are_the_bins_pairs_in_order(seed: int, r: float) -> None:
    rng = np.random.default_rng(seed)
    g = BASES["hex"]
    act = np.flatnonzero(rng.random(len(g.positions)) < 0.7)
    pos = g.positions[act if act.size else [0]]
    pts = np.column_stack([rng.uniform(-10, 40, 2000), rng.uniform(-10, 30, 2000)])
    near = pos[rng.integers(len(pos), size=200)] + rng.uniform(-1.2 * r, 1.2 * r, (200, 2))
    pts = np.concatenate([pts, near])
    bins = _VertexBins(pos, r, np.zeros(len(pos)))
    with pytest.MonkeyPatch.context() as mp:
        got, want = _both(mp, bins.pairs, pts)
        assert got is not None and want is not None and len(want[0]) > 20
        for a, b in zip(got, want, strict=True):
            assert a.dtype == b.dtype and a.tobytes() == b.tobytes()  # order too: bincount's
        # a point exactly r from a vertex: neither decides it
        edge = np.concatenate([pts, pos[:1] + [[r, 0.0]]])
        assert _both(mp, bins.pairs, edge) == [None, None]
        empty = _both(mp, bins.pairs, np.zeros((0, 2)))
        assert [len(e[0]) for e in empty] == [0, 0]


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(1, 60), st.floats(0.0, 3.0))
def test_components_are_n_components(seed: int, n: int, density: float) -> None:
    rng = np.random.default_rng(seed)
    e = rng.integers(n, size=(int(density * n), 2))
    e = e[e[:, 0] != e[:, 1]].reshape(-1, 2)
    count, labels = K.components(n, e[:, 0].copy(), e[:, 1].copy())
    want = _n_components(n, e)
    assert count == want[0] and labels.tolist() == want[1].tolist()


def test_components_by_hand() -> None:
    # 0-3, 1-4-2, 5 alone: components in the order of their smallest vertex
    count, labels = K.components(6, np.array([3, 4, 2]), np.array([0, 1, 4]))
    assert count == 3 and labels.tolist() == [0, 1, 1, 0, 1, 2]


def _alive(base: Graph, rng: np.random.Generator, p: float) -> np.ndarray:
    alive = base.active & (rng.random(len(base.positions)) < p)
    if rng.random() < 0.5:  # clustered survivors: few components, long joins
        c = base.positions[rng.integers(len(base.positions), size=int(rng.integers(1, 5)))]
        d = np.linalg.norm(base.positions[:, None] - c[None], axis=2).min(axis=1)
        alive = base.active & (d < rng.uniform(2, 12))
    if alive.sum() == 0:
        alive[0] = True
    return alive


@settings(max_examples=150, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from(sorted(BASES)), st.floats(0.02, 0.9))
def test_compiled_graph_is_numpys(seed: int, name: str, p: float) -> None:
    base = BASES[name]
    alive = _alive(base, np.random.default_rng(seed), p)
    with pytest.MonkeyPatch.context() as mp:
        got, want = _both(mp, dynamic_graph, base, alive.astype(float), 0.5, [], 0)
    assert got.active.tobytes() == want.active.tobytes()
    assert got.edges.tobytes() == want.edges.tobytes() and got.edges.shape == want.edges.shape
    for g in (got, want):  # built unchecked when no join was needed: what the checks make
        _is_checked(g)


def _is_checked(g: Graph) -> None:
    """g's arrays are those the checked construction makes of them, read-only, same types."""
    ref = Graph(g.positions, g.edges, g.active, g.kind)
    for name in ("positions", "edges", "active"):
        a, b = getattr(g, name), getattr(ref, name)
        assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
        assert not a.flags.writeable and a.flags.c_contiguous


def test_unchecked_graph_of_kept_edges_is_the_checked_one() -> None:
    # with and without joins, on the paper's bases: the unchecked path is the one taken
    rng = np.random.default_rng(5)
    unchecked = 0
    made: list[bool] = []
    real = Graph._canonical

    def counted(*a):  # type: ignore[no-untyped-def]
        made.append(True)
        return real(*a)

    for name in ("paper-hex", "paper-sq"):
        base = BASES[name]
        for p in (0.02, 0.3, 0.95, 1.0):
            for _ in range(5):
                alive = _alive(base, rng, p)
                for on in (True, False):
                    with pytest.MonkeyPatch.context() as mp:
                        mp.setattr(jit, "started", lambda on=on: on)
                        made.clear()
                        mp.setattr(Graph, "_canonical", counted)
                        pruning._LAST.clear()
                        g = dynamic_graph(base, alive.astype(float), 0.5, [], 0)
                    _is_checked(g)
                    assert g.is_connected()
                    unchecked += bool(made)
    assert 0 < unchecked < 80  # both paths taken


def test_compiled_join_decides_or_hands_back() -> None:
    # decided in the kernel: a few components of a few survivors (the paper's G_k); handed
    # back to numpy: more than SMALL survivors (Delaunay), and a tie only Delaunay can break
    from searchopt.config import load_scenario
    from searchopt.resources import scenario_path
    from searchopt.world import World

    world = World.from_scenario(load_scenario(scenario_path("paper")), agents=4, seed=1)
    base, alive = world.base, world.graph.active.copy()
    sub, ncomp, extra, done = K.survivors(base.edges, alive, base.positions, 256, 64)
    assert ncomp >= 2 and done == 1 and len(extra) == ncomp - 1
    idx = np.flatnonzero(alive)
    want = pruning._join(
        base.positions[idx],
        _n_components(idx.size, np.searchsorted(idx, sub))[1],
        ncomp,
        pruning._all_pairs(idx.size),
        only_unique=True,
    )
    assert want is not None and extra.tolist() == want.tolist()
    base = BASES["paper-hex"]
    x = base.positions[:, 0]
    many = base.active & ((x < 30) | (x > 40))  # two halves: a join, too many for all pairs
    assert many.sum() > 256
    assert K.survivors(base.edges, many, base.positions, 256, 64)[1] == 2
    assert K.survivors(base.edges, many, base.positions, 256, 64)[3] == 0
    # four single vertices on a unit square: four spanning trees of the sides, not unique
    sq = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    none = np.zeros((0, 2), np.int64)
    assert K.survivors(none, np.ones(4, bool), sq, 256, 64)[1:] == (4, pytest.approx([]), 0)
    # three: 0-1 (1) and 0-2 (1.5) beat 1-2 (1.80), grown from 0 in Prim's order
    tri = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.5]])
    sub, ncomp, extra, done = K.survivors(none, np.ones(3, bool), tri, 256, 64)
    assert (ncomp, done) == (3, 1) and extra.tolist() == [[0, 1], [0, 2]]


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(0, 400), st.sampled_from([0, 12, 60]))
def test_compiled_pruning_mass_is_numpys(seed: int, n_parts: int, min_v: int) -> None:
    rng = np.random.default_rng(seed)
    g, cells, cw, parts, pw = mass_inputs(rng, n_parts, R_FOR)
    keep = [int(rng.integers(len(g.positions)))]
    for t in [0.5, 1e-12, 1e9]:
        with pytest.MonkeyPatch.context() as mp:
            got, want = _both(mp, pruning_mass, g, cells, cw, parts, pw, R_FOR, t, keep, min_v)
        assert got.tobytes() == want.tobytes()


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(1, 6), st.booleans())
def test_compiled_pruning_mass_on_ties_and_zero_cells(seed: int, k: int, cells_on: bool) -> None:
    # equal particle weights and a threshold of k of them (the paper's tie: the bound cannot
    # decide, the order-free test does), the cells' mass all zero or not, a negative weight
    rng = np.random.default_rng(seed)
    g, cells, cw, parts, pw = mass_inputs(rng, 300, R_FOR)
    cw = cw if cells_on else np.zeros_like(cw)
    pw = np.full(len(pw), 1 / 1500)
    for w, t in [(pw, k / 1500), (pw, k * (1 / 1500)), (np.where(pw == pw[0], -pw, pw), 0.01)]:
        with pytest.MonkeyPatch.context() as mp:
            got, want = _both(mp, pruning_mass, g, cells, cw, parts, w, R_FOR, t, [0, 0], 12)
        assert got.tobytes() == want.tobytes()


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**31 - 1), st.booleans())
def test_compiled_order_free_is_numpys(seed: int, nan: bool) -> None:
    # few distinct weights (0, -0.0 and ties, a NaN at times), vertices with cells only,
    # particles only, both, or no non-zero term at all
    from scipy.sparse import csr_matrix

    rng = np.random.default_rng(seed)
    n_v, n_c, n_p = int(rng.integers(1, 12)), int(rng.integers(1, 30)), int(rng.integers(0, 40))
    dense = rng.random((n_v, n_c)) < rng.uniform(0, 0.5)
    inc = csr_matrix(dense.astype(float))
    values = np.array([0.0, -0.0, 0.25, 0.25, 1 / 3] + ([np.nan] if nan else []))
    cell_w = rng.choice(values, n_c)
    vi = rng.integers(0, n_v, n_p)
    pw = rng.choice(values, n_p)
    u = np.flatnonzero(rng.random(n_v) < 0.6)
    with pytest.MonkeyPatch.context() as mp, np.errstate(invalid="ignore"):  # NaN's min
        got, want = _both(mp, pruning._order_free, inc, cell_w, vi, pw, u)
    assert got is want


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from(list(BASES)), st.floats(0.0, 0.9))
def test_compiled_csr_is_numpys(seed: int, name: str, p: float) -> None:
    # pruned lattices (isolated vertices, joins) and the base lattices themselves; no edge
    base = BASES[name]
    rng = np.random.default_rng(seed)
    g = dynamic_graph(base, rng.random(len(base.positions)), p, [], min_vertices=0)
    empty = Graph(base.positions, np.zeros((0, 2), int), base.active, "x")
    for graph in (g, base, empty):
        with pytest.MonkeyPatch.context() as mp:
            got, want = _both(mp, lambda h: Graph(h.positions, h.edges, h.active, "x")._csr, graph)
        for a, b in zip(got, want, strict=True):
            assert a.dtype == b.dtype and a.tolist() == b.tolist()


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(0, 6))
def test_joined_is_the_checked_construction(seed: int, k: int) -> None:
    # a base's edges between survivors plus join pairs (either way round, any order, one
    # repeated): the rows Graph() makes of their concatenation
    rng = np.random.default_rng(seed)
    base = BASES["paper-hex"]
    alive = _alive(base, rng, 0.4)
    sub = base.edges[alive[base.edges].all(axis=1)]
    idx = np.flatnonzero(alive)
    extra = rng.choice(idx, (k, 2)) if len(idx) > 1 else np.zeros((0, 2), np.int64)
    extra = extra[extra[:, 0] != extra[:, 1]]
    if len(extra):
        extra = np.concatenate([extra, extra[:1, ::-1]])
    both = np.concatenate([sub, extra]).astype(np.int64)
    want = Graph(base.positions, both, np.ones(len(base.positions), bool), "x").edges
    got = K.joined(sub, extra.astype(np.int64))
    assert got.dtype == want.dtype and got.shape == want.shape and got.tobytes() == want.tobytes()


def test_subgraph_edge_lengths_are_the_looked_up_ones() -> None:
    # a G_k's edge lengths read from its base's CSR (the join's looked up) are the doubles
    # looked up pair by pair, on the paper's lattices, joins and all
    from searchopt import routes

    rng = np.random.default_rng(11)
    joins = 0
    for name in ("paper-hex", "paper-sq"):
        base = BASES[name]
        for p in (0.02, 0.1, 0.3, 0.9):
            for _ in range(4):
                alive = _alive(base, rng, p)
                pruning._LAST.clear()
                g = dynamic_graph(base, alive.astype(float), 0.5, [], 0)
                assert routes.SUBGRAPH_OF[g]() is base
                routes._ADJ_KM.clear()
                got = routes._adjacency_km(g)
                with pytest.MonkeyPatch.context() as mp:
                    mp.setattr(jit, "started", lambda: False)
                    routes._ADJ_KM.clear()
                    routes._PAIR_KM.clear()
                    want = routes._adjacency_km(g)
                assert got.dtype == want.dtype and got.tobytes() == want.tobytes()
                joins += len(g.edges) > int(alive[base.edges].all(axis=1).sum())
    assert joins > 0
