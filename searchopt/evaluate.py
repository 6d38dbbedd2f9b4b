"""The one scorer: ``evaluate(problem, plan)``, eq (16) for the whole team.

It works from geometry alone (aim points, FOV discs, element positions at each epoch), not from
any planner's candidate tables, so every planner's plan, heuristic or exact, is measured by the
same independent rule. The team value of the looks S_team, conditioned on the fixed looks S_0
of agents not planning now (eq 15), is

    r = sum_i w_i * prod_{S_0 covering i} (1 - P_D) * (1 - prod_{S_team covering i} (1 - P_D))

which equals the sum over agents 1..M of their sequential rewards (16). Objective "reward" is r;
"rate" is r divided by the agents' total planned flight time (eq 18 for one agent).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .plan import Plan
from .problem import HorizonProblem
from .sensor import TOL, Looks

Array = np.ndarray


class PlanError(ValueError):
    """A plan that breaks the problem's constraints."""


@dataclass(frozen=True)
class Evaluation:
    objective: float
    reward: float
    flight_time_s: float
    agent_reward: tuple[float, ...]


def check_plan(problem: HorizonProblem, plan: Plan) -> list[str]:
    """Every constraint the plan violates, as readable strings (empty: feasible)."""
    errs: list[str] = []
    if len(plan.agents) != problem.n_agents:
        return [f"plan has {len(plan.agents)} agents, problem has {problem.n_agents}"]
    s = problem.sensor
    width, height = problem.grid.width, problem.grid.height
    for a, ap in enumerate(plan.agents):
        try:
            route = problem.route_for(a, ap.path)
        except KeyError:
            errs.append(f"agents[{a}].path {list(ap.path)} is not a candidate path")
            continue
        if len(ap.aims) != len(route.epochs):
            errs.append(
                f"agents[{a}].aims has {len(ap.aims)} entries, route has {len(route.epochs)} epochs"
            )
            continue
        last = problem.agents[a].last_aim
        last_e = -1
        for k, q in enumerate(ap.aims):
            if q is None:
                continue
            e = int(route.epochs[k])
            if not s.in_for(route.uav[k], q):
                errs.append(f"agents[{a}].aims[{k}] lies outside the FOR at epoch {e}")
            if not (-TOL <= q[0] <= width + TOL and -TOL <= q[1] <= height + TOL):
                errs.append(f"agents[{a}].aims[{k}] lies outside the region")
            if not s.slew_ok(q, last, e - last_e):
                errs.append(f"agents[{a}].aims[{k}] breaks the slew limit")
            last, last_e = q, e
    return errs


def plan_looks(problem: HorizonProblem, plan: Plan) -> list[Looks]:
    """Per agent the looks of its schedule (epochs, aims, P_D), idle epochs left out."""
    out = []
    for a, ap in enumerate(plan.agents):
        route = problem.route_for(a, ap.path)
        k = np.array([j for j, q in enumerate(ap.aims) if q is not None], dtype=int)
        aims = np.array([ap.aims[j] for j in k], float).reshape(-1, 2)
        pd = problem.sensor.p_d(route.uav[k], aims) if len(k) else np.zeros(0)
        out.append(Looks(route.epochs[k], aims, pd))
    return out


def log_nondetect(problem: HorizonProblem, looks: Looks) -> Array:
    """sum over looks covering element i of log(1 - P_D): cells first, then particles (eq 12)."""
    if len(looks) and len(problem.part_w) and int(looks.epochs.max()) >= problem.n_epochs:
        raise PlanError(f"epoch {int(looks.epochs.max())} has no predicted particle positions")
    return problem.log_nondetect(looks)


def element_weights(problem: HorizonProblem) -> Array:
    """w_i conditioned on the fixed looks S_0 (eq 15): the weights every planner sees."""
    return problem.weights


def evaluate(problem: HorizonProblem, plan: Plan) -> Evaluation:
    """Team value of ``plan``: eq (16) summed over agents; raises PlanError if infeasible."""
    errs = check_plan(problem, plan)
    if errs:
        raise PlanError(
            "; ".join(errs[:3]) + (f" (+{len(errs) - 3} more)" if len(errs) > 3 else "")
        )
    w = problem.weights
    acc = np.zeros_like(w)
    rewards = []
    before = 0.0
    for looks in plan_looks(problem, plan):
        acc += log_nondetect(problem, looks)
        total = float(np.dot(w, -np.expm1(acc)))
        rewards.append(total - before)
        before = total
    time = sum(problem.flight_time(a, ap.path) for a, ap in enumerate(plan.agents))
    obj = before if problem.objective == "reward" else before / max(time, 1e-9)
    return Evaluation(obj, before, time, tuple(rewards))
