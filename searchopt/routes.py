"""Candidate paths and route trees of one planning instant (paper 3.1 step 5).

An agent at ``position`` has committed to the waypoints ``committed``; its candidate paths are all
l-edge walks on G_k from the last committed waypoint. The route tree shares their prefixes: node 0
is the committed route, and every other node is one path prefix with the measurement epochs that
fall on its last edge. Epochs fall at multiples of the step (speed x period) along the route from
the UAV's position, and each edge owns the epochs of its half-open stretch [start, end). These
rules are documented in models/README.md so that a JSON reader can recompute and check them.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple

import numpy as np

from . import jit
from .graph import SUBGRAPH_OF, Graph

Array = np.ndarray
EPOCH_EPS = 1e-9  # an epoch exactly at an edge's end belongs to the next edge


@dataclass(frozen=True)
class AgentState:
    """A UAV at the planning instant: where it is and the waypoints it has committed to (3.1)."""

    position: tuple[float, float]
    committed: tuple[int, ...]
    previous: int | None = None
    last_aim: tuple[float, float] | None = None


@dataclass(frozen=True, eq=False)
class RouteNode:
    """A node of an agent's route tree: the committed route (root) or one prefix of a path."""

    parent: int
    prefix: tuple[int, ...]
    epochs: tuple[int, ...]
    start_km: float
    end_km: float
    uav: Array  # (len(epochs), 2) UAV positions at the node's epochs


@dataclass(frozen=True, eq=False)
class Route:
    """One candidate path P of an agent with the measurement epochs along its whole route."""

    path: tuple[int, ...]
    nodes: tuple[int, ...]
    epochs: Array
    uav: Array
    length_km: float

    def flight_time(self, speed: float) -> float:
        """Planned flight time c(P) of the committed route and the path (s), eq (18)."""
        return self.length_km / speed


class RouteRows(NamedTuple):
    """An agent's routes as arrays, route after route (route r: rows cut[r]:cut[r + 1] of
    ``epochs`` and ``uav``, the values of its :class:`Route`), for loops over the routes
    without a Python object per route or node."""

    cut: Array
    epochs: Array
    uav: Array
    km: Array  # each route's length_km
    chains: Array  # (routes, horizon + 1): each route's nodes
    paths: Array  # (routes, horizon + 1): each route's path
    edges: Array  # (nodes, 2): the vertices (u, v) of each node's last edge; row 0 -1, -1


@dataclass(frozen=True, eq=False)
class RouteTree:
    """One agent's route tree: the nodes (0 = committed route) and one route per path.

    It remembers what it was built from (graph, agent, horizon, step), so a problem handed a
    tree can check that the tree is its own. A builder hands over what it makes first and how
    to make the rest when first asked for: the compiled one the routes as arrays (``rows``;
    the :class:`RouteNode` and :class:`Route` objects are made from them, a route at a time:
    the decoupled planner and the simulator read arrays and one route per agent), the numpy
    one the objects (the rows are made from them).
    """

    graph: Graph
    agent: AgentState
    horizon: int
    step: float
    committed_km: float  # the committed stretch's length: nodes[0].end_km
    n_epochs: int  # epochs 0..n-1 that some route of this tree reaches
    make_rows: Callable[[], RouteRows] = field(repr=False)
    make_nodes: Callable[[], tuple[RouteNode, ...]] = field(repr=False)
    made_routes: tuple[Route, ...] | None = field(default=None, repr=False)  # None: from rows

    @cached_property
    def rows(self) -> RouteRows:
        return self.make_rows()

    @cached_property
    def nodes(self) -> tuple[RouteNode, ...]:
        return self.make_nodes()

    @cached_property
    def routes(self) -> tuple[Route, ...]:
        if self.made_routes is not None:
            return self.made_routes
        return tuple(self._route_at(r) for r in range(len(self.rows.paths)))

    @cached_property
    def _made(self) -> dict[int, Route]:
        return {}

    @cached_property
    def _index(self) -> dict[tuple[int, ...], int]:
        return {tuple(p): r for r, p in enumerate(self.rows.paths.tolist())}

    def _route_at(self, r: int) -> Route:
        """Route r from the rows, made once (the same object from ``routes`` and ``route``)."""
        out = self._made.get(r)
        if out is None:
            rows = self.rows
            a, b = int(rows.cut[r]), int(rows.cut[r + 1])
            out = self._made[r] = Route(
                tuple(rows.paths[r].tolist()),
                tuple(rows.chains[r].tolist()),
                rows.epochs[a:b],
                rows.uav[a:b],
                float(rows.km[r]),
            )
        return out

    def built_for(self, graph: Graph, agent: AgentState, horizon: int, step: float) -> bool:
        return (
            self.graph is graph
            and (self.agent is agent or self.agent == agent)  # snapshot hands the same one
            and self.horizon == horizon
            and self.step == step
        )

    def route(self, path: tuple[int, ...]) -> Route:
        path = tuple(path)
        if self.made_routes is not None:
            for route in self.made_routes:
                if route.path == path:
                    return route
            raise KeyError(path)
        r = self._index.get(path)
        if r is None:
            raise KeyError(path)
        return self._route_at(r)


