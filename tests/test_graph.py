"""Tests for searchopt.graph (Collins, Riehl & Vegdahl 2007, Sections 2.6, 2.7, 3.1 step 1)."""

from __future__ import annotations

import json
import math
from unittest import mock

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from searchopt.graph import Graph, coverage_radius, hex_lattice, square_lattice
from searchopt.pruning import dynamic_graph, pruning_mass, vertex_mass

from .helpers import mass_inputs

R_FOR = 3.0
A = 2 * R_FOR / math.sqrt(3)  # hex edge length, 2 sqrt(3) = 3.4641 km
W = H = 75.0  # paper region, Section 4
PAPER_HEX = hex_lattice(W, H, R_FOR)
PAPER_SQ = square_lattice(W, H, R_FOR)


def _lengths(g: Graph) -> np.ndarray:
    return np.hypot(*(g.positions[g.edges[:, 0]] - g.positions[g.edges[:, 1]]).T)


def _on_boundary(g: Graph, w: float, h: float, origin=(0.0, 0.0)) -> np.ndarray:
    x, y = g.positions[:, 0] - origin[0], g.positions[:, 1] - origin[1]
    return (x == 0) | (x == w) | (y == 0) | (y == h)


def _degrees(g: Graph) -> np.ndarray:
    return np.bincount(g.edges.ravel(), minlength=len(g.positions))


def _to_nx(g: Graph) -> nx.Graph:
    G = nx.Graph()
    G.add_nodes_from(np.flatnonzero(g.active).tolist())
    G.add_edges_from(g.edges.tolist())
    return G


# ---------------------------------------------------------------- hex lattice (2.6, 3.1 step 1)


def test_hex_paper_region_counts() -> None:
    # Hand count.  Hexagon area (3 sqrt(3)/2) a^2 = 18 sqrt(3) km^2 with 2 vertices per hexagon,
    # i.e. one vertex per (3 sqrt(3)/4) a^2 = 9 sqrt(3) = 15.59 km^2: 5625 / 15.59 = 360.8
    # lattice vertices expected inside R.  Exact: a hexagon centre is at (37.5, 37.5); vertex rows
    # are y = 37.5 + 1.5 a j -/+ a/2, 28 of which lie in (0, 75) (j = -6..6 both, j = -7 upper,
    # j = 7 lower), with x = 37.5 + 3 k, k + j odd, |k| <= 12: 13 vertices on rows with odd j
    # (14 rows) and 12 with even j (14 rows): 14 * 13 + 14 * 12 = 350 interior vertices.
    # Boundary: a vertical side crosses one slanted edge per 1.5 a = 5.196 km (75 / 5.196 ->
    # 14 crossings), a horizontal side here crosses the vertical edges every 6 km (x = 1.5..73.5,
    # 13 crossings); plus 4 corners: 2 * 14 + 2 * 13 + 4 = 58.  Edges: (350 * 3 + 54 * 3 + 4 * 2)
    # / 2 = 610 (interior and non-corner boundary vertices have degree 3, corners 2).
    g = PAPER_HEX
    interior = ~_on_boundary(g, W, H)
    assert g.kind == "hex" and g.active.all()
    assert 0.9 * W * H / (3 * math.sqrt(3) / 4 * A**2) < interior.sum() < 361
    assert interior.sum() == 350
    assert len(g.positions) == 408
    assert len(g.edges) == 610


def test_hex_paper_region_covers_R() -> None:
    rad = coverage_radius(PAPER_HEX, W, H)
    assert rad <= R_FOR + 1e-9
    assert rad >= R_FOR - 1e-6  # tight: hexagon centres (on the 0.25 km sample grid) are at r_for


