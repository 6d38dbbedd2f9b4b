"""Route trees (paper 3.1 step 5) against the straightforward construction they replaced."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from searchopt import jit
from searchopt.graph import Graph, hex_lattice
from searchopt.pruning import dynamic_graph
from searchopt.routes import (
    AgentState,
    along,
    candidate_paths,
    polyline,
    route_tree,
    segment_lengths,
)

BASE = hex_lattice(30.0, 24.0, 3.0)


def _random_agent(seed: int, two: bool) -> tuple[Graph, AgentState]:
    """A pruned copy of BASE (dead ends, joins) and an agent near a random vertex with one or
    (``two``) two committed waypoints and, half the time, a random previous vertex."""
    rng = np.random.default_rng(seed)
    g = dynamic_graph(BASE, rng.random(len(BASE.positions)), 0.4, [], min_vertices=0)
    act = np.flatnonzero(g.active)
    v = int(rng.choice(act))
    nb = g.neighbors(v)
    committed = (v, int(nb[0])) if two and nb.size else (v,)
    prev = int(rng.choice(act)) if rng.random() < 0.5 else None
    pos = tuple(float(c) for c in g.positions[v] + rng.normal(0, 1.0, 2))
    return g, AgentState(pos, committed, prev)


def _plain_tree(graph: Graph, agent: AgentState, horizon: int, step: float):
    """The first implementation: numpy neighbour lists, numpy epochs and positions per node."""
    prev = agent.committed[-2] if len(agent.committed) > 1 else agent.previous
    paths, prevs = [(agent.committed[-1],)], [prev]
    for _ in range(horizon):
        nxt, nprev = [], []
        for p, pv in zip(paths, prevs, strict=True):
            nb = [int(u) for u in graph.neighbors(p[-1])]
            for u in [u for u in nb if u != pv] or nb:
                nxt.append((*p, u))
                nprev.append(p[-1])
        paths, prevs = nxt, nprev

    def epochs(s: float, e: float) -> tuple[int, ...]:
        first = int(np.ceil(s / step - 1e-9))
        return tuple(k for k in range(first, int(np.ceil(e / step - 1e-9))) if k * step < e)

    pts = [np.asarray(agent.position, float)] + [graph.positions[v] for v in agent.committed]
    lc = float(sum(np.linalg.norm(q - p) for p, q in zip(pts[:-1], pts[1:], strict=True)))
    ep0 = epochs(0.0, lc)
    nodes = [(-1, (), ep0, 0.0, lc, along(pts, np.asarray(ep0) * step))]
    index: dict[tuple[int, ...], int] = {(): 0}
    routes = []
    for path in paths:
        chain, start = [0], lc
        for j in range(1, len(path)):
            pre = path[1 : j + 1]
            p, q = graph.positions[path[j - 1]], graph.positions[path[j]]
            end = start + float(np.linalg.norm(q - p))
            if pre not in index:
                index[pre] = len(nodes)
                ep = epochs(start, end)
                f = (np.asarray(ep) * step - start) / max(end - start, 1e-12)
                uav = p + f[:, None] * (q - p) if ep else np.zeros((0, 2))
                nodes.append((index[path[1:j]], pre, ep, start, end, uav))
            chain.append(index[pre])
            start = end
        ep_all = np.array([e for n in chain for e in nodes[n][2]], dtype=int)
        uav_all = np.concatenate([nodes[n][5] for n in chain]).reshape(-1, 2)
        routes.append((tuple(path), tuple(chain), ep_all, uav_all, start))
    return paths, nodes, routes


@settings(max_examples=60, deadline=None)
@given(
    st.integers(0, 2**31 - 1),
    st.integers(0, 4),
    st.sampled_from([1.5, 0.7, 4.0, 10.0]),
    st.booleans(),
)
def test_route_tree_is_the_plain_construction(seed: int, horizon: int, step: float, two: bool):
    # bit for bit: every node's epochs, arc lengths and UAV positions, every route's arrays,
    # on pruned lattices (dead ends, joins) with one or two committed waypoints
    g, agent = _random_agent(seed, two)
    tree = route_tree(g, agent, horizon, step)
    paths, nodes, routes = _plain_tree(g, agent, horizon, step)
    assert candidate_paths(g, agent, horizon) == paths
    assert len(tree.nodes) == len(nodes) and len(tree.routes) == len(routes)
    for n, (parent, pre, ep, s, e, uav) in zip(tree.nodes, nodes, strict=True):
        assert (n.parent, n.prefix, n.epochs, n.start_km, n.end_km) == (parent, pre, ep, s, e)
        assert n.uav.shape == uav.shape and (n.uav == uav).all()
    for r, (path, chain, ep_all, uav_all, length) in zip(tree.routes, routes, strict=True):
        assert (r.path, r.nodes, r.length_km) == (path, chain, length)
        assert r.epochs.dtype == ep_all.dtype and (r.epochs == ep_all).all()
        assert r.uav.shape == uav_all.shape and (r.uav == uav_all).all()


def _same_trees(a, b) -> None:  # type: ignore[no-untyped-def]
    assert len(a.nodes) == len(b.nodes) and len(a.routes) == len(b.routes)
    for n, m in zip(a.nodes, b.nodes, strict=True):
        assert (n.parent, n.prefix, n.epochs, n.start_km, n.end_km) == (
            m.parent,
            m.prefix,
            m.epochs,
            m.start_km,
            m.end_km,
        )
        assert [type(x) for x in (n.parent, n.start_km, *n.prefix, *n.epochs)] == [
            type(x) for x in (m.parent, m.start_km, *m.prefix, *m.epochs)
        ]
        assert n.uav.shape == m.uav.shape and n.uav.tobytes() == m.uav.tobytes()
        assert not n.uav.flags.writeable
    for r, q in zip(a.routes, b.routes, strict=True):
        assert (r.path, r.nodes, r.length_km) == (q.path, q.nodes, q.length_km)
        for x, y in ((r.epochs, q.epochs), (r.uav, q.uav)):
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes()
            assert not x.flags.writeable


@pytest.mark.skipif(not jit.AVAILABLE, reason="numba is not installed")
@settings(max_examples=80, deadline=None)
@given(
    st.integers(0, 2**31 - 1),
    st.integers(0, 4),
    st.sampled_from([1.5, 0.7, 4.0, 10.0, 3.4641016151377544]),
    st.booleans(),
)
def test_compiled_route_tree_is_pythons(seed: int, horizon: int, step: float, two: bool):
    # searchopt._jit_routes below the root: the same tree bit for bit (dead ends, joins, one or
    # two committed waypoints, a step of exactly the hex edge: epochs at the vertices)
    jit.compiled_routes()  # imports numba
    g, agent = _random_agent(seed, two)
    trees = []
    with pytest.MonkeyPatch.context() as mp:
        for on in (True, False):
            mp.setattr(jit, "started", lambda on=on: on)
            trees.append(route_tree(g, agent, horizon, step))
    _same_trees(*trees)


def _random_polyline(
    rng: np.random.Generator, n_max: int, decades: float, collapse: bool = False
) -> np.ndarray:
    # 1..n_max points at a scale of 10^-decades..10^decades inside the region, a repeated
    # point in 30 % of them and, with collapse, all points the same in 10 %
    n = int(rng.integers(1, n_max + 1))
    p = rng.normal(0.0, 10.0 ** rng.uniform(-decades, decades), (n, 2)) + rng.uniform(0, 75, 2)
    if n > 1 and rng.random() < 0.3:
        p[rng.integers(1, n)] = p[rng.integers(0, n)]
    if collapse and rng.random() < 0.1:
        p[:] = p[0]
    return p


@pytest.mark.skipif(not jit.AVAILABLE, reason="numba is not installed")
def test_compiled_along_is_numpys() -> None:
    # bit for bit against along(): random polylines at scales 1e-2..1e2, repeated points, a
    # single point, arc lengths at the vertices, beyond the end and before the start
    k = jit.compiled_routes()
    rng = np.random.default_rng(5)
    for _ in range(3000):
        p = _random_polyline(rng, 4, 2, collapse=True)
        cum = polyline(p)[0]
        d = np.arange(int(rng.integers(0, 30))) * rng.uniform(0.05, 3.0)
        if rng.random() < 0.3:
            d = np.concatenate([d, cum, [1.5 * cum[-1] + 1.0, -1.0]])
        want = along(list(p), d)
        got = k.along(p, np.ascontiguousarray(d, float))
        assert got.shape == want.shape and got.tobytes() == want.tobytes()
    # by hand: (0, 0) -> (3, 4) -> (3, 4) -> (3, 10), at 0, 2.5, 5, 8 and past the end (11)
    p = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 4.0], [3.0, 10.0]])
    got = k.along(p, np.array([0.0, 2.5, 5.0, 8.0, 12.0]))
    assert got.tolist() == [[0.0, 0.0], [1.5, 2.0], [3.0, 4.0], [3.0, 7.0], [3.0, 10.0]]


@pytest.mark.skipif(not jit.AVAILABLE, reason="numba is not installed")
def test_compiled_route_tree_of_a_lone_vertex_and_a_dead_end() -> None:
    # no neighbours: the root alone, no route; a path graph 0-1-2: the U-turn at its ends
    jit.compiled_routes()
    v = int(np.flatnonzero(BASE.active)[7])
    alone = Graph(
        BASE.positions, np.zeros((0, 2), int), np.eye(1, len(BASE.positions), v)[0] > 0, "x"
    )
    pos = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 3.0]])
    line = Graph(pos, np.array([[0, 1], [1, 2]]), np.ones(3, bool), "x")
    cases = [(alone, AgentState((1.0, 2.0), (v,)), 3)]
    cases += [(line, AgentState((0.5, 0.0), (0, 1), None), h) for h in (1, 2, 4)]
    for g, agent, horizon in cases:
        trees = []
        with pytest.MonkeyPatch.context() as mp:
            for on in (True, False):
                mp.setattr(jit, "started", lambda on=on: on)
                trees.append(route_tree(g, agent, horizon, 0.9))
        _same_trees(*trees)
    assert [r.path for r in trees[0].routes] == [(1, 2, 1, 0, 1)]  # forward, back at each end


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(0, 4), st.sampled_from([0.3, 1.5, 40.0]))
def test_tree_epochs_are_its_routes(seed: int, horizon: int, step: float) -> None:
    # n_epochs from the nodes is the routes' largest epoch + 1 (0 without epochs or routes)
    rng = np.random.default_rng(seed)
    g = dynamic_graph(BASE, rng.random(len(BASE.positions)), 0.4, [], min_vertices=0)
    v = int(rng.choice(np.flatnonzero(g.active)))
    tree = route_tree(g, AgentState(tuple(g.positions[v]), (v,)), horizon, step)
    want = max((int(r.epochs.max()) + 1 for r in tree.routes if len(r.epochs)), default=0)
    assert tree.n_epochs == want
    isolated = Graph(
        BASE.positions, np.zeros((0, 2), int), np.eye(1, len(BASE.positions), v)[0] > 0, "x"
    )
    assert route_tree(isolated, AgentState(tuple(g.positions[v]), (v,)), 2, step).n_epochs == 0


def test_segment_lengths_and_polyline_are_numpys_norm_and_the_masked_table():
    # bit for bit against np.linalg.norm(np.diff(...), axis=1) and the table with repeated
    # points masked out, on random polylines at scales 1e-3..1e3 with repeated points
    rng = np.random.default_rng(4)
    for _ in range(3000):
        p = _random_polyline(rng, 7, 3)
        seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
        assert segment_lengths(p).tobytes() == seg.tobytes()
        cum, pts = polyline(p)
        keep = np.concatenate([[True], seg > 0])
        assert cum.tobytes() == np.concatenate([[0.0], np.cumsum(seg[seg > 0])]).tobytes()
        assert pts.tobytes() == p[keep].tobytes()
        assert polyline(list(p), seg)[0].tobytes() == cum.tobytes()


def test_route_tree_arrays_are_read_only_slices():
    # the nodes' and routes' arrays share one buffer each: nobody may write through them
    tree = route_tree(BASE, AgentState((4.0, 5.0), (int(np.flatnonzero(BASE.active)[9]),)), 3, 1.1)
    for arr in [n.uav for n in tree.nodes] + [a for r in tree.routes for a in (r.uav, r.epochs)]:
        assert not arr.flags.writeable


def test_epochs_in_is_the_filtered_range():
    # the prefix shortcut against the test of every k, at exact multiples of the step too
    from searchopt.routes import _epochs_in

    rng = np.random.default_rng(8)
    for _ in range(20000):
        step = float(rng.choice([1.125, 0.7, 1e-3, 40.0, rng.uniform(1e-3, 50)]))
        s = float(rng.uniform(0, 100)) if rng.random() < 0.7 else step * int(rng.integers(0, 90))
        gap = float(rng.uniform(0, 60)) if rng.random() < 0.7 else step * int(rng.integers(0, 9))
        e = s + gap
        first = int(np.ceil(s / step - 1e-9))
        last = int(np.ceil(e / step - 1e-9))
        assert _epochs_in(s, e, step) == tuple(k for k in range(first, last) if k * step < e)
