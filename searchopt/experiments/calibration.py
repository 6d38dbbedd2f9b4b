"""Fit to the paper: how close each setting of a sweep comes to Tables 1 and 2 (issue 10).

For a mission store with several settings (``grid.variants`` or overrides) and the three
Table 2 planners, each setting gets

* Table 2 at M = 4: the final CDP of static-lattice, decoupled and coupled (95% t-intervals), the
  static/coupled ratio (paper 0.32 / 0.78 = 0.41) and coupled's gain over decoupled, paired by
  seed (same truth, same prior draw; paper +4 %);
* Table 1: T* ratios RMST(M) / RMST(1) of the coupled planner against 0.74 / 0.61 / 0.58, from
  the model, E[min(T*, D)] = integral_0^D (1 - CDP(t)) dt of the predicted CDP of each run (far
  less noisy than the realised T* of a few seeds; the calibration section checks the model
  against outcomes), with the Kaplan-Meier ratio of the realised T* beside it;
* whether the setting reproduces both tables: the order static < decoupled < coupled at M = 4,
  static at most half of coupled, coupled 1-10 % over decoupled, and every Table 1 ratio within
  0.05 of the paper's.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from . import stats
from .pairs import paired_diffs
from .report import Figure, Section

# Collins, Riehl & Vegdahl (2007): Table 1 mean T* (s) per M, Table 2 final CDP at M = 4
PAPER_T = {1: 1592.0, 2: 1181.0, 3: 975.0, 4: 931.0}
PAPER_RATIO = {1: 1.0, 2: 0.74, 3: 0.61, 4: 0.58}
PAPER_CDP = {"static-lattice": 0.32, "decoupled": 0.75, "coupled": 0.78}
TABLE2 = tuple(PAPER_CDP)
TEAMS = (2, 3, 4)  # the Table 1 ratios a setting is fitted on (M = 1 is 1 by definition)
RATIO_TOL = 0.05


def km_rmst(runs: pd.DataFrame) -> tuple[float, float]:
    """The Kaplan-Meier restricted mean of T* up to the mission length, with the half-width of
    its 95% interval: a run that never detects is censored at the mission's end (Table 1)."""
    det = runs["detected"].astype(bool).to_numpy()
    t_end = runs["mission_s"].to_numpy(float)
    t = np.where(det, runs["t_detect_s"].fillna(0).to_numpy(float), t_end)
    return stats.rmst(t, det, float(t_end.max()))


def model_rmst(cdp: pd.DataFrame) -> pd.Series:
    """Per task, integral_0^D (1 - CDP(t)) dt of the predicted CDP (trapezoid rule, t = 0 at 0).

    >>> cdp = pd.DataFrame({"task_id": ["a"] * 3, "t_s": [0.0, 10.0, 20.0],
    ...                     "cdp_no_detection": [0.0, 0.5, 1.0]})
    >>> float(model_rmst(cdp)["a"])
    10.0
    """
    c = cdp.sort_values(["task_id", "t_s"])
    t = c["t_s"].to_numpy(float)
    s = 1.0 - c["cdp_no_detection"].to_numpy(float)
    same = c["task_id"].to_numpy()[1:] == c["task_id"].to_numpy()[:-1]
    area = np.where(same, 0.5 * (s[1:] + s[:-1]) * np.diff(t), 0.0)
    first = ~np.r_[False, same]  # a series that starts after 0 counts S = 1 before its first t
    out = pd.Series(area, index=c["task_id"].to_numpy()[1:]).groupby(level=0).sum()
    lead = pd.Series(t[first], index=c["task_id"].to_numpy()[first])
    return out.reindex(lead.index, fill_value=0.0) + lead


def fit_frame(mi: pd.DataFrame, cdp: pd.DataFrame | None) -> pd.DataFrame:
    """One row per setting with the Table 1-2 quantities above (columns documented in place)."""
    mi = mi.copy()
    if cdp is not None and len(cdp):
        mi["model_rmst"] = mi["task_id"].map(model_rmst(cdp))
    # decoupled - coupled at M = 4, paired by seed
    paired = paired_diffs(mi[mi["agents"] == 4], "coupled").set_index(["setting", "planner"])
    rows = []
    for setting, g in mi.groupby("setting", sort=True):
        row: dict[str, Any] = {"setting": setting}
        four = g[g["agents"] == 4]
        for p in TABLE2:
            row[p], row[f"{p}_h"] = stats.mean_ci(four.loc[four["planner"] == p, "reward"])
        row["static/coupled"] = row["static-lattice"] / row["coupled"]
        row["gain"] = row["gain_h"] = math.nan
        if (setting, "decoupled") in paired.index and row["decoupled"]:
            d = paired.loc[(setting, "decoupled")]
            row["gain"] = -float(d["mean diff"]) / row["decoupled"]
            row["gain_h"] = 0.5 * float(d["hi"] - d["lo"]) / row["decoupled"]
        co = g[g["planner"] == "coupled"]
        for col, tag in (("model_rmst", "model"), ("km", "km")):
            base = _rmst(co[co["agents"] == 1], col)
            for m in TEAMS:
                row[f"r{m}_{tag}"] = _rmst(co[co["agents"] == m], col) / base
        dev = [abs(row[f"r{m}_model"] - PAPER_RATIO[m]) for m in TEAMS]
        row["t1_dev"] = max(dev) if all(np.isfinite(dev)) else math.nan
        s, dd, c = (row[p] for p in TABLE2)
        row["t2_ok"] = bool(
            s < dd < c and s <= 0.5 * c and 0.01 <= row["gain"] <= 0.10 and row["gain"] > 0
        )
        row["t1_ok"] = bool(row["t1_dev"] <= RATIO_TOL)
        rows.append(row)
    return pd.DataFrame(rows)


