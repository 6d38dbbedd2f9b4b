"""Candidate sensor tasks of a HorizonProblem and the belief elements each one covers (2.4).

A *slot* is one measurement epoch of one agent on one node of its route tree. Its candidate
tasks aim the FOV at a grid-cell centre, or at the centre of mass of a particle cloud, inside
the FOR of the UAV's position at that epoch; a task that covers no weight is dropped (it can
only tie with staying idle). Coverage is stored as CSR arrays so that task rewards (11) are a
single ``np.add.reduceat`` over the remaining undetected mass.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import Any

import numpy as np

from .belief import GridSpec
from .problem import HorizonProblem
from .sensor import TOL, within

Array = np.ndarray


def _offsets(n: Array) -> Array:
    """0..n[0]-1, 0..n[1]-1, ...: each position's index within its run (a CSR expansion)."""
    return np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)


def _ranges(lo: Array, n: Array) -> Array:
    """lo[0]..lo[0]+n[0]-1, lo[1]..lo[1]+n[1]-1, ...: the runs of n[i] ids from each lo[i]."""
    return np.repeat(lo, n) + _offsets(n)


@dataclass(frozen=True, eq=False)
class LookTable:
    problem: HorizonProblem
    slot_agent: Array
    slot_node: Array
    slot_epoch: Array
    slot_uav: Array
    slot_ptr: Array  # candidates of slot s are slot_ptr[s]:slot_ptr[s+1]
    cand_aim: Array
    cand_pd: Array
    cov_ptr: Array  # elements covered by candidate c are cov_el[cov_ptr[c]:cov_ptr[c+1]]
    cov_el: Array
    w: Array  # element weights conditioned on the fixed looks (eq 15)
    node_slots: tuple[tuple[Array, ...], ...]  # [agent][node] -> slot ids in epoch order

    @property
    def n_cands(self) -> int:
        return len(self.cand_pd)

    @cached_property
    def cand_slot(self) -> Array:
        return np.repeat(np.arange(len(self.slot_epoch)), np.diff(self.slot_ptr))

    def route_slots(self, a: int, r: int) -> Array:
        """Slots of route r of agent a, in epoch order."""
        nodes = self.problem.routes(a)[r].nodes
        return np.concatenate([self.node_slots[a][n] for n in nodes])

    def slot_cands(self, slots: Array) -> Array:
        """Candidate ids of the given slots, slot by slot."""
        slots = np.asarray(slots, int)
        lo, n = self.slot_ptr[slots], np.diff(self.slot_ptr)[slots]
        return _ranges(lo, n)

    # the schedulers call gains/apply per epoch: plain-int pointers and the factors 1 - P_D
    # (the same doubles as computed one by one) spare numpy's per-scalar cost on that path
    @cached_property
    def _cov(self) -> list[int]:
        out: list[int] = self.cov_ptr.tolist()
        return out

    @cached_property
    def cand_miss(self) -> Array:
        return 1.0 - self.cand_pd

    def covered(self, c: int) -> Array:
        return self.cov_el[self._cov[c] : self._cov[c + 1]]

    def gains(self, u: Array, lo: int, hi: int) -> Array:
        """Task rewards (11) P_D * sum of remaining mass u over each candidate lo..hi-1."""
        if hi <= lo:
            return np.zeros(0)
        a, b = self._cov[lo], self._cov[hi]
        sums = np.add.reduceat(u[self.cov_el[a:b]], self.cov_ptr[lo:hi] - a)
        return self.cand_pd[lo:hi] * sums

    @cached_property
    def _rel(self) -> Array:
        """Where each candidate's run of cov_el starts within its slot's run."""
        first = self.cov_ptr[self.slot_ptr[:-1]]
        out: Array = self.cov_ptr[:-1] - first[self.cand_slot]
        return out

    def slot_gains(self, u: Array, lo: int, hi: int) -> Array:
        """:meth:`gains` of the candidates lo..hi-1 of one slot (lo its first, hi > lo)."""
        sums = np.add.reduceat(u[self.cov_el[self._cov[lo] : self._cov[hi]]], self._rel[lo:hi])
        return self.cand_pd[lo:hi] * sums

    def apply(self, u: Array, c: int) -> None:
        """Update (12): the mass covered by task c is multiplied by 1 - P_D."""
        u[self.covered(c)] *= self.cand_miss[c]


