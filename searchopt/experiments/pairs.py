"""Paired comparisons of planners over whole missions, and the per-horizon gaps along each
planner's runs: how an optimality gap per horizon turns (or does not turn) into mission reward.

Every planner of a mission spec flies the same seeds, and a seed fixes the target's draw, its
motion and the sensor's luck, so a seed's runs form a matched set. The difference of final CDP
(the reward, Table 2) between two planners is taken per seed, and its mean gets a 95% Student-t
interval over seeds: far tighter than comparing two independent means when the seed explains
most of the spread. On a gap store, the gap of each heuristic to the proven optimum is split by
the planner that flew the run whose HorizonProblems were solved.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from . import stats
from .analysis import _fig, _plt, _pm, _with_factors
from .gaps import JOINT, gap_frame
from .report import Section

REFERENCE = "coupled"  # the paper's best heuristic: what an exact planner has to beat


def reference(planners: list[str]) -> str:
    """The planner every other is compared with: coupled when present, else the first."""
    return REFERENCE if REFERENCE in planners else sorted(planners)[0]


def paired_diffs(mi: pd.DataFrame, ref: str, value: str = "reward") -> pd.DataFrame:
    """Per (setting, M, planner != ref): the seeds both flew, the mean of planner's ``value``
    minus ref's, its 95% t-interval (lo, hi), and the seeds where the planner was above, equal
    to (within 1e-12) and below ref.

    ``mi`` has one row per run with columns setting, planner, agents, seed and ``value``.
    """
    keys = ["setting", "agents", "seed"]
    wide = mi.pivot_table(index=keys, columns="planner", values=value, aggfunc="first")
    rows = []
    for (setting, m), g in wide.groupby(level=["setting", "agents"], sort=True):
        if ref not in g:
            continue
        for planner in [p for p in g.columns if p != ref]:
            d = (g[planner] - g[ref]).dropna().to_numpy(float)
            if not len(d):  # the planner flew no seed of this setting and M
                continue
            mean, h = stats.mean_ci(d)
            base = float(g.loc[g[planner].notna(), ref].mean())
            rows.append(
                {
                    "setting": setting,
                    "M": int(m),
                    "planner": planner,
                    "pairs": len(d),
                    "mean diff": mean,
                    "lo": mean - h,
                    "hi": mean + h,
                    "relative": mean / base if base else math.nan,
                    "above": int((d > 1e-12).sum()),
                    "equal": int((np.abs(d) <= 1e-12).sum()),
                    "below": int((d < -1e-12).sum()),
                }
            )
    return pd.DataFrame(rows)


def _shown(df: pd.DataFrame, ref: str) -> pd.DataFrame:
    out = df.assign(
        **{
            f"final CDP - {ref}": [
                _pm(m, (hi - lo) / 2, ".4f")
                for m, lo, hi in zip(df["mean diff"], df["lo"], df["hi"], strict=True)
            ],
            "95% CI": [f"[{lo:.4f}, {hi:.4f}]" for lo, hi in zip(df["lo"], df["hi"], strict=True)],
            "relative": df["relative"].map(lambda x: f"{100 * x:+.1f} %"),
            "above / equal / below": [
                f"{a} / {e} / {b}"
                for a, e, b in zip(df["above"], df["equal"], df["below"], strict=True)
            ],
        }
    )
    cols = ["setting", "M", "planner", "pairs", f"final CDP - {ref}", "95% CI", "relative"]
    out = out[[*cols, "above / equal / below"]]
    if out["setting"].nunique() <= 1:
        out = out.drop(columns="setting")
    return out.reset_index(drop=True)


def mission_pairs(tables: dict[str, pd.DataFrame]) -> Section | None:
    """The paired section of a mission report; None with fewer than two planners."""
    mi = tables.get("mission")
    if mi is None or not len(mi) or mi["planner"].nunique() < 2:
        return None
    mi = _with_factors(mi, tables["tasks"], [])
    ref = reference(sorted(mi["planner"].unique()))
    df = paired_diffs(mi, ref)
    s = Section(f"Paired by seed: final CDP against {ref}")
    s.blocks.append(
        f"Each planner's final CDP minus {ref}'s on the same seed (same target, motion and "
        "sensor draws), mean over seeds with a 95% t-interval; relative = mean difference / "
        f"{ref}'s mean; above / equal / below counts the seeds. An interval that holds 0 is no "
        "evidence either way at this number of seeds."
    )
    if not len(df):  # e.g. every planner flew its own seeds
        s.blocks.append(f"No seed was flown by {ref} and another planner: nothing to pair.")
        return s
    s.blocks.append(_shown(df, ref))
    if "replans_optimal" in mi:
        pr = mi.groupby(["setting", "planner", "agents"], sort=True)[["replans_optimal", "replans"]]
        share = pr.sum().reset_index()
        share = share[share["replans_optimal"] > 0]
        if len(share):
            s.blocks.append(
                "Replans an exact planner proved optimal within its per-replan budget (the rest "
                "flew the solver's incumbent when the limit struck):"
            )
            share = share.rename(columns={"agents": "M", "replans_optimal": "proven"})
            share["share proven"] = share["proven"] / share["replans"]
            if share["setting"].nunique() <= 1:
                share = share.drop(columns="setting")
            s.blocks.append(share.reset_index(drop=True))
    s.blocks.append(_pairs_plot(df, ref))
    return s


def _pairs_plot(df: pd.DataFrame, ref: str) -> Any:
    plt = _plt()
    settings = sorted(df["setting"].unique())
    fig, axes = plt.subplots(1, len(settings), figsize=(4.6 * len(settings), 3.2), squeeze=False)
    for ax, setting in zip(axes[0], settings, strict=True):
        d = df[df["setting"] == setting]
        planners = sorted(d["planner"].unique())
        for j, planner in enumerate(planners):
            q = d[d["planner"] == planner]
            x = q["M"].to_numpy(float) + 0.08 * (j - (len(planners) - 1) / 2)
            y = q["mean diff"].to_numpy(float)
            err = np.vstack([y - q["lo"].to_numpy(float), q["hi"].to_numpy(float) - y])
            ax.errorbar(x, y, yerr=err, fmt="o", capsize=3, label=planner)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xticks(sorted(d["M"].unique()))
        ax.set_xlabel("M")
        ax.set_title(str(setting), fontsize=8)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(f"final CDP - {ref} (paired)")
    axes[0][0].legend(fontsize=7)
    return _fig(fig, "paired_cdp", f"Paired difference of final CDP against {ref}, 95% CI")


def gap_by_run(gf: pd.DataFrame, heuristics: list[str]) -> pd.DataFrame:
    """Per (setting, run planner, M) on proven instances: each heuristic's mean relative gap
    (ref - objective) / ref (column ``<h> gap``), the half-width of its 95% t-interval
    (``<h> h``) and the share of instances where its plan is optimal, gap <= 1e-6
    (``<h> optimal``).

    The instances of one run (its planning calls) are not independent, so the interval is taken
    over runs: each run's mean gap is one observation (the mean itself weighs every instance).
    ``gf`` is :func:`~.gaps.gap_frame` with the task factors setting, planner, agents.
    """
    p = gf[gf["proven"]]
    rows = []
    for (setting, planner, m), g in p.groupby(["setting", "planner", "agents"], sort=True):
        row: dict[str, Any] = {"setting": setting, "run planner": planner, "M": int(m)}
        row["runs"], row["proven instances"] = g["task_id"].nunique(), len(g)
        for h in heuristics:
            gap = (g["ref"] - g[f"obj:{h}"]) / g["ref"]
            per_run = gap.groupby(g["task_id"]).agg(["sum", "count"])
            mean = float(gap.mean())
            # the interval of the ratio estimator sum / count over runs (delta method)
            resid = (per_run["sum"] - mean * per_run["count"]) / per_run["count"].mean()
            _, half = stats.mean_ci(resid.to_numpy(float))
            row[f"{h} gap"], row[f"{h} h"] = mean, half
            row[f"{h} optimal"] = float(np.mean(gap.to_numpy(float) <= 1e-6))
        rows.append(row)
    return pd.DataFrame(rows)


def gap_run_section(tables: dict[str, pd.DataFrame]) -> Section | None:
    """Gaps split by the planner that flew the run; None unless the store has two such."""
    inst = tables.get("instances")
    if inst is None or not len(inst):
        return None
    gf = _with_factors(gap_frame(inst), tables["tasks"], ["agents", "planner"])
    if "planner" not in gf or gf["planner"].nunique() < 2:
        return None
    heur = [s for s in sorted(inst["solver"].unique()) if s not in JOINT and "@" not in s]
    df = gap_by_run(gf, heur)
    for h in heur:
        df[f"{h} gap"] = [
            _pm(m, x, ".4f") for m, x in zip(df[f"{h} gap"], df.pop(f"{h} h"), strict=True)
        ]
    s = Section("Gaps along each planner's runs")
    s.blocks.append(
        "The HorizonProblems met at the listed planning calls of runs flown by each planner, "
        "solved by every solver: mean relative gap to the proven optimum with a 95% interval "
        "over runs (the instances of one run are not independent), "
        "and the share of instances where the heuristic's plan is optimal (gap <= 1e-6). Set "
        "these beside the paired mission differences of the mission report to see how a "
        "per-horizon gap turns into mission reward."
    )
    if df["setting"].nunique() <= 1:
        df = df.drop(columns="setting")
    s.blocks.append(df.reset_index(drop=True))
    return s
