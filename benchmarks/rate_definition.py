"""Paired effect of the rate rule on the mission (issue 10 part 3), from a rate-definition export.

    python -m searchopt experiment experiments/specs/rate-definition.toml --store S.sqlite
    python -m searchopt export S.sqlite --format parquet --out DIR/parquet
    python benchmarks/rate_definition.py experiments/results/rate-definition

Per planner and M: the final CDP under planner.rate = "route" (the project's rule) and "path"
(eq 18 as written), and the seed-paired difference path - route with its 95 % t-interval; T* as
a Kaplan-Meier restricted mean (censored at the mission length) and its ratio to M = 1 (Table 1).
Writes DIR/paired.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from searchopt.experiments.stats import mean_ci, rmst


def load(d: Path) -> pd.DataFrame:
    m = pd.read_parquet(d / "parquet" / "mission.parquet")
    t = pd.read_parquet(d / "parquet" / "tasks.parquet")
    m["rate"] = m["task_id"].map(t.set_index("id")["override.planner.rate"])
    return m


def pm(x: float, h: float, f: str = ".3f") -> str:
    return f"{x:{f}} ± {h:{f.lstrip('+')}}" if np.isfinite(h) else f"{x:{f}}"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", type=Path, help="report directory holding parquet/")
    args = ap.parse_args(argv)
    m = load(args.dir)
    tau = float(m["mission_s"].max())
    lines = [
        '# Rate rule: eq 18 on the new path ("path") against the route rate ("route")',
        "",
        f"Produced by `python benchmarks/rate_definition.py {args.dir}` from the export of",
        "`experiments/specs/rate-definition.toml`. Final CDP mean ± 95 % t half-width; the",
        "difference is paired by seed (same seeds, same scenario). T*: Kaplan-Meier restricted",
        f"mean up to {tau:g} s ± 95 % (Greenwood), ratio to the same rule and planner at M = 1.",
        "",
        "| planner | M | n | CDP route | CDP path | path - route (paired) | T* route (s) "
        "| T* path (s) | T*/T*(1) route | T*/T*(1) path |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    base: dict[tuple[str, str], float] = {}
    for planner in ["static-lattice", "decoupled", "coupled"]:
        for agents in sorted(m["agents"].unique()):
            cell = m[(m["planner"] == planner) & (m["agents"] == agents)]
            if cell.empty:
                continue
            wide = cell.pivot(index="seed", columns="rate", values="reward").dropna()
            r, rh = mean_ci(wide["route"].to_numpy())
            p, ph = mean_ci(wide["path"].to_numpy())
            d, dh = mean_ci((wide["path"] - wide["route"]).to_numpy())
            t_cells = []
            for rule in ("route", "path"):
                c = cell[cell["rate"] == rule]
                t = c["t_detect_s"].fillna(tau).to_numpy()
                t_cells.append(rmst(t, c["detected"].astype(bool).to_numpy(), tau))
                if agents == 1:
                    base[(planner, rule)] = t_cells[-1][0]
            ratios = [
                t_cells[i][0] / base[(planner, rule)] for i, rule in enumerate(("route", "path"))
            ]
            lines.append(
                f"| {planner} | {agents} | {len(wide)} | {pm(r, rh)} | {pm(p, ph)} | "
                f"{pm(d, dh, '+.3f')} | {pm(*t_cells[0], '.0f')} | {pm(*t_cells[1], '.0f')} | "
                f"{ratios[0]:.3f} | {ratios[1]:.3f} |"
            )
    (args.dir / "paired.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
