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
from .sensor import TOL, Looks, within

Array = np.ndarray


class Violation(str):
    """One broken constraint: ``"FIELD REASON"`` as text, with ``field`` and ``reason`` apart."""

    field: str
    reason: str

    def __new__(cls, field: str, reason: str) -> Violation:
        v = super().__new__(cls, f"{field} {reason}")
        v.field, v.reason = field, reason
        return v


class PlanError(ValueError):
    """A plan that breaks the problem's constraints; ``field`` and ``reason`` of the first."""

    def __init__(self, violations: list[Violation]) -> None:
        self.violations = tuple(violations)
        first = self.violations[0]
        self.field, self.reason = first.field, first.reason
        more = len(self.violations) - 3
        super().__init__("; ".join(self.violations[:3]) + (f" (+{more} more)" if more > 0 else ""))


@dataclass(frozen=True)
class Evaluation:
    """The score of a plan (eq 16 for the team) and whether its aims are candidate aims.

    ``off_candidate`` lists (agent, route epoch index) of aims that are feasible but not among
    the candidate aims of 2.4 (a grid-cell centre or a particle cloud's centre inside the FOR,
    models/README.md): such a plan is scored, but "optimal" is only claimed over candidates.
    """

    objective: float
    reward: float
    flight_time_s: float
    agent_reward: tuple[float, ...]
    off_candidate: tuple[tuple[int, int], ...] = ()


def check_plan(problem: HorizonProblem, plan: Plan) -> list[Violation]:
    """Every constraint the plan violates (empty: feasible); each reads "FIELD REASON"."""
    errs: list[Violation] = []
    if len(plan.agents) != problem.n_agents:
        return [
            Violation(
                "agents", f"plan has {len(plan.agents)} agents, problem has {problem.n_agents}"
            )
        ]
    s = problem.sensor
    width, height = problem.grid.width, problem.grid.height
    for a, ap in enumerate(plan.agents):
        try:
            route = problem.route_for(a, ap.path)
        except KeyError:
            errs.append(Violation(f"agents[{a}].path", f"{list(ap.path)} is not a candidate path"))
            continue
        if len(ap.aims) != len(route.epochs):
            errs.append(
                Violation(
                    f"agents[{a}].aims",
                    f"has {len(ap.aims)} entries, route has {len(route.epochs)} epochs",
                )
            )
            continue
        k, q = ap.looks()
        if len(k) == 0:
            continue
        e = route.epochs[k]
        bad_for = ~s.in_for(route.uav[k], q)
        bad_region = ~np.all((q >= -TOL) & (q <= np.array([width, height]) + TOL), axis=1)
        # each look against the one before it (the agent's last aim before the first)
        last = problem.agents[a].last_aim
        prev = np.vstack([q[:1] if last is None else np.asarray(last, float)[None], q[:-1]])
        gap = e - np.concatenate([[-1], e[:-1]])
        bad_slew = ~s.slew_ok(q, prev, gap)
        for i in np.flatnonzero(bad_for | bad_region | bad_slew):
            where = f"agents[{a}].aims[{int(k[i])}]"
            if bad_for[i]:
                errs.append(Violation(where, f"lies outside the FOR at epoch {e[i]}"))
            if bad_region[i]:
                errs.append(Violation(where, "lies outside the region"))
            if bad_slew[i]:
                errs.append(Violation(where, "breaks the slew limit"))
    return errs


def plan_looks(problem: HorizonProblem, plan: Plan) -> list[Looks]:
    """Per agent the looks of its schedule (epochs, aims, P_D), idle epochs left out."""
    out = []
    for a, ap in enumerate(plan.agents):
        route = problem.route_for(a, ap.path)
        k, aims = ap.looks()
        pd = problem.sensor.p_d(route.uav[k], aims) if len(k) else np.zeros(0)
        out.append(Looks(route.epochs[k], aims, pd))
    return out


def log_nondetect(problem: HorizonProblem, looks: Looks) -> Array:
    """sum over looks covering element i of log(1 - P_D): cells first, then particles (eq 12)."""
    if len(looks) and len(problem.part_w) and int(looks.epochs.max()) >= problem.n_epochs:
        e = int(looks.epochs.max())
        raise PlanError([Violation("particles.position", f"epoch {e} has no predicted positions")])
    return problem.log_nondetect(looks)


def element_weights(problem: HorizonProblem) -> Array:
    """w_i conditioned on the fixed looks S_0 (eq 15): the weights every planner sees."""
    return problem.weights


def evaluate(problem: HorizonProblem, plan: Plan) -> Evaluation:
    """Team value of ``plan``: eq (16) summed over agents; raises PlanError if infeasible.

    Parameters
    ----------
    problem : HorizonProblem
    plan : Plan
        From any planner, heuristic or exact, or from a file.

    Returns
    -------
    Evaluation
        ``objective`` ("reward": the expected detected mass; "rate": that over the agents' total
        planned flight time), ``reward``, ``flight_time_s``, ``agent_reward`` (eq 16 per agent in
        order) and ``off_candidate``.

    Examples
    --------
    >>> import searchopt as so
    >>> p = so.HorizonProblem.load(so.instance_path("tiny-1a-h1-reward"))
    >>> idle = so.Plan(tuple(so.AgentPlan(r.path, (None,) * len(r.epochs))
    ...                      for r in (p.routes(a)[0] for a in range(p.n_agents))))
    >>> so.evaluate(p, idle).objective
    0.0
    """
    errs = check_plan(problem, plan)
    if errs:
        raise PlanError(errs)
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
    return Evaluation(obj, before, time, tuple(rewards), off_candidate(problem, plan))


def off_candidate(problem: HorizonProblem, plan: Plan) -> tuple[tuple[int, int], ...]:
    """(agent, index) of every aim that is neither a grid-cell centre nor a cloud centre (2.4).

    Both kinds are candidates wherever they lie inside the FOR (the FOR test is check_plan's);
    an aim matches when it lies within the geometric tolerance of one.
    """
    g = problem.grid
    clouds = problem.cloud_centres
    out: list[tuple[int, int]] = []
    for a, ap in enumerate(plan.agents):
        k, q = ap.looks()
        if len(k) == 0:
            continue
        ix = np.clip(np.floor(q[:, 0] / g.dx).astype(int), 0, g.nx - 1)
        iy = np.clip(np.floor(q[:, 1] / g.dy).astype(int), 0, g.ny - 1)
        cell = np.column_stack([(ix + 0.5) * g.dx, (iy + 0.5) * g.dy])
        ok = within(((cell - q) ** 2).sum(1), 0.0)
        if clouds.shape[1]:
            cc = clouds[problem.route_for(a, ap.path).epochs[k]]  # (L, T, 2)
            ok |= within(((cc - q[:, None, :]) ** 2).sum(2), 0.0).any(1)
        out.extend((a, int(j)) for j in k[~ok])
    return tuple(out)
