"""Incumbent and bound over time (``SolveResult.info["trace"]``, issue 8 "solvers" kind)."""

from __future__ import annotations

import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.evaluate import evaluate
from searchopt.looks import build_looks
from searchopt.models import cpsat, milp
from searchopt.models.common import Event, Master, optimise, warm_start
from searchopt.models.jointmodel import build_model

from .helpers import tiny_problem


class ScriptedBackend:
    """A backend that reports two events during its one solve: a bound, then a solution."""

    def __init__(self, optimum: np.ndarray, value: float, early: float) -> None:
        self.optimum, self.value, self.early = optimum, value, early
        self.events: list[Event] = []

    def set_objective(self, c: np.ndarray) -> None:
        pass

    def add_rows(self, rows: list) -> None:
        pass

    def solve(
        self, time_limit: float, start: np.ndarray | None, rel_gap: float, abs_gap: float
    ) -> Master:
        self.events.append((0.0, None, self.early))  # a bound before any solution
        self.events.append((0.0, self.optimum, None))
        return Master("optimal", self.optimum, self.value)


def test_trace_of_scripted_events_by_hand() -> None:
    """Start point, then the bound event, the solution event and the final point, in order."""
    pr = tiny_problem(1, 2, 2, objective="reward")
    md = build_model(pr)
    ref = milp.solve(pr, Budget(time_limit=30, threads=1))
    assert ref.status == "optimal" and ref.plan is not None
    opt = md.encode(ref.plan)
    assert opt is not None
    start = warm_start(pr, build_looks(pr))
    f0, f1 = evaluate(pr, start).objective, float(ref.objective)
    assert f0 < f1  # the instance is one where the warm start is not optimal
    early = 0.5 * (f1 + md.total_w)
    be = ScriptedBackend(opt, f1, early)
    res = optimise(md, be, Budget(time_limit=30), "scripted", 0.0, start)
    pts = [(inc, bnd) for _, inc, bnd in res.info["trace"]]
    assert pts[0] == (f0, pytest.approx(md.total_w))  # the trivial bound: all the mass
    assert pts[1] == (f0, pytest.approx(early))
    assert pts[2][0] == pytest.approx(f1)
    assert pts[-1] == (pytest.approx(f1), pytest.approx(f1))
    assert res.status == "optimal"


@pytest.mark.parametrize("mod", [milp, cpsat], ids=["milp", "cpsat"])
@pytest.mark.parametrize("objective", ["reward", "rate"])
def test_trace_is_monotone_and_ends_at_the_result(mod, objective: str) -> None:
    pr = tiny_problem(1, 2, 2, objective=objective)
    res = mod.solve(pr, Budget(time_limit=60, threads=1))
    assert res.status == "optimal"
    tr = np.array(res.info["trace"])
    t, inc, bnd = tr.T
    assert len(tr) >= 2
    assert np.all(np.diff(t) >= 0) and t[-1] <= res.wall_s + 1e-6
    assert np.all(np.diff(inc) >= 0) and np.all(np.diff(bnd) <= 1e-15)
    assert np.all(bnd >= inc)
    start = warm_start(pr, build_looks(pr))
    assert inc[0] == evaluate(pr, start).objective  # the coupled plan is every backend's start
    assert inc[-1] == res.objective and bnd[-1] == res.bound
