"""Exhaustive search of tiny joint problems (for tests; models/README.md, "Brute force").

Every joint plan is enumerated: one route per agent, and on it every slew-feasible choice of a
candidate task or idle per slot. Schedules are scored in bulk by the log of non-detection
(eq 12) from the LookTable's coverage, sum_i w_i (1 - exp(sum_looks log(1 - P_D))); the best plan
is re-scored by ``evaluate`` so a wrong fast score cannot go unnoticed.
"""

from __future__ import annotations

import itertools
import time

import numpy as np

from ..evaluate import evaluate
from ..looks import LookTable, build_looks
from ..plan import AgentPlan, Plan
from ..problem import HorizonProblem
from ..result import SolveResult
from ..sensor import log_miss

Array = np.ndarray


def agent_schedules(lt: LookTable, a: int, cap: int = 10**7) -> list[tuple[int, tuple[int, ...]]]:
    """All (route, candidate-or--1 per route slot) of agent a that keep the slew limit."""
    pr = lt.problem
    sensor = pr.sensor
    out: list[tuple[int, tuple[int, ...]]] = []
    last0 = pr.agents[a].last_aim
    for r in range(len(pr.routes(a))):
        slots = lt.route_slots(a, r)

        def rec(
            k: int,
            last: Array | None,
            last_e: int,
            acc: tuple[int, ...],
            slots: Array = slots,
            r: int = r,
        ) -> None:
            if k == len(slots):
                out.append((r, acc))
                if len(out) > cap:
                    raise OverflowError("too many schedules")
                return
            s = int(slots[k])
            e = int(lt.slot_epoch[s])
            rec(k + 1, last, last_e, (*acc, -1))
            for c in range(int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])):
                q = lt.cand_aim[c]
                if not sensor.slew_ok(q, last, e - last_e):
                    continue
                rec(k + 1, q, e, (*acc, c))

        rec(0, None if last0 is None else np.asarray(last0, float), -1, ())
    return out


def count(problem: HorizonProblem, cap: int = 10**6) -> int:
    """Number of joint plans (cap + 1 when there are more than cap)."""
    lt = build_looks(problem)
    n = 1
    for a in range(problem.n_agents):
        try:
            n *= len(agent_schedules(lt, a, cap))
        except OverflowError:
            return cap + 1
        if n > cap:
            return cap + 1
    return n


def solve(problem: HorizonProblem, budget: object = None, limit: int = 2_000_000) -> SolveResult:
    """The optimal joint plan by enumeration (raises ValueError beyond ``limit`` plans)."""
    t0 = time.perf_counter()
    lt = build_looks(problem)
    pr = problem
    scheds = [agent_schedules(lt, a) for a in range(pr.n_agents)]
    if int(np.prod([len(s) for s in scheds])) > limit:
        raise ValueError("too many joint plans for brute force")
    n_el = len(lt.w)
    lg = log_miss(lt.cand_pd)
    mats, times = [], []
    for a, sc in enumerate(scheds):
        m = np.zeros((len(sc), n_el))
        for i, (_, ch) in enumerate(sc):
            for c in ch:
                if c >= 0:
                    m[i, lt.covered(c)] += lg[c]
        mats.append(m)
        times.append(np.array([pr.routes(a)[r].length_km / pr.speed for r, _ in sc]))
    best_v, best_idx = -np.inf, None
    for head in itertools.product(*[range(len(s)) for s in scheds[:-1]]):
        acc = sum((mats[a][i] for a, i in enumerate(head)), np.zeros(n_el))
        tot = acc[None, :] + mats[-1]
        val = (-np.expm1(tot)) @ lt.w
        if pr.objective == "rate":
            t = sum(float(times[a][i]) for a, i in enumerate(head)) + times[-1]
            val = val / np.maximum(t, 1e-9)
        j = int(np.argmax(val))
        if val[j] > best_v + 1e-15:
            best_v, best_idx = float(val[j]), (*head, j)
    assert best_idx is not None
    agents = []
    for a, i in enumerate(best_idx):
        r, ch = scheds[a][i]
        agents.append(
            AgentPlan(
                pr.routes(a)[r].path,
                tuple(
                    None if c < 0 else (float(lt.cand_aim[c][0]), float(lt.cand_aim[c][1]))
                    for c in ch
                ),
            )
        )
    plan = Plan(tuple(agents))
    obj = evaluate(pr, plan).objective
    if abs(obj - best_v) > 1e-9 * max(1.0, abs(obj)):
        raise AssertionError(f"fast score {best_v} != evaluate {obj}")
    return SolveResult(
        "bruteforce",
        "optimal",
        plan,
        obj,
        obj,
        0.0,
        time.perf_counter() - t0,
        {"plans": int(np.prod([len(s) for s in scheds]))},
    )
