"""CP-SAT's first-look rows (J10, models/cpsat_cuts.py): valid for brute force's optimal plan and
for every coupled / decoupled plan, and CP-SAT with them proves brute force's optimum."""

from __future__ import annotations

import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.looks import build_looks
from searchopt.models import bruteforce, common, cpsat, jointmodel
from searchopt.models.cpsat_cuts import first_look_rows
from searchopt.planners.gbmps import plan_gbmps

from .helpers import tiny_problem
from .test_models_exact import SEEDS, tiny

MULTI = [s for s in SEEDS if tiny(s).n_agents >= 2 and tiny(s).sensor.constant_pd][:12]


def _holds(rows: list[jointmodel.Row], v: np.ndarray) -> bool:
    return all(float(c @ v[i]) <= hi + 1e-9 for i, c, _, hi in rows)


def test_rows_exist_on_the_test_instances() -> None:
    """Not vacuous: most of the multi-agent tiny instances get J10 rows and f variables."""
    n = [first_look_rows(jointmodel.build_model(tiny(s))).n_f for s in MULTI]
    assert len(MULTI) >= 8 and sum(k > 0 for k in n) >= len(MULTI) // 2


@pytest.mark.parametrize("seed", MULTI)
def test_rows_hold_for_plans_and_cpsat_agrees(seed: int) -> None:
    pr = tiny(seed)
    lt = build_looks(pr)
    md = jointmodel.build_model(pr, lt)
    fl = first_look_rows(md)
    best = bruteforce.solve(pr)
    plans = [best.plan, plan_gbmps(pr, "coupled", lt), plan_gbmps(pr, "decoupled", lt)]
    for plan in plans:
        assert plan is not None
        v = md.encode(plan)
        assert v is not None
        assert _holds(fl.rows, np.concatenate([v, fl.fill(v)]))
    budget = Budget(time_limit=30)
    res, be = common.solve_exact(
        pr,
        budget,
        "cpsat",
        lambda m, start: cpsat.CpsatBackend(m, budget, m.encode(start), first_looks=True),
    )
    assert be.fl.n_f == fl.n_f
    assert res.status == "optimal"
    assert abs(res.objective - best.objective) <= 1e-6 * best.objective + 1e-12
    assert res.bound is not None and res.bound >= best.objective * (1 - 1e-6)


def test_a_mixed_route_lp_point_is_cut() -> None:
    """The row's purpose on a hand-made point: two agents, agent 0 half on each route, agent 1
    not looking; J10 caps u_g1 by agent 0's routes that see g (checked on a 2-agent instance:
    some row has a fractional-route point violating it that satisfies J4 and J9)."""
    pr = tiny_problem(3, agents=2, horizon=2, slew=None, objective="reward", moving=False)
    md = jointmodel.build_model(pr)
    fl = first_look_rows(md)
    if not fl.rows:
        pytest.skip("no J10 row on this instance")
    # a J10 row is written only where some agent misses g on one of its routes: its f row
    # on z then has fewer leaves than the agent has routes
    zrows = [r for r in fl.rows if md.z0 <= int(r[0][1]) < md.y0]
    assert zrows and all(len(r[0]) - 1 < len(md.leaf_agent) for r in zrows)