def _rmst(g: pd.DataFrame, col: str) -> float:
    if not len(g):
        return math.nan
    if col == "model_rmst":
        return float(g["model_rmst"].mean()) if "model_rmst" in g else math.nan
    return km_rmst(g)[0]


def applies(mi: pd.DataFrame) -> bool:
    """The section needs several settings, the three Table 2 planners and M = 1 and 4."""
    return (
        mi["setting"].nunique() > 1
        and set(TABLE2) <= set(mi["planner"])
        and {1, 4} <= set(mi["agents"].astype(int))
    )


def fit_section(mi: pd.DataFrame, cdp: pd.DataFrame | None, fig: Any, plt: Any) -> Section:
    """The section; ``fig(figure, name, caption)`` embeds a plot (analysis._fig)."""
    f = fit_frame(mi, cdp)
    s = Section("Fit to the paper per setting")
    s.blocks.append(
        "Table 2 at M = 4 (final CDP, 95% t-intervals), coupled's gain over decoupled paired by "
        "seed, and Table 1's T* ratios of the coupled planner from the model (E[min(T*, D)] = "
        "integral of 1 - predicted CDP) with the Kaplan-Meier ratio of the realised T* in "
        "brackets. Paper: 0.32 / 0.75 / 0.78, static/coupled 0.41, gain +4 %, ratios 0.74 / "
        f"0.61 / 0.58. 'T2' holds when static < decoupled < coupled, static <= coupled / 2 and "
        f"the gain is 1-10 %; 'T1' when every model ratio is within {RATIO_TOL} of the paper's."
    )
    gain = [
        f"{100 * a:+.1f} ± {100 * b:.1f} %" for a, b in zip(f["gain"], f["gain_h"], strict=True)
    ]
    cols: dict[str, Any] = {"setting": f["setting"]}
    for p in TABLE2:
        cols[p] = [_pm(a, b) for a, b in zip(f[p], f[f"{p}_h"], strict=True)]
    cols["static/coupled"] = f["static/coupled"].round(3)
    cols["gain"] = gain
    for m in TEAMS:
        pairs = zip(f[f"r{m}_model"], f[f"r{m}_km"], strict=True)
        cols[f"ratio M={m}"] = [f"{a:.3f} [{b:.2f}]" for a, b in pairs]
    cols["max ratio dev"] = f["t1_dev"].round(3)
    cols["T2"] = np.where(f["t2_ok"], "yes", "no")
    cols["T1"] = np.where(f["t1_ok"], "yes", "no")
    tab = pd.DataFrame(cols)
    s.blocks.append(tab)
    hits = f[f["t1_ok"] & f["t2_ok"]]["setting"].tolist()
    s.blocks.append(
        "Settings that reproduce both tables: " + (", ".join(hits) if hits else "none") + "."
    )
    s.blocks.append(_plot(f, fig, plt))
    return s


def _pm(m: float, h: float) -> str:
    return f"{m:.3f}" if not np.isfinite(h) else f"{m:.3f} ± {h:.3f}"


def _plot(f: pd.DataFrame, fig: Any, plt: Any) -> Figure:
    y = np.arange(len(f))
    figure, ax = plt.subplots(1, 3, figsize=(13, 0.45 * len(f) + 1.6), sharey=True)
    for k, p in enumerate(TABLE2):
        ax[0].errorbar(f[p], y + 0.2 * (k - 1), xerr=f[f"{p}_h"], fmt="o", ms=4, label=p)
        ax[0].axvline(PAPER_CDP[p], color=f"C{k}", ls=":", lw=1)
    ax[0].set_xlabel("final CDP at M = 4 (dotted: paper)")
    ax[0].legend(fontsize=7)
    ax[1].errorbar(100 * f["gain"], y, xerr=100 * f["gain_h"], fmt="o", ms=4, color="C2")
    ax[1].axvline(4.0, color="k", ls=":", lw=1)
    ax[1].axvline(0.0, color="0.6", lw=0.8)
    ax[1].set_xlabel("coupled over decoupled, M = 4 (%; dotted: paper)")
    for k, m in enumerate(TEAMS):
        ax[2].plot(
            f[f"r{m}_model"], y + 0.2 * (k - 1), "o", ms=4, color=f"C{k + 3}", label=f"M = {m}"
        )
        ax[2].axvline(PAPER_RATIO[m], color=f"C{k + 3}", ls=":", lw=1)
    ax[2].set_xlabel("T* ratio RMST(M) / RMST(1), model (dotted: paper)")
    ax[2].legend(fontsize=7)
    ax[0].set_yticks(y, f["setting"], fontsize=7)
    for a in ax:
        a.grid(alpha=0.3)
    figure.tight_layout()
    out: Figure = fig(figure, "fit_to_paper", "Each setting against the paper's Tables 1 and 2")
    return out
