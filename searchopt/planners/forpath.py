"""FOR(P) rewards of all routes of an agent (eq 17) from compiled loops, for decoupled GBMPS.

The decoupled planner compares every candidate path by its FOR(P) reward: P_D times the
remaining mass u inside the union of FOR discs along the route (2.5, on the positions of
epoch 0). ``gbmps.for_scores`` gets it from :func:`searchopt.forsets.for_elements` (one numpy
join of all nodes); :func:`for_rewards` gives the same doubles from :mod:`._jit_for`: per
problem the particles inside FOR(P) of every flown segment (the cells are the segment cache of
forsets.py, geometry only), per agent one pass over its routes (tests/test_forpath.py checks
both on random and paper problems).
"""

from __future__ import annotations

from itertools import accumulate, chain
from typing import Any

import numpy as np

from ..forsets import _segment_cells
from ..looks import _cached
from ..problem import HorizonProblem
from ..sensor import within_sq
from . import kernels

Array = np.ndarray


def for_rewards(pr: HorizonProblem, a: int, u: Array, own: bool = False) -> Array:
    """FOR(P) reward (17) of every route of agent a, conditioned on the mass u (``own``: of the
    new path's edges only, eq 18 as written): ``gbmps.for_scores``, compiled."""
    route_ptr, route_seg = for_routes(pr, a, own)
    out: Array = kernels.compiled().route_rewards(
        route_ptr, route_seg, *for_segments(pr), np.ascontiguousarray(u, float), pr.sensor.p_detect
    )
    return out


def for_segments(pr: HorizonProblem) -> tuple[Array, Array, Array, Array]:
    """The cells and particles inside FOR(P) of every flown segment (two CSRs, kept with the
    problem): ``route_rewards``' element arguments."""
    return for_nodes(pr)[1]


def for_nodes(
    pr: HorizonProblem,
) -> tuple[tuple[Array, Array, list[int]], tuple[Array, Array, Array, Array]]:
    """((node -> segments CSR over the global node ids, each agent's first global node id),
    :func:`for_segments`), kept with the problem."""
    seg: tuple[Any, ...] = _cached(pr, "for-compiled", lambda: _segments(pr))
    return seg[0], (seg[1], seg[2], seg[3], seg[4])


def for_routes(pr: HorizonProblem, a: int, own: bool) -> tuple[Array, Array]:
    """route -> its segments (CSR, kept with the problem; ``own``: from the second node)."""
    out: tuple[Array, Array] = _cached(
        pr, f"for-routes-{a}-{int(own)}", lambda: _routes(pr, a, own)
    )
    return out


def _segments(pr: HorizonProblem) -> tuple[Any, ...]:
    """(node -> segments CSR, cells CSR, particles CSR) of every flown segment."""
    keys, nodes = _flown(pr)
    cells = _segment_cells(pr, keys)
    cell_ptr = np.zeros(len(cells) + 1, np.int64)
    np.cumsum(np.fromiter(map(len, cells), np.int64, len(cells)), out=cell_ptr[1:])
    cell_el = np.concatenate(cells).astype(np.int64, copy=False) if cells else cell_ptr[:0]
    n_p = len(pr.part_w) if pr.n_epochs else 0
    r = pr.sensor.r_for
    # epoch 0's live particles are read in the kernel (part_w > 0, in order)
    part_ptr, part_el = kernels.compiled_for().segment_particles(
        np.array(keys, float).reshape(-1, 4),
        r,
        within_sq(r),
        pr.part_pos[0] if n_p else np.zeros((0, 2)),
        np.ascontiguousarray(pr.part_w[:n_p], float),
        pr.n_cells,
    )
    return nodes, cell_ptr, cell_el, part_ptr, part_el


def _flown(pr: HorizonProblem) -> tuple[list[tuple[float, ...]], tuple[Array, Array, list[int]]]:
    """``flown_segments``' segments (their end points, in order of first flight) and the
    nodes' CSR of them with each agent's first global node id, by one compiled pass
    (``_jit_for.flown``; tests/test_forpath.py compares the two)."""
    trees, agents = pr.trees, pr.agents
    first = [0, *accumulate(len(t.rows.edges) for t in trees)]
    com = [ag.committed for ag in agents]
    ends, node_ptr, node_seg = kernels.compiled_for().flown(
        pr.graph.positions,
        np.array([ag.position for ag in agents], float).reshape(-1, 2),
        np.array([0, *accumulate(map(len, com))], np.int64),
        np.fromiter(chain.from_iterable(com), np.int64),
        np.concatenate([t.rows.edges for t in trees]).astype(np.int64, copy=False),
        np.array(first, np.int64),
    )
    return list(map(tuple, ends.tolist())), (node_ptr, node_seg, first)


def _routes(pr: HorizonProblem, a: int, own: bool) -> tuple[Array, Array]:
    """route -> the segments of its nodes (from the second with ``own``), CSR."""
    (node_ptr, node_seg, first), *_ = _cached(pr, "for-compiled", lambda: _segments(pr))
    lo = node_ptr[first[a] : first[a + 1] + 1].tolist()  # this agent's nodes, as Python ints
    seg = node_seg.tolist()
    segs = [
        [s for n in route.nodes[int(own) :] for s in seg[lo[n] : lo[n + 1]]]
        for route in pr.routes(a)
    ]
    ptr = np.cumsum([0] + [len(x) for x in segs]).astype(np.int64)
    return ptr, np.array([s for x in segs for s in x], np.int64)
