"""The solve loop shared by the exact backends (models/README.md, "Solve loop").

A backend (:class:`Backend`: the MILP over Pyomo, CP-SAT, route branching) solves one master
problem of the joint model (:mod:`searchopt.models.jointmodel`); :func:`optimise` runs the
Dinkelbach / cut loop over any backend and returns the SolveResult with the proven bound, and
:func:`solve_exact` is the whole chain from the problem to that result.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol, TypeVar

import numpy as np

from .. import interrupt
from ..budget import STALL_ROUNDS, Budget
from ..evaluate import evaluate
from ..looks import LookTable, build_looks
from ..plan import Plan
from ..planners.gbmps import plan_gbmps
from ..problem import HorizonProblem
from ..result import SolveResult
from .jointmodel import Array, ModelData, Row, build_model

# what a backend saw during one master solve: (perf_counter time, values or None, master bound
# or None); :func:`optimise` turns these into the trace of the true objective and bound
Event = tuple[float, "Array | None", "float | None"]


# ---- the solve loop shared by the backends ------------------------------------------------
@dataclass
class Master:
    # optimal | time_limit | interrupted | infeasible | error, or partial: solutions only and
    # no bound (a backend's first phase, CP-SAT's route-fixed one); the loop solves again
    status: str
    values: Array | None
    bound: float | None
    reason: str = ""


class Backend(Protocol):
    """One master problem, re-solved by :func:`optimise`. A backend may also keep an ``events``
    list (:data:`Event`) filled during :meth:`solve` with improving solutions and bounds."""

    def set_objective(self, c: Array) -> None: ...

    def add_rows(self, rows: list[Row]) -> None: ...

    def solve(
        self, time_limit: float, start: Array | None, rel_gap: float, abs_gap: float
    ) -> Master: ...


B = TypeVar("B", bound=Backend)


def warm_start(problem: HorizonProblem, lt: LookTable) -> Plan:
    """The coupled GBMPS plan (the hint of every exact backend)."""
    return plan_gbmps(problem, "coupled", lt)


def solve_exact(
    problem: HorizonProblem,
    budget: Budget,
    name: str,
    make_backend: Callable[[ModelData, Plan], B],
) -> tuple[SolveResult, B]:
    """The exact solving chain, written once: look table (2.4), the coupled plan as warm start,
    the joint model, the backend ``make_backend(model, start)``, then :func:`optimise`.

    The build time reported is everything before the loop; the backend is returned too, for the
    caller's own ``info`` (CP-SAT's scale, the branching statistics).
    """
    t0 = time.perf_counter()
    lt = build_looks(problem)
    start = warm_start(problem, lt)
    md = build_model(problem, lt)
    backend = make_backend(md, start)
    return optimise(md, backend, budget, name, time.perf_counter() - t0, start), backend


def master_gaps(md: ModelData, budget: Budget, lam: float) -> tuple[float, float]:
    """(relative, absolute) gap passed to the backend for one master solve.

    "reward": the budget's pair as it is. "rate": the master is max R - lam T, whose optimum b
    tends to 0; its bound gives lam + b / T_min (:meth:`ModelData.rate_bound`), so the backend
    must close b to within half the rate tolerance times T_min for the outer test to pass.
    """
    if not md.rate:
        return budget.rel_gap, budget.abs_gap
    return budget.rel_gap, 0.5 * budget.tolerance(lam) * md.t_min


class Trace:
    """Incumbent and bound over time: (t_s, incumbent, bound) points from the start of the solve
    (build included), one per change. A bound move smaller than a thousandth of the last one's
    magnitude is not a point of its own (route branching moves its bound at every node)."""

    def __init__(self, origin: float) -> None:
        self.origin = origin
        self.points: list[tuple[float, float, float]] = []

    def mark(self, tp: float, incumbent: float, bound: float) -> None:
        if self.points:
            _, inc, bnd = self.points[-1]
            if incumbent <= inc and bound >= bnd - 1e-3 * abs(bnd):
                return
        self.close(tp, incumbent, bound)

    def close(self, tp: float, incumbent: float, bound: float) -> None:
        """A point, unconditionally: the final one (the curve runs to the end of the solve)."""
        self.points.append((max(tp - self.origin, 0.0), float(incumbent), float(bound)))


def optimise(
    md: ModelData,
    backend: Backend,
    budget: Budget,
    name: str,
    build_s: float,
    start: Plan | None = None,
) -> SolveResult:
    """Dinkelbach (rate) and outer-approximation (varying P_D) loop; README "Solve loop".

    Ends "optimal" only when the gap test of :mod:`searchopt.budget` holds; at the time limit
    with "time_limit"; after :data:`~searchopt.budget.STALL_ROUNDS` rounds in which neither the
    bound nor the incumbent moved by a hundredth of the tolerance with "feasible" and the reason
    "stalled" (the bound stays the proven one).
    """
    with interrupt.solving():
        res = _optimise(md, backend, budget, name, build_s, start)
    interrupt.check()  # a mission (not `solve`) ends at a signal, after the solver stopped
    return res


def _optimise(
    md: ModelData,
    backend: Backend,
    budget: Budget,
    name: str,
    build_s: float,
    start: Plan | None = None,
) -> SolveResult:
    t0 = time.perf_counter()
    pr = md.problem
    deadline = t0 + budget.time_limit - build_s  # the build is part of the time limit
    best = start if start is not None else warm_start(pr, md.lt)
    best_ev = evaluate(pr, best)
    lam = best_ev.objective if md.rate else 0.0
    bound = md.total_w / (md.t_min if md.rate else 1.0)
    status, it, reason, still = "feasible", 0, "", 0
    trace = Trace(t0 - build_s)
    trace.mark(time.perf_counter(), best_ev.objective, bound)
    while True:
        it += 1
        left = deadline - time.perf_counter()
        if interrupt.requested():
            status = "interrupted"
            break
        if left <= 0:
            status = "time_limit"
            break
        backend.set_objective(md.c_reward - lam * md.c_time)
        res = backend.solve(left, md.encode(best), *master_gaps(md, budget, lam))
        if res.status in ("error", "infeasible"):
            return SolveResult(
                name,
                "error" if res.status == "error" else "infeasible",
                best,
                best_ev.objective,
                None,
                build_s,
                time.perf_counter() - t0,
                {"reason": res.reason or res.status},
            )
        before = (bound, best_ev.objective)
        events: list[Event] = getattr(backend, "events", [])
        scored: Array | None = None  # the final solution is mostly the last one reported
        for tp, values, b in [*events, (time.perf_counter(), res.values, res.bound)]:
            if b is not None and math.isfinite(b):
                bound = min(bound, md.rate_bound(lam, b) if md.rate else b)
            if values is not None and not (scored is not None and np.array_equal(values, scored)):
                scored = values
                plan = md.decode(values)
                ev = evaluate(pr, plan)
                if ev.objective > best_ev.objective:
                    best, best_ev = plan, ev
            trace.mark(tp, best_ev.objective, max(bound, best_ev.objective))
        events.clear()
        bound = max(bound, best_ev.objective)
        if res.status == "interrupted" or interrupt.requested():
            status = "interrupted"
            break
        if res.status == "time_limit":
            status = "time_limit"
            break
        if res.status == "partial":  # the master again, from (lambda at) its best plan
            if md.rate:
                lam = max(lam, best_ev.objective)
            continue
        if budget.closed(best_ev.objective, bound):
            status = "optimal"
            break
        eps = 0.01 * budget.tolerance(bound)
        moved = bound < before[0] - eps or best_ev.objective > before[1] + eps
        still = 0 if moved else still + 1
        if still >= STALL_ROUNDS:
            reason = f"stalled: no bound or incumbent progress in {STALL_ROUNDS} rounds"
            break
        cuts = md.oa_cuts(res.values, budget.rel_gap) if res.values is not None else []
        if cuts:
            backend.add_rows(cuts)
        if md.rate and best_ev.objective > lam * (1.0 + 1e-12) + 1e-300:
            lam = best_ev.objective
            continue
        if cuts:
            continue
        reason = "no progress (numerical tolerance)"
        break
    trace.close(time.perf_counter(), best_ev.objective, bound)
    info: dict[str, object] = {
        "iterations": it,
        "cuts": md.cuts,
        "n_vars": md.n,
        "n_rows": len(md.rows),
        "slew_rows": md.n_slew_rows,
        "rel_gap_tol": budget.rel_gap,
        "abs_gap_tol": budget.abs_gap,
        "time_limit_s": budget.time_limit,
        "trace": tuple(trace.points),
    }
    if md.rate:
        info["lambda"] = lam
    if reason:
        info["reason"] = reason
    return SolveResult(
        name, status, best, best_ev.objective, bound, build_s, time.perf_counter() - t0, info
    )
