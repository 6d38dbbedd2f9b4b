"""Schedulers (tree_greedy, assignment, improve) and GBMPS path choice, against brute force."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from searchopt.evaluate import evaluate
from searchopt.looks import build_looks
from searchopt.plan import AgentPlan, Plan
from searchopt.planners.gbmps import plan_gbmps
from searchopt.planners.schedule import (
    assignment,
    assignment_applies,
    improve,
    schedule_value,
    tree_greedy,
)

from .helpers import (
    make_problem,
    ref_centres,
    ref_covered,
    ref_evaluate,
    ref_polyline,
    ref_route,
    ref_weights,
)
from .test_rewards import hand_problem


def _plan_from_choice(lt, a, r, choice):
    route = lt.problem.routes(a)[r]
    aims = tuple(None if c < 0 else tuple(map(float, lt.cand_aim[c])) for c in choice)
    return AgentPlan(route.path, aims)


# ---- assignment: exact on one-element-per-task routes ----------------------------------------
def _brute_best_cells(pr, a, path):
    """Best schedule value over every aim-or-idle choice per epoch: cells only, 1 cell per look.

    Aims are the weighted cell centres inside the FOR of the UAV at each epoch; a cell seen n
    times yields w (1 - (1 - p)^n)."""
    epochs, uavs, _ = ref_route(pr, a, path)
    cen = ref_centres(pr)
    weighted = [i for i in range(len(cen)) if pr.cell_w[i] > 0]
    opts = [[None] + [i for i in weighted if math.dist(cen[i], q) <= pr.sensor.r_for] for q in uavs]
    p = pr.sensor.p_detect
    best = 0.0
    for combo in itertools.product(*opts):
        n = {}
        for i in combo:
            if i is not None:
                n[i] = n.get(i, 0) + 1
        best = max(best, sum(pr.cell_w[i] * (1 - (1 - p) ** k) for i, k in n.items()))
    return best


@pytest.mark.parametrize("seed", range(6))
def test_assignment_equals_brute_force(seed):
    rng = np.random.default_rng(seed)
    pr = make_problem(
        seed,
        n_particles=0,
        n_weighted_cells=int(rng.integers(2, 4)),
        horizon=2,
        scale=1.5,
        p_detect=float(rng.uniform(0.3, 0.95)),
    )
    lt = build_looks(pr)
    u0 = lt.w.copy()
    for r, route in enumerate(pr.routes(0)):
        slots = lt.route_slots(0, r)
        assert assignment_applies(lt, slots)
        val, choice = assignment(lt, slots, u0)
        want = _brute_best_cells(pr, 0, route.path)
        assert val == pytest.approx(want, rel=1e-9, abs=1e-12)
        # the choice realises the value, by the look table and by the independent scorer
        assert schedule_value(lt, choice, u0) == pytest.approx(want, rel=1e-9, abs=1e-12)
        plan = Plan((_plan_from_choice(lt, 0, r, choice),))
        assert ref_evaluate(pr, plan)[0] == pytest.approx(want, rel=1e-9, abs=1e-12)


def test_assignment_on_route_without_epochs():
    lt = build_looks(make_problem(0, n_particles=0))
    empty = np.zeros(0, int)
    assert assignment_applies(lt, empty)
    val, choice = assignment(lt, empty, lt.w.copy())
    assert val == 0.0 and len(choice) == 0


def test_assignment_not_applicable_when_tasks_overlap():
    pr = make_problem(0, n_particles=6, scale=1.0)  # particles: a task covers several elements
    lt = build_looks(pr)
    assert not any(assignment_applies(lt, lt.route_slots(0, r)) for r in range(len(pr.routes(0))))
    pr2 = make_problem(0, n_particles=0, slew=1.0)
    lt2 = build_looks(pr2)
    assert not assignment_applies(lt2, lt2.route_slots(0, 0))


# ---- improve never decreases value -----------------------------------------------------------
@pytest.mark.parametrize("seed", range(6))
def test_improve_never_decreases(seed):
    rng = np.random.default_rng(seed)
    slew = None if seed % 2 == 0 else 1.2
    pr = make_problem(seed, n_agents=2, n_particles=6, scale=1.3, slew=slew, n_fixed=2)
    lt = build_looks(pr)
    u0 = lt.w.copy()
    for a in range(2):
        for r in range(len(pr.routes(a))):
            slots = lt.route_slots(a, r)
            for _ in range(3):
                choice = np.full(len(slots), -1)
                if slew is None:  # random start (slew-free, so any candidates are feasible)
                    for k, s in enumerate(slots):
                        lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                        if hi > lo and rng.random() < 0.7:
                            choice[k] = int(rng.integers(lo, hi))
                before = schedule_value(lt, choice, u0)
                new = improve(lt, a, slots, choice, u0)
                after = schedule_value(lt, new, u0)
                assert after >= before - 1e-12
                for k, c in enumerate(new):  # each task stays in its own epoch's slot
                    s = slots[k]
                    assert c == -1 or lt.slot_ptr[s] <= c < lt.slot_ptr[s + 1]
                plan = [
                    AgentPlan(pr.routes(b)[0].path, (None,) * len(pr.routes(b)[0].epochs))
                    for b in range(2)
                ]
                plan[a] = _plan_from_choice(lt, a, r, new)
                ev = evaluate(pr, Plan(tuple(plan)))  # feasible (slew too) and same value
                assert ev.agent_reward[a] == pytest.approx(after, rel=1e-9, abs=1e-12)


def test_improve_reaches_single_change_local_optimum():
    pr = make_problem(2, n_agents=1, n_particles=6, scale=1.3, n_fixed=1)
    lt = build_looks(pr)
    u0 = lt.w.copy()
    for r in range(len(pr.routes(0))):
        slots = lt.route_slots(0, r)
        start = np.full(len(slots), -1)
        new = improve(lt, 0, slots, start, u0, max_passes=100)
        best = schedule_value(lt, new, u0)
        assert best > 0
        for k, s in enumerate(slots):  # no single epoch's task can be changed for the better
            for c in range(int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])):
                alt = new.copy()
                alt[k] = c
                assert schedule_value(lt, alt, u0) <= best + 1e-12


# ---- tree_greedy route rewards = evaluate of the single-agent plans --------------------------
@pytest.mark.parametrize("seed", range(6))
def test_tree_greedy_rewards_match_evaluate(seed):
    slew = None if seed % 3 else 1.0
    pr = make_problem(
        seed,
        n_agents=1,
        n_particles=5,
        horizon=2 + seed % 2,
        scale=1.4,
        n_fixed=seed % 3,
        slew=slew,
        falloff=0.3 * (seed % 2),
        last_aim=slew is not None,
    )
    lt = build_looks(pr)
    rewards, choices = tree_greedy(lt, 0, lt.w.copy())
    assert len(rewards) == len(pr.routes(0))
    for r, route in enumerate(pr.routes(0)):
        plan = Plan((_plan_from_choice(lt, 0, r, choices[r]),))
        assert len(choices[r]) == len(route.epochs)
        assert evaluate(pr, plan).reward == pytest.approx(rewards[r], rel=1e-9, abs=1e-12)
        assert ref_evaluate(pr, plan)[0] == pytest.approx(rewards[r], rel=1e-9, abs=1e-12)


def test_tree_greedy_by_hand():
    # hand instance (see test_rewards): route (0, 1), epochs 0 and 1. Greedy epoch 0: A + p0
    # (0.44) beats B (0.16); epoch 1: B (0.16) beats A again (0.088): 0.60.
    # Route (0, 5): epochs 0..3, then also p1 (0.8 * 0.25 = 0.2) and a third look:
    # 0.44 + 0.2 + 0.16 + 0.088 = 0.888.
    pr = hand_problem()
    lt = build_looks(pr)
    rewards, _ = tree_greedy(lt, 0, lt.w.copy())
    assert rewards == pytest.approx([0.60, 0.888])


# ---- GBMPS path choice vs brute force over candidate paths ----------------------------------
def _seg_dist(x, p, q) -> float:
    dx, dy = q[0] - p[0], q[1] - p[1]
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((x[0] - p[0]) * dx + (x[1] - p[1]) * dy) / L2))
    return math.dist(x, (p[0] + t * dx, p[1] + t * dy))


def _ref_for_reward(pr, a, path, u):
    """Eq (17): P_D times the mass within r_for of the flown curve (committed part + path),
    elements at their current positions x(k) (particles at epoch 0)."""
    pts = ref_polyline(pr, a, path)
    segs = list(zip(pts[:-1], pts[1:], strict=True)) or [(pts[0], pts[0])]
    el = ref_centres(pr) + [tuple(pr.part_pos[0, j]) for j in range(len(pr.part_w))]
    r = pr.sensor.r_for
    inside = [i for i, x in enumerate(el) if min(_seg_dist(x, p, q) for p, q in segs) <= r]
    return pr.sensor.p_detect * sum(u[i] for i in inside)


def _apply_plan(pr, a, ap, u):
    epochs, uavs, _ = ref_route(pr, a, ap.path)
    for k, q in enumerate(ap.aims):
        if q is not None:
            for i in ref_covered(pr, epochs[k], q):
                u[i] *= 1.0 - pr.sensor.p_detect


def _time(pr, a, path):
    return ref_route(pr, a, path)[2] / pr.speed


@pytest.mark.parametrize("objective", ["rate", "reward"])
@pytest.mark.parametrize("seed", range(4))
def test_decoupled_picks_best_for_path(seed, objective):
    pr = make_problem(
        seed, n_agents=3, n_particles=6, scale=2.0, objective=objective, n_fixed=seed % 2
    )
    plan = plan_gbmps(pr, "decoupled")
    u = ref_weights(pr)
    for a, ap in enumerate(plan.agents):

        def score(path, a=a):
            s = _ref_for_reward(pr, a, path, u)
            return s / _time(pr, a, path) if objective == "rate" else s

        best = max(score(p) for p in pr.candidate_paths(a))
        assert score(ap.path) == pytest.approx(best, rel=1e-9, abs=1e-15)
        _apply_plan(pr, a, ap, u)  # agent a+1 is conditioned on agent a's schedule (eq 15)
    assert evaluate(pr, plan).reward > 0


def test_decoupled_by_hand():
    # FOR rewards (test_rewards): route (0, 1) 0.6 over 30 s, route (0, 5) 0.8 over 60 s
    assert plan_gbmps(hand_problem(objective="rate"), "decoupled").agents[0].path == (0, 1)
    assert plan_gbmps(hand_problem(objective="reward"), "decoupled").agents[0].path == (0, 5)


@pytest.mark.parametrize("objective", ["rate", "reward"])
@pytest.mark.parametrize("seed", range(4))
def test_coupled_picks_best_greedy_path(seed, objective):
    pr = make_problem(
        seed, n_agents=2, n_particles=6, scale=2.0, objective=objective, n_fixed=seed % 2
    )
    lt = build_looks(pr)
    plan = plan_gbmps(pr, "coupled")
    # replay the sequential conditioning independently of the planner's u
    prev: list[AgentPlan] = []
    for a, ap in enumerate(plan.agents):
        lt_u = lt.w.copy()
        for b, bp in enumerate(prev):
            for k, q in enumerate(bp.aims):
                if q is not None:
                    s = lt.route_slots(b, [r.path for r in pr.routes(b)].index(bp.path))[k]
                    lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                    c = lo + int(
                        np.flatnonzero(np.all(np.isclose(lt.cand_aim[lo:hi], q), axis=1))[0]
                    )
                    lt.apply(lt_u, c)
        rewards, _ = tree_greedy(lt, a, lt_u)
        times = np.array([_time(pr, a, r.path) for r in pr.routes(a)])
        val = rewards / times if objective == "rate" else rewards
        chosen = [r.path for r in pr.routes(a)].index(ap.path)
        assert val[chosen] == pytest.approx(val.max(), rel=1e-9)
        # the final schedule on the chosen path is worth at least every path's greedy value
        sub = [AgentPlan(bp.path, (None,) * len(bp.aims)) for bp in plan.agents]
        for b in range(a + 1):
            sub[b] = plan.agents[b]
        _, agent_r, _ = ref_evaluate(pr, Plan(tuple(sub)))
        final = agent_r[a] / times[chosen] if objective == "rate" else agent_r[a]
        assert final >= val.max() - 1e-12
        prev.append(ap)
    ev = evaluate(pr, plan)
    assert ev.reward == pytest.approx(ref_evaluate(pr, plan)[0], rel=1e-9)


def test_coupled_exact_on_one_element_tasks():
    # without particles every task covers one cell: the coupled schedule is the assignment optimum
    pr = make_problem(
        3, n_particles=0, n_weighted_cells=3, horizon=2, scale=1.5, objective="reward"
    )
    plan = plan_gbmps(pr, "coupled")
    ap = plan.agents[0]
    assert evaluate(pr, plan).reward == pytest.approx(_brute_best_cells(pr, 0, ap.path))


def test_plan_gbmps_rejects_unknown_method():
    with pytest.raises(ValueError, match="method"):
        plan_gbmps(make_problem(0), "magic")


def test_path_scorer_is_injected():
    """Any object with ``table`` and ``score`` drives GBMPS: here one that wants each agent's
    last candidate path; the schedule on it is still the optimised one, scored by evaluate."""
    from searchopt.planners.gbmps import COUPLED, PathScores

    class LastPath:
        def table(self, pr):
            return None

        def score(self, pr, a, u, lt):
            r = np.zeros(len(pr.routes(a)))
            r[-1] = 1.0
            return PathScores(r)

    pr = make_problem(2, n_agents=2, n_particles=4, scale=2.0)
    plan = plan_gbmps(pr, LastPath())
    assert [ap.path for ap in plan.agents] == [pr.routes(a)[-1].path for a in range(2)]
    assert evaluate(pr, plan).reward > 0
    # the named strategies are the same objects as the injected ones
    assert plan_gbmps(pr, COUPLED) == plan_gbmps(pr, "coupled")