def test_hex_edge_lengths_and_degrees() -> None:
    g = PAPER_HEX
    onb = _on_boundary(g, W, H)
    lengths = _lengths(g)
    n_onb = onb[g.edges].sum(axis=1)
    # Interior lattice edges: all exactly a.
    np.testing.assert_allclose(lengths[n_onb == 0], A, rtol=1e-12)
    assert (n_onb == 0).sum() == 498
    # Clipped stubs (documented): one endpoint on dR, shorter than a.
    assert np.all((lengths[n_onb == 1] > 0) & (lengths[n_onb == 1] < A))
    # Perimeter edges (documented): both endpoints on the same side of R, at most 2a long.
    per = g.positions[g.edges[n_onb == 2]]
    same_side = (per[:, 0, 0] == per[:, 1, 0]) | (per[:, 0, 1] == per[:, 1, 1])
    assert same_side.all() and np.all(lengths[n_onb == 2] <= 2 * A + 1e-12)
    deg = _degrees(g)
    assert np.all(deg[~onb] == 3)
    corners = np.isin(g.positions, [0.0, W]).all(axis=1)
    assert corners.sum() == 4 and np.all(deg[corners] == 2) and np.all(deg[onb & ~corners] == 3)
    assert g.is_connected() and nx.is_connected(_to_nx(g))
    assert np.all((g.positions >= 0) & (g.positions <= W))


@pytest.mark.parametrize(
    ("w", "h"),
    [(12.0, 2 * A), (12.0, 4 * A), (18.0, A), (2 * A, 12.0), (24.0, 24.0), (0.5, 0.5), (3.0, 40.0)],
)
def test_hex_degenerate_alignments(w: float, h: float) -> None:
    # Multiples of r_for / a put lattice vertices and edges exactly on dR (snapped, deduplicated).
    g = hex_lattice(w, h, R_FOR)
    assert coverage_radius(g, w, h, resolution=0.1) <= R_FOR + 1e-9
    assert len(np.unique(g.positions, axis=0)) == len(g.positions)
    assert _lengths(g).min() > 0.1 and g.is_connected()
    onb = _on_boundary(g, w, h)
    assert np.all(_degrees(g)[~onb] == 3) and np.all(_degrees(g) >= 2)


@settings(max_examples=30, deadline=None)
@given(
    w=st.floats(0.5, 40),
    h=st.floats(0.5, 40),
    r=st.floats(0.5, 5),
    ox=st.floats(-50, 50),
    oy=st.floats(-50, 50),
)
def test_hex_covers_any_rectangle(w: float, h: float, r: float, ox: float, oy: float) -> None:
    g = hex_lattice(w, h, r, (ox, oy))
    assert coverage_radius(g, w, h, (ox, oy), resolution=max(r / 6, max(w, h) / 120)) <= r + 1e-9
    lo, hi = np.array([ox, oy]), np.array([ox + w, oy + h])
    assert np.all((g.positions >= lo) & (g.positions <= hi))
    onb = _on_boundary(g, w, h, (ox, oy)) | np.any(np.abs(g.positions - lo) < 1e-12, axis=1)
    onb |= np.any(np.abs(g.positions - hi) < 1e-12, axis=1)
    assert np.all(_degrees(g)[~onb] == 3)
    np.testing.assert_allclose(_lengths(g)[~onb[g.edges].any(axis=1)], 2 * r / math.sqrt(3))
    assert g.is_connected()


def test_hex_rejects_bad_arguments() -> None:
    with pytest.raises(ValueError):
        hex_lattice(0.0, 10.0, 3.0)
    with pytest.raises(ValueError):
        square_lattice(10.0, 10.0, -1.0)


# ------------------------------------------------------------------ square lattice (Table 2)


def test_square_lattice_paper_region() -> None:
    g = PAPER_SQ
    xs, ys = np.unique(g.positions[:, 0]), np.unique(g.positions[:, 1])
    # Lines at 0, 6, ..., 72 plus the closing line at 75 (documented): 14 x 14 vertices.
    np.testing.assert_allclose(xs, [*np.arange(0, 73, 6.0), 75.0])
    np.testing.assert_array_equal(xs, ys)
    np.testing.assert_allclose(np.diff(xs)[:-1], 2 * R_FOR)
    assert len(g.positions) == 196 and len(g.edges) == 2 * 14 * 13
    assert g.kind == "square" and _degrees(g).max() == 4 and g.is_connected()
    lengths = _lengths(g)
    assert set(np.round(lengths, 12)) == {6.0, 3.0}
    assert coverage_radius(g, W, H) <= R_FOR + 1e-9


