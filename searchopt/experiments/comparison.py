"""The solvers report's sections: status, time and gap per instance and solver configuration,
shifted geometric mean time, Dolan-Moré performance profiles, incumbent and bound over time."""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import stats
from .analysis import _fig, _plt
from .report import Section

GAP_FLOOR = 1e-7  # the progress plots' log scale: below the solvers' gap tolerance (1e-6)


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
