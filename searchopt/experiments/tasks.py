"""What one task does, per kind: a plain ``payload`` dict in, a dict of result tables out.

``run_task(payload) -> {table: [row, ...]}`` is a top-level function of plain data, so any
executor (a local process pool, Dask) can ship it. Every objective in a row is the one scorer's,
``searchopt.evaluate.evaluate``, as the solvers return it. This module is the only place that
talks to the pipeline (``simulate``, ``planning_instances``, the solver registry).
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from ..budget import Budget
from ..config import Scenario
from ..evaluate import evaluate
from ..graph import Graph
from ..plan import AgentPlan, Plan
from ..problem import AgentState, HorizonProblem
from ..registry import get
from ..result import SolveResult

Rows = dict[str, list[dict[str, Any]]]

# columns that measure time on this machine and so differ between two runs of the same task
TIMING_COLUMNS = frozenset(
    {"replan_ms_median", "ms", "build_s", "solve_s", "wall_s", "t_s", "started", "ended"}
)


def _budget(d: dict[str, Any]) -> Budget:
    return Budget(**d)


def run_task(payload: dict[str, Any]) -> Rows:
    kind = payload["kind"]
    if kind == "mission":
        return mission_task(payload)
    if kind == "gap":
        return gap_task(payload)
    if kind == "solvers":
        return solvers_task(payload)
    raise ValueError(f"unknown task kind {kind!r}")


# ---- mission -----------------------------------------------------------------------------------
def mission_task(p: dict[str, Any]) -> Rows:
    """One receding-horizon run: its metrics, the CDP after every period, replan times, tracks."""
    from ..simulation import simulate

    sc = Scenario.model_validate(p["scenario"])
    res = simulate(
        sc, planner=p["planner"], agents=p["agents"], seed=p["seed"], budget=_budget(p["budget"])
    )
    m = res.metrics()
    row = {k: m[k] for k in _MISSION_KEYS}
    row["t_detect_s"] = None if m["t_detect_s"] is None else float(m["t_detect_s"])
    cdp_t = np.asarray(res.cdp_t, float)
    cdp = np.asarray(res.cdp, float)
    nod = np.asarray(res.cdp_no_detection, float)
    out: Rows = {
        "mission": [row],
        "cdp": [
            {"k": k, "t_s": float(t), "cdp": float(c), "cdp_no_detection": float(n)}
            for k, (t, c, n) in enumerate(zip(cdp_t, cdp, nod, strict=True))
        ],
        "replans": [{"i": i, "ms": float(ms)} for i, ms in enumerate(res.replan_ms)],
    }
    if p.get("trajectories", True):
        tr = np.asarray(res.trajectories, float)
        out["trajectories"] = [
            {"agent": a, "k": k, "x": float(tr[a, k, 0]), "y": float(tr[a, k, 1])}
            for a in range(tr.shape[0])
            for k in range(tr.shape[1])
        ]
    return out


_MISSION_KEYS = (
    "scenario",
    "planner",
    "agents",
    "seed",
    "detected",
    "t_detect_s",
    "reward",
    "cdp_no_detection",
    "mission_s",
    "replans",
    "replan_ms_median",
    "replans_optimal",
    "graph_vertices",
)


# ---- gap ---------------------------------------------------------------------------------------
def gap_task(p: dict[str, Any]) -> Rows:
    """The HorizonProblems met at planning calls K of one run, each solved by every solver.

    Beside the listed solvers, when both ``coupled`` and an exact joint solver are listed, the
    joint exact model is solved once more with every agent's route fixed to the coupled plan's
    (solver ``<exact>@coupled-routes``): the exact sensor schedule on the heuristic's own routes,
    which splits the coupled gap into its schedule part and its routing part.
    """
    from ..simulation import planning_instances

    sc = Scenario.model_validate(p["scenario"])
    budget = _budget(p["budget"])
    problems = planning_instances(
        sc,
        calls=p["calls"],
        planner=p["planner"],
        agents=p["agents"],
        seed=p["seed"],
        budget=budget,
    )
    rows: list[dict[str, Any]] = []
    for call, pr in zip(p["calls"], problems, strict=False):
        base = {
            "call": call,
            "t0_s": float(pr.t0),
            "n_agents": pr.n_agents,
            "horizon": pr.horizon,
            "objective_kind": pr.objective,
            "n_paths": sum(len(pr.candidate_paths(a)) for a in range(pr.n_agents)),
        }
        results: dict[str, SolveResult] = {}
        for name in p["solvers"]:
            results[name] = res = _solve(name, pr, budget)
            rows.append({**base, **result_row(res)})
        joint = [n for n in p["solvers"] if n in ("milp", "cpsat")]
        cp = results.get("coupled")
        if joint and cp is not None and cp.plan is not None:
            name = joint[0]
            fixed = fixed_route_problem(pr, cp.plan)
            res = _solve(name, fixed.problem, budget)
            res = fixed.restore(pr, res)
            rows.append({**base, **result_row(res), "solver": f"{name}@coupled-routes"})
    return {"instances": rows}


def _solve(name: str, pr: HorizonProblem, budget: Budget) -> SolveResult:
    try:
        return get(name).solve(pr, budget)
    except Exception as e:  # a solver that raises is one failed cell, not a failed task
        return SolveResult(name, "error", None, None, None, 0.0, 0.0, {"reason": repr(e)})


def result_row(res: SolveResult) -> dict[str, Any]:
    s = res.summary()
    return {
        "solver": res.solver,
        "status": res.status,
        "objective": _f(s["objective"]),
        "bound": _f(s["bound"]),
        "gap": _f(s["gap"]),
        "build_s": float(res.build_s),
        "solve_s": float(res.solve_s),
        "wall_s": float(res.wall_s),
        "reason": str(res.info.get("reason", "")),
    }


def _f(x: Any) -> float | None:
    return None if x is None or not math.isfinite(float(x)) else float(x)


class FixedRoutes:
    """A copy of a problem whose only candidate path per agent is the given plan's.

    Every agent gets private copies of its committed and path vertices (same coordinates), joined
    in a line, so no agent can switch to another's route and a route that revisits a vertex stays
    one walk. The geometry, hence every epoch's UAV position and every look, is unchanged.
    """

    def __init__(self, pr: HorizonProblem, plan: Plan) -> None:
        pos = [pr.graph.positions]
        n = len(pr.graph.positions)
        edges: list[tuple[int, int]] = []
        agents: list[AgentState] = []
        self.back: list[dict[int, int]] = []
        for a, ap in enumerate(plan.agents):
            ag = pr.agents[a]
            chain = list(ag.committed[:-1]) + list(ap.path)
            ids = list(range(n, n + len(chain)))
            pos.append(pr.graph.positions[chain])
            edges += [(i, i + 1) for i in ids[len(ag.committed) - 1 : -1]]
            k = len(ag.committed)
            agents.append(replace(ag, committed=tuple(ids[:k]), previous=None))
            self.back.append(dict(zip(ids, chain, strict=True)))
            n += len(chain)
        allpos = np.concatenate(pos)
        active = np.zeros(len(allpos), bool)
        active[len(pr.graph.positions) :] = True
        graph = Graph(allpos, np.array(edges, int).reshape(-1, 2), active, "fixed-routes")
        self.problem = replace(pr, graph=graph, agents=tuple(agents))
        for a, ap in enumerate(plan.agents):
            only = self.problem.candidate_paths(a)
            if [tuple(self.back[a][v] for v in q) for q in only] != [tuple(ap.path)]:
                raise AssertionError(f"agent {a}: route fixing left {len(only)} candidate paths")

    def restore(self, pr: HorizonProblem, res: SolveResult) -> SolveResult:
        """The result with its plan mapped back to ``pr``'s vertices and re-scored there."""
        if res.plan is None:
            return res
        plan = Plan(
            tuple(
                AgentPlan(tuple(self.back[a][v] for v in ap.path), ap.aims)
                for a, ap in enumerate(res.plan.agents)
            )
        )
        return replace(res, plan=plan, objective=evaluate(pr, plan).objective)


