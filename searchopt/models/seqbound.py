"""Sequence bound: a Dantzig-Wolfe bound of a route-branching node (models/README.md,
"Sequence bound").

An agent's column is one route with one slew-feasible aim sequence on it (README J7), with its
look counts n_g and first-look entries e_g (the tasks covering g whose previous task of the same
agent does not cover g). The master, for the objective c of one Dinkelbach master (constant
P_D, the u_gm of J4), is

    max sum_col c_col lam_col + sum_gm c_gm u_gm
    sum_{col of a} lam_col = 1                          (one column per agent)
    sum_m u_gm <= sum_col n_g(col) lam_col              (J4 on the columns)
    u_g1 <= sum_col e_g(col) lam_col                    (first look: a plan that looks at g has
                                                         an agent whose first task on g is one)
    u_g1 <= sum_{col on a route that sees g} lam_col    (J9)

For integral lam this is the joint model (proof 1), so its LP is a relaxation. Against the
compact LP it convexifies each agent's slew exactly and the entry rows stop a mixture of
sequences that dwell on g from collecting a first look per look: on paper-4a-h3-slew-rate
(first master) compact LP 0.00828, this master 0.00662, best plan 0.00546
(``benchmarks/exact_experiments.py dw-entries``).

The bound of a node is the Lagrangian value L(y) for the coupling duals y >= 0 of the restricted
master, valid for any such y (weak duality):

    L(y) = sum_gm max(0, c_gm - y.A_gm) + sum_a max_{allowed leaf, sequence} (c_col + y.a_col)

The inner maximum, with profits that add over tasks (counts) and over consecutive task pairs
(entries), is a longest path over (slot, aim), arcs from every earlier slot the slew allows:
:class:`SeqPricer`. Column generation adds the maximising sequences until none prices out.
"""

from __future__ import annotations

import math
import time

import highspy
import numpy as np
import scipy.sparse as sp

from .. import interrupt
from .jointmodel import ModelData, T, U, Z

Array = np.ndarray
INF = highspy.kHighsInf
MAX_ROUNDS = 400  # column generation rounds per node (the bound is valid after any round)


def applies(md: ModelData) -> bool:
    """Constant P_D (u variables; the OA rows of t_g have no column form here) and a slew
    limit (without one the compact LP is already tight: README "Route branching")."""
    return md.problem.sensor.slew_km is not None and not np.any(md.kind[md.y0 :] == T)


