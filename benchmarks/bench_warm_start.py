"""How far the exact backends' warm start is from the optimum, and what a better one buys them
(issue 9.2, "CP-SAT within 3x"; results/exact-tried.md, "CP-SAT within 3x, fifth session").

    python benchmarks/bench_warm_start.py [--seeds 3] [--only NAME ..] [--out FILE]

Per library instance: the coupled GBMPS plan (``common.warm_start``, every backend's start)
against the optimum of ``optima.csv``; two local searches around it, both scoring plans on the
look table and keeping a move only when ``evaluate`` confirms it: "routes" (for each agent in
turn, every route with the others' schedules fixed, scheduled by GBMPS's single-route scheduler
``best_schedule`` on the remaining mass, repeated while it improves) and "kicks" (on the coupled
routes: for each slot, each of its five best tasks forced in, then coordinate ascent of every
agent's schedule, kept when better); and the optimum itself (a route-branching MILP solve, a
measurement only). Then each start as the hint and lambda_0 of one CP-SAT chain (without the
route-fixed phase, so that the start alone differs; median CPU s and deterministic time over
``--seeds`` seeds) and of the MILP (route branching, median CPU s of three). Writes
``benchmarks/results/warm_start.json`` with the machine and its load.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np
from record import machine, write

from searchopt.budget import Budget
from searchopt.evaluate import PlanError, evaluate
from searchopt.looks import LookTable, build_looks
from searchopt.models import common, cpsat, jointmodel, milp, routebb
from searchopt.plan import AgentPlan, Plan
from searchopt.planners.gbmps import best_schedule
from searchopt.planners.schedule import improve
from searchopt.problem import HorizonProblem

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "warm_start.json"
INST = ROOT / "models" / "instances"
OPTIMA = ROOT / "searchopt" / "data" / "instances" / "optima.csv"
Array = np.ndarray
State = tuple[list[int], list[Array]]  # route and candidate-per-route-slot of every agent


def state_of(pr: HorizonProblem, lt: LookTable, plan: Plan) -> State:
    md_r, md_ch = [], []
    for a, ap in enumerate(plan.agents):
        r = next(i for i, rt in enumerate(pr.routes(a)) if rt.path == ap.path)
        slots = lt.route_slots(a, r)
        ch = np.full(len(slots), -1)
        for k, (s, q) in enumerate(zip(slots, ap.aims, strict=True)):
            if q is not None:
                lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                ch[k] = lo + int(np.argmin(np.abs(lt.cand_aim[lo:hi] - np.asarray(q)).sum(1)))
        md_r.append(r)
        md_ch.append(ch)
    return md_r, md_ch


def plan_of(pr: HorizonProblem, lt: LookTable, st: State) -> Plan:
    agents = []
    for a, (r, ch) in enumerate(zip(*st, strict=True)):
        aims = tuple(
            None if c < 0 else (float(lt.cand_aim[c][0]), float(lt.cand_aim[c][1])) for c in ch
        )
        agents.append(AgentPlan(pr.routes(a)[r].path, aims))
    return Plan(tuple(agents))


def mass(pr: HorizonProblem, lt: LookTable, chs: list[Array], skip: int = -1) -> Array:
    u = pr.weights.copy()
    for a, ch in enumerate(chs):
        if a != skip:
            for c in ch[ch >= 0].tolist():
                lt.apply(u, c)
    return u


def value(pr: HorizonProblem, lt: LookTable, st: State) -> float:
    reward = float(pr.weights.sum() - mass(pr, lt, st[1]).sum())
    if pr.objective == "reward":
        return reward
    return reward / (sum(pr.routes(a)[r].length_km for a, r in enumerate(st[0])) / pr.speed)


def accept(pr: HorizonProblem, lt: LookTable, new: State, best: float) -> bool:
    """A move is kept when the table's score and evaluate (the one scorer) both improve; a plan
    evaluate refuses (a forced task that breaks the slew limit) is not."""
    if value(pr, lt, new) <= best * (1 + 1e-12):
        return False
    try:
        return evaluate(pr, plan_of(pr, lt, new)).objective > best * (1 + 1e-12)
    except PlanError:
        return False


def route_search(pr: HorizonProblem, lt: LookTable, st: State) -> State:
    best = value(pr, lt, st)
    moved = True
    while moved:
        moved = False
        for a in range(pr.n_agents):
            u = mass(pr, lt, st[1], skip=a)
            for r in range(len(pr.routes(a))):
                slots = lt.route_slots(a, r)
                ch = np.asarray(best_schedule(lt, a, slots, u, st[1][a] if r == st[0][a] else None))
                new = ([*st[0][:a], r, *st[0][a + 1 :]], [*st[1][:a], ch, *st[1][a + 1 :]])
                if accept(pr, lt, new, best):
                    st, best, moved = new, value(pr, lt, new), True
    return st


def ascent(pr: HorizonProblem, lt: LookTable, st: State) -> State:
    chs = [c.copy() for c in st[1]]
    while True:
        v0 = value(pr, lt, (st[0], chs))
        for a in range(pr.n_agents):
            u = mass(pr, lt, chs, skip=a)
            chs[a] = np.asarray(improve(lt, a, lt.route_slots(a, st[0][a]), chs[a], u))
        if value(pr, lt, (st[0], chs)) <= v0 * (1 + 1e-12):
            return st[0], chs


def kick_search(pr: HorizonProblem, lt: LookTable, st: State, top: int = 5) -> State:
    best = value(pr, lt, st)
    moved = True
    while moved:
        moved = False
        for a in range(pr.n_agents):
            for k, s in enumerate(lt.route_slots(a, st[0][a]).tolist()):
                lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                if hi == lo:
                    continue
                own = st[1][a].copy()
                own[k] = -1
                u = mass(pr, lt, [*st[1][:a], own, *st[1][a + 1 :]])
                for j in np.argsort(-lt.slot_gains(u, lo, hi))[:top].tolist():
                    if lo + j == st[1][a][k]:
                        continue
                    own[k] = lo + j
                    new = ascent(pr, lt, (st[0], [*st[1][:a], own.copy(), *st[1][a + 1 :]]))
                    if accept(pr, lt, new, best):
                        st, best, moved = new, value(pr, lt, new), True
                        break
    return st


def chain_times(pr: HorizonProblem, lt: LookTable, start: Plan, seeds: int) -> dict[str, Any]:
    """CP-SAT (no route phase) and MILP from ``start``: median CPU s, CP-SAT's dtime."""
    cpu, dt, mcpu = [], [], []
    for seed in range(seeds):
        b = Budget(time_limit=60, seed=seed)
        c0 = time.process_time()
        md = jointmodel.build_model(pr, lt)
        be = cpsat.CpsatBackend(md, b, md.encode(start), route_phase=False)
        res = common.optimise(md, be, b, "cpsat", 0.0, start)
        cpu.append(time.process_time() - c0)
        dt.append(sum(s["dtime"] for s in be.solves))
        assert res.status == "optimal", res.summary()
    for _ in range(3):
        b = Budget(time_limit=60)
        c0 = time.process_time()
        md = jointmodel.build_model(pr, lt)
        res = common.optimise(md, routebb.RouteBranching(md, b), b, "milp", 0.0, start)
        mcpu.append(time.process_time() - c0)
        assert res.status == "optimal", res.summary()
    return {
        "cpsat_cpu_s": statistics.median(cpu),
        "cpsat_dtime": statistics.median(dt),
        "milp_cpu_s": statistics.median(mcpu),
    }


