"""Candidate sensor tasks of a HorizonProblem and the belief elements each one covers (2.4).

A *slot* is one measurement epoch of one agent on one node of its route tree. Its candidate
tasks aim the FOV at a grid-cell centre, or at the centre of mass of a particle cloud, inside
the FOR of the UAV's position at that epoch; a task that covers no weight is dropped (it can
only tie with staying idle). Coverage is stored as CSR arrays so that task rewards (11) are a
single ``np.add.reduceat`` over the remaining undetected mass.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial import cKDTree

from .evaluate import element_weights
from .problem import HorizonProblem, _along

Array = np.ndarray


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

    def covered(self, c: int) -> Array:
        return self.cov_el[self.cov_ptr[c] : self.cov_ptr[c + 1]]

    def gains(self, u: Array, lo: int, hi: int) -> Array:
        """Task rewards (11) P_D * sum of remaining mass u over each candidate lo..hi-1."""
        if hi <= lo:
            return np.zeros(0)
        a, b = self.cov_ptr[lo], self.cov_ptr[hi]
        sums = np.add.reduceat(u[self.cov_el[a:b]], self.cov_ptr[lo:hi] - a)
        return self.cand_pd[lo:hi] * sums

    def apply(self, u: Array, c: int) -> None:
        """Update (12): the mass covered by task c is multiplied by 1 - P_D."""
        u[self.covered(c)] *= 1.0 - self.cand_pd[c]

    @cached_property
    def for_elements(self) -> tuple[tuple[Array, ...], ...]:
        """[agent][node] -> elements within the FOR of some epoch of the node (FOR(P), eq 17)."""
        pr = self.problem
        r_for = pr.sensor.r_for
        trees = _particle_trees(pr)
        out = []
        for a in range(pr.n_agents):
            per_node = []
            for slots in self.node_slots[a]:
                if len(slots) == 0:
                    per_node.append(np.zeros(0, int))
                    continue
                _, cells = pr.grid.cells_within(self.slot_uav[slots], r_for)
                parts = [cells]
                for s in slots:
                    e = int(self.slot_epoch[s])
                    if e in trees:
                        idx, tree = trees[e]
                        hit = tree.query_ball_point(self.slot_uav[s], r_for)
                        parts.append(pr.n_cells + idx[hit])
                per_node.append(np.unique(np.concatenate(parts)).astype(int))
            out.append(tuple(per_node))
        return tuple(out)


def _particle_trees(pr: HorizonProblem) -> dict[int, tuple[Array, cKDTree]]:
    live = np.flatnonzero(pr.part_w > 0)
    if len(live) == 0:
        return {}
    return {e: (live, cKDTree(pr.part_pos[e, live])) for e in range(pr.n_epochs)}


def cloud_centres(pr: HorizonProblem) -> Array:
    """(n_epochs, n_tracks, 2) weighted centre of mass of each particle cloud per epoch."""
    if len(pr.part_w) == 0 or pr.part_w.sum() <= 0:
        return np.zeros((pr.n_epochs, 0, 2))
    tracks = np.unique(pr.part_track)
    out = np.zeros((pr.n_epochs, len(tracks), 2))
    for j, t in enumerate(tracks):
        m = pr.part_track == t
        wt = pr.part_w[m]
        if wt.sum() > 0:
            out[:, j] = np.einsum("epk,p->ek", pr.part_pos[:, m], wt) / wt.sum()
    return out


def build_looks(pr: HorizonProblem) -> LookTable:
    """Enumerate slots and candidate tasks, and compute their coverage."""
    if pr.required_epochs > pr.n_epochs:
        raise ValueError(f"routes need {pr.required_epochs} epochs, particles have {pr.n_epochs}")
    sa, sn, se, su, node_slots = [], [], [], [], []
    for a in range(pr.n_agents):
        nodes, _ = pr.trees[a]
        per_node = []
        pts = [np.asarray(pr.agents[a].position, float)]
        pts += [pr.graph.positions[v] for v in pr.agents[a].committed]
        for n, node in enumerate(nodes):
            ep = np.asarray(node.epochs, int)
            chain = _chain_points(pr, a, n, pts)
            uav = _along(chain, ep * pr.step_km)
            per_node.append(np.arange(len(se), len(se) + len(ep)))
            se.extend(ep.tolist())
            su.extend(uav.tolist() if len(ep) else [])
            sa.extend([a] * len(ep))
            sn.extend([n] * len(ep))
        node_slots.append(tuple(per_node))
    slot_epoch = np.asarray(se, int)
    slot_uav = np.asarray(su, float).reshape(-1, 2)
    s = pr.sensor
    # candidate aims: cell centres inside the FOR, and cloud centres inside the FOR
    si, ci = pr.grid.cells_within(slot_uav, s.r_for)
    cand_s = [si]
    cand_aim = [pr.cell_centres[ci]]
    cc = cloud_centres(pr)
    if cc.shape[1]:
        cen = cc[slot_epoch]  # (S, T, 2)
        ok = ((cen - slot_uav[:, None, :]) ** 2).sum(-1) <= s.r_for**2
        s2, t2 = np.nonzero(ok)
        cand_s.append(s2)
        cand_aim.append(cen[s2, t2])
    cs = np.concatenate(cand_s)
    aims = np.concatenate(cand_aim)
    # coverage: cells within r_fov of the aim, particles within r_fov at the slot's epoch
    li, cj = pr.grid.cells_within(aims, s.r_fov)
    rows, cols = [li], [cj]
    trees = _particle_trees(pr)
    if trees:
        r2 = s.r_fov**2 + 1e-12
        ep_of = slot_epoch[cs]
        for e in np.unique(ep_of):
            idx, tree = trees[int(e)]
            ks = np.flatnonzero(ep_of == e)
            hits = tree.query_ball_point(aims[ks], s.r_fov + 1e-6)
            lens = np.fromiter((len(h) for h in hits), int, len(hits))
            if lens.sum() == 0:
                continue
            pk = idx[np.concatenate([np.asarray(h, int) for h in hits if h])]
            kk = np.repeat(ks, lens)
            keep = ((pr.part_pos[int(e), pk] - aims[kk]) ** 2).sum(-1) <= r2
            rows.append(kk[keep])
            cols.append(pr.n_cells + pk[keep])
    rows_a, cols_a = np.concatenate(rows), np.concatenate(cols)
    w = element_weights(pr)
    # drop tasks covering no weight, then sort by slot
    val = np.bincount(rows_a, weights=w[cols_a], minlength=len(cs))
    good = np.flatnonzero(val > 0)
    order = good[np.argsort(cs[good], kind="stable")]
    remap = np.full(len(cs), -1)
    remap[order] = np.arange(len(order))
    m = remap[rows_a] >= 0
    r_new, c_new = remap[rows_a[m]], cols_a[m]
    o2 = np.lexsort((c_new, r_new))
    r_new, c_new = r_new[o2], c_new[o2]
    cov_ptr = np.concatenate([[0], np.cumsum(np.bincount(r_new, minlength=len(order)))])
    slot_ptr = np.concatenate([[0], np.cumsum(np.bincount(cs[order], minlength=len(se)))])
    pd = s.p_d(slot_uav[cs[order]], aims[order])
    return LookTable(pr, np.asarray(sa, int), np.asarray(sn, int), slot_epoch, slot_uav,
                     slot_ptr, aims[order], np.asarray(pd, float), cov_ptr, c_new.astype(int), w,
                     tuple(node_slots))


def _chain_points(pr: HorizonProblem, a: int, n: int, pts: list[Array]) -> list[Array]:
    """Polyline of agent a through the committed route and node n's prefix."""
    prefix = pr.nodes(a)[n].prefix
    return pts + [pr.graph.positions[v] for v in prefix]
