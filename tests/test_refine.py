"""Continuous aim refinement (searchopt.refine) against hand-worked optima, scored by evaluate."""

from __future__ import annotations

import numpy as np
import pytest

import searchopt as so
from searchopt.belief import GridSpec
from searchopt.budget import Budget
from searchopt.evaluate import PlanError, check_plan, evaluate
from searchopt.plan import AgentPlan, Plan
from searchopt.problem import AgentState, HorizonProblem, SensorModel
from searchopt.refine import covered_cells, refine_aims, trial_points

from .helpers import make_problem, tiny_graph

P = 0.8


def two_cell_problem(**kw) -> HorizonProblem:
    """Two adjacent 1 km cells of weight 0.5, centres (0.5, 0.5) and (1.5, 0.5), r_fov 0.7.

    A FOV on a candidate aim (a cell centre; no particles, so no cloud centres) holds one weighted
    centre, 1 km from the other; one aimed within 0.7 km of both, e.g. at (0.85, 0.5), holds
    both. Agent at v0 = (0.5, 0.5), horizon 1: paths (0, 1) with 2 epochs and (0, 5) with 4,
    from every one of which both centres and the midpoint lie inside the FOR (3 km).
    """
    grid = GridSpec(4.0, 4.0, 1.0)
    cell_w = np.zeros(grid.n)
    cell_w[[0, 1]] = 0.5
    args = dict(
        grid=grid,
        sensor=SensorModel(0.7, 3.0, P, period=15.0),
        speed=0.05,
        horizon=1,
        objective="reward",
        graph=tiny_graph(),
        agents=(AgentState((0.5, 0.5), (0,), None),),
        cell_w=cell_w,
        part_w=np.zeros(0),
        part_pos=np.zeros((8, 0, 2)),
        part_track=np.zeros(0, int),
    )
    args.update(kw)
    return HorizonProblem(**args)


def test_two_cells_refinement_beats_the_discrete_optimum():
    pr = two_cell_problem()
    assert [len(r.epochs) for r in pr.routes(0)] == [2, 4]
    res = so.solve(pr, "milp", Budget(time_limit=60))
    assert res.status == "optimal"
    # discrete: 4 looks of one cell each, best split 2 + 2: 2 * 0.5 * (1 - 0.2^2) = 0.96
    assert res.objective == pytest.approx(2 * 0.5 * (1 - (1 - P) ** 2))
    out = refine_aims(pr, res.plan)
    # continuous: every look covers both cells: 1 - 0.2^4, the most 4 looks can detect
    assert out.start.objective == pytest.approx(0.96)
    assert out.final.objective == pytest.approx(1 - (1 - P) ** 4)
    assert out.gain == pytest.approx((1 - 0.2**4) / 0.96 - 1)
    assert check_plan(pr, out.plan) == []
    assert evaluate(pr, out.plan).objective == out.final.objective
    assert len(out.final.off_candidate) == 4  # every aim left the cell centres
    for q in out.plan.agents[0].aims:
        assert q is not None and np.hypot(q[0] - 0.5, q[1] - 0.5) <= 0.7 + 1e-9
        assert np.hypot(q[0] - 1.5, q[1] - 0.5) <= 0.7 + 1e-9


def test_one_cell_cannot_gain():
    # with one weighted cell the centre aim already covers all there is: no move may pay
    pr = two_cell_problem(cell_w=np.eye(16)[0])
    res = so.solve(pr, "milp", Budget(time_limit=60))
    out = refine_aims(pr, res.plan)
    assert out.final.objective == out.start.objective == pytest.approx(1 - 0.2**4)
    assert out.moves == 0 and out.plan == res.plan


