"""Exact-solver benchmark: milp vs cpsat build/solve times (median of 3) on the paper instance.

    python benchmarks/bench_exact.py [--repeat 3] [--library]

Writes benchmarks/results/exact.json with the machine (platform, cpu count) noted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
from pathlib import Path

from searchopt.library import instances, paper_problem
from searchopt.models import cpsat, milp
from searchopt.problem import HorizonProblem
from searchopt.registry import Budget

OUT = Path(__file__).resolve().parent / "results" / "exact.json"


def bench(pr: HorizonProblem, repeat: int, limit: float) -> dict[str, object]:
    row: dict[str, object] = {}
    for name, mod in (("milp", milp), ("cpsat", cpsat)):
        runs = [mod.solve(pr, Budget(time_limit=limit)) for _ in range(repeat)]
        row[name] = {
            "status": [r.status for r in runs],
            "objective": runs[-1].objective,
            "bound": runs[-1].bound,
            "build_s": statistics.median(r.build_s for r in runs),
            "solve_s": statistics.median(r.solve_s for r in runs),
            "wall_s": statistics.median(r.wall_s for r in runs),
        }
    m, c = row["milp"], row["cpsat"]
    row["cpsat_over_milp"] = c["wall_s"] / max(m["wall_s"], 1e-9)  # type: ignore[index]
    return row


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--library", action="store_true", help="also every library instance")
    a = ap.parse_args()
    res: dict[str, object] = {
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "cpu_count": os.cpu_count(),
        }
    }
    cases = {
        "paper-4a-h3-noslew": lambda: paper_problem(agents=4),
        "paper-4a-h3-slew3": lambda: paper_problem(slew=3.0, agents=4),
    }
    if a.library:
        cases.update(instances())
    for name, build in cases.items():
        res[name] = bench(build(), a.repeat, a.time_limit)
        print(name, json.dumps(res[name]), flush=True)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1), encoding="utf-8")


if __name__ == "__main__":
    main()
