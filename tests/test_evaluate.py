"""evaluate: structured plan errors and the candidate-aim report (issue 6, part 5)."""

from __future__ import annotations

import pytest

from searchopt.budget import Budget
from searchopt.evaluate import PlanError, evaluate
from searchopt.models import milp
from searchopt.plan import AgentPlan, Plan

from .helpers import tiny_problem


def test_exact_plan_aims_are_candidates_and_a_moved_aim_is_flagged() -> None:
    pr = tiny_problem(3, 2, 2, slew=None, objective="reward")
    res = milp.solve(pr, Budget(time_limit=30))
    assert res.plan is not None and res.status == "optimal"
    ev = evaluate(pr, res.plan)
    assert ev.off_candidate == ()
    a, k = next(
        (a, k)
        for a, ap in enumerate(res.plan.agents)
        for k, q in enumerate(ap.aims)
        if q is not None
    )
    q = res.plan.agents[a].aims[k]
    assert q is not None
    aims = list(res.plan.agents[a].aims)
    aims[k] = (q[0] + 0.01, q[1])  # 10 m off: still inside the FOR, no longer a candidate
    agents = list(res.plan.agents)
    agents[a] = AgentPlan(agents[a].path, tuple(aims))
    moved = evaluate(pr, Plan(tuple(agents)))
    assert moved.off_candidate == ((a, k),)


def test_plan_error_carries_field_and_reason() -> None:
    pr = tiny_problem(1, 1, 1)
    route = pr.routes(0)[0]
    far = (pr.grid.width * 10, 0.0)
    plan = Plan((AgentPlan(route.path, (far,) + (None,) * (len(route.epochs) - 1)),))
    with pytest.raises(PlanError) as e:
        evaluate(pr, plan)
    assert e.value.field == "agents[0].aims[0]"
    assert e.value.reason.startswith("lies outside the FOR")
    with pytest.raises(PlanError) as e2:
        evaluate(pr, Plan(plan.agents * 2))
    assert e2.value.field == "agents" and "2 agents" in e2.value.reason
