"""Speed of the GBMPS heuristics on the paper scenario (issue: one replan, one mission).

    python benchmarks/bench_replan.py [--seeds 5] [--out benchmarks/results/replan.json]

1. One replan of 4 agents: team HorizonProblems (all 4 agents planning) snapshotted along
   coupled runs of the paper scenario; each is timed, per planner, as
   graph regeneration + problem build + look table + planning, median over instants and
   repeats. The split is reported so that it is clear what dominates.
2. `simulate` of a one-hour mission, 4 agents, coupled, no stop at detection: wall time of
   Simulator construction + run (after imports), median over seeds.
Fixed seeds; the machine is recorded in the output.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

from searchopt.config import load_scenario
from searchopt.looks import build_looks
from searchopt.planners.gbmps import plan_gbmps
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator, simulate
from searchopt.world import snapshot

SCENARIO = scenario_path("paper")


def replan_times(seeds: int, every: int = 6) -> dict:
    sc = load_scenario(SCENARIO)
    rows: dict[str, list[dict[str, float]]] = {"coupled": [], "decoupled": []}
    for seed in range(seeds):
        sim = Simulator(sc, planner="coupled", agents=4, seed=seed)
        done, k = False, 0
        while not done:
            if k % every == 0:
                for name in rows:
                    for _ in range(3):
                        t0 = time.perf_counter()
                        sim.world.regenerate_graph()
                        t1 = time.perf_counter()
                        pr = snapshot(sim.world, fixed=False)
                        _ = pr.trees, pr.weights
                        t2 = time.perf_counter()
                        lt = build_looks(pr) if name == "coupled" else None
                        t3 = time.perf_counter()
                        plan_gbmps(pr, name, lt)
                        t4 = time.perf_counter()
                        rows[name].append(
                            {
                                "graph_ms": 1e3 * (t1 - t0),
                                "problem_ms": 1e3 * (t2 - t1),
                                "looks_ms": 1e3 * (t3 - t2),
                                "plan_ms": 1e3 * (t4 - t3),
                                "total_ms": 1e3 * (t4 - t0),
                            }
                        )
            done = sim.step()
            k += 1
    return {
        name: {key: float(np.median([r[key] for r in rs])) for key in rs[0]} | {"n": len(rs)}
        for name, rs in rows.items()
    }


def mission_times(seeds: int) -> dict:
    sc = load_scenario(SCENARIO).with_overrides(
        mission={"after_detection": "search", "duration_s": 3600.0}
    )
    walls, replans = [], []
    for seed in range(seeds):
        t0 = time.perf_counter()
        res = simulate(sc, planner="coupled", agents=4, seed=seed)
        walls.append(time.perf_counter() - t0)
        replans.append(res.replans)
    return {"wall_s_median": float(np.median(walls)), "wall_s": walls, "replans": replans}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "replan.json"))
    a = ap.parse_args()
    res = {
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
        },
        "replan_4_agents": replan_times(a.seeds),
        "mission_1h_4_agents_coupled": mission_times(a.seeds),
    }
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(res, indent=1))
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
