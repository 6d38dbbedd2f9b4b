"""CP-SAT's route-fixed first phase (models/cpsat.py, README "CP-SAT parameters"): on seeded tiny
instances its plan flies the hint's routes, is feasible and scored by ``evaluate`` at least as
high as the coupled plan, and equals the best plan on those routes found by enumeration; the
master it returns carries no bound, and the loop then proves the same optimum as brute force.
The phase on the reduced model (models/cpsat_phase.py) reaches the same CP-SAT optimum as the
phase on the full model with the routes' z fixed, and every solution it reports, mapped back,
satisfies every row of the full proto and scores there what it scored in the reduced model."""

from __future__ import annotations

import itertools
from typing import NamedTuple

import numpy as np
import pytest
from ortools.sat.python import cp_model

from searchopt.budget import Budget
from searchopt.evaluate import evaluate
from searchopt.looks import build_looks
from searchopt.models import bruteforce, common, cpsat, cpsat_phase, jointmodel
from searchopt.plan import AgentPlan, Plan
from searchopt.problem import HorizonProblem

from .test_models_exact import close, config, tiny

# constant P_D (no OA cuts: the route-fixed master's optimum is then the true best plan on the
# routes), few enough plans on one route per agent to score each by evaluate
SEEDS = [
    s for s in range(80) if not config(s)["falloff"] and bruteforce.count(tiny(s), 3_000) <= 3_000
][:14]


def best_on_routes(pr: HorizonProblem, routes: list[int]) -> float:
    """The best objective over every slew-feasible plan that flies ``routes``, by evaluate."""
    lt = build_looks(pr)
    per_agent = [
        [ch for r, ch in bruteforce.agent_schedules(lt, a) if r == routes[a]]
        for a in range(pr.n_agents)
    ]
    best = -np.inf
    for combo in itertools.product(*per_agent):
        plan = Plan(
            tuple(
                AgentPlan(
                    pr.routes(a)[routes[a]].path,
                    tuple(
                        None if c < 0 else (float(lt.cand_aim[c][0]), float(lt.cand_aim[c][1]))
                        for c in ch
                    ),
                )
                for a, ch in enumerate(combo)
            )
        )
        best = max(best, evaluate(pr, plan).objective)
    return float(best)


def test_enough_instances() -> None:
    assert len(SEEDS) >= 10


@pytest.mark.parametrize("reduced", [True, False])
@pytest.mark.parametrize("seed", SEEDS)
def test_route_phase_is_the_best_plan_on_the_hint_routes(seed: int, reduced: bool) -> None:
    pr, start, md, budget, lam, be, res = _run_phase(seed, reduced)
    assert res.status == "partial" and res.bound is None and res.values is not None
    plan = md.decode(res.values)
    assert [ap.path for ap in plan.agents] == [ap.path for ap in start.agents]
    got = evaluate(pr, plan).objective  # raises if the plan is infeasible
    assert got >= evaluate(pr, start).objective * (1 - 1e-12)
    routes = [
        next(r for r, rt in enumerate(pr.routes(a)) if rt.path == ap.path)
        for a, ap in enumerate(plan.agents)
    ]
    assert close(got, best_on_routes(pr, routes)), (got, best_on_routes(pr, routes))
    # the second call is the full master (no phase again); the whole loop proves brute force's
    full = be.solve(30.0, md.encode(plan), *common.master_gaps(md, budget, lam))
    assert full.status == "optimal" and full.bound is not None


@pytest.mark.parametrize("seed", SEEDS[:8])
def test_solve_with_the_phase_matches_bruteforce(seed: int) -> None:
    """With the phase (one loop iteration more), the proven optimum is brute force's; the
    default runs it under slew and with one agent over 3+ steps, all rows at once."""
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    budget = Budget(time_limit=30)
    for phase in (True, None):
        res, be = common.solve_exact(
            pr,
            budget,
            "cpsat",
            lambda md, start, phase=phase: cpsat.CpsatBackend(
                md, budget, md.encode(start), route_phase=phase
            ),
        )
        assert res.status == "optimal" and close(res.objective, best)
        assert res.bound is not None and res.bound >= best * (1 - 1e-6)
        assert len(be.solves) == res.info["iterations"]
        ran = phase or cpsat.default_route_phase(be.md)
        assert not be.route_phase  # spent (or never on)
        assert int(res.info["iterations"]) >= (2 if ran else 1)  # type: ignore[call-overload]


class PhaseRun(NamedTuple):
    """One route-fixed phase of tiny(seed), from the coupled plan with lambda at its rate."""

    pr: HorizonProblem
    start: Plan
    md: jointmodel.ModelData
    budget: Budget
    lam: float
    be: cpsat.CpsatBackend
    res: common.Master


def _run_phase(seed: int, reduced: bool) -> PhaseRun:
    """The route-fixed phase of tiny(seed) on the reduced or the full model (the backend's first
    solve; a second ``be.solve`` is the full master)."""
    pr = tiny(seed)
    lt = build_looks(pr)
    start = common.warm_start(pr, lt)
    md = jointmodel.build_model(pr, lt)
    budget = Budget(time_limit=30)
    be = cpsat.CpsatBackend(md, budget, md.encode(start), route_phase=True, reduced_phase=reduced)
    lam = evaluate(pr, start).objective if md.rate else 0.0
    be.set_objective(md.c_reward - lam * md.c_time)
    res = be.solve(30.0, md.encode(start), *common.master_gaps(md, budget, lam))
    return PhaseRun(pr, start, md, budget, lam, be, res)


