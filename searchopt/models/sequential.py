"""sequential-exact: each agent's subproblem solved exactly, in order 1..M (eq 15).

Agent a's single-agent problem carries the fixed looks of the problem plus the schedules already
chosen for agents 1..a-1; its optimum (MILP, :mod:`searchopt.models.milp`) is appended to them.
For objective "rate" each subproblem maximises that agent's own r(P)/c(P) (eq 18), as GBMPS does.
The joint plan is scored by ``evaluate``. It is a heuristic for the joint problem (bound None,
status "feasible"); ``info["agent_status"]`` says whether every subproblem was proven optimal.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from ..budget import Budget
from ..evaluate import evaluate, plan_looks
from ..plan import Plan
from ..problem import HorizonProblem
from ..result import SolveResult
from .milp import solve as milp_solve


def solve(problem: HorizonProblem, budget: Budget) -> SolveResult:
    t0 = time.perf_counter()
    fe, fa, fp = problem.fixed_epoch, problem.fixed_aim, problem.fixed_pd
    plans, build = [], 0.0
    statuses: list[str] = []
    for a in range(problem.n_agents):
        left = max(budget.time_limit - (time.perf_counter() - t0), 1e-3)
        sub = replace(
            problem, agents=(problem.agents[a],), fixed_epoch=fe, fixed_aim=fa, fixed_pd=fp
        )
        res = milp_solve(sub, replace(budget, time_limit=left), name="sequential-exact")
        if res.plan is None:
            return SolveResult(
                "sequential-exact",
                "error",
                None,
                None,
                None,
                build,
                time.perf_counter() - t0 - build,
                {
                    "reason": f"agent {a}: {res.info.get('reason', res.status)}",
                    "agent_status": statuses + [res.status],
                },
            )
        build += res.build_s
        statuses.append(res.status)
        ap = res.plan.agents[0]
        plans.append(ap)
        ep, aims, pd = plan_looks(sub, res.plan)[0]
        fe = np.concatenate([fe, ep]).astype(int)
        fa = np.concatenate([fa.reshape(-1, 2), aims]).reshape(-1, 2)
        fp = np.concatenate([fp, pd])
    plan = Plan(tuple(plans))
    # a heuristic for the joint problem (no joint bound): never "optimal"; agent_status says
    # whether every subproblem was proven
    status = "time_limit" if "time_limit" in statuses else "feasible"
    status = "interrupted" if "interrupted" in statuses else status  # a signal (interrupt.py)
    return SolveResult(
        "sequential-exact",
        status,
        plan,
        evaluate(problem, plan).objective,
        None,
        build,
        time.perf_counter() - t0 - build,
        {"agent_status": statuses},
    )
