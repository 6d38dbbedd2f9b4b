"""Eq 18 as written ("path": the new path's own reward over c(P)) against the project's route rate.

The references are independent of the planner: the FOR reward is recomputed from the path's
polyline (segment distances), the coupled path reward from ``evaluate`` of the greedy schedule
with and without its path looks, and c(P) from the vertex positions.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import searchopt as so
from searchopt.evaluate import evaluate
from searchopt.looks import build_looks
from searchopt.plan import AgentPlan, Plan
from searchopt.planners.gbmps import plan_gbmps
from searchopt.planners.schedule import tree_greedy

from .helpers import make_problem, ref_centres
from .test_gbmps import _apply_plan, _seg_dist


def _path_rate(pr):
    return dataclasses.replace(pr, meta={**pr.meta, "rate": "path"})


def _path_time(pr, path) -> float:
    """c(P) of 2.6: sum of the edge transit times of P = (v_{i+2}, ..., v_{i+l})."""
    pts = [tuple(map(float, pr.graph.positions[v])) for v in path]
    return sum(math.dist(p, q) for p, q in zip(pts[:-1], pts[1:], strict=True)) / pr.speed


def _ref_path_for_reward(pr, path, u):
    """Eq 17 on the curve of P alone: P_D x the mass within r_for of P's edges."""
    pts = [tuple(map(float, pr.graph.positions[v])) for v in path]
    segs = list(zip(pts[:-1], pts[1:], strict=True))
    el = ref_centres(pr) + [tuple(pr.part_pos[0, j]) for j in range(len(pr.part_w))]
    r = pr.sensor.r_for
    inside = [i for i, x in enumerate(el) if min(_seg_dist(x, p, q) for p, q in segs) <= r]
    return pr.sensor.p_detect * sum(u[i] for i in inside)


def test_instances_have_a_committed_stretch():
    # agents 1 and 2 fly a committed stretch first: there "path" and "route" differ
    pr = make_problem(0, n_agents=3, scale=2.0)
    assert [pr.nodes(a)[0].end_km > 0 for a in range(pr.n_agents)] == [False, True, True]


@pytest.mark.parametrize("seed", range(4))
def test_decoupled_path_rate_picks_best_own_for_reward(seed):
    pr = _path_rate(
        make_problem(seed, n_agents=3, n_particles=6, scale=2.0, objective="rate", n_fixed=1)
    )
    plan = plan_gbmps(pr, "decoupled")
    u = np.concatenate([pr.cell_w, pr.part_w]) * np.exp(pr.log_nondetect(pr.fixed_looks))
    for a, ap in enumerate(plan.agents):
        vals = {
            p: _ref_path_for_reward(pr, p, u) / _path_time(pr, p) for p in pr.candidate_paths(a)
        }
        assert vals[ap.path] == pytest.approx(max(vals.values()), rel=1e-9, abs=1e-15)
        _apply_plan(pr, a, ap, u)


@pytest.mark.parametrize("seed", range(4))
def test_coupled_path_rate_picks_best_own_greedy_reward(seed):
    pr = make_problem(seed, n_agents=3, n_particles=6, scale=2.0, objective="rate", n_fixed=1)
    pr = _path_rate(dataclasses.replace(pr, agents=pr.agents[2:]))  # committed 1 -> 3 first
    lt = build_looks(pr)
    _, choices = tree_greedy(lt, 0, lt.w.copy())
    n_root = len(lt.node_slots[0][0])
    vals = []
    for r, route in enumerate(pr.routes(0)):
        aims = [None if c < 0 else tuple(map(float, lt.cand_aim[c])) for c in choices[r]]
        full = evaluate(pr, Plan((AgentPlan(route.path, tuple(aims)),))).reward
        root = aims[:n_root] + [None] * (len(aims) - n_root)
        before = evaluate(pr, Plan((AgentPlan(route.path, tuple(root)),))).reward
        vals.append((full - before) / _path_time(pr, route.path))
    chosen = [r.path for r in pr.routes(0)].index(plan_gbmps(pr, "coupled").agents[0].path)
    assert vals[chosen] == pytest.approx(max(vals), rel=1e-9, abs=1e-15)


def test_path_rate_changes_choices_and_route_is_the_default():
    differ = 0
    for seed in range(8):
        pr = make_problem(seed, n_agents=2, n_particles=6, scale=2.0, objective="rate")
        assert plan_gbmps(pr, "coupled") == plan_gbmps(
            dataclasses.replace(pr, meta={**pr.meta, "rate": "route"}), "coupled"
        )
        for method in ("decoupled", "coupled"):
            differ += plan_gbmps(pr, method) != plan_gbmps(_path_rate(pr), method)
    assert differ > 0


def test_path_rate_is_ignored_under_objective_reward():
    pr = make_problem(1, n_agents=2, n_particles=6, scale=2.0, objective="reward")
    for method in ("decoupled", "coupled"):
        assert plan_gbmps(pr, method) == plan_gbmps(_path_rate(pr), method)


def test_scenario_rate_reaches_the_snapshot():
    sc = so.load_scenario(so.scenario_path("small"))
    w = so.World.from_scenario(
        sc.model_copy(update={"planner": sc.planner.model_copy(update={"rate": "path"})})
    )
    assert so.snapshot(w).meta["rate"] == "path"
    assert "rate" not in so.snapshot(so.World.from_scenario(sc)).meta
