"""Reproduce the paper's Tables 1 and 2 on experiments/scenarios/paper.toml.

    python experiments/paper_tables.py --seeds 50 [--workers 2] [--out experiments/results]

Table 1: mean time to first detection T* for M = 1..4 agents (coupled GBMPS), with the ratios
T*(M)/T*(1) beside the paper's. Table 2: final cumulative detection probability (CDP, "reward")
of static-lattice, decoupled and coupled GBMPS. Every run is `Simulator(...).run()`, the same
code path as `searchopt simulate`; runs are spread over processes with concurrent.futures.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from tqdm import tqdm

from searchopt.config import load_scenario
from searchopt.simulation import Simulator

PAPER_T = {1: 1592, 2: 1181, 3: 975, 4: 931}
PAPER_R = {"static-lattice": 0.32, "decoupled": 0.75, "coupled": 0.78}
SCENARIO = Path(__file__).parent / "scenarios" / "paper.toml"


def run_one(args: tuple[str, str, int, int]) -> dict:
    path, planner, m, seed = args
    return Simulator(load_scenario(path), planner=planner, agents=m, seed=seed).run()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--scenario", default=str(SCENARIO))
    ap.add_argument("--agents", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--planners", nargs="+", default=list(PAPER_R))
    ap.add_argument("--out", default=str(Path(__file__).parent / "results"))
    a = ap.parse_args()
    jobs = [(a.scenario, p, m, s) for p in a.planners for m in a.agents for s in range(a.seeds)]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.workers) as ex:
        runs = list(tqdm(ex.map(run_one, jobs, chunksize=4), total=len(jobs), file=sys.stderr))
    wall = time.perf_counter() - t0
    rows = []
    for p in a.planners:
        for m in a.agents:
            rs = [r for r in runs if r["planner"] == p and r["agents"] == m]
            det = [r["t_detect_s"] for r in rs if r["detected"]]
            cens = [r["t_detect_s"] if r["detected"] else r["mission_s"] for r in rs]
            rows.append(
                {
                    "planner": p,
                    "agents": m,
                    "runs": len(rs),
                    "detected_frac": len(det) / len(rs),
                    "t_detect_mean_detected": float(np.mean(det)) if det else None,
                    "t_detect_mean_censored": float(np.mean(cens)),
                    "reward_mean": float(np.mean([r["reward"] for r in rs])),
                    "reward_sem": float(np.std([r["reward"] for r in rs]) / np.sqrt(len(rs))),
                    "replan_ms_median": float(np.median([r["replan_ms_median"] for r in rs])),
                }
            )
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    meta = {
        "seeds": a.seeds,
        "scenario": a.scenario,
        "wall_s": wall,
        "machine": f"{platform.machine()} {platform.processor()} cpus={os.cpu_count()}",
        "python": platform.python_version(),
    }
    (out / "paper_tables.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1))
    lines = [
        "# Paper Tables 1 and 2, reproduced",
        "",
        f"{a.seeds} seeds per cell, scenario `{Path(a.scenario).name}`, {meta['machine']}, "
        f"{wall:.0f} s wall.",
        "",
        "| planner | M | detected | mean T* (detected) | mean T* (undetected = mission) "
        "| T*(M)/T*(1) | paper ratio | final CDP | paper CDP |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        base = next(x for x in rows if x["planner"] == r["planner"] and x["agents"] == 1)
        ratio = r["t_detect_mean_censored"] / base["t_detect_mean_censored"]
        pr = PAPER_T[r["agents"]] / PAPER_T[1] if r["agents"] in PAPER_T else float("nan")
        td = r["t_detect_mean_detected"]
        lines.append(
            f"| {r['planner']} | {r['agents']} | {r['detected_frac']:.2f} | "
            f"{'-' if td is None else f'{td:.0f}'} | {r['t_detect_mean_censored']:.0f} | "
            f"{ratio:.2f} | {pr:.2f} | {r['reward_mean']:.3f} ± {r['reward_sem']:.3f} | "
            f"{PAPER_R.get(r['planner'], float('nan')):.2f} |"
        )
    (out / "paper_tables.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