class BinIndex:
    """Points p (with small non-negative int groups pg) binned into squares of side ``radius``.

    ``query`` returns all pairs (i, j) with |q_i - p_j| <= radius (+ the kernel's tolerance)
    and qg_i == pg_j: bins are a little wider than the tolerant radius, so a disc reaches at most
    3 x 3 bins, found by ``searchsorted`` on the sorted bin keys, and only
    those pairs are compared exactly. Build once, query many times (vectorised, no loops over
    points).
    """

    def __init__(self, p: Array, pg: Array, radius: float, lo: Array, hi: Array) -> None:
        self.n, self.r = len(p), radius
        self.side = max(radius, 1e-9) + 2 * TOL
        self.origin = lo - 2 * self.side
        self.nb = (np.ceil((hi - self.origin) / self.side) + 3).astype(np.int64)
        pb = np.clip(((p - self.origin) / self.side).astype(np.int64), 0, self.nb - 1)
        key = (pg.astype(np.int64) * self.nb[1] + pb[:, 1]) * self.nb[0] + pb[:, 0]
        self.order = np.argsort(key)
        self.skey = key[self.order]
        # coordinates in key order: the candidate pairs of one query are runs of this array
        self.sx, self.sy = p[self.order, 0].copy(), p[self.order, 1].copy()

    def query(self, q: Array, qg: Array) -> tuple[Array, Array]:
        if len(q) == 0 or self.n == 0:
            return np.zeros(0, int), np.zeros(0, int)
        qb = np.clip(((q - self.origin) / self.side).astype(np.int64), 1, self.nb - 2)
        base = (qg.astype(np.int64) * self.nb[1] + qb[:, 1]) * self.nb[0] + qb[:, 0]
        # per bin row dy = -1, 0, 1 the three bins dx = -1, 0, 1 are consecutive keys: one range
        k = (base[None, :] + np.array([-1, 0, 1])[:, None] * self.nb[0]).ravel()
        lo = np.searchsorted(self.skey, k - 1, "left")
        cnt = np.searchsorted(self.skey, k + 1, "right") - lo
        tot = int(cnt.sum())
        if tot == 0:
            return np.zeros(0, int), np.zeros(0, int)
        pos = _ranges(lo, cnt)
        i = np.repeat(np.tile(np.arange(len(q)), 3), cnt)
        qx, qy = np.ascontiguousarray(q[:, 0]), np.ascontiguousarray(q[:, 1])
        dx, dy = self.sx[pos] - qx[i], self.sy[pos] - qy[i]
        keep = within(dx * dx + dy * dy, self.r)
        return i[keep], self.order[pos[keep]]


_INDEX: weakref.WeakKeyDictionary[HorizonProblem, dict[str, Any]] = weakref.WeakKeyDictionary()


def _cached(pr: HorizonProblem, name: str, make: Callable[[], Any]) -> Any:
    """Per-problem cache of the bin indices (several look tables share one problem)."""
    d = _INDEX.setdefault(pr, {})
    if name not in d:
        d[name] = make()
    return d[name]


def _particle_pairs(
    pr: HorizonProblem, epochs: Array, points: Array, radius: float, same: Array | None = None
) -> tuple[Array, Array]:
    """Pairs (point index, particle element id): the particle lies within ``radius`` of the
    point at the point's epoch (the particles' predicted positions, one fixed draw).
    ``same``: equal labels for points at equal coordinates (the same aim at several epochs).

    Particles move little over a horizon, so they are indexed once, by the centre of the box
    their predicted track spans, with the radius grown by the largest half-diagonal of those
    boxes; the pairs found are then tested exactly at each point's epoch. Fast movers (a track
    box wider than the radius) are indexed per epoch instead.
    """
    live = np.flatnonzero(pr.part_w > 0)
    if len(live) == 0 or len(points) == 0:
        return np.zeros(0, int), np.zeros(0, int)
    box = np.array([pr.grid.width, pr.grid.height])

    def make() -> tuple[BinIndex, bool]:
        # reduce the C-order array; take the rows (numpy's fancy indexing of (n, 2) rows is slow)
        lo, hi = pr.part_pos.min(0).take(live, axis=0), pr.part_pos.max(0).take(live, axis=0)
        reach = float(np.sqrt((((hi - lo) / 2) ** 2).sum(1).max()))
        if reach <= radius:
            grown = radius + reach + 2 * TOL
            return BinIndex((lo + hi) / 2, np.zeros(len(live), int), grown, np.zeros(2), box), True
        pos = pr.part_pos.take(live, axis=1).reshape(-1, 2)
        grp = np.repeat(np.arange(pr.n_epochs), len(live))
        return BinIndex(pos, grp, radius, np.zeros(2), box), False

    idx, by_track = _cached(pr, f"particles-{radius}", make)
    if not by_track:
        i, j = idx.query(points, epochs)
        return i, pr.n_cells + live[j % len(live)]
    if same is None:
        i, j = idx.query(points, np.zeros(len(points), int))
    else:  # the track index ignores epochs: query each distinct aim once, hand its pairs out
        seen = np.zeros(int(same.max()) + 1, bool)
        seen[same] = True
        of = (np.cumsum(seen) - 1)[same]  # dense label of each point
        first = np.zeros(int(seen.sum()), int)
        first[of] = np.arange(len(same))  # one point per label (any: they are equal)
        qi, qj = idx.query(points[first], np.zeros(len(first), int))
        order = np.argsort(qi, kind="stable")
        ptr = np.concatenate([[0], np.cumsum(np.bincount(qi, minlength=len(first)))])
        n = ptr[of + 1] - ptr[of]
        i = np.repeat(np.arange(len(points)), n)
        j = qj[order[_ranges(ptr[of], n)]]
    px, py = _cached(pr, "part-xy", lambda: _columns(pr.part_pos))
    at = epochs[i] * pr.part_pos.shape[1] + live[j]  # flat (epoch, particle) index
    dx, dy = px[at] - points[:, 0][i], py[at] - points[:, 1][i]
    keep = within(dx * dx + dy * dy, radius)
    return i[keep], pr.n_cells + live[j[keep]]


