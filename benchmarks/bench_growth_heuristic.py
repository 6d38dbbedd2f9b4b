"""Cost growth of one GBMPS replan (issue 9 part 4, heuristic half).

    python benchmarks/bench_growth_heuristic.py [--quick] [--seeds 2] [--epochs 33] [--note TEXT]

The paper scenario is the base point (M = 4 agents, horizon l = 3, a 70 x 70 grid, 1500
particles); one factor at a time is varied: agents M = 1..16, horizon l = 1..5, grid side
35..280 cells (the region, the reports and the base are scaled with it, the cell stays the FOV's
2.4 cell) and particles 10^3..10^5 (split over the two reports). For every point a coupled run is
advanced and, every ``EVERY`` epochs, the team instant (all agents planning) is timed part by
part: graph regeneration G_k (2.7), snapshot (route trees and particle prediction), the coupled
planner (look table + planning) and the decoupled planner. Medians over instants and seeds. A
least-squares line through log(time) against log(factor) gives the growth exponent (the slope)
of each part. Wall time and the process's CPU time are both recorded: on a shared machine the
CPU time is the steadier measure of the work (the code is single-threaded), and the slopes are
fitted to it. Writes ``benchmarks/results/growth_heuristic.json`` and a log-log PNG beside it;
the machine and its load average are recorded.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np

from searchopt.config import Scenario, load_scenario
from searchopt.planners.gbmps import COUPLED, DECOUPLED, plan_gbmps
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot

EVERY = 8  # epochs between timed instants
PARTS = ("graph_ms", "snapshot_ms", "coupled_ms", "decoupled_ms")


def scaled(sc: Scenario, side: int, particles: int, horizon: int) -> Scenario:
    """The paper scenario on a side x side grid with ``particles`` particles, horizon l."""
    f = side / 70.0
    region = {"width_km": sc.region.width_km * f, "height_km": sc.region.height_km * f}
    starts = [[x * f, y * f] for x, y in sc.uav.starts]
    clusters = [
        c.model_dump() | {"mean_km": [m * f for m in c.mean_km], "particles": particles // 2}
        for c in sc.prior.clusters
    ]
    return sc.with_overrides(
        region=region,
        uav={"starts": starts},
        prior={"clusters": clusters},
        planner={"horizon": horizon},
        mission={"after_detection": "search"},
    )


def _clock() -> tuple[float, float]:
    return time.perf_counter(), time.process_time()


def time_point(sc: Scenario, agents: int, seeds: int, epochs: int) -> dict[str, float]:
    """Median wall and CPU ms of each part over the timed instants of ``seeds`` coupled runs."""
    rows: dict[str, list[float]] = {p: [] for p in PARTS} | {f"{p}_cpu": [] for p in PARTS}
    for seed in range(seeds):
        sim = Simulator(sc, planner="coupled", agents=agents, seed=seed)
        for k in range(epochs):
            if k % EVERY == 0:
                c0 = _clock()
                sim.world.regenerate_graph()
                c1 = _clock()
                pr = snapshot(sim.world, fixed=False)
                _ = pr.weights
                c2 = _clock()
                plan_gbmps(pr, COUPLED)
                c3 = _clock()
                pr = snapshot(sim.world, fixed=False)
                _ = pr.weights
                c4 = _clock()
                plan_gbmps(pr, DECOUPLED)
                c5 = _clock()
                for p, (a, b) in zip(PARTS, ((c0, c1), (c1, c2), (c2, c3), (c4, c5)), strict=True):
                    rows[p].append(1e3 * (b[0] - a[0]))
                    rows[f"{p}_cpu"].append(1e3 * (b[1] - a[1]))
            if sim.step():
                break
    return {p: float(np.median(v)) for p, v in rows.items()} | {"n": len(rows[PARTS[0]])}


def slope(x: list[float], y: list[float]) -> float:
    """Least-squares exponent b of y ~ a x^b."""
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def plot(res: dict[str, Any], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(16, 4), constrained_layout=True)
    labels = {"agents": "agents M", "horizon": "horizon l", "side": "grid side", "particles": "N_p"}
    for ax, (factor, curve) in zip(axes, res["curves"].items(), strict=True):
        x = [pt["x"] for pt in curve["points"]]
        for p in PARTS:
            y = [pt[f"{p}_cpu"] for pt in curve["points"]]
            ax.loglog(x, y, "o-", label=f"{p[:-3]} (slope {curve['slopes'][p]:.2f})")
        ax.set_xlabel(labels[factor])
        ax.set_ylabel("CPU ms per replan (median)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("GBMPS replan cost growth, paper scenario base point (M=4, l=3, 70x70, 1500)")
    fig.savefig(out, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer points, one seed (a smoke run)")
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--epochs", type=int, default=33, help="epochs advanced per run")
    default = Path(__file__).parent / "results" / "growth_heuristic.json"
    ap.add_argument("--out", default=str(default))
    ap.add_argument(
        "--note", default="", help="what else ran on the machine (recorded with its load average)"
    )
    a = ap.parse_args()
    base = load_scenario(scenario_path("paper"))
    grid: dict[str, list[int]] = {
        "agents": [1, 2, 4, 8, 16],
        "horizon": [1, 2, 3, 4, 5],
        "side": [35, 70, 140, 280],
        "particles": [1000, 3000, 10000, 30000, 100000],
    }
    seeds, epochs = a.seeds, a.epochs
    if a.quick:
        grid = {k: [v[0], v[-1]] for k, v in grid.items()}
        seeds, epochs = 1, 9
    curves: dict[str, Any] = {}
    for factor, xs in grid.items():
        points = []
        for x in xs:
            at = {"agents": 4, "horizon": 3, "side": 70, "particles": 1500} | {factor: x}
            sc = scaled(base, at["side"], at["particles"], at["horizon"])
            t = time_point(sc, at["agents"], seeds, epochs)
            points.append({"x": x} | t)
            print(factor, x, {k: round(v, 2) for k, v in t.items()}, flush=True)
        xs_f = [float(p["x"]) for p in points]
        slopes = {p: slope(xs_f, [pt[f"{p}_cpu"] for pt in points]) for p in PARTS}
        wall = {p: slope(xs_f, [pt[p] for pt in points]) for p in PARTS}
        curves[factor] = {"points": points, "slopes": slopes, "slopes_wall": wall}
    res = {
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "load_average": os.getloadavg(),
            "note": a.note,
        },
        "base": {"agents": 4, "horizon": 3, "side": 70, "particles": 1500},
        "seeds": seeds,
        "epochs": epochs,
        "every": EVERY,
        "curves": curves,
    }
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=1))
    plot(res, out.with_suffix(".png"))
    print(json.dumps({f: c["slopes"] for f, c in curves.items()}, indent=1))


if __name__ == "__main__":
    main()
