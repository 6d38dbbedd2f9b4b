"""Route-fixed problems of route branching (models/README.md, "Route branching", "Sequence
flow"): one route per agent fixed, the rest of the joint model J1-J9 solved as a MIP.

Two models of the same problem: the compact one (the joint model with the z fixed, HiGHS MIP)
and, under slew with constant P_D, the sequence flow (:mod:`searchopt.models.seqflow`), whose
LP is much tighter (F1-F2 convexify each agent's slew). A leaf is solved by the compact MIP for
:data:`COMPACT_FIRST_S`; if that does not close it, the flow LP (interior point) bounds it, and
the flow MIP runs only if that bound does not prune against the incumbent.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import highspy
import numpy as np
import scipy.sparse as sp

from .. import interrupt
from ..budget import Budget, gap_tolerance
from .flowlagr import FlowLagrangian, coupling_duals
from .highsutil import configured, joint, limit, matrix, option, pass_model, run
from .jointmodel import ModelData, X, Z
from .seqflow import FLOW, FarPair, LeafFlow, RouteArcs

Array = np.ndarray
# the compact route-fixed MIP runs first for this long (s): small ones close in it (0.1 s on
# small-2a-h2-slew-rate, where the flow takes 0.9 s), larger ones go to the sequence flow
COMPACT_FIRST_S = 0.5
# ... unless it has failed to close this many leaves of the solve, and more often than it closed
# one (paper-4a-h3-slew-rate: 10 of 11 open after 0.5 s, exact-tried.md; 2 until the ninth
# session: the second failure cost 0.5 s, the small slew instances' compact MIPs close)
COMPACT_GIVE_UP = 1
# the first flow MIP of a solve runs at once rather than waiting behind its flow LP's bound: the
# Lagrangian fixing of the later leaves needs its incumbent (exact-tried.md, eighth session)
FIRST_FLOW_MIP_AT_ONCE = True
# the flow MIP's arcs are fixed against a guess this far below its LP, as a share of the LP's
# value less the route constant (:meth:`RouteFixed.flow_mip`), growing this much when no plan
# reaches the guess (paper-4a-h3-slew-rate: the leaf LP-MIP gaps are 3e-4 of that value)
GUESS, GUESS_GROWTH = 5e-4, 4.0


@dataclass
class Pending:
    """A leaf whose flow LP is solved and whose flow MIP is still to run."""

    combo: tuple[int, ...]
    flow: LeafFlow
    highs: highspy.Highs
    const: float
    bound: float
    scale: float  # the costs HiGHS holds are c / scale
    floor: float = -math.inf  # the incumbent its arcs were fixed against (flowlagr.py)
    duals: Array | None = None  # its LP's coupling duals (>= 0, row order)
    ub: Array | None = None  # its columns' upper bounds (0: fixed)


class RouteFixed:
    """The route-fixed problems of one joint model: ``c`` and the rows (with any OA cuts) follow
    route branching's master; ``stats`` counts MIPs and flow LPs."""

    def __init__(self, md: ModelData, budget: Budget, flow: bool, stats: dict[str, int]) -> None:
        self.md, self.budget, self.flow, self.stats = md, budget, flow, stats
        self.c = np.zeros(md.n)
        self.a, self.lo, self.hi = matrix(md.rows, md.n)
        self.mip: highspy.Highs | None = None  # built at the first route-fixed MIP
        self.leaves = md.y0 - md.z0
        self.zub = md.ub[md.z0 : md.y0].astype(float)
        self.intk = np.isin(md.kind, (X, Z))  # the integer columns, x and z
        self.compact = [0, 0]  # compact-first MIPs that closed their leaf, that did not
        # the coupling rows' duals of the flow LPs solved without fixing, by route tuple: the
        # start multipliers of the Lagrangian fixing at their siblings (flowlagr.py)
        self.duals: dict[tuple[int, ...], tuple[Array, Array]] = {}
        self.flow_mip_run = False  # the first flow MIP runs at once (:meth:`leaf_bound`)
        self.routes: dict[int, tuple[RouteArcs, list[FarPair]]] = {}  # (LeafFlow's cache)

    def set_objective(self, c: Array) -> None:
        self.c = c
        if self.mip is not None:
            self.mip.changeColsCost(self.md.n, np.arange(self.md.n, dtype=np.int32), c)

    def add_rows(self, a: sp.csr_matrix, lo: Array, hi: Array) -> None:
        if self.mip is not None:
            self.mip.addRows(a.shape[0], lo, hi, a.nnz, a.indptr[:-1], a.indices, a.data)
        self.a = sp.vstack([self.a, a]).tocsr()
        self.lo, self.hi = np.r_[self.lo, lo], np.r_[self.hi, hi]

    def feasible(self, v: Array) -> bool:
        """v satisfies every row of the joint model (and the OA cuts so far) and its bounds."""
        r = self.a @ v
        return bool(
            np.all(r >= self.lo - 1e-7)
            and np.all(r <= self.hi + 1e-7)
            and np.all(v >= -1e-9)
            and np.all(v <= self.md.ub + 1e-9)
        )

    def zbounds(self, fix: tuple[int, ...]) -> tuple[Array, Array]:
        """Bounds of the route variables z with the routes in ``fix`` (-1: free) fixed."""
        la = self.md.leaf_agent
        lo, hi = np.zeros(self.leaves), self.zub.copy()
        for a, j in enumerate(fix):
            if j >= 0:
                hi[la == a] = 0.0
                lo[j] = hi[j] = 1.0
        return lo, hi

    def rounded(self, v: Array) -> Array:
        """v with its integer columns rounded (a MIP's or an integral LP's solution)."""
        out = v.copy()
        out[self.intk] = np.round(out[self.intk])
        return out

    def compact_mip(
        self, combo: tuple[int, ...], deadline: float, rel_gap: float, abs_gap: float
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of the compact route-fixed MIP of one route per agent."""
        md = self.md
        if self.mip is None:
            self.mip = joint(md, True, self.budget)
            for name, val in self.budget.options.items():
                option(self.mip, name, val)
            self.mip.changeColsCost(md.n, np.arange(md.n, dtype=np.int32), self.c)
            k = len(md.rows)  # rows added since (OA cuts) go in as well
            if self.a.shape[0] > k:
                a = self.a[k:]
                self.mip.addRows(
                    a.shape[0], self.lo[k:], self.hi[k:], a.nnz, a.indptr[:-1], a.indices, a.data
                )
        lo, hi = self.zbounds(combo)
        idx = np.arange(md.z0, md.y0, dtype=np.int32)
        self.mip.changeColsBounds(self.leaves, idx, lo, hi)
        limit(self.mip, deadline, mip=True)
        self.mip.setOptionValue("mip_rel_gap", rel_gap)
        self.mip.setOptionValue("mip_abs_gap", abs_gap)
        run(self.mip)
        self.stats["mips"] += 1
        st = self.mip.getModelStatus()
        info = self.mip.getInfo()
        if st == highspy.HighsModelStatus.kInfeasible:
            return -math.inf, -math.inf, None
        vals = None
        if info.primal_solution_status == 2:  # feasible point
            vals = self.rounded(np.asarray(self.mip.getSolution().col_value, float))
        val = float(info.objective_function_value) if vals is not None else -math.inf
        bnd = float(info.mip_dual_bound)
        if not math.isfinite(bnd):
            bnd = math.inf
        return val, bnd, vals

    def leaf(
        self,
        combo: tuple[int, ...],
        deadline: float,
        inc: float,
        rel_gap: float,
        abs_gap: float,
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of a route-fixed problem: the compact MIP, and under slew, if
        it does not close (or is given up, :data:`COMPACT_GIVE_UP`), the sequence flow: its
        LP, then its MIP unless the LP prunes against the incumbent ``inc``."""
        val, bnd, vals, pend = self.leaf_bound(combo, deadline, inc, rel_gap, abs_gap)
        if pend is None:
            return val, bnd, vals
        val2, bnd2, vals2 = self.flow_mip(pend, deadline, rel_gap, abs_gap, max(inc, val))
        if vals2 is not None and val2 > val:
            val, vals = val2, vals2
        return val, min(bnd, bnd2), vals

    def leaf_bound(
        self,
        combo: tuple[int, ...],
        deadline: float,
        inc: float,
        rel_gap: float,
        abs_gap: float,
    ) -> tuple[float, float, Array | None, Pending | None]:
        """:meth:`leaf` up to the flow LP: (value, bound, values, pending), pending the flow
        MIP still to run (:meth:`flow_mip`) when the flow LP does not prune; the bound is then
        at most the flow LP's (``pending.bound``)."""
        val, bnd, vals = -math.inf, math.inf, None
        ok, failed = self.compact
        if self.flow and failed >= COMPACT_GIVE_UP and failed > ok:
            self.stats["compact_skipped"] += 1
        else:
            stop = min(deadline, time.perf_counter() + COMPACT_FIRST_S) if self.flow else deadline
            val, bnd, vals = self.compact_mip(combo, stop, rel_gap, abs_gap)
            top = max(inc, val)
            # (an infinite bound, a MIP stopped before its root, is never within the tolerance)
            closed = math.isfinite(bnd) and bnd <= top + gap_tolerance(bnd, rel_gap, abs_gap)
            if not self.flow:
                return val, bnd, vals, None
            self.compact[0 if closed else 1] += 1
            if closed:
                return val, bnd, vals, None
        if time.perf_counter() >= deadline or interrupt.requested():
            return val, bnd, vals, None
        b, pend = self.flow_lp(combo, deadline, max(inc, val), rel_gap, abs_gap)
        if pend is not None and FIRST_FLOW_MIP_AT_ONCE and not self.flow_mip_run:
            # the first flow MIP of a solve does not wait: its plan is the incumbent that the
            # Lagrangian fixing of the later leaves needs (exact-tried.md, eighth session)
            val2, bnd2, vals2 = self.flow_mip(pend, deadline, rel_gap, abs_gap, max(inc, val))
            if vals2 is not None and val2 > val:
                val, vals = val2, vals2
            return val, min(bnd, bnd2), vals, None
        return val, min(bnd, b), vals, pend

    def flow_lp(
        self, combo: tuple[int, ...], deadline: float, inc: float, rel_gap: float, abs_gap: float
    ) -> tuple[float, Pending | None]:
        """(bound, pending) of the sequence-flow LP of one route per agent (interior point:
        dual simplex degenerates on the flow); pending None if the bound prunes against
        ``inc`` or the LP did not finish (then the bound is infinite).

        With a finite incumbent and the duals of a sibling's flow LP at hand, the Lagrangian
        fixing (:meth:`FlowLagrangian.fix`) first: its bound may prune the leaf with no LP,
        else the LP runs with the arcs it fixed at 0 (a fifth to a half of the columns left
        on paper-4a-h3-slew-rate), and the bound is max(inc, that LP)."""
        lf = LeafFlow(self.md, combo, self.routes)
        cost, const = lf.cost(self.c)
        ub, floor = np.ones(lf.n), -math.inf
        if self.duals and math.isfinite(inc):
            near = max(self.duals, key=lambda k: sum(a == b for a, b in zip(k, combo, strict=True)))
            fl = FlowLagrangian(lf)
            lag, dead = fl.fix(cost, const, fl.multipliers(self.duals[near]), inc)
            self.stats["lagrangians"] += 1
            if lag <= inc + gap_tolerance(lag, rel_gap, abs_gap):
                self.stats["lagr_pruned"] += 1
                return max(lag, inc), None
            ub[dead], floor = 0.0, inc
        # costs scaled to at most 1: IPX's stopping test is absolute in them (they are ~3e-3
        # on paper-4a-h3-slew-rate), 10-20 % fewer iterations (exact-tried.md, sixth session)
        scale = float(np.abs(cost).max(initial=0.0)) or 1.0
        h = configured(self.budget, True)
        h.setOptionValue("solver", "ipm")
        pass_model(h, lf.rows, cost / scale, ub)
        limit(h, deadline)
        run(h)
        self.stats["flow_lps"] += 1
        if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
            return math.inf, None
        b = max(float(h.getInfo().objective_function_value) * scale + const, floor)
        if floor == -math.inf:
            self.duals[combo] = coupling_duals(lf, np.asarray(h.getSolution().row_dual) * scale)
        if b <= inc + gap_tolerance(b, rel_gap, abs_gap):
            self.stats["flow_pruned"] += 1
            return b, None
        y = np.maximum(np.asarray(h.getSolution().row_dual)[lf.kinds != FLOW] * scale, 0.0)
        return b, Pending(combo, lf, h, const, b, scale, floor, y, ub)

    def flow_mip(
        self,
        pend: Pending,
        deadline: float,
        rel_gap: float,
        abs_gap: float,
        inc: float = -math.inf,
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of the flow MIP of a leaf whose flow LP is solved (its root
        LP by interior point too); the bound is at most the LP's, and at least the incumbent
        its arcs were fixed against.

        Arcs are fixed first at that LP's own coupling duals (:meth:`FlowLagrangian.fix`, no
        steps) against a *guess* g = max(inc, LP - delta), delta = :data:`GUESS` times the
        LP's value less the route constant: every plan through a fixed arc is worth at most
        g, so the leaf's optimum is at most max(g, the MIP's bound on the arcs left); if the
        MIP finds a plan of at least g (within the tolerance), that is the leaf solved.
        Otherwise delta grows by :data:`GUESS_GROWTH` and the MIP runs again on the arcs of
        the new guess (the plan found is the incumbent), until g is the incumbent itself.
        (Against the incumbent alone, the first slew leaf's incumbent is the coupled plan's
        master value 0: 1-2 % of its arcs fixed, its MIP 2.7 -> 6-8 s, eighth session; with
        the guess 2/3 of them, 2.9 -> 0.8 s, exact-tried.md, ninth session.)"""
        h, lf = pend.highs, pend.flow
        self.flow_mip_run = True
        if time.perf_counter() >= deadline or interrupt.requested():
            return -math.inf, pend.bound, None
        h.setOptionValue("solver", "choose")
        h.setOptionValue("mip_lp_solver", "ipm")
        for name, val in self.budget.options.items():
            option(h, name, val)
        integral = (np.arange(lf.n) < lf.nx).astype(np.uint8)  # kInteger = 1 for x only
        h.changeColsIntegrality(lf.n, np.arange(lf.n, dtype=np.int32), integral)
        h.setOptionValue("mip_rel_gap", rel_gap)
        h.setOptionValue("mip_abs_gap", abs_gap / pend.scale)
        base = pend.ub.copy() if pend.ub is not None else np.ones(lf.n)
        fl, cost, y = None, np.zeros(0), pend.duals
        if y is not None:
            fl = FlowLagrangian(lf)
            cost, _ = lf.cost(self.c)
        delta = GUESS * max(pend.bound - pend.const, 0.0)
        best, best_vals = -math.inf, None
        while True:
            top = max(inc, best)
            g = max(top, pend.bound - delta) if fl is not None else top
            ub = base
            if fl is not None and y is not None and math.isfinite(g):
                fl.dead = base[fl.var] == 0.0
                _, dead = fl.fix(cost, pend.const, y, g, rounds=1, steps=0)
                ub = np.where(dead, 0.0, base)
            idx = np.arange(lf.n, dtype=np.int32)
            h.changeColsBounds(lf.n, idx, np.zeros(lf.n), ub)
            self.stats["mip_fixed"] += int(np.sum(ub < base))
            limit(h, deadline, mip=True)
            run(h)
            self.stats["mips"] += 1
            info = h.getInfo()
            vals = None
            if info.primal_solution_status == 2:  # feasible point
                vals = lf.values(np.asarray(h.getSolution().col_value, float)[: lf.nx])
                if not self.feasible(vals):
                    vals = None
            val = float(self.c @ vals) if vals is not None else -math.inf
            if val > best:
                best, best_vals = val, vals
            bnd = float(info.mip_dual_bound) * pend.scale + pend.const
            if not math.isfinite(bnd):
                bnd = math.inf
            floor = max(pend.floor, g) if math.isfinite(g) else pend.floor
            done = g <= max(inc, best) + gap_tolerance(g, rel_gap, abs_gap)
            if done or time.perf_counter() >= deadline or interrupt.requested():
                return best, max(min(bnd, pend.bound), floor), best_vals
            self.stats["mip_guess_failed"] += 1
            delta *= GUESS_GROWTH