class SeqPricer:
    """One leaf (agent, route): max over slew-feasible aim sequences of sum_tasks prof(c) +
    sum_g mu_g e_g. A task after a task covering nothing of g, or the first task, enters each
    group it covers; consecutive tasks are those the slew rule tests, so any earlier slot may
    precede (an idle gap of k periods allows slew k, README J7)."""

    def __init__(self, md: ModelData, leaf: int, gc: sp.csr_matrix) -> None:
        pr, lt = md.problem, md.lt
        a = int(md.leaf_agent[leaf])
        slots = lt.route_slots(a, int(md.leaf_route[leaf]))
        cs = [np.arange(lt.slot_ptr[s], lt.slot_ptr[s + 1]) for s in slots]
        cs = [c[md.ub[c] > 0] for c in cs]
        self.flat = np.concatenate([np.zeros(0, int), *cs]).astype(int)
        self.off = np.concatenate([[0], np.cumsum([len(c) for c in cs])]).astype(int)
        ep = np.repeat([int(lt.slot_epoch[s]) for s in slots], [len(c) for c in cs])
        q, sensor, last = lt.cand_aim[self.flat], pr.sensor, pr.agents[a].last_aim
        self.start = sensor.slew_ok(q, None if last is None else np.asarray(last), ep + 1)
        self.ok = [
            sensor.slew_ok(q[lo:hi, None], q[None, :lo], ep[lo:hi, None] - ep[None, :lo])
            for lo, hi in zip(self.off[:-1], self.off[1:], strict=True)
        ]
        sub = gc[self.flat]
        self.groups = np.unique(sub.indices)
        cover = sub[:, self.groups].tocsr()  # [task, group of this route] 0/1
        self.cover = cover
        # [slot] (task j, earlier task k) x group -> 1 if both cover it: the arc's overlap
        prev = cover.tocsc()
        self.pairs = [
            _pairs(cover[lo:hi], prev[:lo].tocsc(), lo)
            for lo, hi in zip(self.off[:-1], self.off[1:], strict=True)
        ]

    def price(self, prof: Array, mu: Array) -> tuple[float, list[int]]:
        """(value, tasks) of the best sequence; the empty sequence has value 0."""
        m = mu[self.groups]
        first = self.cover @ m
        val = np.full(len(self.flat), -np.inf)
        back = np.full(len(self.flat), -1)
        for i, (lo, hi) in enumerate(zip(self.off[:-1], self.off[1:], strict=True)):
            if hi == lo:
                continue
            pv = np.where(self.start[lo:hi], first[lo:hi], -np.inf)
            if lo > 0:
                # arc k -> j: the entries of j = the groups of j that k does not cover
                arc = val[None, :lo] + first[lo:hi, None] - (self.pairs[i] @ m).reshape(hi - lo, lo)
                arc = np.where(self.ok[i], arc, -np.inf)
                k = np.argmax(arc, axis=1)
                mv = arc[np.arange(hi - lo), k]
                up = mv > pv
                pv = np.where(up, mv, pv)
                back[lo:hi] = np.where(up, k, -1)
            val[lo:hi] = prof[self.flat[lo:hi]] + pv
        if len(val) == 0 or not val.max() > 0:
            return 0.0, []
        j = int(np.argmax(val))
        best, tasks = float(val[j]), []
        while j >= 0:
            tasks.append(int(self.flat[j]))
            j = int(back[j])
        return best, tasks[::-1]


def _pairs(ci: sp.csr_matrix, cp: sp.csc_matrix, n_prev: int) -> sp.csr_matrix:
    """Rows (j, k) = j * n_prev + k, columns g: 1 where task j of ``ci`` and task k of ``cp``
    both cover g (the face-splitting product of the two cover matrices, built sparse)."""
    a = ci.tocoo()
    cnt = np.diff(cp.indptr)[a.col]
    tot = int(cnt.sum())
    base = np.repeat(cp.indptr[a.col], cnt) + np.arange(tot) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    rows = np.repeat(a.row, cnt) * n_prev + cp.indices[base]
    return sp.csr_matrix(
        (np.ones(tot), (rows, np.repeat(a.col, cnt))), shape=(ci.shape[0] * n_prev, ci.shape[1])
    )


