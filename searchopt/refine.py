"""Continuous aim refinement: what the candidate aims of 2.4 cost an optimal plan.

The exact models are optimal over the paper's candidate aims (a grid-cell centre or a particle
cloud's centre inside the FOR, 2.4). Here each non-idle aim q_j(k) of a plan is moved, one at a
time, by a compass (pattern) search inside its FOR disc and the region: from the aim, the eight
points at distance ``step`` in the directions k * 45 degrees are tried (a point outside the FOR
is pulled back onto the FOR circle toward the UAV, then clipped to the region); the best one
that raises the objective is taken and the search goes on from there at the same step, else the
step is halved, down to ``min_step``. Sweeps over all aims repeat until one changes nothing.

Every trial plan is scored by :func:`searchopt.evaluate.evaluate`, the one scorer: the team
reward of eq (16) (or its rate over the planned flight time, eq 18 as the project reads it), with
cells credited when their centre lies inside the FOV disc and particles at their predicted
positions (DECISIONS.md). A trial that breaks a constraint (FOR, region, slew limit) raises
PlanError and is skipped, so the refined plan is feasible and never scores below the start. The
objective is piecewise constant in each aim (coverage changes only when an element point crosses
the FOV circle), which is why a derivative-free search is used.

Crediting a cell by its centre makes an aim between cell centres count every cell whose centre it
reaches in full (at the paper's cell size, r_fov = half the cell diagonal, an aim at a cell corner
reaches four), although the FOV covers only part of each. ``keep_cells`` separates that from the
gain on the particles, which are points: a trial must then cover exactly the cells its look
covered at the start, so only what the look sees of the particles can change.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .evaluate import Evaluation, PlanError, evaluate
from .plan import AgentPlan, Aim, Plan
from .problem import HorizonProblem

Array = np.ndarray

# the compass directions k * 45 degrees
DIRECTIONS = np.column_stack([np.cos(np.arange(8) * np.pi / 4), np.sin(np.arange(8) * np.pi / 4)])
REL_IMPROVE = 1e-12  # a move must raise the objective by more than this (relative): no noise


@dataclass(frozen=True)
class Refinement:
    """A refined plan, its score and the start's, and how much work the search did."""

    plan: Plan
    start: Evaluation
    final: Evaluation
    moves: int
    evaluations: int
    sweeps: int

    @property
    def gain(self) -> float:
        """Relative gain (refined - start) / start of the objective (0 when both are 0)."""
        s, f = self.start.objective, self.final.objective
        if s == 0.0:
            return 0.0 if f == 0.0 else math.inf
        return (f - s) / s


def trial_points(q: Array, step: float, uav: Array, r_for: float, box: Array) -> Array:
    """The 8 compass points at ``step`` from ``q``, pulled into the FOR disc about ``uav`` and
    clipped to the region [0, W] x [0, H] (clipping keeps a point inside the disc whenever the
    UAV is inside the region: it only moves a coordinate toward the UAV's)."""
    pts = q[None, :] + step * DIRECTIONS
    d = pts - uav[None, :]
    n = np.hypot(d[:, 0], d[:, 1])
    out = n > r_for
    pts[out] = uav + d[out] * (r_for / n[out])[:, None]
    return np.clip(pts, 0.0, box)


def covered_cells(problem: HorizonProblem, aims: Array) -> list[frozenset[int]]:
    """Per aim the weighted cells whose centre lies inside its FOV disc (the scorer's rule)."""
    li, ci = problem.grid.cells_within(aims, problem.sensor.r_fov)
    keep = problem.weights[ci] > 0
    li, ci = li[keep], ci[keep]
    order = np.argsort(li, kind="stable")
    parts = np.split(ci[order], np.searchsorted(li[order], np.arange(1, len(aims))))
    return [frozenset(map(int, p)) for p in parts]


def _with_aim(plan: Plan, a: int, j: int, q: Aim) -> Plan:
    ap = plan.agents[a]
    aims = ap.aims[:j] + (q,) + ap.aims[j + 1 :]
    return Plan(plan.agents[:a] + (AgentPlan(ap.path, aims),) + plan.agents[a + 1 :])


def refine_aims(
    problem: HorizonProblem,
    plan: Plan,
    *,
    sweeps: int = 4,
    first_step: float | None = None,
    min_step: float | None = None,
    keep_cells: bool = False,
) -> Refinement:
    """Move every non-idle aim of ``plan`` off the candidate points where that pays.

    Parameters
    ----------
    problem, plan
        A feasible plan of ``problem`` (PlanError otherwise), e.g. a proven MILP optimum.
    sweeps
        At most this many passes over all aims (a pass that moves nothing ends the search).
    first_step, min_step
        Compass step at the start of each aim's search (default r_fov, the FOV radius: a cell
        centre then lands on the FOV circle) and the step below which it stops (default
        first_step / 32).
    keep_cells
        Accept only trials that cover the same cell centres as the look did at the start.

    Returns
    -------
    Refinement
        The refined plan with its evaluation; ``final.objective >= start.objective`` always.
    """
    s = problem.sensor
    step0 = s.r_fov if first_step is None else float(first_step)
    floor = step0 / 32 if min_step is None else float(min_step)
    if not step0 > 0 or not floor > 0:
        raise ValueError("first_step and min_step must be positive")
    box = np.array([problem.grid.width, problem.grid.height])
    start = best = evaluate(problem, plan)
    n_eval, moves, done = 1, 0, 0
    for _ in range(sweeps):
        done += 1
        moved = False
        for a, ap in enumerate(plan.agents):
            uav = problem.route_for(a, ap.path).uav
            for j in range(len(ap.aims)):
                q0 = plan.agents[a].aims[j]
                if q0 is None:
                    continue
                q = np.asarray(q0, float)
                cells = covered_cells(problem, q[None])[0] if keep_cells else None
                step = step0
                while step >= floor:
                    pick: tuple[Plan, Evaluation, Array] | None = None
                    pts = trial_points(q, step, uav[j], s.r_for, box)
                    same = (
                        [c == cells for c in covered_cells(problem, pts)]
                        if cells is not None
                        else [True] * len(pts)
                    )
                    for p, ok in zip(pts, same, strict=True):
                        if not ok or np.array_equal(p, q):
                            continue
                        trial = _with_aim(plan, a, j, (float(p[0]), float(p[1])))
                        try:
                            ev = evaluate(problem, trial)
                        except PlanError:  # the slew limit: the FOR and region hold by design
                            continue
                        n_eval += 1
                        top = best if pick is None else pick[1]
                        if ev.objective - top.objective > REL_IMPROVE * abs(top.objective):
                            pick = (trial, ev, p)
                    if pick is None:
                        step /= 2
                        continue
                    plan, best, q = pick
                    moves += 1
                    moved = True
        if not moved:
            break
    return Refinement(plan, start, best, moves, n_eval, done)