def bench(pr: HorizonProblem, opt: float, seeds: int) -> dict[str, Any]:
    lt = build_looks(pr)
    t0 = time.perf_counter()
    coupled = common.warm_start(pr, lt)
    starts: dict[str, tuple[Plan, float]] = {"coupled": (coupled, time.perf_counter() - t0)}
    st = state_of(pr, lt, coupled)
    for name, search in (("routes", route_search), ("kicks", kick_search)):
        t0 = time.perf_counter()
        found = search(pr, lt, st)
        starts[name] = (plan_of(pr, lt, found), time.perf_counter() - t0)
    starts["optimum"] = (milp.solve(pr, Budget(time_limit=600)).plan, 0.0)  # a measurement only
    row: dict[str, Any] = {"optima_csv": opt}
    for name, (plan, secs) in starts.items():
        row[name] = {
            "of_optimum": evaluate(pr, plan).objective / opt,
            "search_s": secs,
            **chain_times(pr, lt, plan, seeds),
        }
    return row


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--out", default=str(OUT))
    a = ap.parse_args()
    with OPTIMA.open() as f:
        optima = {r["instance"]: float(r["optimal"]) for r in csv.DictReader(f)}
    res: dict[str, Any] = {"machine": machine(), "seeds": a.seeds}
    for path in sorted(INST.glob("*.json")):
        skip = path.stem == "paper-4a-h3-slew-rate" and not a.only  # minutes per start
        if skip or (a.only and path.stem not in a.only):
            continue
        res[path.stem] = bench(HorizonProblem.load(path), optima[path.stem], a.seeds)
        r = res[path.stem]
        print(
            path.stem,
            " ".join(
                f"{k} {v['of_optimum']:.4f} ({v['search_s'] * 1e3:.1f} ms) cpsat"
                f" {v['cpsat_cpu_s']:.3f} [{v['cpsat_dtime']:.3f}] milp {v['milp_cpu_s']:.3f}"
                for k, v in r.items()
                if isinstance(v, dict)
            ),
            flush=True,
        )
    write(res, Path(a.out))


if __name__ == "__main__":
    main()
