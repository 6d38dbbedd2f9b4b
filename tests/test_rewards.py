"""Rewards eqs (11)-(18) by hand, and `evaluate` against a brute-force loop over looks."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from searchopt.belief import GridSpec
from searchopt.evaluate import PlanError, check_plan, element_weights, evaluate
from searchopt.looks import build_looks
from searchopt.plan import AgentPlan, Plan
from searchopt.planners.gbmps import for_scores
from searchopt.problem import AgentState, HorizonProblem, SensorModel

from .helpers import CELL, make_problem, random_plan, ref_centres, ref_evaluate, tiny_graph

# Hand instance. R = 4 x 4 km, s = 1.0607 -> 3 x 3 cells of 4/3 km, centres 2/3, 2, 10/3.
# Weighted elements: cell A = #0 at (2/3, 2/3) w 0.3; cell B = #4 at (2, 2) w 0.2;
# particle p0 at (0.8, 0.6) w 0.25 (0.149 km from A's centre: inside FOV(A), r_fov = 0.75);
# particle p1 at (3.2, 3.4) w 0.25. Total mass 1. P_D = 0.8.
# Agent at v0 = (0.5, 0.5), nothing committed, horizon 1: paths (0, 1) and (0, 5).
# step = 0.05 km/s * 15 s = 0.75 km: route (0, 1) has epochs 0, 1 at (0.5, .5), (1.25, .5);
# route (0, 5) has epochs 0..3 at (0.5, 0.5), (0.5, 1.25), (0.5, 2), (0.5, 2.75).
A = (2 / 3, 2 / 3)
B = (2.0, 2.0)
P0 = (0.8, 0.6)
P1 = (3.2, 3.4)
P = 0.8


def hand_problem(n_agents: int = 1, moving: bool = False, **kw) -> HorizonProblem:
    grid = GridSpec(4.0, 4.0, CELL)
    assert (grid.nx, grid.ny) == (3, 3)
    cell_w = np.zeros(9)
    cell_w[0], cell_w[4] = 0.3, 0.2
    pos = np.tile(np.array([P0, P1]), (8, 1, 1))
    if moving:  # p0 leaves FOV(A) from epoch 1 on (0.93 km from A's centre)
        pos[1:, 0] = (1.6, 0.6)
    args = dict(
        grid=grid,
        sensor=SensorModel(0.75, 3.0, P, period=15.0),
        speed=0.05,
        horizon=1,
        objective="reward",
        graph=tiny_graph(),
        agents=tuple(AgentState((0.5, 0.5), (0,), None) for _ in range(n_agents)),
        cell_w=cell_w,
        part_w=np.array([0.25, 0.25]),
        part_pos=pos,
        part_track=np.array([0, 1]),
    )
    args.update(kw)
    return HorizonProblem(**args)


def one(aims, path=(0, 1)) -> AgentPlan:
    return AgentPlan(path, tuple(aims))


def test_hand_instance_geometry():
    pr = hand_problem()
    c = ref_centres(pr)
    assert c[0] == pytest.approx(A) and c[4] == pytest.approx(B)
    np.testing.assert_allclose(pr.cell_centres, np.array(c))
    assert pr.candidate_paths(0) == [(0, 1), (0, 5)]
    assert pr.route_for(0, (0, 1)).epochs.tolist() == [0, 1]


def test_task_reward_eq11_and_update_eq12_in_look_table():
    pr = hand_problem()
    lt = build_looks(pr)
    u = lt.w.copy()
    s0 = int(lt.node_slots[0][1][0])  # first slot of node (1,): epoch 0 at (0.5, 0.5)
    lo, hi = int(lt.slot_ptr[s0]), int(lt.slot_ptr[s0 + 1])
    aims = lt.cand_aim[lo:hi]
    g = lt.gains(u, lo, hi)
    ia = int(np.flatnonzero(np.all(np.isclose(aims, A), axis=1))[0])
    ib = int(np.flatnonzero(np.all(np.isclose(aims, B), axis=1))[0])
    # eq (11): aim at A covers A and p0: 0.8 * (0.3 + 0.25) = 0.44; aim at B: 0.8 * 0.2 = 0.16
    assert g[ia] == pytest.approx(0.44)
    assert g[ib] == pytest.approx(0.16)
    # every candidate lies in the FOR and covers some weight; p1 (4.0 km away) is not a candidate
    assert np.all(np.hypot(*(aims - [0.5, 0.5]).T) <= 3.0 + 1e-9)
    assert not np.any(np.all(np.isclose(aims, P1), axis=1))
    assert np.all(g > 0)
    # eq (12): after the look, A and p0 keep 0.2 of their mass: 0.8 * (0.06 + 0.05) = 0.088
    lt.apply(u, lo + ia)
    assert u[0] == pytest.approx(0.06) and u[9] == pytest.approx(0.05)
    assert lt.gains(u, lo, hi)[ia] == pytest.approx(0.088)


def test_schedule_reward_eq13_14_same_cell_twice():
    pr = hand_problem()
    # w = 0.55 under FOV(A) seen twice: w p + w p (1 - p) = 0.44 + 0.088 = w (1 - 0.2^2) = 0.528
    ev = evaluate(pr, Plan((one([A, A]),)))
    assert ev.reward == pytest.approx(0.55 * P + 0.55 * P * (1 - P))
    assert ev.reward == pytest.approx(0.55 * (1 - (1 - P) ** 2)) == pytest.approx(0.528)
    # disjoint looks add: 0.44 + 0.16
    assert evaluate(pr, Plan((one([A, B]),))).reward == pytest.approx(0.60)
    assert evaluate(pr, Plan((one([None, B]),))).reward == pytest.approx(0.16)
    assert evaluate(pr, Plan((one([None, None]),))).reward == 0.0


def test_schedule_reward_uses_element_positions_at_the_look_epoch():
    pr = hand_problem(moving=True)
    # epoch 1: p0 has left FOV(A); second look only sees A's remaining 0.3 * 0.2
    ev = evaluate(pr, Plan((one([A, A]),)))
    assert ev.reward == pytest.approx(0.44 + P * 0.3 * 0.2)  # 0.488
    # and a look at p0's new position at epoch 1 sees p0's remaining 0.25 * 0.2 only
    ev = evaluate(pr, Plan((one([A, (1.6, 0.6)]),)))
    assert ev.reward == pytest.approx(0.44 + P * 0.25 * 0.2)


def test_sequential_conditioning_eq16():
    pr = hand_problem(n_agents=2)
    plan = Plan((one([A, None]), one([A, None])))
    ev = evaluate(pr, plan)
    # agent 2 looks where agent 1 looked: w (1 - p) p = 0.55 * 0.2 * 0.8 = 0.088
    assert ev.agent_reward == pytest.approx((0.44, 0.55 * (1 - P) * P))
    assert ev.reward == pytest.approx(0.528)
    # eq 16 conditions agent 2 on all of agent 1's tasks, including ones at later epochs
    ev = evaluate(pr, Plan((one([None, A]), one([A, None]))))
    assert ev.agent_reward == pytest.approx((0.44, 0.088))


def test_fixed_looks_condition_weights_eq15():
    pr = hand_problem(fixed_epoch=np.array([0]), fixed_aim=np.array([A]), fixed_pd=np.array([0.5]))
    w = element_weights(pr)
    assert w[0] == pytest.approx(0.15) and w[9] == pytest.approx(0.125)
    assert w[4] == pytest.approx(0.2) and w[10] == pytest.approx(0.25)
    assert evaluate(pr, Plan((one([A, None]),))).reward == pytest.approx(P * 0.275)
    assert build_looks(pr).w == pytest.approx(w)


def test_range_dependent_pd():
    pr = hand_problem(sensor=SensorModel(0.75, 3.0, P, range_falloff=0.5, period=15.0))
    # aim at B from (0.5, 0.5): d = 1.5 sqrt(2), P_D = 0.8 (1 - 0.5 d / 3)
    pd = P * (1 - 0.5 * 1.5 * math.sqrt(2) / 3)
    assert evaluate(pr, Plan((one([B, None]),))).reward == pytest.approx(0.2 * pd)
    # from (1.25, 0.5) at epoch 1 the range is shorter
    pd1 = P * (1 - 0.5 * math.hypot(0.75, 1.5) / 3)
    assert evaluate(pr, Plan((one([None, B]),))).reward == pytest.approx(0.2 * pd1)


def test_for_path_reward_eq17():
    pr = hand_problem(n_agents=2)
    lt = build_looks(pr)
    # FOR(P): every point within r_for = 3 of the flown curve, elements at their current place.
    # Route (0, 1), segment (0.5, .5)-(2, .5): A, B, p0, not p1 (3.14 km from (2, 0.5)).
    # Route (0, 5), segment (0.5, .5)-(0.5, 3.5): p1 is 2.7 km from (0.5, 3.4): all the mass.
    sc = for_scores(pr, 0, lt.w.copy())
    assert sc == pytest.approx([P * 0.75, P * 1.0])
    # conditioned on agent 1 having looked at A once: A and p0 keep 20 %
    u = lt.w.copy()
    s0 = int(lt.node_slots[0][1][0])
    lo, hi = int(lt.slot_ptr[s0]), int(lt.slot_ptr[s0 + 1])
    c = lo + int(np.flatnonzero(np.all(np.isclose(lt.cand_aim[lo:hi], A), axis=1))[0])
    lt.apply(u, c)
    assert for_scores(pr, 1, u) == pytest.approx(
        [P * (0.06 + 0.2 + 0.05), P * (0.06 + 0.2 + 0.05 + 0.25)]
    )


def test_rate_objective_eq18():
    pr = hand_problem(objective="rate")
    ev = evaluate(pr, Plan((one([A, B]),)))
    assert ev.flight_time_s == pytest.approx(1.5 / 0.05)
    assert ev.objective == pytest.approx(0.60 / 30.0)
    ev = evaluate(pr, Plan((one([A, None, None, None], path=(0, 5)),)))
    assert ev.flight_time_s == pytest.approx(60.0)
    assert ev.objective == pytest.approx(0.44 / 60.0)


# ---- evaluate vs brute force ------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(8))
def test_evaluate_matches_brute_force(seed):
    rng = np.random.default_rng(100 + seed)
    pr = make_problem(
        seed,
        n_agents=int(rng.integers(1, 4)),
        n_particles=int(rng.integers(0, 8)),
        n_fixed=int(rng.integers(0, 4)),
        falloff=float(rng.choice([0.0, 0.4])),
        objective=str(rng.choice(["rate", "reward"])),
        scale=1.5,
    )
    for _ in range(6):
        plan = random_plan(pr, rng)
        ev = evaluate(pr, plan)
        reward, agent_r, time = ref_evaluate(pr, plan)
        assert ev.reward == pytest.approx(reward, rel=1e-9, abs=1e-12)
        assert ev.agent_reward == pytest.approx(agent_r, rel=1e-9, abs=1e-12)
        assert ev.flight_time_s == pytest.approx(time)
        want = reward if pr.objective == "reward" else reward / time
        assert ev.objective == pytest.approx(want, rel=1e-9, abs=1e-15)
        assert 0.0 <= ev.reward <= float(pr.cell_w.sum() + pr.part_w.sum()) + 1e-12


@pytest.mark.parametrize("seed", range(4))
def test_team_reward_independent_of_agent_order(seed):
    rng = np.random.default_rng(seed)
    pr = make_problem(seed, n_agents=3, n_particles=5, n_fixed=2, scale=1.2)
    perm = [2, 0, 1]
    pr2 = replace(pr, agents=tuple(pr.agents[i] for i in perm))
    for _ in range(4):
        plan = random_plan(pr, rng)
        plan2 = Plan(tuple(plan.agents[i] for i in perm))
        e1, e2 = evaluate(pr, plan), evaluate(pr2, plan2)
        assert e1.reward == pytest.approx(e2.reward, rel=1e-12)
        assert sum(e1.agent_reward) == pytest.approx(e1.reward)
        assert e1.flight_time_s == pytest.approx(e2.flight_time_s)


# ---- infeasible plans ------------------------------------------------------------------------
def test_infeasible_plans_raise():
    pr = hand_problem(n_agents=1)
    good = Plan((one([A, B]),))
    assert check_plan(pr, good) == []
    bad = {
        "outside the FOR": Plan((one([(3.9, 3.9), None]),)),  # 4.8 km from (0.5, 0.5)
        "outside the region": Plan((one([(-0.4, 0.5), None]),)),
        "not a candidate": Plan((one([None, None], path=(0, 2)),)),  # 0-2 is not an edge
        "entries": Plan((one([A]),)),  # 1 aim, route has 2
        "agents": Plan((one([A, B]), one([A, B]))),
    }
    for msg, plan in bad.items():
        errs = check_plan(pr, plan)
        assert errs and any(msg in e for e in errs), (msg, errs)
        with pytest.raises(PlanError):
            evaluate(pr, plan)
    pr3 = make_problem(0, n_agents=1, horizon=2)
    with pytest.raises(PlanError, match="candidate"):  # U-turn 0 -> 1 -> 0 is no candidate
        evaluate(pr3, Plan((AgentPlan((0, 1, 0), (None,) * 4),)))


def test_slew_limit():
    pr = hand_problem(sensor=SensorModel(0.75, 3.0, P, period=15.0, slew_km=0.5), horizon=1)
    pr = replace(pr, graph=pr.graph)  # route (0, 5): 4 epochs, at most 0.5 km per epoch
    path = (0, 5)
    ok = [(0.5, 0.5), None, (0.5, 1.5), (0.9, 1.8)]  # 1.0 km over 2 epochs, 0.5 over 1
    assert check_plan(pr, Plan((one(ok, path),))) == []
    broken = [(0.5, 0.5), (0.5, 1.2), None, None]  # 0.7 km in one epoch
    errs = check_plan(pr, Plan((one(broken, path),)))
    assert any("slew" in e for e in errs)
    with pytest.raises(PlanError, match="slew"):
        evaluate(pr, Plan((one(broken, path),)))
    # the agent's last aim (epoch -1) constrains the first aim: 1 epoch -> 0.5 km
    pr_l = replace(pr, agents=(AgentState((0.5, 0.5), (0,), None, (0.5, 0.5)),))
    assert check_plan(pr_l, Plan((one([(0.9, 0.5), None, None, None], path),))) == []
    assert check_plan(pr_l, Plan((one([None, (1.4, 0.5), None, None], path),))) == []
    assert check_plan(pr_l, Plan((one([(1.1, 0.5), None, None, None], path),)))
