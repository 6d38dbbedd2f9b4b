"""Joint MILP of all agents in Pyomo (models/README.md, "Joint model" J1-J7).

The sparse model of :mod:`searchopt.models.jointmodel` becomes a Pyomo ``ConcreteModel`` with one
indexed binary and one indexed continuous variable and a ``ConstraintList`` of
``LinearExpression`` rows (no expression trees are generated, which keeps the build fast).
HiGHS through Pyomo's persistent APPSI interface is the default: Dinkelbach steps change only the
objective, OA cuts only add rows, and the coupled plan is the MIP start. Any other Pyomo solver
can be named with :func:`solve_with`.
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import pyomo.environ as pyo
from pyomo.core.expr.numeric_expr import LinearExpression

from .. import interrupt
from ..budget import Budget
from ..evaluate import evaluate
from ..looks import build_looks
from ..problem import HorizonProblem
from ..result import SolveResult
from .common import Master, solve_exact, warm_start
from .jointmodel import ModelData, Row, X, Z, build_model
from .routebb import RouteBranching

Array = np.ndarray
DEFAULT = "appsi_highs"
FEAS_TOL = 1e-9
_TIME_OPTION = {
    "cbc": "seconds",
    "glpk": "tmlim",
    "gurobi": "TimeLimit",
    "cplex": "timelimit",
    "scip": "limits/time",
    "highs": "time_limit",
    "gurobi_direct": "TimeLimit",
}
logging.getLogger("pyomo.contrib.appsi").setLevel(logging.ERROR)


def to_pyomo(md: ModelData, c: Array | None = None) -> tuple[pyo.ConcreteModel, list[Any]]:
    """The Pyomo model of ``md`` with objective c.v (default: the reward) and its variables."""
    m = pyo.ConcreteModel(name="searchopt_joint")
    binary = np.isin(md.kind, (X, Z))
    bi, ci = np.flatnonzero(binary), np.flatnonzero(~binary)
    m.b = pyo.Var(range(len(bi)), within=pyo.Binary)
    m.r = pyo.Var(range(len(ci)), within=pyo.NonNegativeReals)
    vs: list[Any] = [None] * md.n
    for k, j in enumerate(bi):
        vs[j] = m.b[k]
    for k, j in enumerate(ci):
        vs[j] = m.r[k]
        vs[j].setub(float(md.ub[j]))
    for j in np.flatnonzero(binary & (md.ub == 0)):
        vs[j].fix(0)
    m.cons = pyo.ConstraintList()
    add_rows(m, vs, md.rows)
    set_objective(m, vs, md.c_reward if c is None else c)
    return m, vs


def add_rows(m: pyo.ConcreteModel, vs: list[Any], rows: list[Row]) -> None:
    for idx, coef, lo, hi in rows:
        e = LinearExpression(
            constant=0.0, linear_coefs=coef.tolist(), linear_vars=[vs[j] for j in idx]
        )
        m.cons.add((None if math.isinf(lo) else lo, e, None if math.isinf(hi) else hi))


def set_objective(m: pyo.ConcreteModel, vs: list[Any], c: Array) -> None:
    if hasattr(m, "obj"):
        m.del_component(m.obj)
    nz = np.flatnonzero(c)
    m.obj = pyo.Objective(
        expr=LinearExpression(
            constant=0.0, linear_coefs=c[nz].tolist(), linear_vars=[vs[j] for j in nz]
        ),
        sense=pyo.maximize,
    )


class PyomoBackend:
    """A :class:`~searchopt.models.common.Backend` over one Pyomo solver."""

    def __init__(self, md: ModelData, budget: Budget, solver: str) -> None:
        self.md, self.budget, self.solver = md, budget, solver
        self.m, self.vs = to_pyomo(md)
        if solver == DEFAULT:
            from pyomo.contrib.appsi.solvers import Highs

            self.opt: Any = Highs()
            self.opt.config.load_solution = False
            self.opt.config.stream_solver = False
            self.opt.config.stream_solver = budget.log
            # HiGHS's default MIP feasibility tolerance (1e-6) lets an OA row t_g <= cut be
            # violated by 1e-6 of detected mass, 7x the relative gap at a reward of 0.135: the
            # loop then stalls with the bound 1e-6 above the objective (issue 9)
            self.opt.highs_options = {
                "threads": budget.threads or 1,
                "random_seed": budget.seed,
                "output_flag": budget.log,
                "mip_feasibility_tolerance": FEAS_TOL,
                **budget.options,
            }
            # load the model into HiGHS now, so the translation counts as build time (the
            # time limit then holds for the whole solve, not only for HiGHS's own clock)
            self.opt.set_instance(self.m)
        else:
            self.opt = pyo.SolverFactory(solver)

    def set_objective(self, c: Array) -> None:
        set_objective(self.m, self.vs, c)

    def add_rows(self, rows: list[Row]) -> None:
        add_rows(self.m, self.vs, rows)

    def _values(self) -> Array:
        return np.array([v.value if v.value is not None else 0.0 for v in self.vs], float)

    def solve(
        self, time_limit: float, start: Array | None, rel_gap: float, abs_gap: float
    ) -> Master:
        if start is not None:
            for v, val in zip(self.vs, start, strict=True):
                if not v.fixed:
                    v.set_value(float(val), skip_validation=True)
        if self.solver == DEFAULT:
            # both gaps: HiGHS's default absolute gap (1e-6) alone would stop every rate
            # objective (~1e-4) far from the relative tolerance (searchopt.budget)
            self.opt.config.mip_gap = rel_gap
            self.opt.highs_options["mip_abs_gap"] = abs_gap
            return self._solve_appsi(time_limit, start is not None)
        return self._solve_generic(time_limit, start is not None)

    def _solve_appsi(self, time_limit: float, warm: bool) -> Master:
        from pyomo.contrib.appsi.base import TerminationCondition as TC

        t0 = time.perf_counter()
        self.opt.config.time_limit = max(time_limit, 1e-3)
        self.opt.config.warmstart = warm
        res = self._run()
        if warm and res.best_feasible_objective is not None:
            # HiGHS 1.16 can report the MIP start as the solution of a model its presolve
            # solved outright (objective value and column values disagree): solve again cold.
            self.opt.load_vars()
            got = float(pyo.value(self.m.obj))
            if abs(got - res.best_feasible_objective) > 1e-9 * (1.0 + abs(got)):
                self.opt.config.warmstart = False
                left = time_limit - (time.perf_counter() - t0)
                self.opt.config.time_limit = max(left, 1e-3)
                self.opt._solver_model.clearSolver()
                res = self._run()
        tc = res.termination_condition
        if tc == TC.unknown and interrupt.requested():
            return self._interrupted()
        if tc == TC.infeasible:
            return Master("infeasible", None, None, "the MILP is infeasible")
        if tc not in (
            TC.optimal,
            TC.maxTimeLimit,
            TC.objectiveLimit,
            TC.maxIterations,
            TC.interrupted,
        ):
            return Master("error", None, None, f"HiGHS ended with {tc}")
        vals = None
        if res.best_feasible_objective is not None:
            self.opt.load_vars()
            vals = self._values()
        bound = res.best_objective_bound
        status = {TC.optimal: "optimal", TC.interrupted: "interrupted"}.get(tc, "time_limit")
        return Master(status, vals, None if bound is None else float(bound))

    def _interrupted(self) -> Master:
        """HiGHS stopped by a signal (APPSI maps kInterrupt to "unknown"): its incumbent, if
        it has one, and its proven dual bound."""
        h = self.opt._solver_model
        info = h.getInfo()
        vals = None
        if info.primal_solution_status == 2:  # kSolutionStatusFeasible
            self.opt.load_vars()
            vals = self._values()
        b = float(info.mip_dual_bound)
        return Master("interrupted", vals, b if math.isfinite(b) else None)

    def _run(self) -> Any:
        """One APPSI solve; a signal cancels it through HiGHS's interrupt callback."""

        def cancel() -> None:
            h = getattr(self.opt, "_solver_model", None)
            if h is not None:
                h.cancelSolve()

        # in a worker thread: HiGHS calls its interrupt callback from its own threads, where
        # Python never runs a signal handler; the main thread waits and handles the signal
        return interrupt.run_waiting(lambda: self.opt.solve(self.m), cancel)

    def _solve_generic(self, time_limit: float, warm: bool) -> Master:
        from pyomo.opt import TerminationCondition as TC

        opts = {}
        if self.solver in _TIME_OPTION:
            opts[_TIME_OPTION[self.solver]] = max(time_limit, 1e-3)
        kw: dict[str, Any] = {"load_solutions": False, "options": opts}
        if warm and self.opt.warm_start_capable():
            kw["warmstart"] = True
        res = self.opt.solve(self.m, **kw)
        tc = res.solver.termination_condition
        if tc == TC.infeasible:
            return Master("infeasible", None, None, "the MILP is infeasible")
        vals = None
        if len(res.solution) > 0:
            self.m.solutions.load_from(res)
            vals = self._values()
        ub = res.problem.upper_bound
        bound = float(ub) if ub is not None and math.isfinite(float(ub)) else None
        if tc == TC.optimal:
            return Master("optimal", vals, bound if bound is not None else None)
        if tc in (TC.maxTimeLimit, TC.maxIterations) or vals is not None:
            return Master("time_limit", vals, bound)
        return Master("error", None, None, f"{self.solver} ended with {tc}")


