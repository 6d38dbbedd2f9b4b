"""Speed of the GBMPS heuristics on the paper scenario (issue: one replan, one mission).

    python benchmarks/bench_replan.py [--seeds 5] [--out benchmarks/results/replan.json]
                                      [--planners coupled decoupled] [--note TEXT]

1. One replan of 4 agents: team HorizonProblems (all 4 agents planning) snapshotted along
   coupled runs of the paper scenario; each is timed, per planner, as
   graph regeneration + problem build + look table + planning, median over instants and
   repeats (``--planners`` picks the planners; with ``coupled`` alone numba is never started, as
   in a coupled-only process). The split is reported so that it is clear what dominates;
   `draw_ms_cpu` is the particle prediction's normal draw alone at the same size (as the code
   draws it: compiled once numba is started), the part of the problem stage no bit-identical
   change can remove. Each regeneration is timed without the G_k that dynamic_graph remembers
   from the last one (a mission reuses it at about a third of its replans: that shows in 2.,
   not here).
2. `simulate` of a one-hour mission, 4 agents, coupled, no stop at detection: wall time of
   Simulator construction + run (after imports), median over seeds. It runs after 1., so it
   gets the compiled loops when the decoupled rows have started numba
   (``numba_started_at_end`` in the output says which).
Wall time and the process's CPU time are both recorded (``*_cpu``): the code is single-threaded,
so on a shared, loaded machine the CPU time is the steadier measure of the work itself. Fixed
seeds; the machine and its load average are recorded in the output.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

from searchopt import jit
from searchopt.config import load_scenario
from searchopt.looks import build_looks
from searchopt.planners.gbmps import plan_gbmps
from searchopt.pruning import _LAST as graph_memo
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator, simulate
from searchopt.world import snapshot

SCENARIO = scenario_path("paper")


def _clock() -> tuple[float, float]:
    return time.perf_counter(), time.process_time()


def draw_ms_cpu(shape: tuple[int, ...]) -> float:
    """CPU time of the prediction's normal draw alone at this problem's size (a floor).

    Motion.paths draws (epochs, particles, 2) standard normals from the world's stream; the
    values fix every mission number, so no bit-identical speed-up can skip them. Timed as the
    code draws them: through the compiled walk (numba's ziggurat, with the running sum and the
    fold's test) once a compiled planner has started numba (``jit.started()``), else numpy's
    ``standard_normal``.
    """
    rng = np.random.default_rng(0)
    epochs, n, _ = shape
    # unit steps from the middle of a region wide enough that no position needs the fold,
    # as for nearly every particle of a snapshot
    sd, pos, hi = np.ones(epochs), np.full((n, 2), 1e6), np.full(2, 2e6)
    walk = jit.compiled_walk().walk if jit.started() else None
    if walk is not None:
        walk(rng, sd[:2], pos[:1], hi)  # compiled or loaded from the cache before the clock
    c0 = time.process_time()
    if walk is not None:
        walk(rng, sd, pos, hi)
    else:
        rng.standard_normal(shape)
    return 1e3 * (time.process_time() - c0)


def replan_times(seeds: int, planners: list[str], every: int = 6) -> dict:
    sc = load_scenario(SCENARIO)
    rows: dict[str, list[dict[str, float]]] = {name: [] for name in planners}
    for seed in range(seeds):
        sim = Simulator(sc, planner="coupled", agents=4, seed=seed)
        done, k = False, 0
        while not done:
            if k % every == 0:
                for name in rows:
                    for _ in range(3):
                        # every timed regeneration does the full work: the repeats would
                        # otherwise get the G_k that dynamic_graph remembers from the first
                        graph_memo.clear()
                        c0 = _clock()
                        sim.world.regenerate_graph()
                        c1 = _clock()
                        pr = snapshot(sim.world, fixed=False)
                        _ = pr.trees, pr.weights
                        c2 = _clock()
                        lt = build_looks(pr) if name == "coupled" else None
                        c3 = _clock()
                        plan_gbmps(pr, name, lt)
                        c4 = _clock()
                        row = {}
                        for i, part in enumerate(("graph", "problem", "looks", "plan")):
                            a, b = (c0, c1, c2, c3)[i], (c1, c2, c3, c4)[i]
                            row[f"{part}_ms"] = 1e3 * (b[0] - a[0])
                            row[f"{part}_ms_cpu"] = 1e3 * (b[1] - a[1])
                        row["total_ms"] = 1e3 * (c4[0] - c0[0])
                        row["total_ms_cpu"] = 1e3 * (c4[1] - c0[1])
                        row["planner_ms_cpu"] = 1e3 * (c4[1] - c2[1])
                        row["draw_ms_cpu"] = draw_ms_cpu(pr.part_pos.shape)
                        rows[name].append(row)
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
    walls, cpus, replans = [], [], []
    for seed in range(seeds):
        t0, c0 = _clock()
        res = simulate(sc, planner="coupled", agents=4, seed=seed)
        t1, c1 = _clock()
        walls.append(t1 - t0)
        cpus.append(c1 - c0)
        replans.append(res.replans)
    return {
        "wall_s_median": float(np.median(walls)),
        "cpu_s_median": float(np.median(cpus)),
        "wall_s": walls,
        "cpu_s": cpus,
        "replans": replans,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "replan.json"))
    ap.add_argument(
        "--note", default="", help="what else ran on the machine (recorded with its load average)"
    )
    ap.add_argument(
        "--planners",
        nargs="+",
        choices=("coupled", "decoupled"),
        default=["coupled", "decoupled"],
        help="planners to time; `--planners coupled` keeps numba unstarted, as in a coupled-only "
        "process (the compiled walk, G_k and route trees then stay on numpy)",
    )
    a = ap.parse_args()
    res = {
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "load_average_at_start": os.getloadavg(),
            "note": a.note,
        },
        "numba_started_at_end": None,
        "replan_4_agents": replan_times(a.seeds, a.planners),
        "mission_1h_4_agents_coupled": mission_times(a.seeds),
    }
    res["machine"]["load_average_at_end"] = os.getloadavg()
    res["numba_started_at_end"] = jit.started()
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(res, indent=1))
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