def candidate_paths(graph: Graph, agent: AgentState, horizon: int) -> list[tuple[int, ...]]:
    """All l-edge walks on G_k from the last committed waypoint, no immediate U-turns.

    A U-turn is allowed only at a dead end (a vertex whose only neighbour is the one it came
    from), so every agent has at least one candidate path on a connected graph.
    """
    prev = agent.committed[-2] if len(agent.committed) > 1 else agent.previous
    paths: list[tuple[int, ...]] = [(agent.committed[-1],)]
    prevs: list[int | None] = [prev]
    start, adj = graph.adjacency
    for _ in range(horizon):
        nxt: list[tuple[int, ...]] = []
        nprev: list[int | None] = []
        for p, pv in zip(paths, prevs, strict=True):
            nb = adj[start[p[-1]] : start[p[-1] + 1]]
            fwd = [u for u in nb if u != pv] or nb
            for u in fwd:
                nxt.append((*p, u))
                nprev.append(p[-1])
        paths, prevs = nxt, nprev
    return paths


def _epochs_in(s: float, e: float, step: float) -> tuple[int, ...]:
    """Epochs k in [ceil(s / step - eps), ceil(e / step - eps)) with k step < e."""
    first, last = math.ceil(s / step - EPOCH_EPS), math.ceil(e / step - EPOCH_EPS)
    if step <= 0:
        return tuple(k for k in range(first, last) if k * step < e)
    # k step rises with k (rounding is monotone), so the test keeps a prefix of the range:
    # drop its tail instead of testing every k (an edge of G_k can hold tens of epochs)
    while last > first and (last - 1) * step >= e:
        last -= 1
    return tuple(range(first, last))


_EDGE_KM: dict[tuple[float, float, float, float], float] = {}


def _edge_km(px: float, py: float, qx: float, qy: float) -> float:
    """|q - p| (km) by numpy's norm, remembered by end points: the lattice's edges recur in
    every tree (keyed by the coordinates, so every G_k of one base shares them)."""
    key = (px, py, qx, qy)
    d = _EDGE_KM.get(key)
    if d is None:
        if len(_EDGE_KM) > 100_000:
            _EDGE_KM.clear()
        d = _EDGE_KM[key] = float(np.linalg.norm(np.array([qx, qy]) - np.array([px, py])))
    return d


