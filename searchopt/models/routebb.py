"""Route branching: the joint MILP by branch and bound over the agents' routes, HiGHS LPs at the
nodes (models/README.md, "Route branching").

With every agent's route fixed, the LP relaxation of the joint model is integral or nearly so
(the look-count rows J4 and the slot rows J2-J3 of one route form a near-interval structure); its
weakness is the mixing of routes (README, "Root gap"). So the master problem max c.v is solved by
a best-first tree whose nodes fix the route of one more agent: node bound = the LP relaxation with
those routes fixed (dual simplex, warm-started from the previous node), a node whose LP solution
is integral is an incumbent, and a node with every route fixed and a fractional LP is solved as
a route-fixed MIP by HiGHS. A node is pruned when its bound is within the gap tolerance of the
incumbent; the proven bound is the largest bound of every pruned or open node (never below the
incumbent), so it stays valid at a time limit.
"""

from __future__ import annotations

import heapq
import math
import os
import sys
import time
from typing import Any

import highspy
import numpy as np
import scipy.sparse as sp

from .. import interrupt
from ..budget import Budget, gap_tolerance
from .common import Event, Master, ModelData, Row, X, Z
from .seqbound import SequenceBound, applies
from .seqflow import LeafFlow

Array = np.ndarray
INF = highspy.kHighsInf
FEAS_TOL = 1e-9  # the OA rows need it (milp.FEAS_TOL)
INT_TOL = 1e-6
HEURISTIC_SHARE = 0.2
SEQ_MIP_S = 5.0
# the compact route-fixed MIP runs first for this long (s): small ones close in it (0.1 s on
# small-2a-h2-slew-rate, where the flow takes 0.9 s), larger ones go to the sequence flow
COMPACT_FIRST_S = 0.5


def _matrix(rows: list[Row], n: int) -> tuple[sp.csr_matrix, Array, Array]:
    if not rows:
        return sp.csr_matrix((0, n)), np.zeros(0), np.zeros(0)
    ri = np.repeat(np.arange(len(rows)), [len(r[0]) for r in rows])
    ci = np.concatenate([r[0] for r in rows]).astype(np.int64)
    v = np.concatenate([r[1] for r in rows]).astype(float)
    a = sp.csr_matrix((v, (ri, ci)), shape=(len(rows), n))
    lo = np.array([-INF if math.isinf(r[2]) else r[2] for r in rows], float)
    hi = np.array([INF if math.isinf(r[3]) else r[3] for r in rows], float)
    return a, lo, hi


def _new_highs() -> highspy.Highs:
    """A Highs object; the banner its first construction prints on fd 1 goes to /dev/null
    (stdout carries `solve --json`)."""
    sys.stdout.flush()
    saved, null = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        h = highspy.Highs()
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)
    h.HandleUserInterrupt = True  # cancelSolve() (a signal, searchopt.interrupt) stops a run
    return h


def _run(h: highspy.Highs) -> None:
    """h.run() in a worker thread so that a signal stops it (searchopt.interrupt)."""
    interrupt.run_waiting(h.run, h.cancelSolve)


def _configured(budget: Budget, mip: bool) -> highspy.Highs:
    """A quiet, single-thread Highs with the budget's seed and the feasibility tolerances."""
    h = _new_highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("random_seed", budget.seed)
    h.setOptionValue("threads", 1)
    h.setOptionValue("primal_feasibility_tolerance", FEAS_TOL)
    if mip:
        h.setOptionValue("mip_feasibility_tolerance", FEAS_TOL)
    return h


def _pass(
    h: highspy.Highs,
    rows: list[Row],
    cost: Array,
    ub: Array,
    integrality: list[highspy.HighsVarType] | None = None,
) -> None:
    """max cost.v over 0 <= v <= ub and the rows, handed to ``h`` as one column-wise model."""
    n = len(cost)
    a, lo, hi = _matrix(rows, n)
    a = a.tocsc()
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, a.shape[0]
    lp.col_cost_, lp.sense_ = cost, highspy.ObjSense.kMaximize
    lp.col_lower_, lp.col_upper_ = np.zeros(n), ub
    lp.row_lower_, lp.row_upper_ = lo, hi
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_, lp.a_matrix_.index_, lp.a_matrix_.value_ = a.indptr, a.indices, a.data
    if integrality is not None:
        lp.integrality_ = integrality
    h.passModel(lp)


