"""What a 4-agent decoupled replan costs at the least, with its numbers unchanged (issue 9).

    python benchmarks/bench_decoupled_floor.py [--seeds 3] [--out FILE] [--note TEXT]

On the instants of ``bench_replan.py`` (paper scenario, coupled runs, every 6th epoch, 3
repeats each) it times, in CPU time, the decoupled replan's stages as bench_replan does (graph,
problem, plan) and beside them:

* ``draw``: the particle prediction's seeded normal draw of (epochs, particles, 2) alone, as
  the code draws it (``bench_replan.draw_ms_cpu``: the compiled walk when numba is on). Its
  values fix every mission number, so no bit-identical change removes it;
* ``kernels``: the compiled loops the plan stage calls (``planners/_jit*.py`` and
  ``_jit_forsets.py``), replayed on the arguments they were called with: the plan stage's own
  numeric work, numba's per-call dispatch included. The rest of the plan stage
  (``plan - kernels``) is Python and numpy glue.

``floor_ms_cpu`` = draw + kernels: the replan if graph, trees and every other line of Python
cost nothing. Medians over instants and repeats; the machine and its load are recorded.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np
from bench_decoupled_pieces import replan
from bench_replan import draw_ms_cpu
from record import machine, write

from searchopt import _jit_forsets
from searchopt.config import load_scenario
from searchopt.planners import _jit, _jit_for, _jit_plan, _jit_tasks, kernels
from searchopt.planners.gbmps import plan_gbmps
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot

KERNELS = {
    _jit: ("greedy", "improve", "apply_all", "route_rewards"),
    _jit_tasks: ("path_tasks", "cloud_sums"),
    _jit_for: ("segment_particles", "flown"),
    # one agent's whole step (route rewards, pick, tasks, greedy + ascent, update) in one call
    # since 62ae3cd: the kernels above that it runs inside are not called from Python there;
    # the tracks' cloud sums in one call (cloud_runs) since session 20
    _jit_plan: ("agent_step", "cloud_runs"),
    # the cells inside FOR(P) of segments not seen before (session 20)
    _jit_forsets: ("segment_cells",),
}
CALLS: list[tuple[Any, tuple[Any, ...]]] = []


def _recording(f: Any) -> Any:
    def call(*args: Any) -> Any:
        # copies: apply_all changes u in place, and the replay must see the values of the call
        CALLS.append((f, tuple(a.copy() if isinstance(a, np.ndarray) else a for a in args)))
        return f(*args)

    return call


def _replay_ms(calls: list[tuple[Any, tuple[Any, ...]]]) -> dict[str, float]:
    """CPU ms of the calls replayed on copies of their arguments, per kernel (best of 3)."""
    best: dict[str, float] = {}
    for _ in range(3):
        fresh = [
            (f, tuple(a.copy() if isinstance(a, np.ndarray) else a for a in x)) for f, x in calls
        ]
        spent: dict[str, float] = {}
        for f, args in fresh:
            c0 = time.process_time()
            f(*args)
            spent[f.__name__] = spent.get(f.__name__, 0.0) + time.process_time() - c0
        for name, t in spent.items():
            best[name] = min(best.get(name, np.inf), 1e3 * t)
    return best


def floor_times(seeds: int, every: int = 6) -> dict[str, Any]:
    if not kernels.AVAILABLE:
        raise SystemExit("numba is not installed (or SEARCHOPT_NUMBA=0): nothing compiled to time")
    sc = load_scenario(scenario_path("paper"))
    rows: list[dict[str, float]] = []
    saved = {(m, n): getattr(m, n) for m, names in KERNELS.items() for n in names}
    for seed in range(seeds):
        sim = Simulator(sc, planner="coupled", agents=4, seed=seed)
        done, k = False, 0
        while not done:
            if k % every == 0:
                for _ in range(3):
                    graph, problem, plan = replan(sim)
                    # the same plan again on a fresh snapshot, its kernel calls recorded
                    pr2 = snapshot(sim.world, fixed=False)
                    CALLS.clear()
                    for (m, n), f in saved.items():
                        setattr(m, n, _recording(f))
                    try:
                        plan_gbmps(pr2, "decoupled", None)
                    finally:
                        for (m, n), f in saved.items():
                            setattr(m, n, f)
                    rows.append(
                        {
                            "graph_ms_cpu": 1e3 * graph,
                            "problem_ms_cpu": 1e3 * problem,
                            "plan_ms_cpu": 1e3 * plan,
                            "total_ms_cpu": 1e3 * (graph + problem + plan),
                            "draw_ms_cpu": draw_ms_cpu(pr2.part_pos.shape),
                            "kernel_calls": float(len(CALLS)),
                        }
                    )
                    per = _replay_ms(CALLS)
                    rows[-1]["kernels_ms_cpu"] = sum(per.values())
                    rows[-1] |= {f"kernel_{n}_ms_cpu": t for n, t in per.items()}
            done = sim.step()
            k += 1
    keys = sorted({key for r in rows for key in r})
    med = {key: float(np.median([r.get(key, 0.0) for r in rows])) for key in keys}
    med["problem_minus_draw_ms_cpu"] = float(
        np.median([r["problem_ms_cpu"] - r["draw_ms_cpu"] for r in rows])
    )
    med["plan_glue_ms_cpu"] = float(
        np.median([r["plan_ms_cpu"] - r["kernels_ms_cpu"] for r in rows])
    )
    med["floor_ms_cpu"] = float(np.median([r["draw_ms_cpu"] + r["kernels_ms_cpu"] for r in rows]))
    return med | {"n": len(rows)}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument(
        "--out", default=str(Path(__file__).parent / "results" / "decoupled_floor.json")
    )
    ap.add_argument("--note", default="", help="what else ran on the machine")
    a = ap.parse_args()
    res: dict[str, Any] = {"machine": machine() | {"note": a.note}}
    res["decoupled_replan_4_agents"] = floor_times(a.seeds)
    write(res, Path(a.out))
    print(res)


if __name__ == "__main__":
    main()