def test_square_lattice_exact_multiple_has_uniform_spacing() -> None:
    g = square_lattice(24.0, 12.0, 3.0, origin=(5.0, -2.0))
    np.testing.assert_allclose(np.unique(g.positions[:, 0]), [5, 11, 17, 23, 29])
    np.testing.assert_allclose(np.unique(g.positions[:, 1]), [-2, 4, 10])
    np.testing.assert_allclose(_lengths(g), 6.0)
    assert coverage_radius(g, 24.0, 12.0, (5.0, -2.0)) == pytest.approx(3.0)


# -------------------------------------------------------------------------- coverage_radius


def test_coverage_radius_matches_brute_force() -> None:
    rng = np.random.default_rng(0)
    base = hex_lattice(20.0, 15.0, 2.0)
    g = dynamic_graph(base, rng.random(len(base.positions)), 0.5, [], min_vertices=0)
    rad = coverage_radius(g, 20.0, 15.0, resolution=0.5)
    xs, ys = np.meshgrid(np.linspace(0, 20, 41), np.linspace(0, 15, 31))
    p = np.column_stack([xs.ravel(), ys.ravel()])[:, None, :]
    a, b = g.positions[g.edges[:, 0]], g.positions[g.edges[:, 1]]
    t = np.clip(np.sum((p - a) * (b - a), -1) / np.sum((b - a) ** 2, -1), 0, 1)
    brute = np.sqrt(np.min(np.sum((p - a - t[..., None] * (b - a)) ** 2, -1), axis=1)).max()
    assert rad == pytest.approx(brute, abs=1e-12)
    assert rad > 2.0  # pruning breaks the coverage condition


def test_coverage_radius_isolated_vertex_and_empty() -> None:
    g = Graph(np.array([[1.0, 1.0], [5.0, 5.0]]), np.zeros((0, 2), int), [True, False], "dynamic")
    assert coverage_radius(g, 2.0, 2.0, resolution=1.0) == pytest.approx(math.sqrt(2))
    empty = Graph(np.zeros((1, 2)), np.zeros((0, 2), int), [False], "dynamic")
    assert coverage_radius(empty, 1.0, 1.0) == math.inf


# ------------------------------------------------------------------------------ vertex_mass


def test_vertex_mass_matches_brute_force() -> None:
    rng = np.random.default_rng(1)
    pts = rng.uniform(0, 75, size=(4900, 2))
    w = rng.exponential(size=4900)
    keep_mask = rng.random(len(PAPER_HEX.positions)) < 0.6
    g = dynamic_graph(PAPER_HEX, keep_mask.astype(float), 0.5, [], min_vertices=0)
    mass = vertex_mass(g, pts, w, R_FOR)
    d = np.linalg.norm(g.positions[:, None, :] - pts[None, :, :], axis=-1)
    brute = np.where(g.active, ((d <= R_FOR) * w).sum(axis=1), 0.0)
    np.testing.assert_allclose(mass, brute, rtol=1e-12, atol=1e-12)
    assert np.all(mass[~g.active] == 0) and mass[g.active].min() > 0


def test_vertex_mass_inclusive_radius_and_empty() -> None:
    g = Graph(np.array([[0.0, 0.0], [10.0, 0.0]]), [[0, 1]], [True, True], "square")
    mass = vertex_mass(g, [[3.0, 0.0], [0.0, 3.5], [10.0, 0.0]], [1.0, 2.0, 4.0], 3.0)
    np.testing.assert_array_equal(mass, [1.0, 4.0])
    np.testing.assert_array_equal(vertex_mass(g, np.zeros((0, 2)), [], 3.0), [0.0, 0.0])


# ---------------------------------------------------------------- dynamic graph (Section 2.7)


def _expected_active(base: Graph, m, thr, keep, min_v) -> np.ndarray:
    exp = base.active & (m >= thr)
    exp[list(keep)] = True
    if exp.sum() < min_v:
        cand = np.flatnonzero(base.active)
        exp[cand[np.argsort(-m[cand], kind="stable")[:min_v]]] = True
    return exp


