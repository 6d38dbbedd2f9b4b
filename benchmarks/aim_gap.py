"""The aim-discretisation gap (issue 10 part 3): proven MILP optima refined off the candidate aims.

    PYTHONPATH=. python benchmarks/aim_gap.py [--time-limit S] [--out DIR]
    PYTHONPATH=. python benchmarks/aim_gap.py --no-library --gap-seeds N [--gap-scenarios S ..]

The joint MILP is optimal over the candidate aims of 2.4 (cell centres and particle-cloud centres
inside the FOR). Each optimum is refined by :func:`searchopt.refine.refine_aims` (compass search
of every aim inside its FOR, every trial scored by ``evaluate``), and the relative gain
(refined - optimum) / optimum is the part of the objective the candidate set leaves out, within
the scorer's model (cells credited by centre-in-FOV, particles at their predicted positions).
Because a cell counts in full once its centre is in the FOV, an aim between cell centres gains
cells the FOV covers only partly; the second refinement holds every look's covered cells fixed
(``keep_cells``), so its gain comes from the particles (points) alone.

Instances: the library (searchopt/data/instances) and, with ``--gap-seeds N``, the team problems
met at planning calls 0, 4, 8 of coupled runs on the scenarios (default small.toml and
paper.toml) at M = 1..4, seeds 0..N-1 (as the gaps spec derives them). Writes
``aim-gap.json`` (rows, summary, machine) and ``report.md`` to DIR (default
experiments/results/aim-gap). Timings are of a shared machine.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import platform
import statistics
import time
from pathlib import Path
from typing import Any

import searchopt as so
from searchopt.budget import Budget
from searchopt.config import load_scenario
from searchopt.refine import refine_aims
from searchopt.resources import instance_dir
from searchopt.simulation import planning_instances

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "experiments" / "results" / "aim-gap"


def library() -> list[tuple[str, str, so.HorizonProblem]]:
    with open(instance_dir() / "optima.csv", encoding="utf-8") as f:
        names = [row["instance"] for row in csv.DictReader(f)]
    return [(n, n.split("-")[0], so.HorizonProblem.load(so.instance_path(n))) for n in names]


def gap_instances(seeds: int, scenarios: list[str]) -> list[tuple[str, str, so.HorizonProblem]]:
    out = []
    for scen in scenarios:
        sc = load_scenario(so.scenario_path(scen))
        for m in (1, 2, 3, 4):
            for seed in range(seeds):
                for k, pr in zip(
                    (0, 4, 8), planning_instances(sc, [0, 4, 8], "coupled", m, seed), strict=False
                ):
                    out.append((f"{scen}-{m}a-s{seed}-k{k}", f"{scen} (runs)", pr))
    return out


def measure(name: str, group: str, pr: so.HorizonProblem, budget: Budget) -> dict[str, Any]:
    t0 = time.perf_counter()
    res = so.solve(pr, "milp", budget)
    t1 = time.perf_counter()
    assert res.plan is not None
    ref = refine_aims(pr, res.plan)
    t2 = time.perf_counter()
    held = refine_aims(pr, res.plan, keep_cells=True)
    looks = sum(len(ap.looks()[0]) for ap in res.plan.agents)
    return {
        "instance": name,
        "group": group,
        "agents": pr.n_agents,
        "horizon": pr.horizon,
        "objective_kind": pr.objective,
        "slew": pr.sensor.slew_km,
        "milp_status": res.status,
        "optimum": ref.start.objective,
        "refined": ref.final.objective,
        "gain": ref.gain,
        "refined_cells_held": held.final.objective,
        "gain_cells_held": held.gain,
        "looks": looks,
        "moved": len(ref.final.off_candidate),
        "moves": ref.moves,
        "evaluations": ref.evaluations,
        "sweeps": ref.sweeps,
        "milp_s": round(t1 - t0, 3),
        "refine_s": round(t2 - t1, 3),
    }


def summarise(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Mean, median, max relative gain per (group, M), over proven optima only."""
    out = []
    keys = sorted({(r["group"], r["agents"]) for r in rows})
    for g, m in [*keys, ("all", 0)]:
        sel = [
            r
            for r in rows
            if r["milp_status"] == "optimal" and (g == "all" or (r["group"], r["agents"]) == (g, m))
        ]
        if not sel:
            continue
        row: dict[str, Any] = {"group": g, "agents": m if g != "all" else "all", "n": len(sel)}
        for key, tag in (("gain", ""), ("gain_cells_held", "held_")):
            gains = [r[key] for r in sel]
            row[f"{tag}mean"] = statistics.fmean(gains)
            row[f"{tag}median"] = statistics.median(gains)
            row[f"{tag}max"] = max(gains)
            row[f"{tag}improved"] = sum(x > 0 for x in gains)
        out.append(row)
    return out


