"""Graph-based model predictive search, decoupled and coupled (paper 3, 3.1 step 5).

Agents plan in order 1..M; agent a sees the remaining undetected mass after the schedules of
agents 1..a-1 (sequential conditional cooperation, eqs 15, 16). Candidate paths are compared by
the average reward r(P)/c(P) (eq 18, objective "rate") or by r(P) (objective "reward"). By
default ("route", DECISIONS.md) r and c are the reward and planned flight time of the agent's
whole route (committed stretch and path); with the problem's ``meta["rate"] == "path"`` they are
eq 18 as the paper writes it, the reward of the looks on the new path P = (v_{i+2}, ..., v_{i+l})
alone over c(P) = the sum of P's edge transit times (2.6).

How paths are scored is injected (a :class:`PathScorer`, as a Stone Soup sensor manager takes a
reward function), not chosen by a flag inside the loop:

* :class:`ForScorer`, decoupled (method 1): r(P) is the FOR(P) reward (17), P_D(P) = the
  sensor's P_D; the real schedule is optimised afterwards on the chosen path only.
* :class:`ScheduleScorer`, coupled (method 2): r(P) is the reward of a schedule optimised on
  every candidate path (16).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..evaluate import evaluate
from ..forsets import for_elements
from ..looks import LookTable, build_looks
from ..plan import AgentPlan, Plan
from ..problem import HorizonProblem
from ..result import SolveResult
from . import kernels
from .forpath import for_nodes, for_rewards
from .pathtasks import path_table, task_arguments
from .schedule import assignment, assignment_applies, greedy_slots, improve, tree_greedy

Array = np.ndarray


def best_schedule(
    lt: LookTable,
    a: int,
    slots: Array,
    u: Array,
    start: Array | None = None,
    compiled: bool = False,
) -> Array:
    """The final schedule on one route: exact assignment where it applies, else greedy + ascent
    (``compiled``: by :mod:`.kernels` where numba is there and there is no slew limit)."""
    if len(slots) and assignment_applies(lt, slots):
        return assignment(lt, slots, u)[1]
    if compiled and kernels.AVAILABLE and lt.problem.sensor.slew_km is None:
        sl = np.asarray(slots, np.int64)
        lo, hi = lt.slot_ptr[sl], lt.slot_ptr[sl + 1]
        arrays = (lo, hi, lt.cov_ptr, lt.cov_el, lt.cand_pd, lt.cand_miss)
        if start is None:  # as agent_step: the ascent starts from greedy's own mass
            v = u.copy()
            first = kernels.compiled().greedy_into(*arrays, v)
            out: Array = kernels.compiled().improve_from(*arrays, first, u, v, 4)
        else:
            out = kernels.compiled().improve(*arrays, np.asarray(start, np.int64), u, 4)
        return out
    if start is None:
        last = lt.problem.agents[a].last_aim
        start = greedy_slots(lt, slots, u.copy(), None if last is None else np.asarray(last), -1)[0]
    return improve(lt, a, slots, start, u)


def path_rate(pr: HorizonProblem) -> bool:
    """True when paths are compared by eq 18 as written: r(P) / c(P) of the new path alone."""
    return pr.objective == "rate" and pr.meta.get("rate", "route") == "path"


def for_scores(pr: HorizonProblem, a: int, u: Array, own: bool = False) -> Array:
    """FOR(P) reward (17) of every route of agent a, conditioned on the mass u.

    ``own``: of the new path's edges only (eq 18 as written), not of the committed stretch too.
    """
    fe = for_elements(pr, a)
    out = np.empty(len(pr.routes(a)))
    mark = np.zeros(len(u), bool)
    for r, route in enumerate(pr.routes(a)):
        mark[:] = False
        for n in route.nodes[int(own) :]:  # an element seen from several nodes counts once
            mark[fe[n]] = True
        out[r] = pr.sensor.p_detect * float(u[mark].sum())
    return out


@dataclass(frozen=True)
class PathScores:
    """r(P) of every candidate path of one agent, and optionally a schedule on each path that
    the final schedule optimisation starts from (one candidate id or -1 per route slot)."""

    rewards: Array
    starts: list[Array] | None = None


class PathScorer(Protocol):
    """How GBMPS scores an agent's candidate paths (3.1 step 5), given the remaining mass u.

    ``table`` builds the look table shared by all agents before planning (None: the planner
    builds the tasks of each chosen path only); ``score`` returns r(P) for every route. A
    scorer may also set ``compiled`` True: then the planner's per-path loops (tasks, final
    schedule, update 12) run compiled (:mod:`.kernels`) where numba is installed.
    """

    def table(self, pr: HorizonProblem) -> LookTable | None: ...

    def score(self, pr: HorizonProblem, a: int, u: Array, lt: LookTable | None) -> PathScores: ...


def compiled_loops(scorer: object) -> bool:
    """True when the scorer asks for compiled loops (its ``compiled``) and numba is there."""
    return bool(getattr(scorer, "compiled", False)) and kernels.AVAILABLE


@dataclass(frozen=True)
class ForScorer:
    """Decoupled (method 1): r(P) is the FOR(P) reward, eq (17), with P_D(P) the sensor's P_D.

    Only the chosen paths need tasks. ``tables`` says how they are built: "paths", one look
    table per chosen path, after the path is chosen (:func:`.pathtasks.path_table`); "one",
    one table of every slot before planning (the same tasks: a node gets the same candidates
    and coverage in either); "auto" (default): "paths" when they are compiled, else whichever
    :func:`one_table_cheaper` expects to be faster.
    """

    tables: str = "auto"
    compiled: bool = True

    def table(self, pr: HorizonProblem) -> LookTable | None:
        fast = compiled_loops(self)
        if self.tables == "one" or (self.tables == "auto" and not fast and one_table_cheaper(pr)):
            return build_looks(pr)
        return None

    def score(self, pr: HorizonProblem, a: int, u: Array, lt: LookTable | None) -> PathScores:
        f = for_rewards if compiled_loops(self) else for_scores
        return PathScores(f(pr, a, u, own=path_rate(pr)))


# A build_looks call costs about as much as FIXED_SLOTS slots before its first slot (numpy's
# per-call overhead: benchmarks/bench_decoupled_tables.py fits time = fixed + per-slot * slots,
# with numba absent: the compiled path tables have no such fixed cost)
FIXED_SLOTS = 65


def one_table_cheaper(pr: HorizonProblem) -> bool:
    """True when one look table of every slot should cost less than M tables of one path each.

    Cost model: a table costs FIXED_SLOTS + its slots; the M path tables have, on average, the
    mean route slot count of each agent.
    """
    every = sum(len(n.epochs) for a in range(pr.n_agents) for n in pr.nodes(a))
    paths = sum(np.mean([len(r.epochs) for r in pr.routes(a)]) for a in range(pr.n_agents))
    return bool(every - paths <= FIXED_SLOTS * (pr.n_agents - 1))


class ScheduleScorer:
    """Coupled (method 2): r(P) is the reward (16) of a greedy schedule optimised on every path.

    Not compiled: its time is in tree_greedy over every path, and its plan is the exact
    backends' warm start, so that a solve never waits on numba's import and first compile.
    """

    compiled = False

    def table(self, pr: HorizonProblem) -> LookTable | None:
        return build_looks(pr)

    def score(self, pr: HorizonProblem, a: int, u: Array, lt: LookTable | None) -> PathScores:
        if lt is None:
            raise ValueError("the coupled scorer needs the look table of every path")
        # eq 18 as written ("path"): the path's own looks, the committed stretch's taken off
        rewards, choices = tree_greedy(lt, a, u, own=path_rate(pr))
        return PathScores(rewards, choices)


DECOUPLED = ForScorer()
COUPLED = ScheduleScorer()
SCORERS: dict[str, PathScorer] = {"decoupled": DECOUPLED, "coupled": COUPLED}


def scorer_named(name: str | PathScorer) -> PathScorer:
    """The scorer itself, or the one registered under ``name`` ("coupled", "decoupled")."""
    if not isinstance(name, str):
        return name
    if name not in SCORERS:
        raise ValueError(f"unknown GBMPS method {name!r} (known: {', '.join(SCORERS)})")
    return SCORERS[name]


def _pick(pr: HorizonProblem, a: int, scores: Array) -> int:
    """argmax of r(P) / c(P) (eq 18) or r(P); c(P) of the whole route, or of the path alone."""
    if pr.objective == "rate":
        km = np.array([r.length_km for r in pr.routes(a)])
        if path_rate(pr):
            km = km - pr.nodes(a)[0].end_km  # c(P): from v_{i+2}, the last committed waypoint
        scores = scores / np.maximum(km / pr.speed, 1e-9)
    return int(np.argmax(scores))


def plan_gbmps(pr: HorizonProblem, scorer: PathScorer | str, lt: LookTable | None = None) -> Plan:
    """Sequential GBMPS plan for all agents of ``pr``, paths scored by ``scorer``.

    ``lt`` is a look table of all paths built beforehand (default: the scorer's own ``table``);
    without one, the tasks of each chosen path are built after the path is chosen.
    """
    sc = scorer_named(scorer)
    full = sc.table(pr) if lt is None else lt
    u = pr.weights.copy()
    fast = compiled_loops(sc)
    if full is None and fast and isinstance(sc, ForScorer) and one_call_applies(pr):
        return _plan_decoupled(pr, u)
    agents = []
    for a in range(pr.n_agents):
        scores = sc.score(pr, a, u, full)
        r = _pick(pr, a, scores.rewards)
        if full is not None:
            table = full
        elif fast:
            table = path_table(pr, a, r)
        else:
            table = build_looks(pr, {a: pr.routes(a)[r].nodes})
        start = None if scores.starts is None else scores.starts[r]
        choice = best_schedule(table, a, table.route_slots(a, r), u, start, fast)
        if fast:
            kernels.compiled().apply_all(
                u, np.asarray(choice, np.int64), table.cov_ptr, table.cov_el, table.cand_miss
            )
        else:
            for c in choice[choice >= 0]:
                table.apply(u, int(c))
        idx = np.asarray(choice, np.int64)
        ch = idx.tolist()
        # as Python floats; take, not a fancy index of (n, 2) rows (4x slower: 9.2 vs 2.2 us)
        xy = table.cand_aim.take(idx, axis=0).tolist() if table.n_cands else ch
        aims = tuple(None if c < 0 else (q[0], q[1]) for c, q in zip(ch, xy, strict=True))
        agents.append(AgentPlan(pr.routes(a)[r].path, aims))
    return Plan(tuple(agents))


def one_call_applies(pr: HorizonProblem) -> bool:
    """True when :func:`_plan_decoupled` plans ``pr``: numba there, P_D constant, no slew limit
    (``best_schedule``'s compiled case, tasks of the chosen path only), every agent a route."""
    fit = kernels.AVAILABLE and pr.sensor.constant_pd and pr.sensor.slew_km is None
    return fit and all(len(t.rows.paths) for t in pr.trees)  # else _pick's argmax of nothing


def _plan_decoupled(pr: HorizonProblem, u: Array) -> Plan:
    """:func:`plan_gbmps` with :data:`DECOUPLED`, one compiled call per agent
    (``_jit_plan.agent_step``: FOR(P) rewards, eq 18's choice, the chosen path's tasks, greedy
    + ascent and update 12); the same plan as the calls one by one (tests/test_plan_kernel.py).
    Where every task of the chosen path covers one element, the route is scheduled exactly as
    there (the assignment of ``best_schedule``)."""
    step = kernels.compiled_plan().agent_step
    own = path_rate(pr)
    (node_ptr, node_seg, first), seg = for_nodes(pr)
    fixed = task_arguments(pr)
    p, rate = pr.sensor.p_detect, pr.objective == "rate"
    agents = []
    for a in range(pr.n_agents):
        tree = pr.trees[a]
        rows = tree.rows
        km0 = tree.committed_km if own else 0.0
        nodes = node_ptr[first[a] : first[a + 1] + 1]
        r, one_each, aims, choice = step(
            nodes,
            node_seg,
            rows.chains,
            int(own),
            *seg,
            u,
            p,
            rate,
            rows.km,
            km0,
            pr.speed,
            rows.cut,
            rows.epochs,
            rows.uav,
            *fixed,
        )
        if one_each:  # as plan_gbmps: the path's table, then the exact assignment
            table = path_table(pr, a, r)
            choice = best_schedule(table, a, table.route_slots(a, r), u, None, True)
            kernels.compiled().apply_all(
                u, np.asarray(choice, np.int64), table.cov_ptr, table.cov_el, table.cand_miss
            )
            aims = table.cand_aim
        idx = np.asarray(choice, np.int64)
        ch = idx.tolist()
        xy = aims.take(idx, axis=0).tolist() if len(aims) else ch  # as Python floats (as above)
        at = [None if c < 0 else (q[0], q[1]) for c, q in zip(ch, xy, strict=True)]
        agents.append(AgentPlan(tuple(rows.paths[r].tolist()), tuple(at)))
    return Plan(tuple(agents))


def solve_gbmps(pr: HorizonProblem, scorer: PathScorer | str, name: str) -> SolveResult:
    """One GBMPS plan as a SolveResult: look-table build and planning timed apart."""
    sc = scorer_named(scorer)
    t0 = time.perf_counter()
    lt = sc.table(pr)
    t1 = time.perf_counter()
    plan = plan_gbmps(pr, sc, lt)
    t2 = time.perf_counter()
    return SolveResult(name, "feasible", plan, evaluate(pr, plan).objective, None, t1 - t0, t2 - t1)
