"""The report's sections, computed from the store's tables (pandas, vectorised over rows).

Mission: paper Tables 1-2 with 95% CIs (Table 1's censored T* as a Kaplan-Meier restricted mean
beside the mean over detected runs), CDP(t) curves with CI bands, belief calibration. Gap: the
optimality gap of each heuristic to the proven optimum and its parts. Solvers: status, time and
gap per instance, shifted geometric mean time, performance profiles. Every objective was scored
by ``searchopt.evaluate.evaluate`` when the task ran.
"""

from __future__ import annotations

import io
import json
import math
from typing import Any

import numpy as np
import pandas as pd

from . import belief, calibration, stats
from .calibration import PAPER_CDP, PAPER_RATIO, PAPER_T, km_rmst
from .report import Figure, Section, runs_table, spec_block

JOINT = ("milp", "cpsat")
FIXED = "@coupled-routes"
GAP_FLOOR = 1e-7  # the progress plots' log scale: below the solvers' gap tolerance (1e-6)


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


# ---- mission -----------------------------------------------------------------------------------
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


# ---- gap ---------------------------------------------------------------------------------------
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


# ---- solvers -----------------------------------------------------------------------------------
def _comparison(runs: pd.DataFrame, title: str) -> Section:
    """Status / time / gap per instance and solver, shifted geometric means, performance profile.

    ``runs`` has columns instance, solver (a configuration label), status, objective, bound,
    gap, wall_s and optionally time_limit."""
    plt = _plt()
    s = Section(title)
    opt = runs[runs["status"] == "optimal"]
    best = opt.groupby("instance")["objective"].max()
    r = runs.assign(
        ref_gap=(runs["instance"].map(best) - runs["objective"]) / runs["instance"].map(best)
    )
    tl = r["time_limit"] if "time_limit" in r else pd.Series(np.nan, index=r.index)
    t_cap = np.where(r["status"] == "optimal", r["wall_s"], np.fmax(r["wall_s"], tl.fillna(0)))
    r = r.assign(t_cap=t_cap)
    rows = []
    for solver, g in r.groupby("solver", sort=True):
        rows.append(
            {
                "solver": solver,
                "instances": len(g),
                "solved (optimal)": int((g["status"] == "optimal").sum()),
                "statuses": ", ".join(f"{k} {v}" for k, v in g["status"].value_counts().items()),
                "shifted geomean time (s, shift 1)": stats.shifted_geomean(g["t_cap"].to_numpy()),
                "max own gap": g["gap"].max(),
                "max gap to best optimum": g["ref_gap"].max(),
            }
        )
    s.blocks.append(
        "Times in the geometric mean count an unsolved run at its time limit. Own gap: the "
        "solver's (bound - objective) / bound; gap to best optimum: to the best proven objective "
        "of any solver on that instance."
    )
    s.blocks.append(pd.DataFrame(rows))
    wide = r.pivot_table(index="instance", columns="solver", values=["status", "wall_s", "gap"],
                         aggfunc="first")  # fmt: skip
    per = pd.DataFrame(index=wide.index)
    for solver in sorted(r["solver"].unique()):
        per[f"{solver} status"] = wide["status"][solver]
        per[f"{solver} s"] = wide["wall_s"][solver]
        per[f"{solver} gap"] = wide["gap"][solver]
    if len(per) <= 200:
        s.blocks.append(per.reset_index())
    solvers = sorted(r["solver"].unique())
    if len(solvers) >= 1:
        t = r.pivot_table(index="instance", columns="solver", values="wall_s", aggfunc="first")
        st = r.pivot_table(index="instance", columns="solver", values="status", aggfunc="first")
        times = t.where(st == "optimal").reindex(columns=solvers).to_numpy(float)
        times = np.where(np.isnan(times), np.inf, times)
        taus = np.logspace(0, 3, 200)
        rho = stats.performance_profile(times, taus)
        fig, ax = plt.subplots(figsize=(5, 3.2))
        for j, sname in enumerate(solvers):
            ax.step(taus, rho[j], where="post", label=sname)
        ax.set_xscale("log")
        ax.set_xlabel("tau (time / best time)")
        ax.set_ylabel("share of instances solved within tau")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        name = "profile_" + "".join(ch for ch in title.lower() if ch.isalnum())[:20]
        s.blocks.append(_fig(fig, name, f"Dolan-Moré performance profile: {title}"))
    return s


def solver_sections(tables: dict[str, pd.DataFrame]) -> list[Section]:
    if "solver_runs" not in tables or not len(tables["solver_runs"]):
        return [Section("Solver comparison", ["No solver rows in the store."])]
    tasks = tables["tasks"].rename(columns={"id": "task_id"})
    cols = ["task_id", "instance", "threads", "time_limit"]
    runs = tables["solver_runs"].merge(tasks[[c for c in cols if c in tasks]], on="task_id")
    label = runs["solver"].astype(str)
    if runs["threads"].nunique(dropna=False) > 1:
        label = label + " threads=" + runs["threads"].astype(str)
    if runs["time_limit"].nunique() > 1:
        label = label + " limit=" + runs["time_limit"].astype(str) + "s"
    runs = runs.assign(solver=label)
    out = [_comparison(runs, "Solver comparison")]
    prog = tables.get("progress")
    s = Section("Incumbent and bound over time")
    if prog is None or not len(prog):
        s.blocks.append(
            "No solver run recorded its incumbent and bound over time (SolveResult.info "
            "carries no 'trace'), so there are no curves."
        )
    else:
        s.blocks.append(
            "Per instance, relative to the best objective any run found (f*): the primal gap "
            "(f* - incumbent) / f* (solid) and the dual gap (bound - f*) / f* (dashed) over time, "
            f"log scale, floored at {GAP_FLOOR:g}. A run is proven where its two curves meet the "
            "floor; the trace starts when the model is built and the warm start scored."
        )
        plt = _plt()
        pr = prog.merge(runs[["task_id", "instance", "solver"]], on="task_id")
        for j, (inst, g) in enumerate(pr.groupby("instance", sort=True)):
            best = float(g["incumbent"].max())
            fig, ax = plt.subplots(figsize=(5, 3.2))
            for solver, q in g.groupby("solver", sort=True):
                primal = ((best - q["incumbent"]) / best).clip(lower=GAP_FLOOR)
                dual = ((q["bound"] - best) / best).clip(lower=GAP_FLOOR)
                line = ax.step(q["t_s"], primal, where="post", label=str(solver))
                ax.step(q["t_s"], dual, where="post", ls="--", color=line[0].get_color())
            ax.set_yscale("log")
            ax.set_xlabel("t (s)")
            ax.set_ylabel("gap to best found")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
            s.blocks.append(
                _fig(fig, f"progress_{j}", f"Primal (solid) and dual (dashed) gap, {inst}")
            )
    out.append(s)
    return out
