"""The mission report's sections: paper Tables 1-2, CDP(t) curves, belief calibration.

Table 1's censored T* is a Kaplan-Meier restricted mean beside the mean over detected runs; every
interval is 95%. The belief's discretisation cost and the calibration fit are the sections of
:mod:`.belief` and :mod:`.calibration`, added where the store has their factors.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from . import belief, calibration, stats
from .analysis import _fig, _plt, _pm, _with_factors
from .calibration import PAPER_CDP, PAPER_RATIO, PAPER_T, km_rmst
from .report import Section


def mission_sections(tables: dict[str, pd.DataFrame]) -> list[Section]:
    if "mission" not in tables or not len(tables["mission"]):
        return [Section("Paper tables", ["No mission rows in the store."])]
    mi = _with_factors(tables["mission"], tables["tasks"], [])
    out = [_table1(mi), _table2(mi)]
    if "cdp" in tables:
        cdp = tables["cdp"].merge(
            mi[["task_id", "setting", "planner", "agents", "t_detect_s"]], on="task_id"
        )
        out += [_cdp_curves(cdp), _calibration(cdp)]
    if belief.applies(tables["tasks"]):
        out.append(belief.discretisation_section(tables["mission"], tables["tasks"]))
    if calibration.applies(mi):
        out.append(calibration.fit_section(mi, tables.get("cdp"), _fig, _plt()))
    return out


def _groups(df: pd.DataFrame, keys: list[str]) -> Any:
    return df.groupby(keys, sort=True, dropna=False)


def _table1(mi: pd.DataFrame) -> Section:
    s = Section("Paper Table 1: time to first detection T*")
    s.blocks.append(
        "Runs that never detect are right-censored at the mission length, so the mean T* over "
        "all runs is a Kaplan-Meier restricted mean (RMST, 95% CI by Greenwood's variance) up to "
        "the mission length; the mean over detected runs alone is beside it. Ratio = RMST(M) / "
        "RMST(1) of the same planner. Paper (Collins et al. 2007, Table 1): T* = 1592 s at M = 1, "
        "ratios 1 / 0.74 / 0.61 / 0.58 for M = 1..4."
    )
    rows = []
    for (setting, planner, m), g in _groups(mi, ["setting", "planner", "agents"]):
        det = g["detected"].astype(bool).to_numpy()
        r, rh = km_rmst(g)
        md, mh = stats.mean_ci(g.loc[det, "t_detect_s"].to_numpy(float))
        rows.append(
            {
                "setting": setting,
                "planner": planner,
                "M": int(m),
                "runs": len(g),
                "detected": f"{det.mean():.2f}",
                "T* detected (s)": _pm(md, mh, ".0f"),
                "T* RMST (s)": _pm(r, rh, ".0f"),
                "_rmst": r,
                "paper T* (s)": PAPER_T.get(int(m)),
                "paper ratio": PAPER_RATIO.get(int(m)),
            }
        )
    df = pd.DataFrame(rows)
    base = df[df["M"] == 1].set_index(["setting", "planner"])["_rmst"]
    idx = pd.MultiIndex.from_frame(df[["setting", "planner"]])
    df.insert(8, "ratio", (df["_rmst"].to_numpy() / base.reindex(idx).to_numpy()).round(3))
    s.blocks.append(_drop_setting(df.drop(columns="_rmst")))
    return s


def _drop_setting(df: pd.DataFrame) -> pd.DataFrame:
    if "setting" in df and df["setting"].nunique() <= 1:
        return df.drop(columns="setting").reset_index(drop=True)
    return df.reset_index(drop=True)


def _table2(mi: pd.DataFrame) -> Section:
    s = Section("Paper Table 2: final cumulative detection probability")
    s.blocks.append(
        "Final model CDP (the reward, max 1) per planner and M, mean with a 95% t-interval. "
        "Paper (Table 2, four agents): static lattice 0.32, decoupled 0.75, coupled 0.78."
    )
    rows = []
    for (setting, planner, m), g in _groups(mi, ["setting", "planner", "agents"]):
        mean, h = stats.mean_ci(g["reward"].to_numpy(float))
        rows.append(
            {
                "setting": setting,
                "planner": planner,
                "M": int(m),
                "runs": len(g),
                "final CDP": _pm(mean, h),
                "paper (M = 4)": PAPER_CDP.get(str(planner)) if int(m) == 4 else None,
                "replans": float(g["replans"].mean()),
                "replan ms (median)": float(g["replan_ms_median"].median()),
            }
        )
    s.blocks.append(_drop_setting(pd.DataFrame(rows)))
    return s


def _curve_stats(cdp: pd.DataFrame, keys: list[str], col: str) -> pd.DataFrame:
    g = cdp.groupby([*keys, "t_s"], sort=True)[col].agg(["mean", "std", "count"]).reset_index()
    g["half"] = 1.96 * g["std"].fillna(0) / np.sqrt(g["count"].clip(lower=1))
    return g


def _cdp_curves(cdp: pd.DataFrame) -> Section:
    plt = _plt()
    s = Section("CDP(t) curves")
    s.blocks.append("Mean model CDP after every measurement period, band: 95% CI of the mean.")
    st = _curve_stats(cdp, ["setting", "planner", "agents"], "cdp")
    for j, (setting, gs) in enumerate(st.groupby("setting", sort=True)):
        ms = sorted(gs["agents"].unique())
        fig, axes = plt.subplots(1, len(ms), figsize=(4 * len(ms), 3.2), squeeze=False, sharey=True)
        for ax, m in zip(axes[0], ms, strict=True):
            for planner, g in gs[gs["agents"] == m].groupby("planner", sort=True):
                t = g["t_s"].to_numpy()
                ax.plot(t, g["mean"], label=str(planner))
                ax.fill_between(t, g["mean"] - g["half"], g["mean"] + g["half"], alpha=0.25)
            ax.set_title(f"M = {m}")
            ax.set_xlabel("t (s)")
            ax.grid(alpha=0.3)
        axes[0][0].set_ylabel("CDP")
        axes[0][0].legend(fontsize=8)
        s.blocks.append(_fig(fig, f"cdp_curves_{j}", f"CDP(t) per planner and M, {setting}"))
    return s


def _calibration(cdp: pd.DataFrame) -> Section:
    plt = _plt()
    s = Section("Belief calibration")
    s.blocks.append(
        "If the belief is calibrated, the model's predicted probability of having detected the "
        "target by t (the CDP without the realised detection, averaged over runs) equals the "
        "fraction of runs that have detected by t (a detection in the dwell starting at T* "
        "counts from the end of that period). Band and interval: 95% Wilson interval of the "
        "fraction."
    )
    c = cdp.assign(hit=(cdp["t_detect_s"].notna() & (cdp["t_detect_s"] < cdp["t_s"])).astype(float))
    keys = ["setting", "planner", "agents", "t_s"]
    g = c.groupby(keys, sort=True).agg(
        pred=("cdp_no_detection", "mean"), hits=("hit", "sum"), n=("hit", "count")
    )
    g = g.reset_index()
    g["lo"], g["hi"] = stats.wilson(g["hits"].to_numpy(), g["n"].to_numpy())
    g["emp"] = g["hits"] / g["n"]
    rows = []
    for (setting, planner, m), q in g.groupby(["setting", "planner", "agents"], sort=True):
        last = q.iloc[-1]
        inside = ((q["pred"] >= q["lo"]) & (q["pred"] <= q["hi"])).mean()
        rows.append(
            {
                "setting": setting,
                "planner": planner,
                "M": int(m),
                "runs": int(last["n"]),
                "predicted final": float(last["pred"]),
                "detected final": f"{last['emp']:.3f} [{last['lo']:.3f}, {last['hi']:.3f}]",
                "max abs(pred - emp)": float((q["pred"] - q["emp"]).abs().max()),
                "share of t inside CI": float(inside),
            }
        )
    s.blocks.append(_drop_setting(pd.DataFrame(rows)))
    for j, (setting, gs) in enumerate(g.groupby("setting", sort=True)):
        planners = sorted(gs["planner"].unique())
        fig, axes = plt.subplots(1, len(planners), figsize=(3.6 * len(planners), 3.4),
                                 squeeze=False)  # fmt: skip
        for ax, planner in zip(axes[0], planners, strict=True):
            for m, q in gs[gs["planner"] == planner].groupby("agents", sort=True):
                line = ax.plot(q["pred"], q["emp"], label=f"M = {m}")[0]
                ax.fill_between(q["pred"], q["lo"], q["hi"], alpha=0.15, color=line.get_color())
            top = float(max(gs["hi"].max(), gs["pred"].max(), 0.05))
            ax.plot([0, top], [0, top], "k--", lw=0.8)
            ax.set_title(str(planner))
            ax.set_xlabel("mean predicted CDP(t)")
            ax.grid(alpha=0.3)
        axes[0][0].set_ylabel("fraction detected by t")
        axes[0][0].legend(fontsize=8)
        s.blocks.append(_fig(fig, f"calibration_{j}", f"Belief calibration, {setting}"))
    return s