def _columns(pos: Array) -> tuple[Array, Array]:
    """x and y of (..., 2) positions as two flat contiguous arrays (1-D gathers are faster
    than gathers of (n, 2) rows from a 3-D array)."""
    flat = pos.reshape(-1, 2)
    return np.ascontiguousarray(flat[:, 0]), np.ascontiguousarray(flat[:, 1])


@lru_cache(maxsize=8)
def _cell_discs(grid: GridSpec, radius: float) -> tuple[Array, Array]:
    """CSR (ptr, cells) of the cells within ``radius`` of each cell centre: geometry only, so
    one table serves every look table on this grid."""
    i, c = grid.cells_within(grid.centres(), radius)
    ptr = np.concatenate([[0], np.cumsum(np.bincount(i, minlength=grid.n))])
    ptr.setflags(write=False)
    c.setflags(write=False)
    return ptr, c


def _fov_cells(
    pr: HorizonProblem, aims: Array, rep: Array, n_cell: int, ci: Array, radius: float
) -> tuple[Array, Array]:
    """Pairs (index into rep, cell) with the cell centre within ``radius`` of aims[rep].

    Candidates 0..n_cell-1 aim at the centre of cell ci[...]: their pairs are read from
    :func:`_cell_discs` (the same test on the same centres); the cloud-centre aims are tested.
    """
    at_cell = rep < n_cell
    k = np.flatnonzero(at_cell)
    ptr, disc = _cell_discs(pr.grid, radius)
    cell = ci[rep[k]]
    n = ptr[cell + 1] - ptr[cell]
    cj = disc[_ranges(ptr[cell], n)]
    o = np.flatnonzero(~at_cell)
    lo, co = pr.grid.cells_within(aims[rep[o]], radius)
    return np.concatenate([np.repeat(k, n), o[lo]]), np.concatenate([cj, co])


def _all_slots(pr: HorizonProblem) -> tuple[Array, Array, Array, Array, Array]:
    """Every slot of every node of every agent: (agent, node, epoch, UAV position), and the
    pointer from each node (numbered agent by agent) to its run of slots."""
    sa: list[int] = []
    sn: list[int] = []
    se: list[int] = []
    su: list[Array] = [np.zeros((0, 2))]
    sizes = []
    for a in range(pr.n_agents):
        for n, node in enumerate(pr.nodes(a)):
            k = len(node.epochs)
            se.extend(node.epochs)
            su.append(np.asarray(node.uav[:k], float).reshape(-1, 2))
            sa.extend([a] * k)
            sn.extend([n] * k)
            sizes.append(k)
    node_ptr = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
    return (
        np.asarray(sa, int),
        np.asarray(sn, int),
        np.asarray(se, int),
        np.concatenate(su),
        node_ptr,
    )


def _slot_for_cells(pr: HorizonProblem, uav: Array) -> tuple[Array, Array]:
    """CSR (ptr, cells) of the cell centres inside the FOR of every slot's UAV position
    (:meth:`GridSpec.cells_within`'s pairs, which come slot by slot)."""
    si, ci = pr.grid.cells_within(uav, pr.sensor.r_for)
    return np.concatenate([[0], np.cumsum(np.bincount(si, minlength=len(uav)))]), ci


