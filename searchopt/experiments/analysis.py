"""The report's sections, computed from the store's tables (pandas, vectorised over rows).

This module holds what every kind of report shares: the task labels and factors merged into a
table, the figure and interval helpers, the overview and the provenance. The sections of each
store kind are in :mod:`.mission` (paper Tables 1-2 with 95% CIs, Table 1's censored T* as a
Kaplan-Meier restricted mean beside the mean over detected runs, CDP(t) curves with CI bands,
belief calibration), :mod:`.gaps` (the optimality gap of each heuristic to the proven optimum and
its parts) and :mod:`.comparison` (status, time and gap per instance and solver, shifted
geometric mean time, performance profiles). Every objective was scored by
``searchopt.evaluate.evaluate`` when the task ran.
"""

from __future__ import annotations

import io
import json
import math
from typing import Any

import pandas as pd

from .report import Figure, Section, runs_table, spec_block


def _pm(m: float, h: float, fmt: str = ".3f") -> str:
    if m is None or (isinstance(m, float) and math.isnan(m)):
        return "-"
    return f"{m:{fmt}}" + ("" if math.isnan(h) else f" ± {h:{fmt}}")


def _fig(fig: Any, name: str, caption: str) -> Figure:
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    plt.close(fig)
    return Figure(name, buf.getvalue(), caption)


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _settings(tasks: pd.DataFrame) -> pd.Series:
    """A label per task for its scenario file and overrides (all factors but planner/M/seed)."""
    over = [c for c in tasks.columns if c.startswith("override.") or c == "variant"]
    base = (
        tasks["scenario_file"].astype(str)
        if "scenario_file" in tasks
        else pd.Series("", index=tasks.index)
    )
    if not over:
        return base
    parts = [
        tasks[c].astype(str)
        if c == "variant"
        else c.removeprefix("override.") + "=" + tasks[c].astype(str)
        for c in over
    ]
    lab = base
    for p in parts:
        lab = lab + " " + p
    return lab


def _with_factors(df: pd.DataFrame, tasks: pd.DataFrame, cols: list[str]) -> pd.DataFrame:
    t = tasks.rename(columns={"id": "task_id"})
    t = t.assign(setting=_settings(tasks))
    keep = ["task_id", "setting"] + [c for c in cols if c in t.columns and c not in df.columns]
    return df.merge(t[keep], on="task_id", how="left")


# ---- overview / provenance ---------------------------------------------------------------------
def overview(tables: dict[str, pd.DataFrame], meta: dict[str, str]) -> Section:
    tasks = tables["tasks"]
    n_done = int((tasks["status"] == "done").sum()) if len(tasks) else 0
    n_fail = int((tasks["status"] == "failed").sum()) if len(tasks) else 0
    s = Section("Overview")
    s.blocks.append(
        f"Spec `{meta.get('spec_name')}` (kind {meta.get('kind')}, hash {meta.get('spec_hash')}): "
        f"{n_done} tasks done, {n_fail} failed. Every objective was scored by "
        "searchopt.evaluate.evaluate; intervals are 95%."
    )
    try:
        import tomllib

        desc = tomllib.loads(meta.get("spec_text", "")).get("description", "")
    except ValueError:
        desc = ""
    if desc:
        s.blocks.append(str(desc))
    return s


def provenance(tables: dict[str, pd.DataFrame], meta: dict[str, str]) -> Section:
    s = Section("Provenance")
    runs = json.loads(meta.get("runs", "[]"))
    tasks = tables["tasks"]
    wall = sum(float(r.get("wall_s", 0.0)) for r in runs)
    cpu = float(tasks["wall_s"].sum()) if len(tasks) else 0.0
    commits = sorted(set(tasks["git_commit"].dropna())) if len(tasks) else []
    s.blocks.append(
        f"Wall time {wall:.1f} s over {len(runs)} invocation(s); task time {cpu:.1f} s summed "
        f"over tasks. Git commit(s) of the tasks: {', '.join(commits) or '-'}. "
        f"Store created {meta.get('created', '?')}. Timings were measured on a shared machine."
    )
    if runs:
        s.blocks.append(runs_table(meta))
        v = runs[-1].get("versions", {})
        s.blocks.append(pd.DataFrame({"package": list(v), "version": list(v.values())}))
    failed = tasks[tasks["status"] == "failed"] if len(tasks) else tasks
    if len(failed):
        s.blocks.append(f"{len(failed)} failed task(s):")
        s.blocks.append(failed[["id", "error"]].head(30).reset_index(drop=True))
    s.blocks.append("The spec:")
    s.blocks.append(spec_block(meta))
    return s