def _brute_force_reconnection_length(base: Graph, active: np.ndarray) -> tuple[int, float]:
    """(#components, total Kruskal length over all survivor pairs) - independent oracle."""
    idx = np.flatnonzero(active)
    G = nx.Graph()
    G.add_nodes_from(idx.tolist())
    G.add_edges_from(e for e in base.edges.tolist() if active[e].all())
    comps = list(nx.connected_components(G))
    parent = list(range(len(comps)))
    label = {v: c for c, comp in enumerate(comps) for v in comp}

    def find(c: int) -> int:
        while parent[c] != c:
            c = parent[c]
        return c

    pairs = sorted(
        (float(np.linalg.norm(base.positions[u] - base.positions[v])), u, v)
        for i, u in enumerate(idx)
        for v in idx[i + 1 :]
        if label[u] != label[v]
    )
    total = 0.0
    for length, u, v in pairs:
        cu, cv = find(label[u]), find(label[v])
        if cu != cv:
            parent[cu] = cv
            total += length
    return len(comps), total


_BASES = {
    "hex": hex_lattice(30.0, 24.0, 3.0),
    "square": square_lattice(30.0, 24.0, 3.0),
}
_BASES["dyn"] = dynamic_graph(
    _BASES["hex"], np.arange(len(_BASES["hex"].positions)) % 3, 1.0, [], min_vertices=0
)


@settings(max_examples=80, deadline=None)
@given(data=st.data(), name=st.sampled_from(sorted(_BASES)), min_v=st.integers(0, 30))
def test_dynamic_graph_properties(data: st.DataObject, name: str, min_v: int) -> None:
    base = _BASES[name]
    n = len(base.positions)
    elems = st.one_of(st.floats(0, 10), st.sampled_from([0.0, 1.0, 2.0]))
    m = data.draw(arrays(np.float64, n, elements=elems), label="mass")
    thr = data.draw(st.floats(0, 11), label="threshold")
    active_idx = np.flatnonzero(base.active).tolist()
    keep = data.draw(st.lists(st.sampled_from(active_idx), max_size=6), label="keep")

    g = dynamic_graph(base, m, thr, keep, min_vertices=min_v)
    assert g.kind == "dynamic"
    np.testing.assert_array_equal(g.positions, base.positions)
    assert g.is_connected() and (g.active.sum() <= 1 or nx.is_connected(_to_nx(g)))
    assert g.active[keep].all()  # every keep vertex survives
    assert np.all(g.active[base.active & (m >= thr)])  # every vertex with enough mass survives
    assert not np.any(g.active & ~base.active)
    extras = g.active & (m < thr)
    extras[keep] = False
    if extras.any():  # only to reach min_vertices, and only the highest-mass ones
        assert (base.active & ((m >= thr) | np.isin(np.arange(n), keep))).sum() < min_v
        cand = np.flatnonzero(base.active)
        assert m[extras].min() >= np.sort(m[cand])[::-1][min(min_v, cand.size) - 1]
    np.testing.assert_array_equal(g.active, _expected_active(base, m, thr, keep, min_v))
    # Edges: all base edges among survivors, plus (#components - 1) shortest reconnections.
    base_set = set(map(tuple, base.edges.tolist()))
    inner = {e for e in base_set if g.active[list(e)].all()}
    got = set(map(tuple, g.edges.tolist()))
    assert inner <= got
    added = np.array(sorted(got - inner), dtype=int).reshape(-1, 2)
    ncomp, total = _brute_force_reconnection_length(base, g.active)
    assert len(added) == max(ncomp - 1, 0)
    lengths = np.linalg.norm(g.positions[added[:, 0]] - g.positions[added[:, 1]], axis=1)
    assert lengths.sum() == pytest.approx(total, rel=1e-12, abs=1e-12)


def test_dynamic_graph_ladder_one_reconnection_edge() -> None:
    # 2 x 5 ladder; vertex id = 5 * row + column.  The top-right vertex pair is shifted so the
    # shortest pair across the pruned middle column is unique: (1, 1) - (3, 1), length 2,
    # vs (1, 0) - (3.2, 0) = 2.2 and (1, 0) - (3, 1) = sqrt(5).
    xs = np.array([0.0, 1.0, 2.0, 3.2, 4.2, 0.0, 1.0, 2.0, 3.0, 4.0])
    pos = np.column_stack([xs, np.repeat([0.0, 1.0], 5)])
    rungs = [[c, c + 5] for c in range(5)]
    rails = [[r * 5 + c, r * 5 + c + 1] for r in (0, 1) for c in range(4)]
    base = Graph(pos, rungs + rails, np.ones(10, bool), "square")
    mass = np.array([5.0, 5.0, 0.1, 5.0, 5.0, 5.0, 5.0, 0.2, 5.0, 5.0])
    g = dynamic_graph(base, mass, threshold=1.0, keep=[0], min_vertices=4)
    np.testing.assert_array_equal(np.flatnonzero(~g.active), [2, 7])
    added = set(map(tuple, g.edges.tolist())) - set(map(tuple, base.edges.tolist()))
    assert added == {(6, 8)}
    assert g.edge_length(6, 8) == pytest.approx(2.0) and g.has_edge(8, 6)
    assert len(g.edges) == 13 - 5 + 1 and g.is_connected()  # 5 base edges touch 2 or 7


