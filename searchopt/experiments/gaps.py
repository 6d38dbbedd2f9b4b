"""The gap report's sections: the optimality gap of each heuristic to the proven optimum.

The reference of an instance is the best proven optimum of the joint exact solvers (:data:`JOINT`),
else their least bound; the gap splits into its scoring, schedule, routing and cooperation parts.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .analysis import _fig, _plt, _with_factors
from .comparison import _comparison
from .report import Section

JOINT = ("milp", "cpsat")
FIXED = "@coupled-routes"


def _summ(x: pd.Series) -> dict[str, Any]:
    v = x.dropna().to_numpy(float)
    if not len(v):
        return {"n": 0, "mean": None, "median": None, "p90": None, "max": None}
    return {
        "n": len(v),
        "mean": float(v.mean()),
        "median": float(np.median(v)),
        "p90": float(np.quantile(v, 0.9)),
        "max": float(v.max()),
    }


def gap_frame(inst: pd.DataFrame) -> pd.DataFrame:
    """One row per instance (task, call): each solver's objective and status, the reference
    (the best proven optimum of the joint exact solvers, else their least bound) and whether
    it was proven."""
    key = ["task_id", "call"]
    obj = inst.pivot_table(index=key, columns="solver", values="objective", aggfunc="first")
    status = inst.pivot_table(index=key, columns="solver", values="status", aggfunc="first")
    bound = inst.pivot_table(index=key, columns="solver", values="bound", aggfunc="first")
    joint = [s for s in JOINT if s in obj.columns]
    ref = pd.Series(np.nan, index=obj.index)
    proven = pd.Series(False, index=obj.index)
    if joint:
        opt = obj[joint].where(status[joint] == "optimal")
        proven = opt.notna().any(axis=1)
        ref = opt.max(axis=1)
        best_bound = bound.reindex(columns=joint).min(axis=1)
        ref = ref.where(proven, best_bound)
    out = obj.add_prefix("obj:")
    out["ref"], out["proven"] = ref, proven
    return out.reset_index()


def gap_sections(tables: dict[str, pd.DataFrame]) -> list[Section]:
    if "instances" not in tables or not len(tables["instances"]):
        return [Section("Optimality gaps", ["No instance rows in the store."])]
    inst = tables["instances"]
    gf = gap_frame(inst)
    gf = _with_factors(gf, tables["tasks"], ["agents", "planner", "seed"])
    solvers = sorted(inst["solver"].unique())
    heur = [s for s in solvers if s not in JOINT and FIXED not in s]
    s = Section("Optimality gaps per heuristic")
    s.blocks.append(
        "Relative gap (ref - objective) / ref per instance, ref the proven optimum of the joint "
        "exact model (the best of " + ", ".join(j for j in JOINT if j in solvers) + "). Where no "
        "joint solver proved optimality within the budget the reference is the best proven bound: "
        "those gaps are upper bounds on the true gap and are counted apart."
    )
    rows = []
    for h in heur:
        g = (gf["ref"] - gf[f"obj:{h}"]) / gf["ref"]
        proven_stats = _summ(g[gf["proven"]])
        proven_stats.pop("n")
        rows.append(
            {
                "heuristic": h,
                "instances": int(g.notna().sum()),
                "proven": int(gf["proven"][g.notna()].sum()),
                **proven_stats,
                "mean gap to bound (unproven)": _summ(g[~gf["proven"]])["mean"],
            }
        )
        gf[f"gap:{h}"] = g
    s.blocks.append(pd.DataFrame(rows))
    if "agents" in gf:
        # per scenario/setting and flying planner too, where the store has several
        keys = [c for c in ("setting", "planner") if c in gf and gf[c].nunique() > 1]
        keys.append("agents")
        pg = gf[gf["proven"]].groupby(keys)
        by_m = pg[[f"gap:{h}" for h in heur]].mean()
        by_m.columns = [c.removeprefix("gap:") for c in by_m.columns]
        by_m.insert(0, "proven", pg.size())
        what = " and ".join(["the run's planner" if k == "planner" else k for k in keys[:-1]])
        s.blocks.append(
            "Mean gap on proven instances per number of agents M"
            + (f" (per {what}):" if what else ":")
        )
        s.blocks.append(by_m.reset_index().rename(columns={"agents": "M", "planner": "run by"}))
    parts = _gap_parts(gf, solvers)
    out = [s]
    if parts is not None:
        out.append(parts)
    if heur:
        plt = _plt()
        fig, ax = plt.subplots(figsize=(1.8 + 1.4 * len(heur), 3.2))
        data = [gf.loc[gf["proven"], f"gap:{h}"].dropna().to_numpy() for h in heur]
        ax.boxplot(data, showmeans=True)
        ax.set_xticks(range(1, len(heur) + 1), heur)
        ax.set_ylabel("relative gap to optimum")
        ax.grid(alpha=0.3)
        s.blocks.append(_fig(fig, "gaps", "Gap to the proven optimum per heuristic"))
    exact = inst[inst["solver"].isin(JOINT)]
    if len(exact):
        keyed = exact.assign(instance=exact["task_id"] + ":" + exact["call"].astype(str))
        out.append(_comparison(keyed, "Exact solvers on these instances"))
    return out


def _gap_parts(gf: pd.DataFrame, solvers: list[str]) -> Section | None:
    fixed = next((s for s in solvers if s.endswith(FIXED)), None)
    p = gf[gf["proven"]]
    ref = p["ref"]
    parts: dict[str, pd.Series] = {}
    if "obj:decoupled" in p and "obj:coupled" in p:
        parts["scoring (coupled - decoupled)"] = (p["obj:coupled"] - p["obj:decoupled"]) / ref
    if fixed and "obj:coupled" in p:
        f = p[f"obj:{fixed}"]
        parts["coupled: schedule (exact on coupled routes - coupled)"] = (
            f - p["obj:coupled"]
        ) / ref
        parts["coupled: routing (optimum - exact on coupled routes)"] = (ref - f) / ref
    if "obj:sequential-exact" in p:
        parts["cooperation (optimum - sequential-exact)"] = (ref - p["obj:sequential-exact"]) / ref
    if not parts:
        return None
    s = Section("Parts of the gap")
    s.blocks.append(
        "On proven instances, relative to the optimum: the coupled gap splits into its "
        "sensor-schedule part (the joint exact model solved with every agent's route fixed to "
        "the coupled plan's, minus coupled) and its routing part (the optimum minus that); the "
        "cooperation part is the optimum minus sequential-exact (each agent exact, in order)."
    )
    s.blocks.append(pd.DataFrame([{"part": k, **_summ(v)} for k, v in parts.items()]))
    return s
