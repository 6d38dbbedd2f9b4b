"""Paper tables over 10 seeds, to compare two checkouts run for run (issue 6: same numbers).

    PYTHONPATH=CHECKOUT python benchmarks/same_numbers.py OUT.json [--seeds 10]
    python benchmarks/same_numbers.py --compare BEFORE.json AFTER.json

The first form runs static-lattice, decoupled and coupled at M = 1..4 on the paper scenario as it
was before the calibration of issue 10 (tests/data/paper-pinned.toml) for
each seed
and writes every run's metrics (wall-clock fields dropped); the second says whether two such
files agree run for run and prints the Table 2 means. It works with the Simulator of before the
World/snapshot split (`Simulator(...).run()` returning a dict) and with today's `simulate`.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

PLANNERS = ("static-lattice", "decoupled", "coupled")
SCENARIO = Path(__file__).resolve().parents[1] / "tests" / "data" / "paper-pinned.toml"


def _runner() -> Any:
    from searchopt.config import load_scenario

    sc = load_scenario(SCENARIO)
    try:
        from searchopt.simulation import simulate

        return lambda p, m, s: simulate(sc, p, m, s).metrics()
    except ImportError:  # before the pipeline
        from searchopt.simulation import Simulator

        return lambda p, m, s: Simulator(sc, planner=p, agents=m, seed=s).run()


def run(out: str, seeds: int) -> None:
    go = _runner()
    rows = {}
    for p in PLANNERS:
        for m in (1, 2, 3, 4):
            for s in range(seeds):
                r = dict(go(p, m, s))
                r.pop("replan_ms_median", None)
                rows[f"{p}/{m}/{s}"] = r
    Path(out).write_text(json.dumps(rows, indent=0, sort_keys=True), encoding="utf-8")


def compare(a_path: str, b_path: str) -> bool:
    a = json.loads(Path(a_path).read_text(encoding="utf-8"))
    b = json.loads(Path(b_path).read_text(encoding="utf-8"))
    diff = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
    print(f"{len(a)} runs, {len(diff)} differ" + (f": {diff[:5]}" if diff else ""))
    seeds = 1 + max(int(k.split("/")[2]) for k in a)
    for p in PLANNERS:
        cdp = [sum(a[f"{p}/{m}/{s}"]["reward"] for s in range(seeds)) / seeds for m in (1, 2, 3, 4)]
        print(f"  final CDP {p:15}" + "".join(f"  M={m}: {c:.3f}" for m, c in enumerate(cdp, 1)))
    return not diff


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--compare", nargs=2, metavar=("BEFORE", "AFTER"))
    a = ap.parse_args()
    if a.compare:
        raise SystemExit(0 if compare(*a.compare) else 1)
    run(a.out, a.seeds)


if __name__ == "__main__":
    main()
