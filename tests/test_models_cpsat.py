"""CP-SAT backend: the rounding bound's integrality term and the per-master solve record."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.looks import build_looks
from searchopt.models import bruteforce, common, cpsat, jointmodel
from searchopt.problem import HorizonProblem

from .test_models_exact import SEEDS, close, tiny

INST = Path(__file__).resolve().parents[1] / "models" / "instances"


def _chain(pr: HorizonProblem, budget: Budget) -> tuple[jointmodel.ModelData, cpsat.CpsatBackend]:
    lt = build_looks(pr)
    start = common.warm_start(pr, lt)
    md = jointmodel.build_model(pr, lt)
    return md, cpsat.CpsatBackend(md, budget, md.encode(start))


def test_rounding_bound_counts_each_integer_group_value() -> None:
    """Varying P_D: E holds one unit per T_g (coefficient 1) beside the rounding of the others,
    and the bound it gives still covers the brute-force optimum."""
    pr = HorizonProblem.load(INST / "tiny-1a-h3-falloff-reward.json")
    md, be = _chain(pr, Budget(time_limit=30))
    n_t = int(np.sum(md.kind == jointmodel.T))
    assert n_t > 0
    c = md.c_reward
    be.set_objective(c)
    sc = be.S * c[md.kind != jointmodel.T]
    assert be.err == pytest.approx(np.maximum(sc - np.rint(sc), 0.0).sum() + n_t)
    res = cpsat.solve(pr, Budget(time_limit=30))
    assert res.info["rounding_error_bound"] >= n_t / res.info["scale"]
    opt = bruteforce.solve(pr).objective
    assert res.status == "optimal" and math.isclose(res.objective, opt, rel_tol=1e-6)
    assert res.bound is not None and res.bound >= opt


@pytest.mark.parametrize("name", ["tiny-1a-h3-falloff-reward", "small-1a-h2-rate"])
def test_one_solve_record_per_master(name: str) -> None:
    """backend.solves (bench_cpsat_split.py) has one entry per loop iteration, each inside the
    loop's time, with CP-SAT's own counters."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    budget = Budget(time_limit=30)
    md, be = _chain(pr, budget)
    res = common.optimise(md, be, budget, "cpsat", 0.0)
    assert res.status == "optimal"
    assert len(be.solves) == res.info["iterations"] >= 1
    assert sum(s["wall_s"] for s in be.solves) <= res.solve_s
    assert all(s["branches"] >= 0 and s["dtime"] >= 0 for s in be.solves)


def test_integer_rows_only_without_t() -> None:
    """Constant P_D: no T variables, so E is the coefficient rounding alone (no unit added)."""
    pr = HorizonProblem.load(INST / "tiny-2a-h1-rate.json")
    md, be = _chain(pr, Budget(time_limit=30))
    assert not np.any(md.kind == jointmodel.T)
    be.set_objective(md.c_reward)
    sc = be.S * md.c_reward
    assert be.err == pytest.approx(np.maximum(sc - np.rint(sc), 0.0).sum())


@pytest.mark.parametrize(
    ("name", "eager"),
    [
        ("paper-1a-h3-rate", True),  # 7 routes
        ("small-2a-h2-rate", True),  # 4 x 4 = 16 route combinations
        ("small-1a-h4-reward", True),  # 16 routes
        ("paper-2a-h3-rate", True),  # 6 x 5 = 30
        ("paper-4a-h3-rate", False),  # 6 x 5 x 6 x 3 = 540
        ("small-2a-h2-slew-rate", False),  # 16, but slew rows
        ("tiny-1a-h3-falloff-reward", False),  # 8, but varying P_D (OA rounds)
    ],
)
def test_eager_rows_rule(name: str, eager: bool) -> None:
    """All rows in CP-SAT's LP at once only for constant P_D, no slew and at most 32 route
    combinations (route counts by hand in the comments)."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    md, be = _chain(pr, Budget(time_limit=30))
    combos = math.prod(len(pr.routes(a)) for a in range(pr.n_agents))
    assert (combos <= cpsat.EAGER_COMBOS) == (name != "paper-4a-h3-rate")
    assert cpsat.eager_rows(md) is eager and be.eager is eager


@pytest.mark.parametrize("seed", SEEDS[:10])
def test_eager_and_lazy_rows_prove_brute_forces_optimum(seed: int) -> None:
    """The row setting changes CP-SAT's LP, not the model: both prove brute force's optimum."""
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    budget = Budget(time_limit=30)
    for eager in (True, False):
        res, be = common.solve_exact(
            pr,
            budget,
            "cpsat",
            lambda md, start, eager=eager: cpsat.CpsatBackend(
                md, budget, md.encode(start), eager=eager
            ),
        )
        assert be.eager is eager
        assert res.status == "optimal" and close(res.objective, best), (eager, res.objective, best)
        assert res.bound is not None and res.bound >= best * (1 - 1e-6)


@pytest.mark.parametrize(
    ("name", "phase"),
    [
        ("paper-1a-h3-rate", True),  # one agent, horizon 3, all rows at once
        ("small-1a-h4-reward", True),
        ("small-1a-h2-rate", False),  # horizon 2
        ("small-2a-h2-rate", False),  # two agents
        ("paper-2a-h3-rate", False),
        ("small-2a-h2-slew-rate", True),  # slew
        ("tiny-1a-h3-falloff-reward", False),  # one agent, but varying P_D: rows lazily
    ],
)
def test_route_phase_rule(name: str, phase: bool) -> None:
    """The route-fixed first phase by default under slew, or with one agent, a horizon of at
    least 3 and all rows at once."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    md, be = _chain(pr, Budget(time_limit=30))
    assert cpsat.default_route_phase(md) is phase and be.route_phase is phase