def test_dynamic_graph_hex_split_adds_shortest_edge() -> None:
    base = hex_lattice(30.0, 12.0, 3.0)
    x = base.positions[:, 0]
    mass = np.where((x > 12.0) & (x < 18.0), 0.0, 1.0)  # prune a vertical band -> 2 components
    g = dynamic_graph(base, mass, 0.5, [], min_vertices=0)
    inner = base.edges[g.active[base.edges].all(axis=1)]
    assert nx.number_connected_components(_to_nx(Graph(base.positions, inner, g.active, "x"))) == 2
    added = set(map(tuple, g.edges.tolist())) - set(map(tuple, inner.tolist()))
    assert len(added) == 1
    (u, v) = added.pop()
    assert (x[u] <= 12.0) != (x[v] <= 12.0)  # joins the left and right pieces
    left, right = np.flatnonzero(g.active & (x <= 12.0)), np.flatnonzero(g.active & (x >= 18.0))
    d = np.linalg.norm(base.positions[left][:, None] - base.positions[right][None], axis=-1)
    assert g.edge_length(u, v) == pytest.approx(d.min(), abs=1e-12)


def test_dynamic_graph_collinear_and_tiny_fallbacks() -> None:
    pos = np.column_stack([np.arange(6.0), np.zeros(6)])  # collinear: Qhull fails
    base = Graph(pos, [[i, i + 1] for i in range(5)], np.ones(6, bool), "square")
    g = dynamic_graph(base, [1, 1, 0, 0, 1, 1], 0.5, [], min_vertices=0)
    np.testing.assert_array_equal(g.edges, [[0, 1], [1, 4], [4, 5]])
    g2 = dynamic_graph(base, [1, 0, 0, 0, 0, 2], 0.5, [], min_vertices=0)  # 2 survivors
    np.testing.assert_array_equal(g2.edges, [[0, 5]])
    g3 = dynamic_graph(base, np.zeros(6), 0.5, [3], min_vertices=1)  # keep alone suffices
    assert np.flatnonzero(g3.active).tolist() == [3] and g3.edges.size == 0
    g4 = dynamic_graph(base, np.zeros(6), 0.5, [3], min_vertices=2)  # top-2 (ties: low index)
    assert np.flatnonzero(g4.active).tolist() == [0, 1, 3]
    assert g4.edges.tolist() == [[0, 1], [1, 3]]


def test_dynamic_graph_rejects_bad_keep() -> None:
    with pytest.raises(ValueError):
        dynamic_graph(_BASES["dyn"], np.ones(len(_BASES["dyn"].positions)), 0.5, [0])
    with pytest.raises(ValueError):
        dynamic_graph(PAPER_HEX, np.ones(len(PAPER_HEX.positions)), 0.5, [10_000])
    with pytest.raises(ValueError):
        dynamic_graph(PAPER_HEX, np.ones(3), 0.5, [])


# ---------------------------------------------------------------------------- Graph API


def test_graph_adjacency_matches_networkx() -> None:
    g = _BASES["dyn"]
    G = _to_nx(g)
    for v in range(len(g.positions)):
        nb = g.neighbors(v)
        expected = sorted(G.neighbors(v)) if g.active[v] else []
        assert nb.tolist() == expected
        assert np.all(np.diff(nb) > 0)
    u, v = g.edges[0]
    assert g.has_edge(int(u), int(v)) and g.has_edge(int(v), int(u))
    assert not g.has_edge(int(u), int(u))
    assert g.edge_length(int(u), int(v)) == pytest.approx(
        np.linalg.norm(g.positions[u] - g.positions[v])
    )


