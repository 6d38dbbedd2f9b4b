"""The model's reductions and its route branching, checked against brute force on tiny instances:
every feasible joint plan satisfies every row (J1-J9, so the first-look route rows J9 cut off no
plan), the model value of a plan is its evaluated reward, and route branching, the Pyomo MIP and
brute force find the same optimum."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from searchopt.evaluate import evaluate
from searchopt.models import bruteforce, milp
from searchopt.models.jointmodel import U, build_model
from searchopt.models.routebb import RouteBranching
from searchopt.plan import AgentPlan, Plan
from searchopt.registry import Budget

from .helpers import tiny_problem

CONFIGS = [
    (2, 1, None, "reward"),
    (2, 2, None, "rate"),
    (3, 1, None, "reward"),
    (2, 2, 0.6, "reward"),
    (1, 3, None, "reward"),
    (2, 1, 0.6, "rate"),
]


def small_cases(per_config: int = 2, cap: int = 3000) -> list[tuple]:  # type: ignore[type-arg]
    """(seed, config) of the first seeds whose joint plans number at most ``cap``."""
    out = []
    for agents, horizon, slew, objective in CONFIGS:
        seeds = (
            s
            for s in range(100, 400)
            if bruteforce.count(
                tiny_problem(s, agents, horizon, slew=slew, objective=objective), cap
            )
            <= cap
        )
        out += [(s, agents, horizon, slew, objective) for s in itertools.islice(seeds, per_config)]
    return out


CASES = small_cases()


def all_plans(pr):  # type: ignore[no-untyped-def]
    md = build_model(pr)
    lt = md.lt
    scheds = [bruteforce.agent_schedules(lt, a) for a in range(pr.n_agents)]
    if math.prod(len(s) for s in scheds) > 3000:
        return md, []
    plans = []
    for combo in itertools.product(*scheds):
        agents = []
        for a, (r, ch) in enumerate(combo):
            aims = tuple(
                None if c < 0 else (float(lt.cand_aim[c][0]), float(lt.cand_aim[c][1])) for c in ch
            )
            agents.append(AgentPlan(pr.routes(a)[r].path, aims))
        plans.append(Plan(tuple(agents)))
    return md, plans


@pytest.mark.parametrize("case", CASES)
def test_every_feasible_plan_satisfies_every_row(case: tuple) -> None:  # type: ignore[type-arg]
    seed, agents, horizon, slew, objective = case
    pr = tiny_problem(seed, agents, horizon, slew=slew, objective=objective)
    md, plans = all_plans(pr)
    if not plans:
        pytest.skip("too many plans")
    idx = np.concatenate([r[0] for r in md.rows])
    coef = np.concatenate([r[1] for r in md.rows])
    row = np.repeat(np.arange(len(md.rows)), [len(r[0]) for r in md.rows])
    lo = np.array([r[2] for r in md.rows])
    hi = np.array([r[3] for r in md.rows])
    for plan in plans:
        v = md.encode(plan)
        assert v is not None
        act = np.bincount(row, weights=coef * v[idx], minlength=len(md.rows))
        assert np.all(act >= lo - 1e-9) and np.all(act <= hi + 1e-9)
        assert np.all(v <= md.ub + 1e-12)
        assert math.isclose(
            float(md.c_reward @ v), evaluate(pr, plan).reward, rel_tol=1e-9, abs_tol=1e-12
        )


def is_j9(md, row) -> bool:  # type: ignore[no-untyped-def]
    idx, _, _, hi = row
    return bool(md.kind[idx[0]] == U and hi == 0 and np.all((idx[1:] >= md.z0) & (idx[1:] < md.y0)))


def test_j9_rows_exist_and_are_checked() -> None:
    """The instances above hold first-look route rows, so the test exercises J9."""
    found = 0
    for seed, agents, horizon, slew, objective in CASES:
        pr = tiny_problem(seed, agents, horizon, slew=slew, objective=objective)
        md, plans = all_plans(pr)
        if plans:
            found += sum(is_j9(md, r) for r in md.rows)
    assert found > 0


# seeds whose joint plans brute force enumerates quickly (bruteforce.count < 40 000)
AGREE = [(200, 1), (202, 2), (206, 2), (208, 2), (210, 2), (220, 2), (224, 2), (225, 2)]


@pytest.mark.parametrize(("seed", "horizon"), AGREE)
def test_route_branching_pyomo_and_bruteforce_agree(seed: int, horizon: int) -> None:
    pr = tiny_problem(seed, 2, horizon, objective="rate" if seed % 2 == 0 else "reward")
    best = bruteforce.solve(pr)
    rb = milp.solve(pr, Budget(time_limit=30))
    py = milp.solve_with(pr, Budget(time_limit=30))
    for r in (rb, py):
        assert r.status == "optimal"
        assert math.isclose(r.objective, best.objective, rel_tol=1e-6, abs_tol=1e-12)
        assert r.bound is not None and r.bound >= best.objective * (1 - 1e-6)
    assert rb.info["backend"] == "highs-route-branching"


def test_route_branching_bound_is_valid_at_a_node_limit() -> None:
    """Stopped after one node, the master bound still covers the optimum (open nodes count)."""
    pr = tiny_problem(206, 2, 2)
    best = bruteforce.solve(pr)
    md = build_model(pr)
    rb = RouteBranching(md, Budget())
    rb.set_objective(md.c_reward)
    res = rb.solve(1e-6, None, 1e-6, 1e-12)
    assert res.bound is None or res.bound >= best.objective * (1 - 1e-6)
    full = rb.solve(30.0, None, 1e-6, 1e-12)
    assert full.status == "optimal" and full.bound is not None
    assert math.isclose(full.bound, best.objective, rel_tol=1e-6)


def test_route_fixed_mips_keep_their_time_limit() -> None:
    """HiGHS counts a MIP's time limit from the start of each run (an LP's from the object's
    creation): repeated route-fixed MIPs of the slew library instance, 1 s each, each end near
    1 s (adding the run time so far, as for LPs, gave the k-th one k s)."""
    from pathlib import Path
    from time import perf_counter

    from searchopt.problem import HorizonProblem

    path = Path(__file__).resolve().parents[1] / "models" / "instances"
    pr = HorizonProblem.load(path / "paper-4a-h3-slew-rate.json")
    md = build_model(pr)
    rb = RouteBranching(md, Budget())
    rb.set_objective(md.c_reward)
    combos = [(0, 9, 12, 19), (4, 6, 12, 19), (1, 7, 13, 18), (2, 8, 14, 17)]
    took = []
    for combo in combos:  # each one longer than 1 s without the limit
        t = perf_counter()
        rb._mip(combo, t + 1.0, 1e-6, 1e-12)
        took.append(perf_counter() - t)
    assert max(took) < 2.5, took
