"""The sensing kernel by hand: boundaries, the P_D clamp, slew at the limit, one rule everywhere."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from searchopt.belief import Belief, GridSpec, Motion
from searchopt.evaluate import check_plan
from searchopt.looks import build_looks
from searchopt.plan import AgentPlan, Plan
from searchopt.sensor import TOL, Looks, SensorModel, covers, log_miss, log_nondetect, within

from .helpers import make_problem

S = SensorModel(0.75, 3.0, 0.8, period=15.0, slew_km=0.5)


def test_fov_boundary_is_inside():
    aim = np.array([[1.0, 1.0]])
    # (0.75, 0), (0, -0.75) and the 3-4-5 point (0.45, 0.6) lie exactly r_fov = 0.75 away
    pts = np.array([[1.75, 1.0], [1.0, 0.25], [1.45, 1.6], [1.0 + 0.75 + 1e-6, 1.0], [3.0, 3.0]])
    assert covers(aim, pts, 0.75).tolist() == [[True, True, True, False, False]]
    assert bool(within(0.75**2, 0.75)) and not bool(within((0.75 + 10 * TOL) ** 2, 0.75))


def test_covers_per_look_positions():
    # two looks at the same aim, at epochs where the one particle sits inside, then outside
    pos = np.array([[[0.2, 0.0]], [[0.9, 0.0]]])  # (L, n, 2)
    assert covers(np.zeros((2, 2)), pos, 0.75).tolist() == [[True], [False]]


def test_log_miss_clamp():
    got = log_miss(np.array([0.0, 0.8, 1.0]))
    assert got[0] == 0.0
    assert got[1] == pytest.approx(math.log(0.2))
    # P_D = 1 is clamped to 1 - 1e-15 (which rounds to 1 - 1.00000000000008e-15): finite
    assert got[2] == pytest.approx(math.log(1.0 - (1.0 - 1e-15)))
    assert np.isfinite(got).all()


def test_slew_exactly_at_the_limit():
    last = np.array([1.0, 1.0])
    # 0.5 km per period; two periods allow exactly 1.0 km: (2, 1) and the 3-4-5 point (1.6, 1.8)
    aims = np.array([[2.0, 1.0], [1.6, 1.8], [2.0 + 1e-6, 1.0], [1.0, 1.0]])
    assert S.slew_ok(aims, last, 2).tolist() == [True, True, False, True]
    assert S.slew_ok(aims, last, 1).tolist() == [False, False, False, True]
    assert S.slew_ok(aims, None, 1).all()  # no previous aim: anything goes
    free = SensorModel(0.75, 3.0, 0.8)
    assert free.slew_ok(aims, last, 1).all()  # no slew limit
    # broadcasting: (3, 1, 2) against (1, 2, 2), one gap per pair
    a, b = aims[:3, None], np.array([[[1.0, 1.0], [3.0, 1.0]]])
    assert S.slew_ok(a, b, np.array([[2, 2]])).tolist() == [
        [True, True],
        [True, False],
        [False, True],
    ]
    # without a limit (or a previous aim) the same pairwise shape, all True: (3, 2), not (3, 1)
    for sensor, prev in ((free, b), (S, None)):
        got = sensor.slew_ok(a, prev, np.array([[2, 2]]))
        assert got.shape == (3, 2) and got.all()
    assert free.slew_ok(aims[0], last, np.array([1, 2, 3])).tolist() == [True, True, True]


def test_for_boundary_and_falloff_pd():
    uav = np.array([0.0, 0.0])
    aims = np.array([[3.0, 0.0], [1.8, 2.4], [3.0 + 1e-6, 0.0]])
    assert S.in_for(uav, aims).tolist() == [True, True, False]
    fall = SensorModel(0.75, 3.0, 0.8, range_falloff=0.5)
    # P_D = 0.8 (1 - 0.5 d / 3): d = 1.5 gives 0.6, d = 3 gives 0.4, d = 6 is clamped to 0.4
    got = fall.p_d(uav, np.array([[1.5, 0.0], [0.0, 3.0], [6.0, 0.0]]))
    assert got == pytest.approx([0.6, 0.4, 0.4])


def test_log_nondetect_by_hand():
    grid = GridSpec(3.0, 3.0, 1.0)  # 3 x 3 cells, centres 0.5, 1.5, 2.5
    # one look at (0.5, 0.5), r = 1: cells (0.5, 0.5), (1.5, 0.5), (0.5, 1.5) (the last two
    # exactly on the boundary), not (1.5, 1.5) at sqrt(2)
    part_pos = np.array([[[0.5, 1.5], [2.5, 2.5]], [[0.5, 1.6], [2.5, 2.5]]])
    looks = Looks([0, 1], [[0.5, 0.5], [2.5, 2.0]], [0.5, 0.8])
    out = log_nondetect(grid, part_pos, 1.0, looks)
    l5, l8 = math.log(0.5), math.log(0.2)
    want = np.zeros(9 + 2)
    want[[0, 1, 3]] = l5
    # second look (2.5, 2.0), r = 1: cells (2.5, 1.5) and (2.5, 2.5) at 0.5, (1.5, 1.5) and
    # (1.5, 2.5) at sqrt(1.25) > 1: not covered
    want[[5, 8]] += l8
    want[9] = l5  # particle 0 at epoch 0 sits on look 0's boundary
    want[10] = l8  # particle 1 at epoch 1 is 0.5 from look 1
    assert out == pytest.approx(want)
    with pytest.raises(ValueError, match="epoch 2"):
        log_nondetect(grid, part_pos, 1.0, Looks([2], [[0.5, 0.5]], [0.5]))


def test_looks_record():
    lk = Looks([3, 1], [[0.0, 1.0], [2.0, 3.0]], [0.5, 0.25])
    ep, aims, pd = lk
    assert len(lk) == 2 and ep.tolist() == [3, 1] and aims.shape == (2, 2)
    both = Looks.concat(lk, Looks())
    assert both.epochs.tolist() == [3, 1] and both.p_d.tolist() == [0.5, 0.25]
    assert len(Looks.concat()) == 0 and Looks().aims.shape == (0, 2)
    with pytest.raises(ValueError, match="same length"):
        Looks([1], [[0.0, 0.0], [1.0, 1.0]], [0.5])


def test_belief_scorer_and_tables_agree_on_a_boundary_particle():
    """A particle exactly r_fov from an aim is seen by the belief update, the scorer and the
    candidate table alike (one rule, one tolerance)."""
    pr = make_problem(0, n_particles=2, horizon=1)
    lt = build_looks(pr)
    s0 = int(lt.route_slots(0, 0)[0])
    c = int(lt.slot_ptr[s0])
    aim = lt.cand_aim[c]
    e = int(lt.slot_epoch[s0])
    pos = pr.part_pos.copy()
    pos[e, 0] = aim + np.array([0.6, 0.45])  # |(0.6, 0.45)| = 0.75 = r_fov
    pos[e, 1] = aim + np.array([0.75 + 1e-6, 0.0])  # just outside
    pr2 = replace(pr, part_pos=pos)
    lt2 = build_looks(pr2)
    n = pr2.n_cells
    cov = set(lt2.covered(c).tolist()) if np.allclose(lt2.cand_aim[c], aim) else None
    assert cov is not None and n in cov and n + 1 not in cov
    lg = pr2.log_nondetect(Looks([e], [aim], [0.8]))
    assert lg[n] == pytest.approx(math.log(0.2)) and lg[n + 1] == 0.0
    b = Belief(
        pr2.grid, pr2.cell_w.copy(), pos[e].copy(), np.zeros((2, 2)), pr2.part_w.copy(),
        np.zeros(2, int), Motion(),
    )  # fmt: skip
    _, fp = b.nondetect_factors(aim[None], np.array([0.8]), pr2.sensor.r_fov)
    assert fp == pytest.approx([0.2, 1.0])


def test_scorer_accepts_an_aim_exactly_at_the_for_and_slew_limits():
    pr = make_problem(1, horizon=1, slew=0.5, last_aim=True)
    route = pr.routes(0)[0]
    last = np.asarray(pr.agents[0].last_aim)
    # aim 0.5 km (the slew limit for one period) from last_aim, away from the region's edge
    step = np.array([0.3, 0.4])
    for sign in (1, -1):
        q = last + sign * step
        if 0 <= q[0] <= pr.grid.width and 0 <= q[1] <= pr.grid.height:
            break
    aims = [None] * len(route.epochs)
    aims[0] = (float(q[0]), float(q[1]))
    assert check_plan(pr, Plan((AgentPlan(route.path, tuple(aims)),))) == []
    far = last + 1.001 * step * sign
    aims[0] = (float(far[0]), float(far[1]))
    errs = check_plan(pr, Plan((AgentPlan(route.path, tuple(aims)),)))
    assert any("slew" in e for e in errs)