def test_graph_canonicalises_and_validates() -> None:
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [5.0, 5.0]])
    g = Graph(pos, [[1, 0], [0, 1], [2, 1]], [True, True, True, False], "dynamic")
    np.testing.assert_array_equal(g.edges, [[0, 1], [1, 2]])
    assert g.is_connected()
    assert not Graph(pos, [[0, 1]], [True, True, True, False], "dynamic").is_connected()
    assert not g.positions.flags.writeable and not g.edges.flags.writeable
    pos[0, 0] = 99.0
    assert g.positions[0, 0] == 0.0  # copied on construction
    with pytest.raises(ValueError):
        Graph(pos, [[0, 3]], [True, True, True, False], "dynamic")  # inactive endpoint
    with pytest.raises(ValueError):
        Graph(pos, [[1, 1]], [True] * 4, "dynamic")
    with pytest.raises(ValueError):
        Graph(pos, [[0, 7]], [True] * 4, "dynamic")


@pytest.mark.parametrize("g", [PAPER_HEX, PAPER_SQ, _BASES["dyn"]], ids=["hex", "sq", "dyn"])
def test_to_dict_round_trip_exact(g: Graph) -> None:
    d = json.loads(json.dumps(g.to_dict()))
    h = Graph.from_dict(d)
    assert h.kind == g.kind
    np.testing.assert_array_equal(h.positions, g.positions)  # bit-exact floats
    np.testing.assert_array_equal(h.edges, g.edges)
    np.testing.assert_array_equal(h.active, g.active)
    assert h.to_dict() == g.to_dict()


def _kept(g: Graph, mass: np.ndarray, threshold: float, keep: list[int], min_v: int) -> np.ndarray:
    return dynamic_graph(g, mass, threshold, keep, min_v).active


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(0, 40), st.sampled_from([0, 12, 60]))
def test_pruning_mass_prunes_as_vertex_mass(seed: int, n_parts: int, min_v: int) -> None:
    # thresholds at exactly some vertex's mass (a decision within rounding) and between masses
    rng = np.random.default_rng(seed)
    g, cells, cw, parts, pw = mass_inputs(rng, n_parts, R_FOR)
    ref = vertex_mass(g, np.concatenate([cells, parts]), np.concatenate([cw, pw]), R_FOR)
    keep = [int(rng.integers(len(ref)))]
    for t in [ref[rng.integers(len(ref))], float(np.median(ref)), 1e9, 1e-12]:
        got = pruning_mass(g, cells, cw, parts, pw, R_FOR, t, keep, min_v)
        assert (_kept(g, got, t, keep, min_v) == _kept(g, ref, t, keep, min_v)).all()
    # a mass exactly at the threshold is a decision the rounding bound cannot certify: the
    # vertices in doubt get vertex_mass's value (their terms are order-free, or vertex_mass all)
    t = float(ref[ref > 0][0])
    got = pruning_mass(g, cells, cw, parts, pw, R_FOR, t, [], 0)
    assert (_kept(g, got, t, [], 0) == _kept(g, ref, t, [], 0)).all()
    assert got[ref == t].tobytes() == ref[ref == t].tobytes()