def test_slew_limit_is_kept():
    # a 0.2 km slew limit per period: the looks may creep toward the midpoint only that fast
    pr = two_cell_problem(sensor=SensorModel(0.7, 3.0, P, period=15.0, slew_km=0.2))
    res = so.solve(pr, "milp", Budget(time_limit=60))
    out = refine_aims(pr, res.plan)
    assert check_plan(pr, out.plan) == []
    assert out.final.objective >= out.start.objective
    aims = [q for q in out.plan.agents[0].aims if q is not None]
    steps = np.hypot(*np.diff(np.array(aims), axis=0).T)
    assert np.all(steps <= 0.2 + 1e-9)


def test_trial_points_stay_in_for_and_region():
    pts = trial_points(np.array([0.1, 3.9]), 2.0, np.array([0.5, 3.5]), 1.0, np.array([4.0, 4.0]))
    assert pts.shape == (8, 2)
    assert np.all(np.hypot(*(pts - [0.5, 3.5]).T) <= 1.0 + 1e-12)
    assert np.all((pts >= 0) & (pts <= 4.0))


@pytest.mark.parametrize("seed", range(4))
def test_never_worse_and_feasible_on_random_instances(seed):
    pr = make_problem(
        seed,
        n_agents=2,
        n_particles=6,
        objective="rate" if seed % 2 else "reward",
        slew=1.0 if seed >= 2 else None,
        last_aim=seed >= 2,
        n_fixed=seed % 2,
    )
    res = so.solve(pr, "coupled")
    out = refine_aims(pr, res.plan, sweeps=2)
    assert out.start.objective == pytest.approx(res.objective)
    assert out.final.objective >= out.start.objective
    assert check_plan(pr, out.plan) == []
    assert [ap.path for ap in out.plan.agents] == [ap.path for ap in res.plan.agents]
    # idle epochs stay idle
    for ap0, ap1 in zip(res.plan.agents, out.plan.agents, strict=True):
        assert [q is None for q in ap0.aims] == [q is None for q in ap1.aims]


def test_infeasible_start_is_refused():
    pr = make_problem(0)
    bad = Plan((AgentPlan(pr.routes(0)[0].path, ((99.0, 99.0),) * len(pr.routes(0)[0].epochs)),))
    with pytest.raises(PlanError):
        refine_aims(pr, bad)


def test_keep_cells_forbids_the_two_cell_aim():
    # the whole gain of the two-cell instance is cell crediting: with the cells held, none is left
    pr = two_cell_problem()
    res = so.solve(pr, "milp", Budget(time_limit=60))
    out = refine_aims(pr, res.plan, keep_cells=True)
    assert out.final.objective == pytest.approx(0.96) and out.gain == pytest.approx(0.0)


def test_keep_cells_still_gains_on_particles():
    # cell 0 (centre C = (0.5, 0.5), weight 0.5) and two particles of 0.25, each its own track
    # (so its own cloud centre), on an equilateral triangle of side 1.1 with C: every candidate
    # aim covers one of the three (the zero-weight cell centres near them reach one particle at
    # most), while aims near the circumcentre (circumradius 0.635 < r_fov) cover all three, and
    # aims between C and a particle two, the cell still in view: a gain with the cells held
    h = 1.1 * np.sqrt(3) / 2
    pos = np.tile(np.array([[1.6, 0.5], [1.05, 0.5 + h]]), (8, 1, 1))
    pr = two_cell_problem(
        cell_w=0.5 * np.eye(16)[0],
        part_w=np.array([0.25, 0.25]),
        part_pos=pos,
        part_track=np.array([0, 1]),
    )
    assert covered_cells(pr, np.array([[0.5, 0.5], [1.0, 0.5], [3.5, 3.5]])) == [
        frozenset({0}),
        frozenset({0}),
        frozenset(),
    ]
    res = so.solve(pr, "milp", Budget(time_limit=60))
    out = refine_aims(pr, res.plan, keep_cells=True)
    assert out.final.objective > out.start.objective
    assert check_plan(pr, out.plan) == []
    for q0, q1 in zip(res.plan.agents[0].aims, out.plan.agents[0].aims, strict=True):
        if q0 is not None:
            assert covered_cells(pr, np.array([q1])) == covered_cells(pr, np.array([q0]))