def shown(path: Path) -> str:
    """``path`` relative to the repository root when inside it."""
    p = path.resolve()
    return str(p.relative_to(ROOT)) if p.is_relative_to(ROOT) else str(p)


def pct(x: float) -> str:
    return f"{100 * x:.2f} %"


def markdown(rows: list[dict[str, Any]], summary: list[dict[str, Any]], cmd: str) -> str:
    lines = [
        "# Aim-discretisation gap: proven MILP optima refined off the candidate aims",
        "",
        f"Produced by `{cmd}`.",
        "Relative gain = (refined - optimum) / optimum of the evaluated objective;",
        "statistics over the instances the MILP proved optimal. The refinement is a",
        "compass search of each aim inside its FOR (searchopt/refine.py), every trial scored by",
        "`evaluate` (cells credited by centre-in-FOV, particles at their predicted positions).",
        "",
        "Columns 'cells held': the refinement that keeps every look's covered cells (gain on",
        "the particles alone).",
        "",
        "| instances | M | n | mean gain | median | max | improved "
        "| cells held: mean | median | max | improved |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for s in summary:
        lines.append(
            f"| {s['group']} | {s['agents']} | {s['n']} | {pct(s['mean'])} | "
            f"{pct(s['median'])} | {pct(s['max'])} | {s['improved']} | {pct(s['held_mean'])} | "
            f"{pct(s['held_median'])} | {pct(s['held_max'])} | {s['held_improved']} |"
        )
    lines += [
        "",
        "| instance | M | MILP | optimum | refined | gain | cells held | aims moved / looks "
        "| refine s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['instance']} | {r['agents']} | {r['milp_status']} | {r['optimum']:.6g} | "
            f"{r['refined']:.6g} | {pct(r['gain'])} | {pct(r['gain_cells_held'])} | "
            f"{r['moved']} / {r['looks']} | {r['refine_s']:.1f} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time-limit", type=float, default=60.0, help="MILP limit per instance (s)")
    ap.add_argument("--gap-seeds", type=int, default=0, help="seeds of the run instances")
    ap.add_argument("--gap-scenarios", nargs="+", default=["small", "paper"], metavar="NAME")
    ap.add_argument("--no-library", action="store_true", help="run instances only")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)
    budget = Budget(time_limit=args.time_limit, threads=1)
    todo = [] if args.no_library else library()
    if args.gap_seeds:
        todo += gap_instances(args.gap_seeds, args.gap_scenarios)
    rows = []
    for name, group, pr in todo:
        rows.append(measure(name, group, pr, budget))
        print(json.dumps(rows[-1]), flush=True)
    summary = summarise(rows)
    cmd = (
        "PYTHONPATH=. python benchmarks/aim_gap.py"
        + (f" --time-limit {args.time_limit:g}" if args.time_limit != 60.0 else "")
        + (" --no-library" if args.no_library else "")
        + (f" --gap-seeds {args.gap_seeds}" if args.gap_seeds else "")
        + (f" --gap-scenarios {' '.join(args.gap_scenarios)}" if args.gap_seeds else "")
        + (f" --out {shown(args.out)}" if args.out != DEFAULT_OUT else "")
    )
    args.out.mkdir(parents=True, exist_ok=True)
    doc = {
        "command": cmd,
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "cpus": os.cpu_count(),
            "note": "shared machine under other engineers' load: timings are inflated",
        },
        "summary": summary,
        "rows": rows,
    }
    (args.out / "aim-gap.json").write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    (args.out / "report.md").write_text(markdown(rows, summary, cmd), encoding="utf-8")
    for s in summary:
        print(json.dumps(s))


if __name__ == "__main__":
    main()