@pytest.mark.parametrize("seed", range(40))
def test_pruning_mass_ties_of_equal_weights_need_no_vertex_mass(seed: int) -> None:
    # the paper's tie: untouched particles of weight 1/N_p, k of them near a vertex, threshold
    # k / N_p. Sums of equal terms are the same in any order, so the masses are vertex_mass's
    # bit for bit without calling it (zero cells, of either sign, change no sum); one odd
    # weight near a vertex in doubt makes the order matter again: then vertex_mass decides
    import searchopt.pruning as pruning

    rng = np.random.default_rng(seed)
    g = hex_lattice(30.0, 20.0, R_FOR)
    cells = np.column_stack([rng.uniform(0, 30, 300), rng.uniform(0, 20, 300)])
    cw = np.where(rng.random(300) < 0.5, 0.0, -0.0)
    n = int(rng.integers(50, 600))
    centre = rng.uniform([5, 5], [25, 15], (3, 2))
    parts = centre[rng.integers(3, size=n)] + rng.normal(0, 2.0, (n, 2))
    pw = np.full(n, 1.0 / n) if seed % 2 else np.full(n, rng.random())
    ref = vertex_mass(g, np.concatenate([cells, parts]), np.concatenate([cw, pw]), R_FOR)
    t = float(rng.choice(ref[ref > 0]))  # exactly some vertex's mass
    calls: list[int] = []

    def counted(*a):
        calls.append(1)
        return vertex_mass(*a)

    with mock.patch.object(pruning, "vertex_mass", counted):
        got = pruning_mass(g, cells, cw, parts, pw, R_FOR, t, [], 0)
        assert got.tobytes() == ref.tobytes() and not calls
        doubt = np.flatnonzero(ref == t)[0]
        near = np.flatnonzero(np.hypot(*(parts - g.positions[doubt]).T) <= R_FOR)
        odd = pw.copy()
        odd[near[0]] *= 0.2 + rng.random()
        ref2 = vertex_mass(g, np.concatenate([cells, parts]), np.concatenate([cw, odd]), R_FOR)
        t2 = float(ref2[doubt])  # the vertex's new mass, still exactly the threshold
        got2 = pruning_mass(g, cells, cw, parts, odd, R_FOR, t2, [], 0)
    assert (_kept(g, got2, t2, [], 0) == _kept(g, ref2, t2, [], 0)).all()
    if len(near) > 1:  # mixed weights where a decision is in doubt: vertex_mass was asked
        assert calls and got2.tobytes() == ref2.tobytes()


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from([0.7, 3.0, 0.02]))
def test_vertex_bins_pairs_are_the_kd_tree_pairs(seed: int, r: float) -> None:
    # the bin table's pairs against scipy's kd-tree join, points outside the vertices' reach too
    from scipy.spatial import cKDTree

    from searchopt.pruning import _VertexBins

    rng = np.random.default_rng(seed)
    g = hex_lattice(30.0, 20.0, R_FOR)
    act = np.flatnonzero(rng.random(len(g.positions)) < 0.7)
    if act.size == 0:
        act = np.array([0])
    pos = g.positions[act]
    pts = np.column_stack([rng.uniform(-10, 40, 2000), rng.uniform(-10, 30, 2000)])
    near = pos[rng.integers(len(pos), size=200)] + rng.uniform(-1.2 * r, 1.2 * r, (200, 2))
    pts = np.concatenate([pts, near])  # some within r of a vertex, some just beyond
    bins = _VertexBins(pos, r, np.zeros(len(pos)))
    got = bins.pairs(pts)
    assert got is not None
    sdm = cKDTree(pos).sparse_distance_matrix(cKDTree(pts), r, output_type="ndarray")
    assert sorted(zip(*got, strict=True)) == sorted(zip(sdm["i"], sdm["j"], strict=True))
    assert len(sdm) > 20
    assert bins.ptr.size <= 513 * 513 + 1  # a tiny r does not blow up the table
    # a point exactly r from a vertex is inside for the kd-tree; the bins cannot certify it
    edge = pos[:1] + [[r, 0.0]]
    assert bins.pairs(np.concatenate([pts, edge])) is None
    assert len(bins.pairs(np.zeros((0, 2)))[0]) == 0


# ------------------------------------- G_k join: the straightforward implementation it replaced