def route_tree(graph: Graph, agent: AgentState, horizon: int, step: float) -> RouteTree:
    """The route tree of one agent, every candidate path's prefixes built once.

    Epochs fall at multiples of ``step`` along the route from the UAV (models/README.md), on an
    edge pq at p + f (q - p), f = (k step - start) / (end - start), in Python floats (numpy's
    float64 operations, bit for bit). The positions of all nodes are one array, and those of
    all routes one gather from it, handed out as read-only slices: a numpy call or two per
    node and per route were most of the time.
    """
    pts = [np.asarray(agent.position, float)] + [graph.positions[v] for v in agent.committed]
    lc = 0.0
    for p, q in zip(pts[:-1], pts[1:], strict=True):
        d = q - p
        lc += math.sqrt(d.dot(d))  # np.linalg.norm of a vector: sqrt(d.dot(d)), the same ddot
    ep0 = _epochs_in(0.0, lc, step)
    if step > 0 and jit.started():
        return _compiled_tree(graph, agent, horizon, step, pts, lc, ep0)
    xy = graph.xy
    # per node: parent, prefix, epochs, start_km, end_km, first row in the positions
    info: list[tuple[int, tuple[int, ...], tuple[int, ...], float, float, int]] = [
        (-1, (), ep0, 0.0, lc, 0)
    ]
    flat: list[float] = []  # the positions of the nodes after the root, x y x y ...
    index: dict[tuple[int, ...], int] = {(): 0}
    rows: list[int] = []  # every route's rows, route after route
    cut = [0]
    chains: list[tuple[int, ...]] = []
    paths = candidate_paths(graph, agent, horizon)
    n0 = len(ep0)
    for path in paths:
        chain, parent = [0], 0
        rows.extend(range(n0))
        for j in range(1, len(path)):
            pre = path[1 : j + 1]
            n = index.get(pre)
            if n is None:
                start = info[parent][4]
                (px, py), (qx, qy) = xy[path[j - 1]], xy[path[j]]
                end = start + _edge_km(px, py, qx, qy)
                ep = _epochs_in(start, end, step)
                n = index[pre] = len(info)
                info.append((parent, pre, ep, start, end, n0 + len(flat) // 2))
                den = max(end - start, 1e-12)
                for k in ep:
                    f = (k * step - start) / den
                    flat.append(px + f * (qx - px))
                    flat.append(py + f * (qy - py))
            i = info[n]
            rows.extend(range(i[5], i[5] + len(i[2])))
            chain.append(n)
            parent = n
        chains.append(tuple(chain))
        cut.append(len(rows))
    uav_nodes = np.concatenate(
        [along(pts, np.asarray(ep0) * step), np.array(flat, float).reshape(-1, 2)]
    )
    k_nodes = np.array([k for i in info for k in i[2]], dtype=int)
    nodes = tuple(
        RouteNode(i[0], i[1], i[2], i[3], i[4], _frozen(uav_nodes[i[5] : i[5] + len(i[2])]))
        for i in info
    )
    take = np.array(rows, dtype=np.int64)
    uav, eps = _frozen(uav_nodes[take]), _frozen(k_nodes[take])
    routes = tuple(
        Route(tuple(path), chain, eps[a:b], uav[a:b], info[chain[-1]][4])
        for path, chain, a, b in zip(paths, chains, cut[:-1], cut[1:], strict=True)
    )

    def make_rows() -> RouteRows:
        last = agent.committed[-1]
        pre = [n.prefix for n in nodes[1:]]
        return RouteRows(
            np.array(cut, np.int64),
            eps.astype(np.int64, copy=False),
            uav,
            np.array([r.length_km for r in routes], float),
            np.array(chains, np.int64).reshape(len(paths), horizon + 1),
            np.array(paths, np.int64).reshape(len(paths), horizon + 1),
            np.array([(-1, -1)] + [(p[-2] if len(p) > 1 else last, p[-1]) for p in pre], np.int64),
        )

    # every node lies on some route (the root on all): the nodes' epochs are the routes'
    n_ep = max((n.epochs[-1] + 1 for n in nodes if n.epochs), default=0) if paths else 0
    tree = RouteTree(graph, agent, horizon, step, lc, n_ep, make_rows, lambda: nodes, routes)
    vars(tree).update(nodes=nodes, routes=routes)  # made: the cached properties' values
    return tree


_ADJ_KM: weakref.WeakKeyDictionary[Graph, Array] = weakref.WeakKeyDictionary()
_PAIR_KM: dict[int, tuple[list[list[float]], dict[int, float]]] = {}  # id(xy) -> (xy, memo)


def _adjacency_km(graph: Graph) -> Array:
    """|q - p| of every CSR entry p -> q of the graph (:func:`_edge_km`'s doubles), per graph.

    Remembered by vertex pair per list of positions (``graph.xy``, which every G_k shares with
    its base lattice): a new G_k looks its edges up instead of building coordinate keys; once
    numba is started, a G_k that knows its base (``pruning._graph``) reads its base edges' in
    one compiled pass (``_jit_graph.sub_km``) and looks up only its join's.
    """
    km = _ADJ_KM.get(graph)
    if km is None:
        ref = SUBGRAPH_OF.get(graph)
        base = None if ref is None else ref()
        if base is not None and jit.started():
            b_ptr, b_idx = base._csr
            km, miss = jit.compiled_graph().sub_km(*graph._csr, b_ptr, b_idx, _adjacency_km(base))
            if len(miss):  # the join's edges
                xy, memo = graph.xy, _pair_memo(graph)
                for t, v, u in miss.tolist():
                    d = memo.get(v * len(xy) + u)
                    if d is None:
                        d = memo[v * len(xy) + u] = _edge_km(*xy[v], *xy[u])
                    km[t] = d
        else:
            indptr, indices = graph._csr
            n = len(graph.xy)
            keys = (np.repeat(np.arange(n), np.diff(indptr)) * n + indices).tolist()
            memo = _pair_memo(graph)
            vals = list(map(memo.get, keys))
            if None in vals:
                xy = graph.xy
                for i, k in enumerate(keys):
                    if vals[i] is None:
                        vals[i] = memo[k] = _edge_km(*xy[k // n], *xy[k % n])
            km = np.array(vals, float)
        _ADJ_KM[graph] = km
    return km


def _pair_memo(graph: Graph) -> dict[int, float]:
    """:func:`_edge_km` by vertex pair key v * V + u, per list of positions (``graph.xy``)."""
    xy = graph.xy
    entry = _PAIR_KM.get(id(xy))
    if entry is None or entry[0] is not xy:
        if len(_PAIR_KM) > 64:
            _PAIR_KM.clear()
        entry = _PAIR_KM[id(xy)] = (xy, {})  # holds xy: its id is not reused
    if len(entry[1]) > 100_000:  # a bound, as _EDGE_KM's
        entry[1].clear()
    return entry[1]


def _compiled_tree(
    graph: Graph,
    agent: AgentState,
    horizon: int,
    step: float,
    pts: list[Array],
    lc: float,
    ep0: tuple[int, ...],
) -> RouteTree:
    """:func:`route_tree` by the compiled loops (searchopt._jit_routes: ``along`` on the
    committed stretch, ``tree`` below it, and the routes' rows, in one ``tree_rows`` call):
    the same paths, node numbering, epochs, arc lengths and positions."""
    prev = agent.committed[-2] if len(agent.committed) > 1 else agent.previous
    indptr, indices = graph._csr
    n0 = len(ep0)
    k0 = np.array(ep0, np.int64)
    paths, chains, node_i, node_f, uav_nodes, cut, eps, uav, km, edges, n_ep = (
        jit.compiled_routes().tree_rows(
            indptr,
            indices,
            _adjacency_km(graph),
            graph.positions,
            agent.committed[-1],
            -1 if prev is None else prev,
            horizon,
            step,
            lc,
            np.array(pts, float),
            k0,
        )
    )
    _frozen(uav_nodes)  # its slices are read-only too

    def make_nodes() -> tuple[RouteNode, ...]:
        pl = paths.tolist()
        nodes = [RouteNode(-1, (), ep0, 0.0, lc, uav_nodes[:n0])]
        for (par, p, d, f, c, at), (s, e) in zip(node_i.tolist(), node_f.tolist(), strict=True):
            at += n0
            pre = tuple(pl[p][1 : d + 1])
            nodes.append(RouteNode(par, pre, tuple(range(f, f + c)), s, e, uav_nodes[at : at + c]))
        return tuple(nodes)

    by_route = RouteRows(cut, _frozen(eps), _frozen(uav), km, chains, paths, edges)
    return RouteTree(graph, agent, horizon, step, lc, n_ep, lambda: by_route, make_nodes)


def _frozen(a: Array) -> Array:
    a.setflags(write=False)  # handed out as shared slices
    return a


def segment_lengths(points: list[Array] | Array) -> Array:
    """|p_{i+1} - p_i| of consecutive points: ``np.linalg.norm(np.diff(pts, axis=0), axis=1)``
    bit for bit (the same subtraction, squares, sum and root) without its Python overhead."""
    pts = np.asarray(points, float).reshape(-1, 2)
    d = pts[1:] - pts[:-1]
    d *= d
    out: Array = np.sqrt(np.add.reduce(d, axis=1))
    return out


def polyline(points: list[Array] | Array, seg: Array | None = None) -> tuple[Array, Array]:
    """(arc length at each vertex, vertex) of the polyline through ``points``, repeated points
    dropped: the table :func:`along` interpolates (kept by a UAV flying one route). ``seg``:
    the :func:`segment_lengths` of the points, if already computed."""
    pts = np.asarray(points, float)
    seg = segment_lengths(pts) if seg is None else seg
    if seg.all():  # no repeated point (the usual case): nothing to drop
        return np.concatenate([[0.0], np.cumsum(seg)]), pts
    keep = np.concatenate([[True], seg > 0])  # np.interp needs increasing abscissae
    return np.concatenate([[0.0], np.cumsum(seg[seg > 0])]), pts[keep]


def along(
    points: list[Array] | Array, dist: Array, table: tuple[Array, Array] | None = None
) -> Array:
    """Positions at arc lengths ``dist`` along the polyline through ``points`` (``table``: its
    :func:`polyline`, if already computed)."""
    dist = np.asarray(dist, float)
    cum, pts = polyline(points) if table is None else table
    if len(dist) == 0:
        return np.zeros((0, 2))
    return np.column_stack([np.interp(dist, cum, pts[:, 0]), np.interp(dist, cum, pts[:, 1])])
