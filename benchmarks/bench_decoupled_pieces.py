"""The pieces of a 4-agent decoupled replan, timed apart (issue 9, third pass).

    PYTHONPATH=CHECKOUT python benchmarks/bench_decoupled_pieces.py [--profile]

Two coupled runs of the paper scenario (seeds 0, 1), stepped; every third step a decoupled
replan as bench_replan.py times it (graph regeneration without the remembered G_k, snapshot,
plan_gbmps "decoupled"), 5 repeats: the stage medians, CPU. Then the pieces, replayed on the
arguments they were called with during those replans (min over 7 replays, CPU, per replan):
pruning_mass, the bin table's pairs, _surviving (G_k's join), route_tree, forpath._segments
and forsets._segment_cells (its memo warm), and the particle prediction. It runs on checkouts
from before the third pass too, so that old and new can be timed back to back.
``--profile``: a cProfile (CPU clock) of 200 replans instead of the replays. ``--plan``: the
three stages instead, on 20 instants (every third step), each replanned 15 times afresh (no
remembered G_k, the problem's caches dropped): per stage the mean over instants of its least
CPU time, a measure that the machine's other jobs inflate less than medians.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import time
from typing import Any

import numpy as np

from searchopt import problem as _problem
from searchopt import pruning as _pruning
from searchopt import world as _world
from searchopt.config import load_scenario
from searchopt.planners import forpath as _forpath
from searchopt.planners.gbmps import plan_gbmps
from searchopt.pruning import _LAST as graph_memo
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot

RECORDING = [False]
CALLS: dict[str, tuple[Any, list[tuple[Any, ...]]]] = {}


def _predict(belief: Any, offsets: Any, stream: Any) -> Any:
    """The prediction as snapshot draws it: from the stream itself, its state put back (after
    cb94a4e, world._predict_pure), or from a copy of the stream on older checkouts."""
    if hasattr(_world, "_predict_pure"):
        return _world._predict_pure(belief, offsets, stream)
    return belief.predict(offsets, _world._copy_stream(stream))


def _record(owner: Any, name: str, label: str) -> None:
    f = getattr(owner, name)
    CALLS[label] = (f, [])

    def call(*a: Any) -> Any:
        if RECORDING[0]:
            CALLS[label][1].append(a)
        return f(*a)

    setattr(owner, name, call)


def replan(sim: Simulator) -> tuple[float, float, float]:
    """CPU s of one decoupled replan's stages as bench_replan.py times them: graph regeneration
    (without the remembered G_k), snapshot with its trees and weights, plan_gbmps."""
    graph_memo.clear()
    c0 = time.process_time()
    sim.world.regenerate_graph()
    c1 = time.process_time()
    pr = snapshot(sim.world, fixed=False)
    _ = pr.trees, pr.weights
    c2 = time.process_time()
    plan_gbmps(pr, "decoupled", None)
    c3 = time.process_time()
    return c1 - c0, c2 - c1, c3 - c2


def plan_min() -> None:
    """Per stage (graph, problem, plan) the mean over snapshots of its least CPU time over 15
    repeats, each repeat doing the stage's whole work (no remembered G_k, problem caches
    dropped: each snapshot is a new problem, and the caches are keyed by identity)."""
    sc = load_scenario(scenario_path("paper"))
    best: list[list[float]] = []
    for seed in range(2):
        sim = Simulator(sc, planner="coupled", agents=4, seed=seed)
        for k in range(30):
            sim.step()
            if k % 3:
                continue
            replan(sim)  # numba started, compiled loops loaded
            t = [np.inf] * 3
            for _ in range(15):
                t = [min(a, b) for a, b in zip(t, replan(sim), strict=True)]
            best.append(t)
    g, p, q = 1e3 * np.mean(best, axis=0)
    print(
        f"least of 15 (ms CPU, mean over {len(best)}): graph {g:.3f} problem {p:.3f} "
        f"plan {q:.3f} total {g + p + q:.3f}"
    )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--plan", action="store_true")
    args = ap.parse_args()
    if args.plan:
        plan_min()
        return
    sc = load_scenario(scenario_path("paper"))
    sims = [Simulator(sc, planner="coupled", agents=4, seed=s) for s in range(2)]
    for sim in sims:  # warm: numba started and compiled loops loaded
        for _ in range(12):
            sim.step()
        replan(sim)
    if args.profile:
        prof = cProfile.Profile(time.process_time)
        prof.enable()
        for _ in range(100):
            for sim in sims:
                replan(sim)
        prof.disable()
        pstats.Stats(prof).sort_stats("tottime").print_stats(40)
        return
    _record(_world, "pruning_mass", "pruning_mass")
    _record(_pruning._VertexBins, "pairs", "pairs")
    _record(_pruning, "_surviving", "_surviving")
    _record(_problem, "route_tree", "route_tree")
    _record(_forpath, "_segments", "_segments")
    _record(_forpath, "_segment_cells", "_segment_cells")
    stages: list[tuple[float, float, float]] = []
    predict: list[tuple[Any, Any, Any]] = []
    n = 0
    for k in range(30):
        for sim in sims:
            sim.step()
            if k % 3 == 0:
                w = sim.world
                RECORDING[0] = True
                stages.append(replan(sim))
                RECORDING[0] = False
                n += 1
                epochs = snapshot(w, fixed=False).n_epochs
                predict.append((w.belief, np.arange(epochs) * w.sensor.period, w.streams.plan))
                stages += [replan(sim) for _ in range(4)]
    med = np.median(np.array(stages), axis=0) * 1e3
    print(f"stages (ms CPU, median): graph {med[0]:.3f} problem {med[1]:.3f} plan {med[2]:.3f}")
    for label, (f, calls) in CALLS.items():
        best = np.inf
        for _ in range(7):
            c0 = time.process_time()
            for a in calls:
                f(*a)
            best = min(best, time.process_time() - c0)
        print(f"  {label:16s} {1e6 * best / n:8.1f} us per replan ({len(calls) / n:.0f} calls)")
    best = np.inf
    for _ in range(7):
        c0 = time.process_time()
        for b, offsets, stream in predict:
            _predict(b, offsets, stream)
        best = min(best, time.process_time() - c0)
    print(f"  {'predict':16s} {1e6 * best / len(predict):8.1f} us per replan")


if __name__ == "__main__":
    main()