def _phase(seed: int, reduced: bool) -> tuple[cpsat.CpsatBackend, jointmodel.ModelData, np.ndarray]:
    """The route-fixed phase of tiny(seed) on the reduced or the full model."""
    _, start, md, _, _, be, res = _run_phase(seed, reduced)
    assert res.status == "partial" and res.values is not None
    hint = md.encode(start)
    assert hint is not None
    return be, md, hint


def test_enough_slew_instances() -> None:
    """The seeds hold slew instances (where the default phase runs) and others."""
    assert 5 <= sum(bool(config(s)["slew"]) for s in SEEDS) <= len(SEEDS) - 5


@pytest.mark.parametrize("seed", SEEDS)
def test_reduced_phase_reaches_the_full_phase_optimum(seed: int) -> None:
    full, _, _ = _phase(seed, False)
    red, _, _ = _phase(seed, True)
    assert full.cp_status == red.cp_status == cp_model.OPTIMAL
    # the same scaled objective (the reduced one carries the fixed part as its offset)
    assert red.cp_value == full.cp_value


@pytest.mark.parametrize("seed", SEEDS)
def test_reduced_solutions_are_full_model_solutions(seed: int) -> None:
    be, md, start = _phase(seed, False)  # the full proto with the objective set
    zs = (md.z0 + np.flatnonzero(start[md.z0 : md.y0] > 0.5)).tolist()
    red = cpsat_phase.Reduced(be, zs)
    assert red.model is not None
    assert len(red.free) < md.n  # the other routes' z at least are out
    sol = cp_model.CpSolver()
    sol.parameters.enumerate_all_solutions = False
    sol.parameters.num_workers = 1
    sol.parameters.max_time_in_seconds = 20
    got: list[tuple[np.ndarray, int]] = []

    class Cb(cp_model.CpSolverSolutionCallback):
        def on_solution_callback(self) -> None:
            r = list(self.response_proto.solution)
            o = red.model.model_proto.objective  # type: ignore[union-attr]
            inner = sum(a * r[j] for j, a in zip(o.vars, o.coeffs, strict=True))
            got.append((red.expand(r), inner + red.offset))

    assert sol.solve(red.model, Cb()) == cp_model.OPTIMAL
    p = be.m.model_proto
    for v, value in got:
        assert np.array_equal(v, np.rint(v))
        vi = v.astype(np.int64)
        assert vi[zs].tolist() == [1] * len(zs)
        for c in p.constraints:
            lin = c.linear
            act = int(sum(a * int(vi[j]) for j, a in zip(lin.vars, lin.coeffs, strict=True)))
            d = list(lin.domain)
            assert d[0] <= act <= d[-1]
        for j, var in enumerate(p.variables):
            d = list(var.domain)
            assert d[0] <= vi[j] <= d[-1]
        o = p.objective
        assert sum(a * int(vi[j]) for j, a in zip(o.vars, o.coeffs, strict=True)) == value
    # the best of them is a feasible plan on the hint's routes (evaluate raises otherwise)
    plan = md.decode(be.unscaled(got[-1][0]))
    evaluate(md.problem, plan)


def test_phase_branches_by_pseudo_costs_and_the_masters_on_the_lp() -> None:
    """The phase's one worker branches by pseudo-costs, the masters' by the LP solution; an
    option given in the budget still decides."""
    pr = tiny(SEEDS[0])
    md = jointmodel.build_model(pr)
    be = cpsat.CpsatBackend(md, Budget(time_limit=30))
    assert be.solver(1.0, 0.0, 0.0, phase=True).parameters.search_branching == (
        cp_model.PSEUDO_COST_SEARCH
    )
    assert be.solver(1.0, 0.0, 0.0).parameters.search_branching == cp_model.LP_SEARCH
    opt = cpsat.CpsatBackend(md, Budget(time_limit=30, options={"search_branching": "LP_SEARCH"}))
    assert opt.solver(1.0, 0.0, 0.0, phase=True).parameters.search_branching == (cp_model.LP_SEARCH)


@pytest.mark.parametrize("seed", [s for s in SEEDS if config(s)["slew"]][:4])
def test_reduced_phase_with_a_task_strategy_matches_bruteforce(seed: int) -> None:
    """With an option set the strategy lists the tasks too (``CpsatBackend._strategy``): the
    reduced phase keeps its free part, and the loop still proves brute force's optimum."""
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    budget = Budget(time_limit=30, options={"max_time_in_seconds": 30.0})
    res, be = common.solve_exact(
        pr, budget, "cpsat", lambda md, start: cpsat.CpsatBackend(md, budget, md.encode(start))
    )
    assert res.status == "optimal" and close(res.objective, best)
    assert res.bound is not None and res.bound >= best * (1 - 1e-6)
    assert int(res.info["iterations"]) >= 2  # type: ignore[call-overload]


def test_the_slew_phase_runs_one_worker_whatever_the_threads() -> None:
    """Under slew the phase's solver has one worker (pseudo-cost branching) with two threads in
    the budget, while the masters get the two; without slew rows the budget's threads decide."""
    slew = next(s for s in SEEDS if config(s)["slew"])
    plain = next(s for s in SEEDS if not config(s)["slew"])
    md = jointmodel.build_model(tiny(slew))
    assert md.n_slew_rows > 0
    be = cpsat.CpsatBackend(md, Budget(time_limit=30, threads=2))
    phase = be.solver(1.0, 0.0, 0.0, phase=True).parameters
    assert phase.num_workers == 1 and phase.search_branching == cp_model.PSEUDO_COST_SEARCH
    assert be.solver(1.0, 0.0, 0.0).parameters.num_workers == 2
    md0 = jointmodel.build_model(tiny(plain))
    assert md0.n_slew_rows == 0
    be0 = cpsat.CpsatBackend(md0, Budget(time_limit=30, threads=2))
    assert be0.solver(1.0, 0.0, 0.0, phase=True).parameters.num_workers == 2
