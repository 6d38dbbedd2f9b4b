"""FOR(P): the belief elements inside the field of regard of a flown route (eq 17, 2.5).

The decoupled planner scores a candidate path P by the mass inside FOR(P), the union of the FOR
discs over every point of the flown curve, evaluated on the current positions x(k) (epoch 0).
:func:`for_elements` gives, per route-tree node, the elements inside FOR(P) of the node's
stretch of route: every distinct flown segment (:func:`flown_segments`) is cut into pieces no
longer than r_for and tested against the cells and particles near each piece with the exact
point-to-piece distance. (Moved out of :mod:`searchopt.looks`, which builds the sensor tasks.)
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import jit
from .looks import _cached, _offsets, _ranges
from .problem import HorizonProblem
from .sensor import TOL, within, within_sq

Array = np.ndarray


def for_elements(pr: HorizonProblem, a: int) -> tuple[Array, ...]:
    """[node] -> elements inside FOR(P) of agent a's stretch of route at that node (eq 17).

    FOR(P) is the union of the FOR discs over every point of the flown curve (2.5), evaluated,
    as the paper says, on the current positions x(k) (epoch 0). Computed for every node of every
    agent in one join (:func:`_for_join`) and kept with the problem.
    """
    per_agent: tuple[tuple[Array, ...], ...] = _cached(pr, "for-nodes", lambda: _for_join(pr))
    return per_agent[a]


def _for_join(pr: HorizonProblem) -> tuple[tuple[Array, ...], ...]:
    """FOR(P) elements of all route-tree nodes of all agents in one join.

    Every node's segment is cut into pieces no longer than r_for; a piece's candidates are the
    cells in the window of its bounding box grown by r_for and the particles inside that box,
    tested with the exact point-to-piece distance. A segment shared by several nodes or agents
    (agents leaving one base) is tested once; its cells, which depend on its end points only,
    are kept from one problem to the next (:func:`_segment_cells`).
    """
    keys, occ, first = flown_segments(pr)
    cells = _segment_cells(pr, keys)
    parts = [np.zeros(0, int)] * len(keys)
    live = np.flatnonzero(pr.part_w > 0)
    if len(live) and pr.n_epochs:
        x0 = pr.part_pos[0].take(live, axis=0)  # the rows, faster than fancy indexing
        seg, sa, sb, lo, hi = _pieces(np.array(keys, float).reshape(-1, 4), pr.sensor.r_for)
        pi, jj = _box_points(pr, x0, lo, hi)
        near = _near_pieces(pi, x0[jj], sa, sb, pr.sensor.r_for)
        parts = _per_segment(seg[pi[near]], live[jj[near]], len(keys), pr.n_cells)
    elems = [np.concatenate([c, q]) for c, q in zip(cells, parts, strict=True)]  # both sorted
    out: list[list[Array]] = [[] for _ in range(first[-1])]
    for g, u in occ:
        out[g].append(elems[u])
    nodes = [np.unique(np.concatenate(x)) if len(x) > 1 else x[0] for x in out]
    return tuple(tuple(nodes[first[a] : first[a + 1]]) for a in range(pr.n_agents))


def flown_segments(
    pr: HorizonProblem,
) -> tuple[list[tuple[float, ...]], list[tuple[int, int]], list[int]]:
    """The distinct flown segments (end points x0, y0, x1, y1) of all route-tree nodes of all
    agents, the (global node id, segment) pairs, and each agent's first global node id (the
    last entry: the node count). Node 0 of an agent flies its committed stretch."""
    pos = pr.graph.xy  # the same floats as positions[v].tolist(), listed once per base graph
    seg_id: dict[tuple[float, ...], int] = {}  # segment end points -> segment
    occ: list[tuple[int, int]] = []  # (global node id, segment) of every flown segment
    first = [0]  # global id of each agent's node 0
    for a in range(pr.n_agents):
        ag = pr.agents[a]
        root = [tuple(map(float, ag.position))] + [tuple(pos[v]) for v in ag.committed]
        for p, q in zip(root[:-1], root[1:], strict=True):
            occ.append((first[-1], seg_id.setdefault((*p, *q), len(seg_id))))
        g, edges = first[-1], pr.trees[a].rows.edges.tolist()
        for n, (u, v) in enumerate(edges[1:], start=1):  # a node flies its last edge
            key = (*pos[u], *pos[v])
            occ.append((g + n, seg_id.setdefault(key, len(seg_id))))
        first.append(first[-1] + len(edges))
    return list(seg_id), occ, first


def _pieces(ends: Array, r: float) -> tuple[Array, Array, Array, Array, Array]:
    """Segments (p, q) cut into pieces no longer than r: (segment, start, end, box lo, box hi),
    the boxes grown by r."""
    p0, q0 = ends[:, :2], ends[:, 2:]
    k = np.maximum(1, np.ceil(np.linalg.norm(q0 - p0, axis=1) / r).astype(int))
    seg = np.repeat(np.arange(len(ends)), k)
    m = _offsets(k)  # piece index within its segment
    dv = (q0 - p0)[seg]
    sa = p0[seg] + (m / k[seg])[:, None] * dv
    sb = p0[seg] + ((m + 1) / k[seg])[:, None] * dv
    return seg, sa, sb, np.minimum(sa, sb) - r - TOL, np.maximum(sa, sb) + r + TOL


def _near_pieces(pi: Array, pts: Array, sa: Array, sb: Array, r: float) -> Array:
    """Whether each point pts[i] lies within r of piece pi[i] (exact point-to-piece distance)."""
    # on x and y columns apart: the same products and two-term sums as on (n, 2) rows, without
    # numpy's slow axis-1 reductions over pairs of doubles (4x faster, same booleans)
    ax, ay = sa[:, 0], sa[:, 1]
    dx, dy = sb[:, 0] - ax, sb[:, 1] - ay
    dd = np.maximum(dx * dx + dy * dy, 1e-18)
    ex, ey = pts[:, 0] - ax[pi], pts[:, 1] - ay[pi]
    gx, gy = dx[pi], dy[pi]
    t = np.clip((ex * gx + ey * gy) / dd[pi], 0.0, 1.0)
    ex -= t * gx
    ey -= t * gy
    out: Array = within(ex * ex + ey * ey, r)
    return out


def _per_segment(seg: Array, el: Array, n_seg: int, offset: int = 0) -> list[Array]:
    """The distinct elements (+ offset) of each segment, sorted, from (segment, element) pairs."""
    if len(seg) == 0:
        return [np.zeros(0, int)] * n_seg
    width = int(el.max()) + 1
    mark = np.zeros(n_seg * width, bool)  # a bitmap: distinct and sorted without a sort
    mark[seg * width + el] = True
    sp = np.flatnonzero(mark)
    bounds = np.searchsorted(sp, np.arange(n_seg + 1) * width)
    e = sp % width + offset
    return [e[bounds[i] : bounds[i + 1]] for i in range(n_seg)]


_SEG_CELLS: dict[tuple[Any, ...], dict[tuple[float, ...], Array]] = {}


def _segment_cells(pr: HorizonProblem, keys: list[tuple[float, ...]]) -> list[Array]:
    """Cells inside FOR(P) of each segment (end points ``keys``), sorted: geometry only, so
    they are computed once per segment and grid (bounded cache) and reused by later problems.
    Kept per (grid, r_for), so that the grid's dataclass hash is taken once per call."""
    r = pr.sensor.r_for
    if (pr.grid, r) not in _SEG_CELLS and len(_SEG_CELLS) >= 8:
        _SEG_CELLS.clear()  # a bound on the grids kept, too
    memo = _SEG_CELLS.setdefault((pr.grid, r), {})
    todo = [k for k in dict.fromkeys(keys) if k not in memo]
    if todo:
        if len(memo) + len(todo) > 20_000:
            memo.clear()
        ends = np.array(todo, float).reshape(-1, 4)
        if jit.started():  # the same cells by one compiled pass (searchopt._jit_forsets)
            g = pr.grid
            ptr, el = jit.compiled_forsets().segment_cells(
                ends, r, within_sq(r), TOL, g.nx, g.ny, g.dx, g.dy
            )
            cut = ptr.tolist()
            per = [el[a:b] for a, b in zip(cut[:-1], cut[1:], strict=True)]
        else:
            seg, sa, sb, lo, hi = _pieces(ends, r)
            pi, el, pts = _box_cells(pr, lo, hi)
            near = _near_pieces(pi, pts, sa, sb, r)
            per = _per_segment(seg[pi[near]], el[near], len(todo))
        for k, c in zip(todo, per, strict=True):
            c.setflags(write=False)
            memo[k] = c
    return [memo[k] for k in keys]


