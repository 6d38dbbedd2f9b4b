"""Graph-based model predictive search, decoupled and coupled (paper 3, 3.1 step 5).

Agents plan in order 1..M; agent a sees the remaining undetected mass after the schedules of
agents 1..a-1 (sequential conditional cooperation, eqs 15, 16). Candidate paths are compared by
the average reward r(P)/c(P) (eq 18, objective "rate") or by r(P) (objective "reward"), where
c(P) is the planned flight time of the agent's whole route (committed part and path).

* decoupled (method 1): r(P) is the FOR(P) reward (17), P_D(P) = the sensor's P_D; the real
  schedule is optimised afterwards on the chosen path only.
* coupled (method 2): r(P) is the reward of a schedule optimised on every candidate path.
"""

from __future__ import annotations

import time

import numpy as np

from ..evaluate import evaluate
from ..looks import LookTable, build_looks, for_elements
from ..plan import AgentPlan, Plan
from ..problem import HorizonProblem
from ..result import SolveResult
from .schedule import assignment, assignment_applies, greedy_slots, improve, tree_greedy

Array = np.ndarray


def best_schedule(
    lt: LookTable, a: int, slots: Array, u: Array, start: Array | None = None
) -> Array:
    """The final schedule on one route: exact assignment where it applies, else greedy + ascent."""
    if len(slots) and assignment_applies(lt, slots):
        return assignment(lt, slots, u)[1]
    if start is None:
        last = lt.problem.agents[a].last_aim
        start = greedy_slots(lt, slots, u.copy(), None if last is None else np.asarray(last), -1)[0]
    return improve(lt, a, slots, start, u)


def for_scores(pr: HorizonProblem, a: int, u: Array) -> Array:
    """FOR(P) reward (17) of every route of agent a, conditioned on the mass u."""
    fe = for_elements(pr, a)
    out = np.empty(len(pr.routes(a)))
    mark = np.zeros(len(u), bool)
    for r, route in enumerate(pr.routes(a)):
        mark[:] = False
        for n in route.nodes:  # an element seen from several nodes counts once (union)
            mark[fe[n]] = True
        out[r] = pr.sensor.p_detect * float(u[mark].sum())
    return out


def _pick(pr: HorizonProblem, a: int, scores: Array) -> int:
    if pr.objective == "rate":
        times = np.array([r.length_km / pr.speed for r in pr.routes(a)])
        scores = scores / np.maximum(times, 1e-9)
    return int(np.argmax(scores))


def plan_gbmps(pr: HorizonProblem, method: str, lt: LookTable | None = None) -> Plan:
    """Sequential GBMPS plan for all agents of ``pr``.

    Without a given look table the decoupled method builds the tasks of each chosen path only.
    """
    if method not in ("coupled", "decoupled"):
        raise ValueError(f"unknown GBMPS method {method!r}")
    full = build_looks(pr) if lt is None and method == "coupled" else lt
    u = pr.weights.copy()
    agents = []
    for a in range(pr.n_agents):
        if method == "coupled":
            assert full is not None
            table = full
            rewards, choices = tree_greedy(table, a, u)
            r = _pick(pr, a, rewards)
            start: Array | None = choices[r]
        else:
            r = _pick(pr, a, for_scores(pr, a, u))
            table = full if full is not None else build_looks(pr, {a: pr.routes(a)[r].nodes})
            start = None
        choice = best_schedule(table, a, table.route_slots(a, r), u, start=start)
        for c in choice[choice >= 0]:
            table.apply(u, int(c))
        aims = tuple(
            None if c < 0 else (float(table.cand_aim[c][0]), float(table.cand_aim[c][1]))
            for c in choice
        )
        agents.append(AgentPlan(pr.routes(a)[r].path, aims))
    return Plan(tuple(agents))


def solve_gbmps(pr: HorizonProblem, method: str, name: str) -> SolveResult:
    t0 = time.perf_counter()
    lt = build_looks(pr) if method == "coupled" else None
    t1 = time.perf_counter()
    plan = plan_gbmps(pr, method, lt)
    t2 = time.perf_counter()
    return SolveResult(name, "feasible", plan, evaluate(pr, plan).objective, None, t1 - t0, t2 - t1)