def _highs(md: ModelData, integer: bool, budget: Budget) -> highspy.Highs:
    h = _configured(budget, integer)
    h.setOptionValue("presolve", "off" if not integer else "choose")
    integrality = None
    if integer:
        ik, ck = highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous
        integrality = [ik if k in (X, Z) else ck for k in md.kind]
    _pass(h, md.rows, np.zeros(md.n), md.ub.astype(float), integrality)
    return h


def _option(h: highspy.Highs, name: str, val: Any) -> None:
    """One of ``Budget.options`` set on ``h``; an unknown name or a bad value is refused."""
    if h.setOptionValue(name, val) != highspy.HighsStatus.kOk:
        raise ValueError(f"options: {name}: not a HiGHS option, or {val!r} is not a valid value")


def _limit(h: highspy.Highs, deadline: float, mip: bool = False) -> None:
    """HiGHS's LP time limit counts from the object's creation (add the run time so far), its
    MIP time limit from the start of each run (measured, HiGHS 1.16: adding the run time there
    let the third route-fixed MIP of the slew instance run 12 s on a 3 s budget)."""
    left = max(deadline - time.perf_counter(), 1e-3)
    h.setOptionValue("time_limit", left if mip else h.getRunTime() + left)


class RouteBranching:
    """A :class:`~searchopt.models.common.Backend`: best-first branching on agents' routes."""

    def __init__(
        self,
        md: ModelData,
        budget: Budget,
        sequence_bound: bool = False,
        leaf_flow: bool = True,
    ) -> None:
        self.md, self.budget = md, budget
        self.lp = _highs(md, False, budget)  # first: it sends HiGHS's banner to /dev/null
        if budget.options:  # they go to the route-fixed MIPs: checked now, not there
            probe = _new_highs()
            probe.setOptionValue("output_flag", False)
            for name, val in budget.options.items():
                _option(probe, name, val)
        # opt-in: tighter node bounds under slew, but slower on the library (exact-tried.md)
        self.seq = SequenceBound(md) if sequence_bound and applies(md) else None
        self.mip: highspy.Highs | None = None  # built at the first route-fixed MIP
        # route-fixed problems under slew by the sequence flow (seqflow.py; README "Sequence
        # flow"): its LP prunes most leaves, its MIP closes at the root
        self.flow = leaf_flow and applies(md)
        self.c = np.zeros(md.n)
        self.a, self.lo, self.hi = _matrix(md.rows, md.n)
        self.leaves = md.y0 - md.z0
        self.zub = md.ub[md.z0 : md.y0].astype(float)
        self.intk = np.isin(md.kind, (X, Z))
        self.stats = {"nodes": 0, "lps": 0, "mips": 0, "flow_lps": 0, "flow_pruned": 0}
        self.events: list[Event] = []

    # ---- Backend ---------------------------------------------------------------------------
    def set_objective(self, c: Array) -> None:
        self.c = np.asarray(c, float)
        if self.seq is not None:
            self.seq.set_objective(self.c)
        idx = np.arange(self.md.n, dtype=np.int32)
        for h in (self.lp, self.mip):
            if h is not None:
                h.changeColsCost(self.md.n, idx, self.c)

    def add_rows(self, rows: list[Row]) -> None:
        if not rows:
            return
        a, lo, hi = _matrix(rows, self.md.n)
        for h in (self.lp, self.mip):
            if h is not None:
                h.addRows(a.shape[0], lo, hi, a.nnz, a.indptr[:-1], a.indices, a.data)
        self.a = sp.vstack([self.a, a]).tocsr()
        self.lo, self.hi = np.r_[self.lo, lo], np.r_[self.hi, hi]

    def solve(
        self, time_limit: float, start: Array | None, rel_gap: float, abs_gap: float
    ) -> Master:
        deadline = time.perf_counter() + time_limit
        md, la = self.md, self.md.leaf_agent

        def tol(b: float) -> float:
            return gap_tolerance(b, rel_gap, abs_gap)

        inc, best = -math.inf, None
        if start is not None and self._feasible(start):
            inc, best = float(self.c @ start), start.copy()
        closed = -math.inf  # largest bound of a node pruned within the tolerance
        # route combinations already solved as MIPs -> their proven bound (a heuristic MIP may
        # have stopped at its share of the time: the leaf is solved again if it stays open)
        seen: dict[tuple[int, ...], float] = {}
        n_ag = md.problem.n_agents
        heap: list[tuple[float, int, int, tuple[int, ...]]] = [(-math.inf, 0, 0, (-1,) * n_ag)]
        count, timed_out = 0, False
        last = (inc, math.inf)  # the (incumbent, bound) of the last event

        def note() -> None:
            """An event when the incumbent or the best-first bound moved (the trace)."""
            nonlocal last
            top = -heap[0][0] if heap else -math.inf
            bnd = max(inc, closed, top)
            if inc > last[0] or bnd < last[1]:
                self.events.append((time.perf_counter(), best if inc > last[0] else None, bnd))
                last = (inc, bnd)

        while heap:
            note()
            nb, depth, _, fix = heap[0]
            if -nb <= inc + tol(-nb) and nb != -math.inf:
                break  # best first: every open node is within the tolerance
            if time.perf_counter() >= deadline or interrupt.requested():
                timed_out = True
                break
            heapq.heappop(heap)
            b, v = self._lp(fix, deadline)
            if v is None:
                if b == math.inf:  # the LP hit the time limit: keep the parent's bound
                    heapq.heappush(heap, (nb, depth, count, fix))
                    timed_out = True
                    break
                continue  # infeasible
            self.stats["nodes"] += 1
            if b <= inc + tol(b):
                closed = max(closed, b)
                continue
            w = v[self.intk]
            if np.all(np.abs(w - np.round(w)) <= INT_TOL):
                inc, best = b, self._round(v)
                continue
            if self.seq is not None:
                allowed = [
                    np.array([fix[a]])
                    if fix[a] >= 0
                    else np.flatnonzero((la == a) & (self.zub > 0))
                    for a in range(n_ag)
                ]
                b = min(b, self.seq.bound(allowed, inc + tol(b), deadline))
                if b > inc + tol(b) and depth == 0:
                    # a plan of pooled columns (a fifth of the time left at most)
                    now = time.perf_counter()
                    vals = self.seq.incumbent(
                        now + min(SEQ_MIP_S, HEURISTIC_SHARE * (deadline - now))
                    )
                    if vals is not None and self._feasible(vals) and self.c @ vals > inc:
                        inc, best = float(self.c @ vals), vals
                if b <= inc + tol(b):
                    closed = max(closed, b)
                    continue
            z = v[md.z0 : md.y0]
            free = [a for a in range(n_ag) if fix[a] < 0]
            routes_int = all(np.max(z[la == a]) >= 1 - INT_TOL for a in free)
            if routes_int:
                combo = tuple(int(np.argmax(np.where(la == a, z, -1.0))) for a in range(n_ag))
                old = seen.get(combo)
                if old is None or (not free and not old <= inc + tol(min(old, b))):
                    # a heuristic MIP (free agents remain) gets a fifth of the time left
                    now = time.perf_counter()
                    stop = deadline if not free else now + HEURISTIC_SHARE * (deadline - now)
                    val, bnd, vals = self._leaf(combo, stop, inc, rel_gap, abs_gap)
                    seen[combo] = bnd if old is None else min(old, bnd)
                    if vals is not None and val > inc:
                        inc, best = val, vals
                if not free:  # the node is the route-fixed MIP itself
                    bnd = min(seen[combo], b)
                    closed = max(closed, bnd)
                    timed_out = timed_out or bnd > inc + tol(bnd)
                    continue
            # branch on the free agent whose route is the most fractional
            a = min(free, key=lambda a: (float(np.max(z[la == a])), a))
            for j in np.flatnonzero(la == a):
                if self.zub[j] <= 0:
                    continue
                count += 1
                f2 = list(fix)
                f2[a] = int(j)
                # children inherit the parent bound; deeper first (the key is minus the depth),
                # then the LP's favourite route
                heapq.heappush(heap, (-b, depth - 1, count + int(1e6 * (1 - z[j])), tuple(f2)))
        bound = max([inc, closed] + [-h[0] for h in heap if h[0] != -math.inf])
        if heap and heap[0][0] == -math.inf:
            bound = math.inf
        status = "time_limit" if timed_out else "optimal"
        status = "interrupted" if interrupt.requested() else status
        return Master(status, best, None if math.isinf(bound) else bound)

    # ---- helpers ---------------------------------------------------------------------------
    def _feasible(self, v: Array) -> bool:
        r = self.a @ v
        return bool(
            np.all(r >= self.lo - 1e-7)
            and np.all(r <= self.hi + 1e-7)
            and np.all(v >= -1e-9)
            and np.all(v <= self.md.ub + 1e-9)
        )

    def _round(self, v: Array) -> Array:
        out = v.copy()
        out[self.intk] = np.round(out[self.intk])
        return out

    def _zbounds(self, fix: tuple[int, ...]) -> tuple[Array, Array]:
        la = self.md.leaf_agent
        lo, hi = np.zeros(self.leaves), self.zub.copy()
        for a, j in enumerate(fix):
            if j >= 0:
                hi[la == a] = 0.0
                lo[j] = hi[j] = 1.0
        return lo, hi

    def _lp(self, fix: tuple[int, ...], deadline: float) -> tuple[float, Array | None]:
        """(bound, values) of the node LP; (-inf, None) infeasible; (inf, None) time limit."""
        lo, hi = self._zbounds(fix)
        idx = np.arange(self.md.z0, self.md.y0, dtype=np.int32)
        self.lp.changeColsBounds(self.leaves, idx, lo, hi)
        _limit(self.lp, deadline)
        # the first LP from scratch by primal simplex (dual simplex degenerates on the slew
        # rows: 27 s against 1.3 s), then dual simplex warm-started from the parent's basis
        self.lp.setOptionValue("simplex_strategy", 4 if self.stats["lps"] == 0 else 1)
        _run(self.lp)
        self.stats["lps"] += 1
        st = self.lp.getModelStatus()
        if st == highspy.HighsModelStatus.kOptimal:
            v = np.asarray(self.lp.getSolution().col_value, float)
            return float(self.lp.getInfo().objective_function_value), v
        if st == highspy.HighsModelStatus.kInfeasible:
            return -math.inf, None
        return math.inf, None

    def _mip(
        self, combo: tuple[int, ...], deadline: float, rel_gap: float, abs_gap: float
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of the route-fixed MIP of one route per agent."""
        if self.mip is None:
            self.mip = _highs(self.md, True, self.budget)
            for name, val in self.budget.options.items():
                _option(self.mip, name, val)
            idx = np.arange(self.md.n, dtype=np.int32)
            self.mip.changeColsCost(self.md.n, idx, self.c)
            k = len(self.md.rows)  # rows added since (OA cuts) go in as well
            if self.a.shape[0] > k:
                a = self.a[k:]
                self.mip.addRows(
                    a.shape[0], self.lo[k:], self.hi[k:], a.nnz, a.indptr[:-1], a.indices, a.data
                )
        lo, hi = self._zbounds(combo)
        idx = np.arange(self.md.z0, self.md.y0, dtype=np.int32)
        self.mip.changeColsBounds(self.leaves, idx, lo, hi)
        _limit(self.mip, deadline, mip=True)
        self.mip.setOptionValue("mip_rel_gap", rel_gap)
        self.mip.setOptionValue("mip_abs_gap", abs_gap)
        _run(self.mip)
        self.stats["mips"] += 1
        st = self.mip.getModelStatus()
        info = self.mip.getInfo()
        if st == highspy.HighsModelStatus.kInfeasible:
            return -math.inf, -math.inf, None
        vals = None
        if info.primal_solution_status == 2:  # feasible point
            vals = self._round(np.asarray(self.mip.getSolution().col_value, float))
        val = float(info.objective_function_value) if vals is not None else -math.inf
        bnd = float(info.mip_dual_bound)
        if not math.isfinite(bnd):
            bnd = math.inf
        return val, bnd, vals

    def _leaf(
        self, combo: tuple[int, ...], deadline: float, inc: float, rel_gap: float, abs_gap: float
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of a route-fixed problem: the compact MIP, and under slew,
        if it does not close within COMPACT_FIRST_S, the sequence flow (:meth:`_flow`)."""
        stop = min(deadline, time.perf_counter() + COMPACT_FIRST_S) if self.flow else deadline
        val, bnd, vals = self._mip(combo, stop, rel_gap, abs_gap)
        top = max(inc, val)
        # (an infinite bound, a MIP stopped before its root, is never within the tolerance)
        if not self.flow or (
            math.isfinite(bnd) and bnd <= top + gap_tolerance(bnd, rel_gap, abs_gap)
        ):
            return val, bnd, vals
        if time.perf_counter() >= deadline or interrupt.requested():
            return val, bnd, vals
        val2, bnd2, vals2 = self._flow(combo, deadline, top, rel_gap, abs_gap)
        if vals2 is not None and val2 > val:
            val, vals = val2, vals2
        return val, min(bnd, bnd2), vals

    def _flow(
        self, combo: tuple[int, ...], deadline: float, inc: float, rel_gap: float, abs_gap: float
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of the route-fixed problem of one route per agent by the
        sequence flow: its LP first (interior point: dual simplex degenerates on the flow), and
        only if that bound does not prune against the incumbent ``inc``, its MIP."""
        lf = LeafFlow(self.md, combo)
        cost, const = lf.cost(self.c)
        h = _configured(self.budget, True)
        h.setOptionValue("solver", "ipm")
        _pass(h, lf.rows, cost, np.ones(lf.n))
        _limit(h, deadline)
        _run(h)
        self.stats["flow_lps"] += 1
        if h.getModelStatus() == highspy.HighsModelStatus.kOptimal:
            b = float(h.getInfo().objective_function_value) + const
            if b <= inc + gap_tolerance(b, rel_gap, abs_gap):
                self.stats["flow_pruned"] += 1
                return -math.inf, b, None
        if time.perf_counter() >= deadline or interrupt.requested():
            return -math.inf, math.inf, None
        h.setOptionValue("solver", "choose")
        h.setOptionValue("mip_lp_solver", "ipm")
        for name, val in self.budget.options.items():
            _option(h, name, val)
        integral = (np.arange(lf.n) < lf.nx).astype(np.uint8)  # kInteger = 1 for x only
        h.changeColsIntegrality(lf.n, np.arange(lf.n, dtype=np.int32), integral)
        h.setOptionValue("mip_rel_gap", rel_gap)
        h.setOptionValue("mip_abs_gap", abs_gap)
        _limit(h, deadline, mip=True)
        _run(h)
        self.stats["mips"] += 1
        info = h.getInfo()
        vals = None
        if info.primal_solution_status == 2:  # feasible point
            vals = lf.values(np.asarray(h.getSolution().col_value, float)[: lf.nx])
            if not self._feasible(vals):
                vals = None
        val = float(self.c @ vals) if vals is not None else -math.inf
        bnd = float(info.mip_dual_bound) + const
        if not math.isfinite(bnd):
            bnd = math.inf
        return val, bnd, vals
