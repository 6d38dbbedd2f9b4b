"""Exact models: brute force == MILP == CP-SAT on seeded tiny instances; heuristics below."""

from __future__ import annotations

import pytest

from searchopt.evaluate import evaluate
from searchopt.models import bruteforce, cpsat, milp, routebb, sequential
from searchopt.models.jointmodel import build_model
from searchopt.planners.gbmps import solve_gbmps
from searchopt.registry import Budget

from .helpers import tiny_problem

REL = 1e-6


def config(seed: int) -> dict[str, object]:
    agents = 1 + seed % 3
    rate = (seed // 2) % 2 == 1
    # varying P_D only with "reward": OA cuts inside Dinkelbach converge slowly (models/README)
    return {
        "agents": agents,
        "horizon": 1 if agents == 3 else 1 + (seed // 3) % 2,
        "slew": 0.6 if seed % 2 else None,
        "objective": "rate" if rate else "reward",
        "moving": seed % 5 == 0,
        "falloff": 0.4 if seed % 7 == 0 and not rate else 0.0,
    }


def tiny(seed: int):  # type: ignore[no-untyped-def]
    return tiny_problem(seed, **config(seed))  # type: ignore[arg-type]


SEEDS = [s for s in range(80) if bruteforce.count(tiny(s), 20_000) <= 20_000][:56]


def close(a: float, b: float) -> bool:
    return abs(a - b) <= REL * max(abs(a), abs(b)) + 1e-12


def test_enough_instances() -> None:
    assert len(SEEDS) >= 50


@pytest.mark.parametrize("seed", SEEDS)
def test_bruteforce_milp_cpsat_agree(seed: int) -> None:
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    m = milp.solve(pr, Budget())
    c = cpsat.solve(pr, Budget())
    assert m.status == "optimal" and c.status == "optimal", (m.summary(), c.summary())
    assert close(m.objective, best.objective), (m.objective, best.objective)
    assert close(c.objective, best.objective), (c.objective, best.objective)
    for r in (m, c):
        assert r.plan is not None and close(evaluate(pr, r.plan).objective, r.objective)
        assert r.bound is not None and r.bound >= best.objective * (1 - REL)
    others = [
        solve_gbmps(pr, "coupled", "coupled"),
        solve_gbmps(pr, "decoupled", "decoupled"),
        sequential.solve(pr, Budget()),
    ]
    for o in others:
        assert o.plan is not None
        assert evaluate(pr, o.plan).objective <= best.objective * (1 + REL) + 1e-12, o.solver


@pytest.mark.parametrize("seed", SEEDS[:10])
def test_model_value_is_evaluate(seed: int) -> None:
    """The model's objective at its own solution equals the scorer (constant P_D: exact)."""
    pr = tiny(seed)
    if pr.sensor.range_falloff:
        pytest.skip("varying P_D: the model value is the OA over-estimate until convergence")
    md = build_model(pr)
    r = milp.solve(pr, Budget())
    assert r.plan is not None
    v = md.encode(r.plan)
    assert v is not None
    reward = float(md.c_reward @ v)
    assert close(reward, evaluate(pr, r.plan).reward)


def test_unavailable_pyomo_solver_is_an_error() -> None:
    r = milp.solve_with(tiny(1), Budget(), solver_name="no-such-solver-xyz")
    assert r.status == "error"
    assert r.info["reason"] == "solver no-such-solver-xyz is not available"


def test_single_agent_with_fixed_looks() -> None:
    for seed in range(30):
        pr = tiny(seed)
        if pr.n_agents == 1 and len(pr.fixed_epoch):
            break
    else:
        pytest.skip("no instance with fixed looks")
    best = bruteforce.solve(pr)
    for mod in (milp, cpsat):
        r = mod.solve(pr, Budget())
        assert close(r.objective, best.objective)


@pytest.mark.parametrize("seed", SEEDS)
def test_route_branching_exact_when_heuristic_mips_stop_early(
    seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """With (almost) no time for the heuristic route-fixed MIPs every one of them stops at its
    limit; route branching must solve such a leaf again when it reaches it (before: the leaf
    was dropped and 5 of 56 instances ended "optimal" below brute force's optimum)."""
    monkeypatch.setattr(routebb, "HEURISTIC_SHARE", 1e-9)
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    res = milp.solve(pr, Budget(time_limit=60))
    assert res.status == "optimal"
    assert close(res.objective, best.objective)
    assert res.bound is not None and res.bound >= best.objective - REL * abs(best.objective)
