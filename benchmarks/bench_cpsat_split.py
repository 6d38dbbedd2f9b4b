"""Where CP-SAT's time goes on the library instances, beside the MILP's total (issue 9.2).

    python benchmarks/bench_cpsat_split.py [--repeat 3] [--seeds 1] [--only NAME ..]
                                           [--options JSON] [--first-looks] [--out FILE]

Per instance, medians over ``--repeat`` runs of the CP-SAT chain split as the solve runs it
(:func:`searchopt.models.common.solve_exact`): look table, warm start (coupled plan), joint model,
CP-SAT proto (the backend), then the Dinkelbach / OA loop; inside the loop the CP-SAT solves
(count = masters, CP-SAT's own wall time, deterministic time, branches, LP iterations) and the
rest (decoding and scoring the solutions). Deterministic time does not depend on the machine's
load, so it compares CP-SAT settings on a shared machine; it is summed over ``--seeds`` seeds
(CP-SAT's per-seed spread is up to 5x on some instances). The MILP's wall time (route branching)
is measured in the same minutes for the ratio. Writes ``benchmarks/results/cpsat_split.json``
with the machine and its load average. ``--first-looks`` adds the J10 rows
(:mod:`searchopt.models.cpsat_cuts`, off by default).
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

from searchopt.budget import Budget
from searchopt.looks import build_looks
from searchopt.models import common, cpsat, jointmodel, milp
from searchopt.problem import HorizonProblem

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "cpsat_split.json"
INST = ROOT / "models" / "instances"


def split(pr: HorizonProblem, budget: Budget, first_looks: bool = False) -> dict[str, Any]:
    """One CP-SAT solve of ``pr``, phase by phase (the steps of ``solve_exact``)."""
    t = [time.perf_counter()]
    lt = build_looks(pr)
    t.append(time.perf_counter())
    start = common.warm_start(pr, lt)
    t.append(time.perf_counter())
    md = jointmodel.build_model(pr, lt)
    t.append(time.perf_counter())
    backend = cpsat.CpsatBackend(md, budget, md.encode(start), first_looks=first_looks)
    t.append(time.perf_counter())
    res = common.optimise(md, backend, budget, "cpsat", t[-1] - t[0], start)
    solves = backend.solves
    return {
        "status": res.status,
        "looks_s": t[1] - t[0],
        "warm_start_s": t[2] - t[1],
        "model_s": t[3] - t[2],
        "proto_s": t[4] - t[3],
        "loop_s": res.solve_s,
        "masters": len(solves),
        "cpsat_wall_s": sum(s["wall_s"] for s in solves),
        "loop_rest_s": res.solve_s - sum(s["wall_s"] for s in solves),
        "part_lp_s": backend.lp_s,  # glop's part LPs of a split master (in loop_rest_s)
        "dtime": sum(s["dtime"] for s in solves),
        "branches": sum(s["branches"] for s in solves),
        "lp_iterations": sum(s["lp_iterations"] for s in solves),
        "wall_s": res.wall_s,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--options", default="{}", help="CP-SAT options as JSON (Budget.options)")
    ap.add_argument("--first-looks", action="store_true", help="add the J10 rows (cpsat_cuts)")
    ap.add_argument("--out", default=str(OUT))
    a = ap.parse_args()
    opts = json.loads(a.options)
    res: dict[str, Any] = {
        "machine": machine(),
        "repeat": a.repeat,
        "seeds": a.seeds,
        "options": opts,
        "first_looks": a.first_looks,
    }
    for path in sorted(INST.glob("*.json")):
        if a.only and path.stem not in a.only:
            continue
        pr = HorizonProblem.load(path)
        runs = [
            split(pr, Budget(time_limit=a.time_limit, seed=s, options=opts), a.first_looks)
            for s in range(a.seeds)
            for _ in range(a.repeat)
        ]
        row: dict[str, Any] = {"status": sorted({r["status"] for r in runs})}
        for k in runs[0]:
            if k != "status":
                row[k] = statistics.median(r[k] for r in runs)
        row["dtime_sum_over_seeds"] = sum(r["dtime"] for r in runs) / a.repeat
        mw = [milp.solve(pr, Budget(time_limit=a.time_limit)).wall_s for _ in range(a.repeat)]
        row["milp_wall_s"] = statistics.median(mw)
        row["cpsat_over_milp"] = row["wall_s"] / max(row["milp_wall_s"], 1e-9)
        row["load_avg"] = os.getloadavg()[0]
        res[path.stem] = row
        print(
            path.stem,
            json.dumps({k: round(v, 4) if isinstance(v, float) else v for k, v in row.items()}),
            flush=True,
        )
    write(res, Path(a.out))


if __name__ == "__main__":
    main()
