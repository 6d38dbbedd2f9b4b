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
import time

import highspy
import numpy as np
import scipy.sparse as sp

from .. import interrupt
from ..budget import Budget, gap_tolerance
from .common import Event, Master
from .highsutil import INF, joint, limit, matrix, new_highs, option, run
from .jointmodel import ModelData, Row
from .leafsolve import Pending, RouteFixed
from .seqbound import SequenceBound, applies

Array = np.ndarray
INT_TOL = 1e-6
HEURISTIC_SHARE = 0.2
SEQ_MIP_S = 5.0
DEAD_ROUNDS = 20  # rounds of the forced-zero rule (:meth:`RouteBranching._dead`)
# under the flow, a node with this many free agents or more branches first on an agent whose
# route its LP has integral (:meth:`RouteBranching.solve`). Fitted: with two free agents the
# fractional one's children are leaves already, and small-2a-h2-slew-rate's root would reach a
# different leaf of the same LP bound (a tie) whose compact MIP takes 0.33 s instead of 0.14 s
INT_FIRST_FREE = 3
# the first node LP starts from the start's values with this many agents or more
# (:meth:`RouteBranching.solve`). Fitted: small-2a-h2-slew-rate's root LP (2 agents, 0.02 s)
# gains nothing and its vertex moves to a leaf of the same bound (a tie) whose compact MIP
# takes 0.33 s instead of 0.14 s; paper-4a-h3-rate's 50 nodes are unchanged
START_LP_AGENTS = 3
# (names the tests and benchmarks use)
_matrix, _new_highs = matrix, new_highs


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
        self.lp = joint(md, False, budget)  # first: it sends HiGHS's banner to /dev/null
        if budget.options:  # they go to the route-fixed MIPs: checked now, not there
            probe = new_highs()
            probe.setOptionValue("output_flag", False)
            for name, val in budget.options.items():
                option(probe, name, val)
        # opt-in: tighter node bounds under slew, but slower on the library (exact-tried.md)
        self.seq = SequenceBound(md) if sequence_bound and applies(md) else None
        self.stats = {
            "nodes": 0,
            "lps": 0,
            "mips": 0,
            "flow_lps": 0,
            "flow_pruned": 0,
            "compact_skipped": 0,
            "flow_waiting": 0,
            "requeued": 0,
            "dual_pruned": 0,
            "leaf_skipped": 0,
            "lagrangians": 0,
            "lagr_pruned": 0,
            "mip_fixed": 0,
            "mip_guess_failed": 0,
            "lp_cutoff": 0,
            "lp_resumed": 0,
            "int_first": 0,
        }
        # route-fixed problems (leafsolve.py); under slew by the sequence flow (seqflow.py;
        # README "Sequence flow"): its LP prunes most leaves, its MIP closes at the root
        self.flow = leaf_flow and applies(md)
        # under the flow the node LP is min -c.v: HiGHS's dual simplex stops at its
        # ``objective_bound`` (the incumbent, :meth:`_lp`) in a minimisation only (without the
        # flow the sense stays: the other sense moves paper-4a-h3-rate's LP vertices, 32 -> 41
        # nodes)
        self.sign = -1.0 if self.flow else 1.0
        if self.flow:
            self.lp.changeObjectiveSense(highspy.ObjSense.kMinimize)
        self.fixed = RouteFixed(md, budget, self.flow, self.stats)
        self.c = np.zeros(md.n)
        self.events: list[Event] = []
        # under the flow: the column bounds the node LP holds (route bounds and the columns
        # they force to 0, :meth:`_dead`); the positive and negative parts of the rows
        self.cur = (np.zeros(md.n), md.ub.astype(float))
        self.parts: tuple[sp.csr_matrix, sp.csr_matrix] | None = None
        self.dead: dict[tuple[int, ...], Array] = {}  # route tuple -> :meth:`_dead`'s columns
        self.last_y: Array | None = None  # row duals of the last node LP (under the flow)

    # ---- Backend ---------------------------------------------------------------------------
    def set_objective(self, c: Array) -> None:
        self.c = np.asarray(c, float)
        if self.seq is not None:
            self.seq.set_objective(self.c)
        self.lp.changeColsCost(self.md.n, np.arange(self.md.n, dtype=np.int32), self.sign * self.c)
        self.fixed.set_objective(self.c)

    def add_rows(self, rows: list[Row]) -> None:
        if not rows:
            return
        a, lo, hi = matrix(rows, self.md.n)
        self.lp.addRows(a.shape[0], lo, hi, a.nnz, a.indptr[:-1], a.indices, a.data)
        self.fixed.add_rows(a, lo, hi)
        self.parts, self.dead = None, {}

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
            if self.stats["lps"] == 0 and md.problem.n_agents >= START_LP_AGENTS:
                # the first LP starts from the start's values (HiGHS finds a basis from
                # them): paper-4a-h3-slew-rate's root 7 364 -> 3 862 primal simplex
                # iterations, 1.0 -> 0.46 s (exact-tried.md, tenth session)
                sol = highspy.HighsSolution()
                sol.col_value = start.astype(float).tolist()
                sol.value_valid = True
                self.lp.setSolution(sol)
        closed = -math.inf  # largest bound of a node pruned within the tolerance
        # route combinations already solved as MIPs -> their proven bound (a heuristic MIP may
        # have stopped at its share of the time: the leaf is solved again if it stays open)
        seen: dict[tuple[int, ...], float] = {}
        # under the sequence flow (README "Sequence flow"): a leaf whose flow LP does not prune
        # waits in the heap, keyed by that LP's bound, for its flow MIP; a node whose routes are
        # integral and whose LP bound is below the best open key goes back into the heap with
        # that bound before any leaf solve. Both are keyed by minus a serial number in the
        # entry's third place (the branching children's entries there are >= 0)
        waiting: dict[int, Pending] = {}
        known: dict[int, tuple[float, Array, Array]] = {}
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
            _, _, key, _ = heapq.heappop(heap)
            if key in waiting:  # a leaf's flow MIP (its flow LP did not prune it)
                pw = waiting.pop(key)
                val, bnd, vals = self.fixed.flow_mip(pw, deadline, rel_gap, abs_gap, inc)
                seen[pw.combo] = min(seen[pw.combo], bnd)
                if vals is not None and val > inc:
                    inc, best = val, vals
                closed = max(closed, bnd)
                timed_out = timed_out or bnd > inc + tol(bnd)
                continue
            again = key in known  # (counted as a node when it was first solved)
            y: Array | None = None  # the node LP's row duals, fetched when needed
            v: Array | None
            if again:
                b, v, y = known.pop(key)
            else:
                if self.flow and self.last_y is not None and math.isfinite(inc):
                    # the weak-duality bound again, from the last node LP's duals (a sibling's
                    # or a cousin's, usually): a node it closes needs no LP of its own
                    kb = float(self._dual_bounds(self.last_y, [fix])[0])
                    if kb <= inc + tol(kb):
                        closed = max(closed, kb)
                        self.stats["dual_pruned"] += 1
                        continue
                cut = inc + tol(inc) if self.flow and math.isfinite(inc) else math.inf
                b, v = self._lp(fix, deadline, cut)
                stopped = v is None and -math.inf < b < cut  # at the cutoff (:meth:`_lp`)
                if self.flow and (v is not None or stopped):
                    self.last_y = y = self._duals()
                if stopped:
                    self.stats["nodes"] += 1
                    self.stats["lp_cutoff"] += 1
                    closed = max(closed, b)
                    continue
            if v is None:
                if b == math.inf:  # the LP hit the time limit: keep the parent's bound
                    heapq.heappush(heap, (nb, depth, count, fix))
                    timed_out = True
                    break
                continue  # infeasible
            self.stats["nodes"] += 0 if again else 1
            if b <= inc + tol(b):
                closed = max(closed, b)
                continue
            w = v[self.fixed.intk]
            if np.all(np.abs(w - np.round(w)) <= INT_TOL):
                inc, best = b, self.fixed.rounded(v)
                continue
            if self.seq is not None:
                allowed = [
                    np.array([fix[a]])
                    if fix[a] >= 0
                    else np.flatnonzero((la == a) & (self.fixed.zub > 0))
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
                if self.flow and heap and b < -heap[0][0] and (old is None or not free):
                    # best first by the node's own bound, not its parent's, before a leaf
                    # solve (exact-tried.md, sixth session)
                    count += 1
                    self.stats["requeued"] += 1
                    known[-count] = (b, v, self._duals() if y is None else y)
                    heapq.heappush(heap, (-b, depth, -count, fix))
                    continue
                if combo in (pw.combo for pw in waiting.values()):
                    if not free:  # the waiting flow MIP's entry carries this leaf's bound
                        continue
                elif old is None or (not free and not old <= inc + tol(min(old, b))):
                    # a heuristic MIP (free agents remain) gets a fifth of the time left
                    now = time.perf_counter()
                    stop = deadline if not free else now + HEURISTIC_SHARE * (deadline - now)
                    if self.flow:
                        val, bnd, vals, pend = self.fixed.leaf_bound(
                            combo, stop, inc, rel_gap, abs_gap
                        )
                    else:
                        val, bnd, vals = self.fixed.leaf(combo, stop, inc, rel_gap, abs_gap)
                        pend = None
                    seen[combo] = bnd if old is None else min(old, bnd)
                    if vals is not None and val > inc:
                        inc, best = val, vals
                    if pend is not None and pend.bound > inc + tol(pend.bound):
                        count += 1
                        self.stats["flow_waiting"] += 1
                        waiting[-count] = pend
                        heapq.heappush(heap, (-pend.bound, -n_ag - 1, -count, combo))
                        if not free:
                            continue
                if not free:  # the node is the route-fixed MIP itself
                    bnd = min(seen[combo], b)
                    closed = max(closed, bnd)
                    timed_out = timed_out or bnd > inc + tol(bnd)
                    continue
            # branch on the free agent whose route is the most fractional; under the flow, with
            # INT_FIRST_FREE free agents or more, first on one whose route is integral in this
            # LP: its child on that route has this LP, the dual bounds close most of its
            # siblings, and the choice is made once here instead of again below every route
            # of the fractional agents (paper-4a-h3-slew-rate: 79 -> 48 node LPs; exact-tried.md,
            # tenth session)
            once = self.flow and len(free) >= INT_FIRST_FREE
            zm = {a: float(np.max(z[la == a])) for a in free}
            a = min(free, key=lambda a: (not (once and zm[a] >= 1 - INT_TOL), zm[a], a))
            self.stats["int_first"] += int(once and zm[a] >= 1 - INT_TOL)
            js = [int(j) for j in np.flatnonzero(la == a) if self.fixed.zub[j] > 0]
            kids = []
            for j in js:
                f2 = list(fix)
                f2[a] = j
                kids.append(tuple(f2))
            keys = np.full(len(js), b)
            if self.flow:  # under slew: the children's weak-duality bounds from this LP's duals
                keys = np.minimum(keys, self._dual_bounds(self._duals() if y is None else y, kids))
            waits = {pw.combo for pw in waiting.values()}
            for j, f2t, kb in zip(js, kids, keys, strict=True):
                count += 1
                if self.flow and f2t in waits:  # the waiting flow MIP's entry carries its bound
                    self.stats["leaf_skipped"] += 1
                    continue
                sb = seen.get(f2t, math.inf) if self.flow else math.inf
                if math.isfinite(sb) and sb <= inc + tol(sb):
                    closed = max(closed, sb)  # solved already (a heuristic leaf solve)
                    self.stats["leaf_skipped"] += 1
                    continue
                if math.isfinite(kb) and kb <= inc + tol(kb):
                    closed = max(closed, float(kb))
                    self.stats["dual_pruned"] += 1
                    continue
                # children inherit the parent bound; deeper first (the key is minus the depth),
                # then the LP's favourite route
                heapq.heappush(heap, (-kb, depth - 1, count + int(1e6 * (1 - z[j])), f2t))
        bound = max([inc, closed] + [-h[0] for h in heap if h[0] != -math.inf])
        if heap and heap[0][0] == -math.inf:
            bound = math.inf
        status = "time_limit" if timed_out else "optimal"
        status = "interrupted" if interrupt.requested() else status
        return Master(status, best, None if math.isinf(bound) else bound)

    # ---- helpers ---------------------------------------------------------------------------
    def _feasible(self, v: Array) -> bool:
        return self.fixed.feasible(v)

    def _duals(self) -> Array:
        """Row duals of the node LP last solved, for max c.v (:attr:`sign`)."""
        return self.sign * np.asarray(self.lp.getSolution().row_dual, float)

    def _dual_bounds(self, y: Array, kids: list[tuple[int, ...]]) -> Array:
        """Upper bounds of the node LPs of ``kids`` (route tuples) from row duals y of any LP of
        the same rows (weak duality): for lo <= A v <= hi and l <= v <= u,
        c.v <= sum_i y_i (hi_i if y_i > 0 else lo_i) + sum_j max(d_j l_j, d_j u_j),
        d = c - A'y; a dual whose row side is infinite is set to 0 (the bound stays valid)."""
        f = self.fixed
        y = np.where((y > 0) & np.isfinite(f.hi) | (y < 0) & np.isfinite(f.lo), y, 0.0)
        rhs = np.where(y > 0, f.hi, 0.0) + np.where(y < 0, f.lo, 0.0)
        d = self.c - f.a.T @ y
        out = np.empty(len(kids))
        for k, fx in enumerate(kids):  # with the child's node LP bounds (:meth:`_lp`)
            cl, cu = self._bounds(fx)
            out[k] = float(y @ rhs) + float(np.maximum(d * cl, d * cu).sum())
        return out

    def _bounds(self, fix: tuple[int, ...]) -> tuple[Array, Array]:
        """Column bounds of the node LP of ``fix`` under the flow: the route bounds, and 0 on
        the columns they force to 0 (:meth:`_dead`)."""
        md = self.md
        cl, cu = np.zeros(md.n), md.ub.astype(float)
        cl[md.z0 : md.y0], cu[md.z0 : md.y0] = self.fixed.zbounds(fix)
        dead = self.dead.get(fix)
        if dead is None:  # (a node's bounds are asked for up to three times: its key, its
            # sibling's duals, its LP)
            dead = self.dead[fix] = np.flatnonzero(self._dead(cl, cu)).astype(np.int32)
        cu[dead] = 0.0
        return cl, cu

    def _dead(self, cl: Array, cu: Array) -> Array:
        """Columns at lower bound 0 that the rows force to 0 under the bounds cl <= v <= cu (a
        row lo <= A v <= hi whose least activity is hi: every column of a positive coefficient
        sits at its lower bound, of a negative one at its upper bound; alike for lo), by rounds
        of that rule: they are 0 in every feasible point, so fixing them leaves the node LP
        unchanged, and the dual simplex skips them (exact-tried.md, seventh session)."""
        f = self.fixed
        if self.parts is None:
            self.parts = (f.a.maximum(0).tocsr(), f.a.minimum(0).tocsr())
        ap, am = self.parts
        fin_hi, fin_lo = np.isfinite(f.hi) & (f.hi < INF), np.isfinite(f.lo) & (f.lo > -INF)
        dead = np.zeros(len(cl), bool)
        cu = cu.copy()
        for _ in range(DEAD_ROUNDS):
            tight_hi = fin_hi & (f.hi - (ap @ cl + am @ cu) <= 0.0)
            tight_lo = fin_lo & (ap @ cu + am @ cl - f.lo <= 0.0)
            hit = (ap.T @ tight_hi.astype(float) > 0) | (am.T @ tight_lo.astype(float) < 0)
            new = hit & (cl == 0) & (cu > 0)
            if not new.any():
                break
            dead |= new
            cu[new] = 0.0
        return dead

    def _lp(
        self, fix: tuple[int, ...], deadline: float, cutoff: float = math.inf
    ) -> tuple[float, Array | None]:
        """(bound, values) of the node LP; (-inf, None) infeasible; (inf, None) time limit;
        (b, None) with b < ``cutoff`` (under the flow): the dual simplex stopped once its dual
        objective proved the LP below the cutoff, b the weak-duality bound of its duals
        (:meth:`_dual_bounds`, valid for any duals)."""
        md = self.md
        if self.flow:  # the columns the route bounds force to 0 fixed there as well
            cl, cu = self._bounds(fix)
            idx = np.flatnonzero((cl != self.cur[0]) | (cu != self.cur[1])).astype(np.int32)
            self.lp.changeColsBounds(len(idx), idx, cl[idx], cu[idx])
            self.cur = (cl, cu)
        else:
            lo, hi = self.fixed.zbounds(fix)
            idx = np.arange(md.z0, md.y0, dtype=np.int32)
            self.lp.changeColsBounds(self.fixed.leaves, idx, lo, hi)
        limit(self.lp, deadline)
        # the first LP from scratch by primal simplex (dual simplex degenerates on the slew
        # rows: 27 s against 1.3 s), then dual simplex warm-started from the parent's basis
        self.lp.setOptionValue("simplex_strategy", 4 if self.stats["lps"] == 0 else 1)
        if self.flow:
            self.lp.setOptionValue("objective_bound", -cutoff if math.isfinite(cutoff) else INF)
        run(self.lp)
        self.stats["lps"] += 1
        st = self.lp.getModelStatus()
        if st == highspy.HighsModelStatus.kObjectiveBound:
            b = float(self._dual_bounds(self._duals(), [fix])[0])
            if b < cutoff:
                return b, None
            self.stats["lp_resumed"] += 1  # (HiGHS's tolerances): on to the optimum
            self.lp.setOptionValue("objective_bound", INF)
            run(self.lp)
            st = self.lp.getModelStatus()
        if st == highspy.HighsModelStatus.kOptimal:
            v = np.asarray(self.lp.getSolution().col_value, float)
            return self.sign * float(self.lp.getInfo().objective_function_value), v
        if st == highspy.HighsModelStatus.kInfeasible:
            return -math.inf, None
        return math.inf, None

    def _mip(
        self, combo: tuple[int, ...], deadline: float, rel_gap: float, abs_gap: float
    ) -> tuple[float, float, Array | None]:
        """(value, bound, values) of the compact route-fixed MIP (:mod:`leafsolve`)."""
        return self.fixed.compact_mip(combo, deadline, rel_gap, abs_gap)