def fixed_route_problem(pr: HorizonProblem, plan: Plan) -> FixedRoutes:
    return FixedRoutes(pr, plan)


# ---- solvers -----------------------------------------------------------------------------------
def solvers_task(p: dict[str, Any]) -> Rows:
    """One instance file solved by one solver under one Budget (threads, time limit)."""
    pr = HorizonProblem.load(p["instance"])
    budget = _budget(p["budget"])
    res = _solve(p["solver"], pr, budget)
    row = {
        **result_row(res),
        "n_agents": pr.n_agents,
        "horizon": pr.horizon,
        "objective_kind": pr.objective,
    }
    out: Rows = {"solver_runs": [row]}
    trace = res.info.get("trace")
    if trace:  # (t_s, incumbent, bound) triples, when the backend records them
        out["progress"] = [
            {"t_s": float(t), "incumbent": _f(inc), "bound": _f(b)} for t, inc, b in trace
        ]
    return out


def trivial_task(payload: dict[str, Any]) -> Rows:
    """A task that does nothing but sleep ``payload['sleep']`` s (benchmarks, executor tests)."""
    import time

    if payload.get("sleep"):
        time.sleep(float(payload["sleep"]))
    if payload.get("fail"):
        raise RuntimeError(str(payload["fail"]))
    return {"trivial": [{"value": payload.get("value", 0)}]}
