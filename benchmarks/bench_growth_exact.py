"""Cost growth of the exact models (issue 9 part 4, exact half).

    python benchmarks/bench_growth_exact.py [--milp-limit 60] [--cpsat-limit 15] [--quick]

The paper scenario after 40 coupled steps (as the library's paper instances) with M = 1..8
agents and horizon l = 1..4, objective "rate": for every (M, l) the MILP (route branching) and
CP-SAT are timed to a proven optimum, or their gap is recorded at the time limit. CP-SAT gets a
shorter limit than the MILP (it rarely closes the larger instances; the machine is shared, see
the load average recorded). Peak memory of the model build (look table, joint model and both
backends' solver models; tracemalloc, Python allocations, plus the process's max RSS) is measured
at the largest sizes. A least-squares fit of log(time) = a + b log M + c log l over the points
proven optimal gives the growth exponents; the model size (variables) is fitted the same way
over all points. Writes ``benchmarks/results/growth_exact.json`` and ``growth_exact.png``.
"""

from __future__ import annotations

import argparse
import json
import resource
import time
import tracemalloc
from pathlib import Path
from typing import Any

import numpy as np
from record import machine, write

from searchopt.budget import Budget
from searchopt.library import scenario_problem
from searchopt.looks import build_looks
from searchopt.models import cpsat, milp
from searchopt.models.cpsat import CpsatBackend
from searchopt.models.jointmodel import build_model
from searchopt.models.routebb import RouteBranching
from searchopt.problem import HorizonProblem

OUT = Path(__file__).resolve().parent / "results"


def instance(m: int, horizon: int) -> HorizonProblem:
    return scenario_problem("paper", m, 40, planner={"objective": "rate", "horizon": horizon})


def gap(obj: float | None, bound: float | None) -> float | None:
    if obj is None or bound is None or bound <= 0:
        return None
    return (bound - obj) / bound


def run(pr: HorizonProblem, mod: Any, limit: float) -> dict[str, Any]:
    t0, c0 = time.perf_counter(), time.process_time()
    r = mod.solve(pr, Budget(time_limit=limit))
    return {
        "status": r.status,
        "objective": r.objective,
        "bound": r.bound,
        "gap": gap(r.objective, r.bound),
        "wall_s": time.perf_counter() - t0,
        "cpu_s": time.process_time() - c0,
        "build_s": r.build_s,
        "n_vars": r.info.get("n_vars"),
        "n_rows": r.info.get("n_rows"),
    }


def build_memory(pr: HorizonProblem) -> dict[str, float]:
    """Peak Python allocation of the build (look table, model, both backends' models), MiB."""
    tracemalloc.start()
    t0 = time.perf_counter()
    lt = build_looks(pr)
    md = build_model(pr, lt)
    RouteBranching(md, Budget())
    CpsatBackend(md, Budget())
    dt = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {
        "peak_mib": peak / 2**20,
        "build_s_traced": dt,
        "n_vars": float(md.n),
        "n_rows": float(len(md.rows)),
        "max_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def fit(points: list[tuple[int, int, float]]) -> dict[str, float] | None:
    """log y = a + b log M + c log l (least squares); needs both factors to vary."""
    if len(points) < 4:
        return None
    m, l_, y = (np.array(v, float) for v in zip(*points, strict=True))
    if len(set(m)) < 2 or len(set(l_)) < 2:
        return None
    a = np.column_stack([np.ones(len(y)), np.log(m), np.log(l_)])
    coef, *_ = np.linalg.lstsq(a, np.log(np.maximum(y, 1e-6)), rcond=None)
    return {"slope_M": float(coef[1]), "slope_l": float(coef[2]), "n_points": len(y)}


def fits(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Slopes of wall and CPU time (points proven optimal) and of the model size (all points)."""
    out: dict[str, Any] = {}
    for k in ("milp", "cpsat"):
        for t in ("wall_s", "cpu_s"):
            pts = [
                (r["agents"], r["horizon"], r[k][t]) for r in rows if r[k]["status"] == "optimal"
            ]
            out[f"{k}_{t}"] = fit(pts)
    out["n_vars"] = fit([(r["agents"], r["horizon"], r["milp"]["n_vars"]) for r in rows])
    return out


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, label in (
        (axes[0], "milp", "MILP (route branching)"),
        (axes[1], "cpsat", "CP-SAT"),
    ):
        for h in sorted({r["horizon"] for r in rows}):
            pts = sorted((r["agents"], r[key]) for r in rows if r["horizon"] == h)
            ms = [p[0] for p in pts]
            ts = [p[1]["wall_s"] for p in pts]
            (line,) = ax.loglog(ms, ts, "-", label=f"l = {h}")
            opt = [
                (m, t) for (m, res), t in zip(pts, ts, strict=True) if res["status"] == "optimal"
            ]
            if opt:
                ax.loglog(*zip(*opt, strict=True), "o", color=line.get_color())
            cut = [
                (m, t) for (m, res), t in zip(pts, ts, strict=True) if res["status"] != "optimal"
            ]
            if cut:
                ax.loglog(*zip(*cut, strict=True), "x", color=line.get_color(), ms=9)
        ax.set_xlabel("agents M")
        ax.set_ylabel("wall time to proven optimum (s)")
        ax.set_title(f"{label}: o optimal, x time limit")
        ax.set_xticks(range(1, 9))
        ax.set_xticklabels([str(i) for i in range(1, 9)])
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--milp-limit", type=float, default=60.0)
    ap.add_argument("--cpsat-limit", type=float, default=15.0)
    ap.add_argument("--quick", action="store_true", help="M = 1, 2 and l = 1, 2 only")
    ap.add_argument("--replot", action="store_true", help="refit and replot the saved JSON")
    a = ap.parse_args()
    if a.replot:
        path = OUT / ("growth_exact_quick.json" if a.quick else "growth_exact.json")
        saved = json.loads(path.read_text(encoding="utf-8"))
        saved["fits"] = fits(saved["rows"])
        path.write_text(json.dumps(saved, indent=1), encoding="utf-8")
        plot(saved["rows"], path.with_suffix(".png"))
        print(json.dumps(saved["fits"], indent=1))
        return
    ms = [1, 2] if a.quick else list(range(1, 9))
    hs = [1, 2] if a.quick else [1, 2, 3, 4]
    res: dict[str, Any] = {
        "machine": machine(),
        "limits_s": {"milp": a.milp_limit, "cpsat": a.cpsat_limit},
        "rows": [],
    }
    rows: list[dict[str, Any]] = res["rows"]
    for h in hs:
        for m in ms:
            pr = instance(m, h)
            row = {"agents": m, "horizon": h}
            row["milp"] = run(pr, milp, a.milp_limit)
            row["cpsat"] = run(pr, cpsat, a.cpsat_limit)
            rows.append(row)
            print(json.dumps(row), flush=True)
    big = [(max(ms), max(hs)), (max(ms), 3), (4, max(hs))]
    res["build_memory"] = {f"M{m}-l{h}": build_memory(instance(m, h)) for m, h in big}
    res["fits"] = fits(rows)
    name = "growth_exact_quick" if a.quick else "growth_exact"
    write(res, OUT / f"{name}.json")
    plot(rows, OUT / f"{name}.png")
    print(json.dumps({"fits": res["fits"], "build_memory": res["build_memory"]}, indent=1))


if __name__ == "__main__":
    main()
