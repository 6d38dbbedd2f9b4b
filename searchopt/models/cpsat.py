"""Joint model of all agents in OR-Tools CP-SAT, integer-scaled (models/README.md, "CP-SAT").

Same variables and rows as the MILP (:mod:`searchopt.models.common`). x, z, y and u are
Booleans (u is integral at an optimum, README proof 1); a varying-P_D group value t_g becomes the
integer T_g = S t_g and its cut rows are rounded *outwards* (coefficients of x up, right-hand side
up), so the scaled model stays a relaxation. Objective coefficients are rounded to the nearest
integer of S c_j; for every 0/1 solution v

    c.v <= (round(S c).v + E) / S,   E = sum_j max(0, S c_j - round(S c_j)) <= n_terms / 2,

so bound = (CP-SAT bound + E) / S is a proven upper bound. The status is "optimal" only when
that bound and the evaluated objective agree within the tolerance (README, "CP-SAT rounding").
"""

from __future__ import annotations

import math
import os
import time

import numpy as np
from ortools.sat.python import cp_model

from .. import interrupt
from ..budget import Budget
from ..problem import HorizonProblem
from ..result import SolveResult
from .common import Event, Master, ModelData, Row, T, solve_exact

Array = np.ndarray
SCALE = 1e9  # S = SCALE / max |c_j|: E / S <= n_terms * max|c| / (2 SCALE)


class _Recorder(cp_model.CpSolverSolutionCallback):
    """Each improving solution as an :data:`~searchopt.models.common.Event` (unscaled values)."""

    def __init__(self, backend: CpsatBackend) -> None:
        super().__init__()
        self.b = backend

    def on_solution_callback(self) -> None:
        b = self.b
        v = np.fromiter(self.response_proto.solution, float)[: b.md.n]
        v[b.md.kind == T] /= b.S
        b.events.append((time.perf_counter(), v, b.unscale(self.best_objective_bound)))