def _box_points(pr: HorizonProblem, x: Array, lo: Array, hi: Array) -> tuple[Array, Array]:
    """(box index, point index) of the points x that lie in the grid cells meeting each box.

    The points are bucketed by grid cell (a counting sort); a box reads the buckets of the
    window of cells it overlaps, a superset of the points inside it.
    """
    g = pr.grid
    ix = np.clip((x[:, 0] / g.dx).astype(int), 0, g.nx - 1)
    iy = np.clip((x[:, 1] / g.dy).astype(int), 0, g.ny - 1)
    order = np.argsort(iy * g.nx + ix, kind="stable")
    ptr = np.concatenate([[0], np.cumsum(np.bincount(iy * g.nx + ix, minlength=g.n))])
    bx0 = np.clip(np.floor(lo[:, 0] / g.dx), 0, g.nx - 1).astype(int)
    by0 = np.clip(np.floor(lo[:, 1] / g.dy), 0, g.ny - 1).astype(int)
    bx1 = np.clip(np.floor(hi[:, 0] / g.dx), 0, g.nx - 1).astype(int)
    by1 = np.clip(np.floor(hi[:, 1] / g.dy), 0, g.ny - 1).astype(int)
    # one run of consecutive cells per (box, cell row): rows by0..by1, columns bx0..bx1
    rows = by1 - by0 + 1
    b = np.repeat(np.arange(len(lo)), rows)
    row = _ranges(by0, rows)
    start, stop = ptr[row * g.nx + bx0[b]], ptr[row * g.nx + bx1[b] + 1]
    cnt = stop - start
    pos = _ranges(start, cnt)
    return np.repeat(b, cnt), order[pos]


def _box_cells(pr: HorizonProblem, lo: Array, hi: Array) -> tuple[Array, Array, Array]:
    """(box index, cell index, cell centre) of every cell centre inside each box [lo, hi]."""
    g = pr.grid
    ix0 = np.maximum(np.ceil(lo[:, 0] / g.dx - 0.5), 0).astype(int)
    iy0 = np.maximum(np.ceil(lo[:, 1] / g.dy - 0.5), 0).astype(int)
    ix1 = np.minimum(np.floor(hi[:, 0] / g.dx - 0.5), g.nx - 1).astype(int)
    iy1 = np.minimum(np.floor(hi[:, 1] / g.dy - 0.5), g.ny - 1).astype(int)
    nx, ny = np.maximum(ix1 - ix0 + 1, 0), np.maximum(iy1 - iy0 + 1, 0)
    cnt = nx * ny
    b = np.repeat(np.arange(len(lo)), cnt)
    j = _offsets(cnt)
    ix, iy = ix0[b] + j % nx[b], iy0[b] + j // nx[b]
    cell = iy * g.nx + ix
    return b, cell, pr.cell_centres[cell]
