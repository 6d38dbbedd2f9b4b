"""Decoupled GBMPS: one look table of every slot against one table per chosen path.

    python benchmarks/bench_decoupled_tables.py [--seeds 2] [--out FILE] [--note TEXT]

Team snapshots (4 agents planning) along coupled runs of the paper scenario, as in
bench_replan.py. On each: (1) build_looks of every route of every agent alone and of all slots,
with the problem's caches warm, CPU time fitted as fixed + per_slot * slots (least squares);
FIXED_SLOTS in planners/gbmps.py is the rounded ratio fixed / per_slot. (2) The decoupled plan
stage (caches cold, as in a replan) with ForScorer("paths"), ForScorer("one") and
ForScorer("auto"), alternated on each snapshot, CPU medians; the three plans must be equal.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

from searchopt import looks
from searchopt.config import load_scenario
from searchopt.looks import build_looks
from searchopt.planners.gbmps import ForScorer, plan_gbmps
from searchopt.problem import HorizonProblem
from searchopt.pruning import _LAST as graph_memo
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot


def snapshots(seeds: int, every: int = 6) -> list[HorizonProblem]:
    sc = load_scenario(scenario_path("paper"))
    out = []
    for seed in range(seeds):
        sim = Simulator(sc, planner="coupled", agents=4, seed=seed)
        done, k = False, 0
        while not done:
            if k % every == 0:
                graph_memo.clear()
                sim.world.regenerate_graph()
                pr = snapshot(sim.world, fixed=False)
                _ = pr.trees, pr.weights
                out.append(pr)
            done = sim.step()
            k += 1
    return out


def _cold(pr: HorizonProblem) -> None:
    """Forget what earlier plans kept with the problem (a replan starts from a new one)."""
    looks._INDEX.pop(pr, None)
    for name in ("cloud_centres", "cell_centres"):
        pr.__dict__.pop(name, None)


def _cpu_ms(f: object, reps: int = 5) -> float:
    ts = []
    for _ in range(reps):
        c = time.process_time()
        f()  # type: ignore[operator]
        ts.append(time.process_time() - c)
    return 1e3 * float(np.median(ts))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument(
        "--out", default=str(Path(__file__).parent / "results" / "decoupled_tables.json")
    )
    ap.add_argument("--note", default="", help="what else ran on the machine")
    a = ap.parse_args()
    load0 = os.getloadavg()
    prs = snapshots(a.seeds)
    slots, ms = [], []
    for pr in prs[::4]:
        plan_gbmps(pr, "decoupled")  # warm the problem's caches
        for ag in range(pr.n_agents):
            for route in pr.routes(ag):
                slots.append(len(route.epochs))
                ms.append(
                    _cpu_ms(lambda pr=pr, ag=ag, route=route: build_looks(pr, {ag: route.nodes}))
                )
        slots.append(sum(len(n.epochs) for ag in range(pr.n_agents) for n in pr.nodes(ag)))
        ms.append(_cpu_ms(lambda pr=pr: build_looks(pr)))
    per_slot, fixed = np.polyfit(slots, ms, 1)
    stage: dict[str, list[float]] = {"paths": [], "one": [], "auto": []}
    for pr in prs:
        plans = []
        for name in stage:
            _cold(pr)
            c = time.process_time()
            plans.append(plan_gbmps(pr, ForScorer(name)))
            stage[name].append(1e3 * (time.process_time() - c))
        if not plans[0] == plans[1] == plans[2]:
            raise SystemExit("the three table choices gave different plans")
    res = {
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "load_average_at_start": load0,
            "load_average_at_end": os.getloadavg(),
            "note": a.note,
        },
        "build_looks_fit_ms": {
            "fixed": float(fixed),
            "per_slot": float(per_slot),
            "fixed_in_slots": float(fixed / per_slot),
            "points": len(slots),
        },
        "plan_stage_ms_cpu_median": {k: float(np.median(v)) for k, v in stage.items()},
        "snapshots": len(prs),
    }
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(res, indent=1))
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