class CpsatBackend:
    """A :class:`~searchopt.models.common.Backend` over CP-SAT."""

    def __init__(self, md: ModelData, budget: Budget, hint: Array | None = None) -> None:
        self.md, self.budget = md, budget
        self.m = cp_model.CpModel()
        big = float(np.max(np.abs(md.c_reward))) if md.n else 0.0
        self.S = SCALE / (big if big > 0 else 1.0)
        self.vs: list[cp_model.IntVar] = []
        for j in range(md.n):
            if md.kind[j] == T:
                self.vs.append(self.m.new_int_var(0, int(math.ceil(self.S * md.ub[j])), f"t{j}"))
            else:
                v = self.m.new_bool_var(f"v{j}")
                if md.ub[j] == 0:
                    self.m.add(v == 0)
                self.vs.append(v)
        self.add_rows(md.rows)
        self.err = 0.0
        self.events: list[Event] = []
        # routes first (the LP is near-integral once they are fixed; README "Route branching"),
        # each agent's hinted route before its others
        zs = np.arange(md.z0, md.y0)
        pref = np.zeros(len(zs)) if hint is None else -hint[md.z0 : md.y0]
        order = zs[np.lexsort((pref, md.leaf_agent))]
        # then the tasks: hinted ones first, then by their single-look reward (a greedy dive)
        gain = md.lt.gains(md.lt.w, 0, md.lt.n_cands)
        hx = np.zeros(len(gain)) if hint is None else hint[: md.lt.n_cands]
        xs = np.lexsort((-gain, -hx))
        self.m.add_decision_strategy(
            [self.vs[j] for j in order] + [self.vs[j] for j in xs],
            cp_model.CHOOSE_FIRST,
            cp_model.SELECT_MAX_VALUE,
        )

    def unscale(self, b: float) -> float:
        """A CP-SAT bound of the scaled objective as a bound of c.v (module docstring)."""
        return (b + self.err) / self.S

    def add_rows(self, rows: list[Row]) -> None:
        kind = self.md.kind
        for idx, coef, lo, hi in rows:
            if kind[idx[0]] == T:  # t - sum a x <= b  ->  T - sum ceil(S a) x <= ceil(S b)
                ic = np.concatenate([[1], np.floor(self.S * coef[1:])]).astype(np.int64)
                lo_i, hi_i = -math.inf, float(math.ceil(self.S * hi))
            else:
                ic = np.rint(coef).astype(np.int64)
                lo_i, hi_i = lo, hi
            e = cp_model.LinearExpr.weighted_sum([self.vs[j] for j in idx], ic.tolist())
            if lo_i == hi_i:
                self.m.add(e == int(hi_i))
            else:
                if not math.isinf(hi_i):
                    self.m.add(e <= int(hi_i))
                if not math.isinf(lo_i):
                    self.m.add(e >= int(lo_i))

    def set_objective(self, c: Array) -> None:
        is_t = self.md.kind == T
        sc = np.where(is_t, c, self.S * c)
        ic = np.rint(sc)
        self.err = float(np.maximum(sc - ic, 0.0)[~is_t].sum())
        nz = np.flatnonzero(ic)
        self.m.maximize(
            cp_model.LinearExpr.weighted_sum(
                [self.vs[j] for j in nz], ic[nz].astype(np.int64).tolist()
            )
        )

    def solve(
        self, time_limit: float, start: Array | None, rel_gap: float, abs_gap: float
    ) -> Master:
        self.m.clear_hints()
        if start is not None:
            for j, (v, val) in enumerate(zip(self.vs, start, strict=True)):
                self.m.add_hint(
                    v, int(round(val * self.S)) if self.md.kind[j] == T else int(round(val))
                )
        sol = cp_model.CpSolver()
        p = sol.parameters
        p.num_workers = max(1, self.budget.threads or os.cpu_count() or 1)
        # fitted to the model (benchmarks/results/exact-tried.md): the full LP relaxation
        # (its bound is tight once the routes are fixed) and, on two workers, the route-first
        # fixed search beside an LP worker instead of the default portfolio
        p.linearization_level = 2
        if p.num_workers == 2 and "subsolvers" not in self.budget.options:
            p.subsolvers.extend(["fixed", "max_lp"])  # options {"subsolvers": []}: the default
        p.relative_gap_limit = rel_gap
        p.absolute_gap_limit = abs_gap * self.S  # the objective is scaled by S
        p.random_seed = self.budget.seed
        p.log_search_progress = self.budget.log
        p.max_time_in_seconds = max(time_limit, 1e-3)
        p.catch_sigint_signal = False  # its own handler aborts when the solve runs in a thread
        for k, v in self.budget.options.items():
            if isinstance(v, list):
                getattr(p, k).extend(v)
                continue
            if k == "search_branching":
                v = getattr(cp_model, v) if isinstance(v, str) else v
            setattr(p, k, v)
        sol.best_bound_callback = lambda b: self.events.append(
            (time.perf_counter(), None, self.unscale(b))
        )
        rec = _Recorder(self)
        st = interrupt.run_waiting(lambda: sol.solve(self.m, rec), sol.stop_search)
        if st == cp_model.INFEASIBLE:
            return Master("infeasible", None, None, "the CP-SAT model is infeasible")
        if st not in (cp_model.OPTIMAL, cp_model.FEASIBLE, cp_model.UNKNOWN):
            return Master("error", None, None, f"CP-SAT ended with {sol.status_name(st)}")
        vals = None
        if st in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            vals = np.array([sol.value(v) for v in self.vs], float)
            vals[self.md.kind == T] /= self.S
        bound = self.unscale(sol.best_objective_bound) if st != cp_model.UNKNOWN else None
        status = "optimal" if st == cp_model.OPTIMAL else "time_limit"
        return Master("interrupted" if interrupt.requested() else status, vals, bound)


def solve(problem: HorizonProblem, budget: Budget) -> SolveResult:
    """Registry entry: the joint model in CP-SAT with the coupled plan as hint."""
    res, backend = solve_exact(
        problem, budget, "cpsat", lambda md, start: CpsatBackend(md, budget, md.encode(start))
    )
    return res.with_info(scale=backend.S, rounding_error_bound=backend.err / backend.S)
