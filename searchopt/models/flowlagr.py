"""Lagrangian bound of the sequence flow (models/README.md, "Sequence flow"): a cheap valid
upper bound of a route-fixed problem between its compact LP and its flow LP.

The coupling rows of a :class:`~searchopt.models.seqflow.LeafFlow` (the look counts J4, the
entry rows F2 and the long-gap slew rows J7, all of the form A_R v <= h_R) are dualized with
multipliers y >= 0; what is left is each agent's unit path flow F1 over its (slot, aim) DAG,
with x_c the flow into task c, and the look variables u in [0, 1] alone. So (weak duality)

    L(y) = y.h_R + sum_u max(0, d_u) + sum_routes longest path(d_f + d_x(head)),   d = c - A_R'y

is at least the flow LP's value (hence the leaf's optimum) for every y >= 0, and equal to it at
the LP's optimal row duals (the path polytope of a DAG is integral). The longest paths are one
vectorised pass over the DAGs' layers (topological ranks) for all routes at once. The
multipliers are improved by projected subgradient steps (Polyak's step to a target), started
from those of a solved sibling leaf, matched by the rows' keys (LeafFlow.keys); with an
incumbent, the arcs no plan above it can use are fixed at 0 (:meth:`FlowLagrangian.fix`).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp

from .seqflow import FLOW, J7, LeafFlow

Array = np.ndarray
ROUNDS, STEPS, THETA = 5, 100, 1.5  # fixing rounds, subgradient steps each, Polyak factor
# Polyak's steps aim below the incumbent by this many times the first gap L - inc: the dual
# minimum (the flow LP) is often well below inc, and steps to inc itself shrink as L nears it
# (slew replay: 6 of 8 leaves pruned by L alone at 2, none at 0; exact-tried.md, eighth session)
AIM_BELOW = 2.0


def coupling_duals(lf: LeafFlow, row_dual: Array) -> tuple[Array, Array]:
    """(sorted keys, values) of the coupling rows' duals of a solved flow LP (clipped at 0:
    every coupling row is A v <= h), the start multipliers of its siblings."""
    coup = lf.kinds != FLOW
    keys = lf.kinds[coup].astype(np.int64) + 4 * lf.keys[coup]
    o = np.argsort(keys)
    return keys[o], np.maximum(np.asarray(row_dual, float)[coup][o], 0.0)


class FlowLagrangian:
    """L(y) of one leaf's flow (module docstring); ``keys`` name its coupling rows."""

    def __init__(self, lf: LeafFlow) -> None:
        from .highsutil import matrix

        self.lf = lf
        coup = np.flatnonzero(lf.kinds != FLOW)
        a, lo, hi = matrix([lf.rows[i] for i in coup], lf.n)
        assert np.all(lo <= -1e29) and np.all(hi < 1e29)  # every coupling row is A v <= h
        self.a, self.at, self.h = a.tocsr(), a.T.tocsr(), hi
        self.keys = lf.kinds[coup].astype(np.int64) + 4 * lf.keys[coup]
        self.ucol = np.arange(lf.nx, lf.nx + lf.nu)
        tails, heads, var, xh, rank, srcs, snks = [], [], [], [], [], [], []
        off = 0
        for tail, head, v, x, n, src in lf.paths:
            n_s = src - n
            rk = np.empty(src + 2, int)  # source 0, hub F_i 2i + 1, tasks of slot i 2i + 2
            rk[src], rk[src + 1] = 0, 2 * n_s + 1
            rk[n:src] = 2 * np.arange(n_s) + 1
            hub = (tail >= n) & (tail < src) & (head < n)  # F_i -> its tasks: their slot
            rk[head[hub]] = 2 * (tail[hub] - n) + 2
            tails.append(tail + off)
            heads.append(head + off)
            var.append(v)
            xh.append(x)
            rank.append(rk)
            srcs.append(src + off)
            snks.append(src + 1 + off)
            off += src + 2
        rank_all = np.concatenate(rank)
        t, hd = np.concatenate(tails), np.concatenate(heads)
        order = np.lexsort((hd, rank_all[hd]))
        self.tail, self.head = t[order], hd[order]
        self.var, self.xh = np.concatenate(var)[order], np.concatenate(xh)[order]
        self.n_nodes, self.srcs, self.snks = off, np.array(srcs), np.array(snks)
        self.route = np.repeat(np.arange(len(lf.paths)), [p[5] + 2 for p in lf.paths])
        self.tr, self.hr = rank_all[self.tail], rank_all[self.head]  # tail and head ranks
        self.xmask = self.xh >= 0
        self._dead = np.zeros(len(self.tail), bool)  # arcs fixed at 0 (:attr:`dead`)
        # the arc weights d_f + d_x(head) as one product (sparse, columns in order: the same
        # doubles, x + f = f + x); A' without the long-gap J7 rows, whose multipliers stay 0
        # on the slew leaves (0 of 4.8 million over a solve of paper-4a-h3-slew-rate): their
        # terms add +-0 (exact-tried.md, tenth session)
        m, ar = len(self.tail), np.arange(len(self.tail))
        xa = np.flatnonzero(self.xmask)
        self.arcs = sp.csr_matrix(
            (np.ones(m + len(xa)), (np.r_[ar, xa], np.r_[self.var, self.xh[xa]])), shape=(m, lf.n)
        )
        self.arcs.sort_indices()
        self._compress()
        self.j7 = lf.kinds[coup] == J7
        self.at_o = a[~self.j7].T.tocsr()

    @property
    def dead(self) -> Array:
        """The arcs fixed at 0 (:meth:`fix`, or set by the caller); setting it rebuilds the
        passes' arrays over the arcs left (:meth:`_compress`)."""
        return self._dead

    @dead.setter
    def dead(self, dead: Array) -> None:
        self._dead = dead
        self._compress()

    def _compress(self) -> None:
        """The passes' arrays over the live arcs only (not ``dead``, in the same order): a dead
        arc's weight is -inf, so it never sets a maximum, and L, the maximiser and the
        through-arc values are the same doubles without it; after the first fixing round of
        a slew leaf a fifth to a half of the arcs are left (exact-tried.md, tenth session)."""
        live = np.flatnonzero(~self._dead)
        lt, lh = self.tail[live], self.head[live]
        self.live, self.lt, self.lh = live, lt, lh
        self.lvar, self.lxh, self.larcs = self.var[live], self.xh[live], self.arcs[live]
        # the forward pass: layers by the head's rank (the arcs are sorted by it, then head)
        hr = self.hr[live]
        new = np.r_[True, lh[1:] != lh[:-1]]  # first arc into each head
        self.groups: list[tuple[int, int, Array, Array]] = []
        for r in range(1, int(hr.max(initial=0)) + 1):  # (layers of the DAGs, not arcs)
            a0, a1 = np.searchsorted(hr, [r, r + 1])
            if a1 > a0:
                st = np.flatnonzero(new[a0:a1])
                self.groups.append((int(a0), int(a1), st, lh[a0 + st]))
        # the backward pass: arcs by their tail's rank, last first
        tr = self.tr[live]
        self.back = np.argsort(-tr, kind="stable")
        btr = tr[self.back]
        cut = np.flatnonzero(np.r_[True, btr[1:] != btr[:-1], True])
        self.bgroups = [(int(a), int(b)) for a, b in zip(cut[:-1], cut[1:], strict=True)]

    def multipliers(self, known: tuple[Array, Array] | None) -> Array:
        """Start multipliers: those of the rows of the same key in ``known`` = (sorted keys,
        values) (a sibling leaf's), 0 for rows it does not have."""
        y = np.zeros(len(self.keys))
        if known is None or not len(known[0]):
            return y
        ks, vs = known
        i = np.minimum(np.searchsorted(ks, self.keys), len(ks) - 1)
        hit = ks[i] == self.keys
        y[hit] = vs[i[hit]]
        return y

    def weights(self, cost: Array, y: Array) -> tuple[Array, Array]:
        """(reduced costs d = c - A_R'y of the leaf's columns, the live arcs' weights
        d_f + d_x(head): those not fixed at 0 in ``self.dead``, :meth:`_compress`)."""
        d = cost - (self.at @ y if y[self.j7].any() else self.at_o @ y[~self.j7])
        return d, self.larcs @ d

    def forward(self, w: Array) -> Array:
        """Longest path values from each route's source to every node (-inf: unreached), ``w``
        the live arcs' weights."""
        val = np.full(self.n_nodes, -math.inf)
        val[self.srcs] = 0.0
        tail = self.lt
        for a0, a1, st, hs in self.groups:
            val[hs] = np.maximum.reduceat(val[tail[a0:a1]] + w[a0:a1], st)
        return val

    def through(self, cost: Array, y: Array) -> tuple[float, Array]:
        """(L(y) without the route constant, per arc the best path through it less its
        route's longest path, <= 0): a plan using the arc has value at most L(y) plus that."""
        d, w = self.weights(cost, y)
        val = self.forward(w)
        bwd = np.full(self.n_nodes, -math.inf)
        bwd[self.snks] = 0.0
        o = self.back
        t, h, wb = self.lt[o], self.lh[o], w[o]
        for a0, a1 in self.bgroups:  # (layers)
            np.maximum.at(bwd, t[a0:a1], bwd[h[a0:a1]] + wb[a0:a1])
        best = val[self.snks]
        total = float(y @ self.h) + float(np.maximum(d[self.ucol], 0.0).sum()) + float(best.sum())
        wa = np.full(len(self.tail), -math.inf)  # every arc's weight, -inf the dead ones
        wa[self.live] = w
        return total, val[self.tail] + wa + bwd[self.head] - best[self.route[self.tail]]

    def value(self, cost: Array, y: Array) -> tuple[float, Array]:
        """(L(y) without the route constant, a subgradient h_R - A_R v*) at y >= 0, ``cost``
        the leaf's local costs (LeafFlow.cost)."""
        d, w = self.weights(cost, y)
        val = self.forward(w)
        tail = self.lt
        du = d[self.ucol]
        total = float(y @ self.h) + float(np.maximum(du, 0.0).sum()) + float(val[self.snks].sum())
        if total == -math.inf:  # a route with every path fixed at 0: no plan (beats inc)
            return total, np.zeros(len(self.h))
        # the maximiser: a tight arc into every node on the paths back from the sinks
        tight = np.flatnonzero(val[tail] + w == val[self.lh])
        pred = np.full(self.n_nodes, -1)
        pred[self.lh[tight]] = tight
        on: list[int] = []
        srcs = set(self.srcs.tolist())
        for node in self.snks.tolist():
            while node not in srcs:
                arc = int(pred[node])
                on.append(arc)
                node = int(tail[arc])
        v = np.zeros(self.lf.n)
        arcs = np.array(on, int)
        v[self.lvar[arcs]] = 1.0
        xs = self.lxh[arcs]
        v[xs[xs >= 0]] = 1.0
        v[self.ucol[du > 0]] = 1.0
        return total, self.h - self.a @ v

    def fix(
        self,
        cost: Array,
        const: float,
        y: Array,
        inc: float,
        rounds: int = ROUNDS,
        steps: int = STEPS,
    ) -> tuple[float, Array]:
        """Lagrangian fixing against the incumbent ``inc``: (L, dead), L >= the value of every
        plan of the leaf that uses no dead arc, and every plan through a dead arc at most
        ``inc``; so the leaf's optimum is at most max(inc, L), and at most max(inc, the LP
        with the dead arcs' flows fixed at 0). ``rounds`` of ``steps`` projected subgradient
        steps (Polyak's step to a target :data:`AIM_BELOW` first gaps below ``inc``), each
        followed by the fixing test of every arc: the best path through it, L(y) + (that
        path - its route's longest path) <= inc. ``dead`` marks the leaf's columns (the arcs'
        flows) fixed at 0; ``const`` is the route constant."""
        best, target = math.inf, -math.inf
        margin = 1e-9 * (abs(inc) + float(np.abs(cost).max(initial=0.0)))  # (rounding)
        for _ in range(rounds):
            for _ in range(steps):
                lag, g = self.value(cost, y)
                best = min(best, lag + const)
                gg = float(g @ g)
                if best <= inc or gg == 0.0:
                    break
                if target == -math.inf:
                    target = inc - AIM_BELOW * (lag + const - inc)
                y = np.maximum(y - THETA * (lag + const - target) / gg * g, 0.0)
            lag, thr = self.through(cost, y)
            best = min(best, lag + const)
            if best <= inc:
                break
            new = (lag + const + thr <= inc - margin) & ~self.dead
            if not new.any():
                break
            self.dead |= new  # (the setter: the passes over the arcs left)
        dead = np.zeros(self.lf.n, bool)
        dead[self.var[self.dead]] = True
        return best, dead
