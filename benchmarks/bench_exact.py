"""Exact-solver benchmark: the MILP (route branching), the plain Pyomo/HiGHS MIP of the same
model and CP-SAT, wall times (median of ``--repeat``) on the library instances.

    python benchmarks/bench_exact.py [--repeat 1] [--time-limit 60] [--only NAME ..]
                                     [--backends milp milp-seq milp-noflow
                                     milp-pyomo cpsat]

The instances are the saved library files ``models/instances/*.json`` (the problems whose optima
``optima.csv`` certifies). ``milp-pyomo`` is the model as one MIP through Pyomo's APPSI HiGHS
(the solve path before route branching, kept for any Pyomo solver); ``milp-seq`` is route
branching with the sequence bound (searchopt/models/seqbound.py); ``milp-noflow`` is route
branching with the compact route-fixed MIPs (before searchopt/models/seqflow.py). Writes
``benchmarks/results/exact.json`` with the machine and its load average: on a shared machine the
times are inflated, compare the backends within one run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path
from typing import Any

from record import machine, write

from searchopt.models import cpsat, milp
from searchopt.problem import HorizonProblem
from searchopt.registry import Budget

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "exact.json"
INST = ROOT / "models" / "instances"
BACKENDS: dict[str, Any] = {
    "milp": milp.solve,
    "milp-seq": lambda pr, b: milp.solve(pr, b, sequence_bound=True),
    "milp-noflow": lambda pr, b: milp.solve(pr, b, leaf_flow=False),
    "milp-pyomo": milp.solve_with,
    "cpsat": cpsat.solve,
}
# route branching's work (the last run): node LPs, route-fixed MIPs, sequence-flow LPs (and
# those that pruned their leaf), compact-first MIPs skipped (leafsolve.COMPACT_GIVE_UP), flow
# MIPs that waited in the heap, nodes put back with their own bound, children pruned by their
# parent's duals, leaves not pushed because their route-fixed problem is solved or waiting
# (routebb.py), Lagrangian fixings and the leaves they pruned (flowlagr.py), node LPs stopped at
# the incumbent as cutoff (routebb.py)
COUNTS = (
    "nodes",
    "lps",
    "mips",
    "flow_lps",
    "flow_pruned",
    "compact_skipped",
    "flow_waiting",
    "requeued",
    "dual_pruned",
    "leaf_skipped",
    "lagrangians",
    "lagr_pruned",
    "lp_cutoff",
)


def bench(pr: HorizonProblem, repeat: int, budget: Budget, backends: list[str]) -> dict[str, Any]:
    row: dict[str, Any] = {}
    for name in backends:
        runs, cpu = [], []
        for _ in range(repeat):
            c0 = time.process_time()  # all threads of the process: CP-SAT's workers too
            runs.append(BACKENDS[name](pr, budget))
            cpu.append(time.process_time() - c0)
        row[name] = {
            "status": [r.status for r in runs],
            "load_avg": os.getloadavg()[0],
            "objective": runs[-1].objective,
            "bound": runs[-1].bound,
            "build_s": statistics.median(r.build_s for r in runs),
            "solve_s": statistics.median(r.solve_s for r in runs),
            "wall_s": statistics.median(r.wall_s for r in runs),
            "cpu_s": statistics.median(cpu),
            "counts": {k: runs[-1].info[k] for k in COUNTS if k in runs[-1].info},
        }
    if "milp" in row and "cpsat" in row:
        row["cpsat_over_milp"] = row["cpsat"]["wall_s"] / max(row["milp"]["wall_s"], 1e-9)
    if "milp" in row and "milp-seq" in row:
        row["seq_over_milp"] = row["milp-seq"]["wall_s"] / max(row["milp"]["wall_s"], 1e-9)
    if "milp" in row and "milp-noflow" in row:
        row["noflow_over_milp"] = row["milp-noflow"]["wall_s"] / max(row["milp"]["wall_s"], 1e-9)
    if "milp" in row and "milp-pyomo" in row:
        row["pyomo_over_milp"] = row["milp-pyomo"]["wall_s"] / max(row["milp"]["wall_s"], 1e-9)
    return row


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--backends", nargs="*", default=list(BACKENDS), choices=list(BACKENDS))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--options", default="{}", help="backend options as JSON (Budget.options)")
    ap.add_argument("--out", default=str(OUT))
    a = ap.parse_args()
    budget = Budget(time_limit=a.time_limit, threads=a.threads, options=json.loads(a.options))
    res: dict[str, Any] = {
        "machine": machine(),
        "time_limit_s": a.time_limit,
        "repeat": a.repeat,
        "threads": a.threads,
        "options": budget.options,
    }
    for path in sorted(INST.glob("*.json")):
        if a.only and path.stem not in a.only:
            continue
        res[path.stem] = bench(HorizonProblem.load(path), a.repeat, budget, a.backends)
        print(path.stem, json.dumps(res[path.stem]), flush=True)
    write(res, Path(a.out))


if __name__ == "__main__":
    main()