def _old_surviving(base: Graph, alive: np.ndarray) -> np.ndarray:
    """G_k's edges as first implemented: scipy components, every Delaunay edge a candidate,
    the shortest per component pair, scipy's minimum spanning tree (weights + 1)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components, minimum_spanning_tree
    from scipy.spatial import Delaunay, QhullError

    idx = np.flatnonzero(alive)
    sub = base.edges[alive[base.edges].all(axis=1)]
    local = np.searchsorted(idx, sub)
    adj = coo_matrix((np.ones(len(local)), (local[:, 0], local[:, 1])), shape=(idx.size,) * 2)
    ncomp, labels = connected_components(adj, directed=False)
    pts = base.positions[idx]

    def join(cand: np.ndarray) -> np.ndarray:
        la, lb = labels[cand[:, 0]], labels[cand[:, 1]]
        cross = la != lb
        cand, la, lb = cand[cross], la[cross], lb[cross]
        length = np.hypot(*(pts[cand[:, 0]] - pts[cand[:, 1]]).T)
        order = np.argsort(length, kind="stable")
        key = np.minimum(la, lb) * ncomp + np.maximum(la, lb)
        _, first = np.unique(key[order], return_index=True)
        best = order[first]
        w = coo_matrix((length[best] + 1.0, (la[best], lb[best])), shape=(ncomp, ncomp))
        tree = minimum_spanning_tree(w).tocoo()
        tkey = np.minimum(tree.row, tree.col) * ncomp + np.maximum(tree.row, tree.col)
        return cand[best[np.searchsorted(key[best], tkey)]]

    every = np.column_stack(np.triu_indices(idx.size, k=1))
    if ncomp > 1:
        try:
            simp = Delaunay(pts).simplices if idx.size >= 3 else None
        except QhullError:
            simp = None
        if simp is None:
            cand = every
        else:
            tri = np.concatenate([simp[:, [0, 1]], simp[:, [1, 2]], simp[:, [0, 2]]])
            cand = np.unique(np.sort(tri, axis=1), axis=0)
        extra = join(cand)
        if extra.shape[0] != ncomp - 1:
            extra = join(every)
        sub = np.concatenate([sub, idx[extra]])
    return np.unique(np.sort(sub, axis=1), axis=0).reshape(-1, 2)


@settings(max_examples=120, deadline=None)
@given(
    st.integers(0, 2**31 - 1),
    st.sampled_from(["hex", "square", "paper-hex", "paper-sq"]),
    st.floats(0.05, 0.9),
)
def test_dynamic_graph_edges_are_the_first_implementations(seed: int, name: str, p: float):
    # the same edges bit for bit, ties included (the square lattice is full of exact ties,
    # the hex lattice of ties that rounding breaks), from a few survivors to most of them
    base = {"paper-hex": PAPER_HEX, "paper-sq": PAPER_SQ}.get(name) or _BASES[name]
    rng = np.random.default_rng(seed)
    alive = base.active & (rng.random(len(base.positions)) < p)
    if rng.random() < 0.5:  # clustered survivors: few components, long joins
        c = base.positions[rng.integers(len(base.positions), size=3)]
        d = np.linalg.norm(base.positions[:, None] - c[None], axis=2).min(axis=1)
        alive = base.active & (d < rng.uniform(3, 12))
    if alive.sum() == 0:
        alive[0] = True
    g = dynamic_graph(base, alive.astype(float), 0.5, [], min_vertices=0)
    np.testing.assert_array_equal(g.active, alive)
    np.testing.assert_array_equal(g.edges, _old_surviving(base, alive))


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(1, 60), st.floats(0.0, 3.0))
def test_components_are_scipys(seed: int, n: int, density: float) -> None:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    from searchopt.graph import _n_components

    rng = np.random.default_rng(seed)
    e = rng.integers(n, size=(int(density * n), 2))
    e = e[e[:, 0] != e[:, 1]].reshape(-1, 2)
    want = connected_components(
        coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n)), directed=False
    )
    got = _n_components(n, e)
    assert got[0] == want[0]
    np.testing.assert_array_equal(got[1], want[1])


def test_prim_tree_and_uniqueness_by_hand() -> None:
    from searchopt.pruning import _prim

    # square 0-1-2-3 with a diagonal: sides 1, 2, 3, 4 and diagonal 2.5 -> tree 1, 2, 3
    a, b = np.array([0, 1, 2, 3, 0]), np.array([1, 2, 3, 0, 2])
    rows, unique = _prim(4, a, b, np.array([1.0, 2.0, 3.0, 4.0, 2.5]))
    assert sorted(rows.tolist()) == [0, 1, 2] and unique
    # diagonal 2 ties side 1-2 on the cycle 0-1-2: two trees
    rows, unique = _prim(4, a, b, np.array([1.0, 2.0, 3.0, 4.0, 2.0]))
    assert sorted(rows.tolist()) == [0, 2, 4] and not unique
    # within the margin counts as a tie
    assert not _prim(4, a, b, np.array([1.0, 2.0, 3.0, 4.0, 2.5]), margin=0.6)[1]
    # not connected: a forest from node 0 only, never unique
    rows, unique = _prim(4, np.array([0, 2]), np.array([1, 3]), np.array([1.0, 1.0]))
    assert rows.tolist() == [0] and not unique