@pytest.mark.parametrize(
    ("name", "limit"),
    [
        ("small-2a-h2-rate", 0),  # two agents, all rows at once, no route phase
        ("small-2a-h1-reward", 0),
        ("small-1a-h2-rate", 1),  # one agent
        ("paper-1a-h3-rate", 1),  # the route phase's optimum is the hint
        ("paper-2a-h3-rate", 0),
        ("paper-4a-h3-rate", 1),  # rows lazily
        ("small-2a-h2-slew-rate", 1),  # slew
    ],
)
def test_hint_phase_rule(name: str, limit: int) -> None:
    """CP-SAT walks the hint first (hint_conflict_limit 1) except with two or more agents, all
    rows at once and no route phase."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    _, be = _chain(pr, Budget(time_limit=30))
    assert be.hint_limit == limit


@pytest.mark.parametrize(
    ("name", "inprocessing"),
    [
        ("paper-2a-h3-rate", False),
        ("paper-4a-h3-rate", False),
        ("small-2a-h2-rate", False),
        ("tiny-1a-h3-falloff-reward", False),  # varying P_D, no slew
        ("small-2a-h2-slew-rate", True),  # slew rows
        ("tiny-2a-h2-slew-reward", True),
    ],
)
def test_inprocessing_rule(name: str, inprocessing: bool) -> None:
    """CP-SAT's SAT inprocessing runs only under slew rows, and every solve is given that
    setting (the solve record reads it back from the parameters CP-SAT ran with)."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    budget = Budget(time_limit=30)
    md, be = _chain(pr, budget)
    assert (md.n_slew_rows > 0) is inprocessing
    assert cpsat.sat_inprocessing(md) is inprocessing and be.inprocessing is inprocessing
    res = common.optimise(md, be, budget, "cpsat", 0.0)
    assert res.status == "optimal"
    assert [s["inprocessing"] for s in be.solves] == [float(inprocessing)] * len(be.solves)


@pytest.mark.parametrize("seed", SEEDS[:10])
def test_inprocessing_on_and_off_prove_brute_forces_optimum(seed: int) -> None:
    """Inprocessing changes CP-SAT's search, not the model: both prove brute force's optimum."""
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    budget = Budget(time_limit=30)
    for on in (True, False):
        res, be = common.solve_exact(
            pr,
            budget,
            "cpsat",
            lambda md, start, on=on: cpsat.CpsatBackend(
                md, budget, md.encode(start), inprocessing=on
            ),
        )
        assert all(s["inprocessing"] == float(on) for s in be.solves)
        assert res.status == "optimal" and close(res.objective, best), (on, res.objective, best)
        assert res.bound is not None and res.bound >= best * (1 - 1e-6)


@pytest.mark.parametrize(
    ("name", "cuts"),
    [
        ("paper-2a-h3-rate", False),  # all rows at once, two agents, no route phase
        ("small-2a-h2-rate", False),
        ("small-1a-h2-rate", False),  # one agent, horizon 2: no route phase
        ("small-1a-h4-reward", True),  # route phase
        ("paper-1a-h3-rate", True),
        ("paper-4a-h3-rate", True),  # rows lazily
        ("small-2a-h2-slew-rate", True),  # slew: rows lazily, route phase
    ],
)
def test_root_cuts_rule(name: str, cuts: bool) -> None:
    """CP-SAT's cuts are off exactly when every row is in the LP at once and no route phase
    runs, in every solve of the chain (the phase's and the master's; read back from the
    parameters CP-SAT ran with)."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    budget = Budget(time_limit=60)
    md, be = _chain(pr, budget)
    assert be.root_cuts is (not be.eager or be.route_phase) is cuts
    res = common.optimise(md, be, budget, "cpsat", 0.0)
    assert res.status == "optimal"
    assert [s["cut_level"] for s in be.solves] == [float(cuts)] * len(be.solves)


@pytest.mark.parametrize("seed", SEEDS[:10])
def test_cuts_on_and_off_prove_brute_forces_optimum(seed: int) -> None:
    """The cut setting changes CP-SAT's LP, not the model: both prove brute force's optimum,
    with rows lazily and at once."""
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    budget = Budget(time_limit=30)
    for cuts in (True, False):
        for eager in (True, False):
            res, be = common.solve_exact(
                pr,
                budget,
                "cpsat",
                lambda md, start, cuts=cuts, eager=eager: cpsat.CpsatBackend(
                    md, budget, md.encode(start), eager=eager, root_cuts=cuts
                ),
            )
            assert all(s["cut_level"] == float(cuts) for s in be.solves)
            assert res.status == "optimal" and close(res.objective, best), (cuts, res.objective)
            assert res.bound is not None and res.bound >= best * (1 - 1e-6)