class SequenceBound:
    """The column pool and restricted master of one solve; :meth:`bound` prices one node."""

    def __init__(self, md: ModelData, entries: bool = True) -> None:
        self.md = md
        lt, n_ag = md.lt, md.problem.n_agents
        self.gvar = [(cands, j, k) for cands, _, j, k in md.groups if j >= 0]
        n_g = self.n_g = len(self.gvar)
        sizes = [len(g[0]) for g in self.gvar]
        self.gc = sp.csr_matrix(
            (
                np.ones(sum(sizes)),
                (
                    np.concatenate([np.zeros(0, int), *(g[0] for g in self.gvar)]),
                    np.repeat(np.arange(n_g), sizes),
                ),
            ),
            shape=(lt.n_cands, n_g),
        )
        # J9 rows of the compact model: (u column, leaves that see g)
        j9: list[tuple[int, Array]] = []
        for idx, _, _, hi in md.rows:
            rest = idx[1:]
            if hi == 0 and md.kind[idx[0]] == U and np.all(md.kind[rest] == Z) and len(rest):
                j9.append((int(idx[0]), rest - md.z0))
        self.r_cnt, self.r_ent, self.r_j9 = n_ag, n_ag + n_g, n_ag + 2 * n_g
        self.n_rows = self.r_j9 + len(j9)
        n_leaves = md.y0 - md.z0
        self.leaf_j9: list[list[int]] = [[] for _ in range(n_leaves)]
        for i, (_, leaves) in enumerate(j9):
            for lf in leaves:
                self.leaf_j9[int(lf)].append(self.r_j9 + i)
        j9_row = {j: self.r_j9 + i for i, (j, _) in enumerate(j9)}
        h = self.h = highspy.Highs()
        h.HandleUserInterrupt = True  # a signal stops a run (searchopt.interrupt)
        h.setOptionValue("output_flag", False)
        h.setOptionValue("threads", 1)
        lo = np.r_[np.ones(n_ag), np.full(self.n_rows - n_ag, -INF)]
        hi = np.r_[np.ones(n_ag), np.zeros(self.n_rows - n_ag)]
        if not entries:  # the entry rows stay, never binding (the plain count master)
            hi[self.r_ent : self.r_j9] = INF
        h.addRows(self.n_rows, lo, hi, 0, np.zeros(self.n_rows, np.int32), [], [])
        h.changeObjectiveSense(highspy.ObjSense.kMaximize)
        # u_gm columns: (variable index, rows) ; their costs follow set_objective
        self.ucols: list[tuple[int, list[int]]] = []
        for gi, (_, j, k) in enumerate(self.gvar):
            for m in range(k):
                rows = [self.r_cnt + gi]
                if m == 0:
                    rows += [self.r_ent + gi] + ([j9_row[j]] if j in j9_row else [])
                self.ucols.append((j + m, rows))
        for _, rows in self.ucols:
            h.addCol(0.0, 0.0, 1.0, len(rows), np.array(rows, np.int32), np.ones(len(rows)))
        self.u_a = sp.csc_matrix(
            (
                np.ones(sum(len(r) for _, r in self.ucols)),
                (
                    np.concatenate([r for _, r in self.ucols]).astype(int),
                    np.repeat(np.arange(len(self.ucols)), [len(r) for _, r in self.ucols]),
                ),
            ),
            shape=(self.n_rows, len(self.ucols)),
        )
        self.u_var = np.array([v for v, _ in self.ucols], int)
        self.cols: list[tuple[int, list[int]]] = []  # (leaf, tasks) per master column
        self.seen: set[tuple[int, ...]] = set()
        self.pricers: dict[int, SeqPricer] = {}
        self.c = np.zeros(md.n)
        self.stats = {"dw_nodes": 0, "dw_rounds": 0, "dw_columns": 0, "dw_pruned": 0, "dw_mips": 0}
        for lf in range(n_leaves):
            if md.ub[md.z0 + lf] > 0:
                self._add(lf, [])

    def set_objective(self, c: Array) -> None:
        self.c = np.asarray(c, float)
        nu = len(self.ucols)
        self.h.changeColsCost(nu, np.arange(nu, dtype=np.int32), self.c[self.u_var])
        if self.cols:
            obj = np.array([self._obj(lf, t) for lf, t in self.cols])
            idx = np.arange(nu, nu + len(self.cols), dtype=np.int32)
            self.h.changeColsCost(len(idx), idx, obj)

    def _obj(self, leaf: int, tasks: list[int]) -> float:
        return float(self.c[self.md.z0 + leaf] + self.c[tasks].sum())

    def _add(self, leaf: int, tasks: list[int]) -> bool:
        md, n_g = self.md, self.n_g
        key = (leaf, *tasks)
        if key in self.seen:
            return False
        self.seen.add(key)
        a = int(md.leaf_agent[leaf])
        cov = self.gc[tasks].toarray() if tasks else np.zeros((0, n_g))
        coef = np.zeros(self.n_rows)
        coef[a] = 1.0
        coef[self.r_cnt : self.r_cnt + n_g] = -cov.sum(axis=0)
        if tasks:
            prev = np.vstack([np.zeros((1, n_g)), cov[:-1]])
            coef[self.r_ent : self.r_ent + n_g] = -((cov > 0) & (prev == 0)).sum(axis=0)
        coef[self.leaf_j9[leaf]] -= 1.0
        nz = np.flatnonzero(coef).astype(np.int32)
        self.h.addCol(self._obj(leaf, tasks), 0.0, INF, len(nz), nz, coef[nz])
        self.cols.append((leaf, tasks))
        self.stats["dw_columns"] += 1
        return True

    def bound(self, allowed: list[Array], target: float, deadline: float) -> float:
        """Upper bound on max c.v over the plans whose agent a flies a leaf in ``allowed[a]``;
        stops as soon as it is <= ``target`` (the node is pruned) or at ``deadline``."""
        md, h = self.md, self.h
        self.stats["dw_nodes"] += 1
        nu = len(self.ucols)
        ok = np.zeros(md.y0 - md.z0, bool)
        for lv in allowed:
            ok[lv] = True
        col_ok = ok[[lf for lf, _ in self.cols]]
        idx = np.arange(nu, nu + len(self.cols), dtype=np.int32)
        h.changeColsBounds(len(idx), idx, np.zeros(len(idx)), np.where(col_ok, INF, 0.0))
        prof0 = self.c[: md.lt.n_cands]
        best = math.inf
        for _ in range(MAX_ROUNDS):
            interrupt.run_waiting(h.run, h.cancelSolve)
            if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
                break
            self.stats["dw_rounds"] += 1
            y = np.maximum(np.asarray(h.getSolution().row_dual, float), 0.0)
            y[: md.problem.n_agents] = 0.0  # the convexity rows are not dualised in L(y)
            # L(y): the u part, then each agent's best column (the empty one is worth c_z)
            lag = float(np.maximum(self.c[self.u_var] - self.u_a.T @ y, 0.0).sum())
            prof = prof0 + self.gc @ y[self.r_cnt : self.r_cnt + self.n_g]
            mu = y[self.r_ent : self.r_ent + self.n_g]
            new = []
            for lv in allowed:
                top = -math.inf
                for lf in lv:
                    lf = int(lf)
                    pz = self.pricers.get(lf)
                    if pz is None:
                        pz = self.pricers[lf] = SeqPricer(md, lf, self.gc)
                    val, tasks = pz.price(prof, mu)
                    tot = self.c[md.z0 + lf] + y[self.leaf_j9[lf]].sum() + val
                    top = max(top, tot)
                    new.append((lf, tasks, tot))
                lag += top
            # a column prices out when it beats its agent's convexity dual
            duals = np.asarray(h.getSolution().row_dual, float)
            best = min(best, lag)
            added = 0
            for lf, tasks, tot in new:
                if tot - duals[int(md.leaf_agent[lf])] > 1e-9 * max(abs(tot), 1e-12):
                    added += self._add(lf, tasks)
            if best <= target or added == 0 or time.perf_counter() >= deadline:
                break
            if interrupt.requested():
                break
        if best <= target:
            self.stats["dw_pruned"] += 1
        return best

    def incumbent(self, deadline: float) -> Array | None:
        """The best plan made of pooled columns (the restricted master with integral lam, the
        allowed leaves of the last :meth:`bound`), as compact-model values, or None. For
        integral lam the master's value is the plan's (the rows only count its looks)."""
        lp = self.h.getLp()
        nu = len(self.ucols)
        lp.integrality_ = [highspy.HighsVarType.kContinuous] * nu + [
            highspy.HighsVarType.kInteger
        ] * len(self.cols)
        m = highspy.Highs()
        m.HandleUserInterrupt = True
        m.setOptionValue("output_flag", False)
        m.setOptionValue("threads", 1)
        m.setOptionValue("time_limit", max(deadline - time.perf_counter(), 1e-3))
        m.passModel(lp)
        interrupt.run_waiting(m.run, m.cancelSolve)
        self.stats["dw_mips"] += 1
        if m.getInfo().primal_solution_status != 2:
            return None
        lam = np.asarray(m.getSolution().col_value, float)[nu:]
        md, lt = self.md, self.md.lt
        v = np.zeros(md.n)
        for k in np.flatnonzero(lam > 0.5):
            leaf, tasks = self.cols[k]
            v[md.z0 + leaf] = 1.0
            v[tasks] = 1.0
            v[md.y0 + lt.cand_slot[tasks]] = 1.0
        return md.encode(md.decode(v))
