"""What the cell-centre point model costs (issue 10, part 2).

The belief credits a look with a grid cell's mass when the cell's centre lies in the FOV (2.2,
2.4); a real target sits anywhere inside its cell, so a look at a neighbour cell that covers half
of it gets no credit and a look credited with a cell can miss a target in its corner. A mission
spec with the factor ``target.truth_in_cell = ["uniform", "centre"]`` flies the same seeds with
the truth uniform in its cell and at the cell's centre: the draws, hence the plans (with
``after_detection = "search"``), are the same, so the two arms differ only in whether the looks
detect, and the paired difference of the detected fraction is the cost of the point model.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from . import stats
from .analysis import _settings
from .report import Section

FACTOR = "override.target.truth_in_cell"


def applies(tasks: pd.DataFrame) -> bool:
    return FACTOR in tasks and {"uniform", "centre"} <= set(tasks[FACTOR].dropna())


def discretisation_frame(mission: pd.DataFrame, tasks: pd.DataFrame) -> pd.DataFrame:
    """Per setting (every factor but the truth placement and the seed), planner and M: the
    detected fraction in each arm over the seeds both ran, and the paired difference."""
    # the setting of a pair: every factor but the truth placement (and planner, M, seed)
    t = tasks.rename(columns={"id": "task_id"})
    t = t.assign(setting=_settings(tasks.drop(columns=FACTOR)))
    mi = mission.drop(columns=[c for c in ("planner", "agents", "seed") if c in mission])
    mi = mi.merge(t[["task_id", FACTOR, "setting", "planner", "agents", "seed"]], on="task_id")
    rows: list[dict[str, Any]] = []
    for (setting, planner, m), g in mi.groupby(["setting", "planner", "agents"], sort=True):
        arms = {
            arm: q.set_index("seed")[["detected", "cdp_no_detection"]]
            for arm, q in g.groupby(FACTOR)
        }
        if not {"uniform", "centre"} <= set(arms):
            continue
        u, c = arms["uniform"], arms["centre"]
        seeds = u.index.intersection(c.index)
        du = u.loc[seeds, "detected"].astype(float).to_numpy()
        dc = c.loc[seeds, "detected"].astype(float).to_numpy()
        diff, half = stats.mean_ci(dc - du)
        rows.append(
            {
                "setting": setting,
                "planner": planner,
                "M": int(m),
                "pairs": len(seeds),
                "predicted final CDP": float(u.loc[seeds, "cdp_no_detection"].mean()),
                "detected, uniform": float(du.mean()),
                "detected, centre": float(dc.mean()),
                "centre - uniform": diff,
                "ci": half,
                "runs that differ": int((du != dc).sum()),
            }
        )
    return pd.DataFrame(rows)


def discretisation_section(mission: pd.DataFrame, tasks: pd.DataFrame) -> Section:
    f = discretisation_frame(mission, tasks)
    s = Section("Cost of the cell-centre point model")
    s.blocks.append(
        "The same seeds flown with the truth uniform inside its grid cell (the world) and at the "
        "cell's centre (what the belief's hypothesis assumes): same draws, same plans, so the "
        "arms differ only in whether a look detects. The belief is exact for the centre arm. "
        "'centre - uniform' is the paired difference of the fraction of runs that detected, "
        "with its 95% t-interval: negative when a target that is really anywhere in its cell "
        "is found more often than the point model credits (a FOV also covers parts of "
        "neighbour cells, which get no credit), positive when less often (a credited cell's "
        "corners lie outside the FOV)."
    )
    if not len(f):
        s.blocks.append("No setting ran both arms.")
        return s
    tab = f.assign(
        **{
            "centre - uniform": [
                f"{a:+.3f} ± {b:.3f}" if np.isfinite(b) else f"{a:+.3f}"
                for a, b in zip(f["centre - uniform"], f["ci"], strict=True)
            ]
        }
    ).drop(columns="ci")
    if tab["setting"].nunique() <= 1:
        tab = tab.drop(columns="setting")
    s.blocks.append(tab.round(4))
    return s
