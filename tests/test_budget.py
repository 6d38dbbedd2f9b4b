"""The one pair of tolerances, the stall test and exact JSON round trips (issue 9, part 1)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from searchopt.budget import ABS_GAP, REL_GAP, STALL_ROUNDS, Budget, gap_closed
from searchopt.models import cpsat, milp
from searchopt.models.common import Master, optimise
from searchopt.models.jointmodel import T, build_model
from searchopt.problem import HorizonProblem

from .helpers import tiny_problem


def test_gap_test_by_hand() -> None:
    # relative part: B = 0.5, tolerance 5e-7
    assert gap_closed(0.5 - 4e-7, 0.5)
    assert not gap_closed(0.5 - 6e-7, 0.5)
    # absolute part: B = 1e-8, relative tolerance 1e-14 < 1e-12 = absolute
    assert gap_closed(1e-8 - 9e-13, 1e-8)
    assert not gap_closed(1e-8 - 2e-12, 1e-8)
    assert gap_closed(0.1, 0.2, rel_gap=0.0, abs_gap=0.1)
    assert (REL_GAP, ABS_GAP) == (Budget().rel_gap, Budget().abs_gap)


@pytest.mark.parametrize(
    "bad",
    [
        {"time_limit": 0},
        {"time_limit": math.inf},
        {"time_limit": math.nan},
        {"rel_gap": -1e-6},
        {"abs_gap": math.nan},
        {"threads": 0},
    ],
)
def test_budget_rejects_bad_values(bad: dict[str, float]) -> None:
    with pytest.raises(ValueError):
        Budget(**bad)  # type: ignore[arg-type]


class StuckBackend:
    """A master that always returns the warm start and a bound just out of reach."""

    def __init__(self, md, lift: float) -> None:  # type: ignore[no-untyped-def]
        self.md, self.lift, self.calls = md, lift, 0

    def set_objective(self, c: np.ndarray) -> None:
        pass

    def add_rows(self, rows: list[object]) -> None:
        pass

    def solve(
        self, time_limit: float, start: np.ndarray | None, rel_gap: float, abs_gap: float
    ) -> Master:
        self.calls += 1
        assert start is not None
        v = start.copy()
        v[self.md.kind == T] += self.lift  # over-estimated group values: cuts every round
        return Master("optimal", v, float(self.md.c_reward @ start) + self.lift)


def test_stalled_loop_ends_with_the_proven_bound_and_never_optimal() -> None:
    pr = tiny_problem(3, 1, 2, objective="reward", falloff=0.4)
    md = build_model(pr)
    assert (md.kind == T).any()
    lift = 1e-4  # far above the tolerance: the gap can never close
    be = StuckBackend(md, lift)
    res = optimise(md, be, Budget(time_limit=60), "stuck", 0.0)
    assert res.status == "feasible"
    assert "stalled" in res.info["reason"]
    assert be.calls == STALL_ROUNDS + 1  # one round to set the bound, then STALL_ROUNDS still
    assert res.bound is not None and res.bound - res.objective > 0.5 * lift


def test_saved_instance_is_the_same_problem() -> None:
    """JSON keeps every float (repr), so a reloaded instance solves exactly like the original."""
    pr = tiny_problem(5, 1, 3, objective="reward", falloff=0.4, moving=True)
    again = HorizonProblem.from_dict(json.loads(json.dumps(pr.to_dict())))
    assert np.array_equal(again.part_pos, pr.part_pos)
    assert np.array_equal(again.cell_w, pr.cell_w)
    one = Budget(time_limit=30, threads=1)  # one worker: CP-SAT's portfolio is not deterministic
    for mod in (milp, cpsat):
        a, b = mod.solve(pr, one), mod.solve(again, one)
        assert a.status == b.status == "optimal"
        assert a.objective == b.objective and a.bound == b.bound
        assert a.info["iterations"] == b.info["iterations"]


@pytest.mark.parametrize(
    ("backend", "options", "message"),
    [
        (milp, {"no_such_option": 1}, "options: no_such_option: not a HiGHS option"),
        (milp, {"presolve": 5}, "options: presolve: not a HiGHS option, or 5 is not a valid"),
        (cpsat, {"no_such_option": 1}, "options: no_such_option: not a CP-SAT parameter"),
        (cpsat, {"cut_level": "x"}, "options: cut_level: 'x' is not a valid value"),
    ],
)
def test_bad_backend_options_are_refused_by_name(
    backend: object, options: dict[str, object], message: str
) -> None:
    pr = tiny_problem(0, agents=2, horizon=2, objective="rate")
    with pytest.raises(ValueError, match=message):
        backend.solve(pr, Budget(time_limit=5, options=options))  # type: ignore[attr-defined]


def test_valid_backend_options_pass_the_check() -> None:
    pr = tiny_problem(0, agents=2, horizon=2, objective="rate")
    assert milp.solve(pr, Budget(time_limit=5, options={"mip_rel_gap": 1e-7})).status == "optimal"
    res = cpsat.solve(pr, Budget(time_limit=5, options={"cut_level": 0}))
    assert res.status == "optimal"