def build_looks(pr: HorizonProblem, only: dict[int, Sequence[int]] | None = None) -> LookTable:
    """Enumerate slots and candidate tasks, and compute their coverage.

    ``only`` restricts the slots to some route-tree nodes per agent (the decoupled planner needs
    the tasks of its chosen path only); the other nodes get no slots.
    """
    if pr.required_epochs > pr.n_epochs:
        raise ValueError(f"routes need {pr.required_epochs} epochs, particles have {pr.n_epochs}")
    all_a, all_n, all_e, all_u, node_ptr = _cached(pr, "slots", lambda: _all_slots(pr))
    take = np.ones(len(all_e), bool)
    if only is not None:
        # the slots of the listed nodes only: a node's slots are one run of the full list
        node_id = np.full(len(node_ptr) - 1, False)
        first = np.concatenate([[0], np.cumsum([len(pr.nodes(a)) for a in range(pr.n_agents)])])
        for a, ns in only.items():
            node_id[first[a] + np.asarray(list(ns), int)] = True
        take = np.repeat(node_id, np.diff(node_ptr))
    sa, sn, slot_epoch, slot_uav = all_a[take], all_n[take], all_e[take], all_u[take]
    se = slot_epoch
    ptr = np.concatenate([[0], np.cumsum(take)])[node_ptr]  # node -> first kept slot
    ids, at = np.arange(int(ptr[-1])), ptr.tolist()
    ids.setflags(write=False)  # the nodes' slot lists are views of it
    node_slots = []
    g = 0
    for a in range(pr.n_agents):
        k = len(pr.nodes(a))
        node_slots.append(tuple(ids[at[i] : at[i + 1]] for i in range(g, g + k)))
        g += k
    s = pr.sensor
    # candidate aims: cell centres inside the FOR, and cloud centres inside the FOR
    for_ptr, for_ci = _cached(pr, "slot-for", lambda: _slot_for_cells(pr, all_u))
    if only is None:
        si = np.repeat(np.arange(len(all_u)), np.diff(for_ptr))
        ci = for_ci
    else:  # the kept slots' runs of the table of every slot: the same cells in the same order
        kept = np.flatnonzero(take)
        n_for = for_ptr[kept + 1] - for_ptr[kept]
        si, ci = np.repeat(np.arange(len(kept)), n_for), for_ci[_ranges(for_ptr[kept], n_for)]
    cand_s = [si]
    cand_aim = [pr.cell_centres[ci]]
    cc = pr.cloud_centres
    if cc.shape[1]:
        cen = cc[slot_epoch]  # (S, T, 2)
        ok = s.in_for(slot_uav[:, None, :], cen)
        s2, t2 = np.nonzero(ok)
        cand_s.append(s2)
        cand_aim.append(cen[s2, t2])
    cs = np.concatenate(cand_s)
    aims = np.concatenate(cand_aim)
    # coverage: cells within r_fov of the aim, particles within r_fov at the slot's epoch;
    # computed once per distinct (epoch, aim) (sibling nodes and agents share many), then
    # handed to every candidate with that epoch and aim
    ep_c = slot_epoch[cs]
    key = np.concatenate([ep_c[: len(si)] * pr.n_cells + ci, -1 - np.arange(len(cs) - len(si))])
    uniq, inv = np.unique(key, return_inverse=True)
    rep = np.zeros(len(uniq), int)
    rep[inv] = np.arange(len(cs))  # one candidate standing for each distinct key
    li, cj = _fov_cells(pr, aims, rep, len(si), ci, s.r_fov)
    same = pr.n_cells + rep  # a label per aim: the cell, or one of its own for a cloud centre
    at_cell = rep < len(si)
    same[at_cell] = ci[rep[at_cell]]
    pi, pj = _particle_pairs(pr, ep_c[rep], aims[rep], s.r_fov, same)
    ru, cu = np.concatenate([li, pi]), np.concatenate([cj, pj])
    w = pr.weights
    cu = cu[np.argsort(ru * len(w) + cu)]  # by distinct key, then element (pairs are distinct)
    cnt_u = np.bincount(ru, minlength=len(uniq))
    start_u = np.cumsum(cnt_u) - cnt_u
    # drop tasks covering no weight, then sort by slot
    val = np.bincount(ru, weights=w[np.concatenate([cj, pj])], minlength=len(uniq))[inv]
    good = np.flatnonzero(val > 0)
    order = good[np.argsort(cs[good], kind="stable")]
    cnt = cnt_u[inv[order]]
    cov_ptr = np.concatenate([[0], np.cumsum(cnt)])
    c_new = cu[np.arange(int(cov_ptr[-1])) + np.repeat(start_u[inv[order]] - cov_ptr[:-1], cnt)]
    slot_ptr = np.concatenate([[0], np.cumsum(np.bincount(cs[order], minlength=len(se)))])
    pd = s.p_d(slot_uav[cs[order]], aims[order])
    return LookTable(
        pr,
        sa,
        sn,
        slot_epoch,
        slot_uav,
        slot_ptr,
        aims[order],
        np.asarray(pd, float),
        cov_ptr,
        c_new.astype(int),
        w,
        tuple(node_slots),
    )