def _available(solver: str) -> bool:
    try:
        if solver == DEFAULT:
            from pyomo.contrib.appsi.solvers import Highs

            return bool(Highs().available())
        return bool(pyo.SolverFactory(solver).available(exception_flag=False))
    except Exception:  # noqa: BLE001 - any failure to load a plugin means "not available"
        return False


def solve_with(
    problem: HorizonProblem, budget: Budget, solver_name: str = DEFAULT, name: str = "milp"
) -> SolveResult:
    """Solve the joint MILP with a named Pyomo solver (status "error" if it is unavailable)."""
    if not _available(solver_name):
        return SolveResult(
            name,
            "error",
            None,
            None,
            None,
            0.0,
            0.0,
            {"reason": f"solver {solver_name} is not available"},
        )
    res, _ = solve_exact(problem, budget, name, lambda md, _: PyomoBackend(md, budget, solver_name))
    return res.with_info(backend=solver_name)


def solve(
    problem: HorizonProblem,
    budget: Budget,
    name: str = "milp",
    sequence_bound: bool = False,
    leaf_flow: bool = True,
) -> SolveResult:
    """Registry entry: the joint MILP, solved by HiGHS with branching on the agents' routes
    (:mod:`searchopt.models.routebb`; README "Route branching"); ``sequence_bound`` tightens
    the node bounds by the column bound of :mod:`searchopt.models.seqbound` (README "Sequence
    bound"; slew and constant P_D only, off by default: slower on the library);
    ``leaf_flow`` solves the route-fixed problems under slew by the sequence flow of
    :mod:`searchopt.models.seqflow` (README "Sequence flow"; on by default).
    :func:`solve_with` runs the same model as one Pyomo MIP with any solver."""
    res, backend = solve_exact(
        problem, budget, name, lambda md, _: RouteBranching(md, budget, sequence_bound, leaf_flow)
    )
    stats = dict(backend.stats)
    if backend.seq is not None:
        stats.update(backend.seq.stats)
    return res.with_info(backend="highs-route-branching", **stats)


def export(problem: HorizonProblem, path: str | Path, lam: float | None = None) -> None:
    """Write the model as MPS or LP (by suffix).

    Objective "reward": max R. Objective "rate": the Dinkelbach subproblem max R - lam T at
    ``lam`` (default: the coupled plan's rate); at lam = the optimal rate its optimum is 0.
    """
    p = Path(path)
    fmt = {".mps": "mps", ".lp": "lp"}.get(p.suffix.lower())
    if fmt is None:
        raise ValueError(f"{p}: the suffix must be .mps or .lp")
    lt = build_looks(problem)
    md = build_model(problem, lt)
    c = md.c_reward
    if md.rate:
        if lam is None:
            lam = evaluate(problem, warm_start(problem, lt)).objective
        c = md.c_reward - lam * md.c_time
    m, _ = to_pyomo(md, c)
    m.write(str(p), format=fmt, io_options={"symbolic_solver_labels": False})
