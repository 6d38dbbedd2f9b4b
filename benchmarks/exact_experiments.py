"""The formulation experiments behind benchmarks/results/exact-tried.md (kept and dropped).

    python benchmarks/exact_experiments.py dominance [NAME ..]
    python benchmarks/exact_experiments.py lp-bounds [NAME ..]
    python benchmarks/exact_experiments.py slew-lifting [NAME ..]
    python benchmarks/exact_experiments.py route-fixed-lp [NAME ..]
    python benchmarks/exact_experiments.py highs-options [NAME ..]
    python benchmarks/exact_experiments.py dw-count|dw-entries [NAME ..] [--leaf coupled]

NAME = a library instance (models/instances/NAME.json). "rate" instances are measured on the
first Dinkelbach master (lambda = the coupled plan's rate), as the solvers meet it. Prints one
JSON line per measurement.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path
from typing import Any

import highspy
import numpy as np
import scipy.sparse as sp

from searchopt.budget import Budget
from searchopt.evaluate import evaluate
from searchopt.looks import build_looks
from searchopt.models import milp
from searchopt.models.common import warm_start
from searchopt.models.jointmodel import ModelData, Row, U, build_model, route_looks
from searchopt.models.routebb import RouteBranching
from searchopt.models.seqbound import SequenceBound
from searchopt.problem import HorizonProblem

INST = Path(__file__).resolve().parents[1] / "models" / "instances"
Array = np.ndarray


def master(name: str) -> tuple[HorizonProblem, ModelData, Array, Array]:
    pr = HorizonProblem.load(INST / f"{name}.json")
    lt = build_looks(pr)
    md = build_model(pr, lt)
    plan = warm_start(pr, lt)
    lam = evaluate(pr, plan).objective if md.rate else 0.0
    v0 = md.encode(plan)
    assert v0 is not None
    return pr, md, md.c_reward - lam * md.c_time, v0


def is_j9(md: ModelData, row: Row) -> bool:
    idx, _, _, hi = row
    return bool(md.kind[idx[0]] == U and hi == 0 and np.all((idx[1:] >= md.z0) & (idx[1:] < md.y0)))


def lp_bound(
    md: ModelData, c: Array, rows: list[Row], fix_z: Array | None = None
) -> dict[str, float]:
    """The LP relaxation max c.v over ``rows`` (z fixed to ``fix_z`` if given), by HiGHS."""
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("simplex_strategy", 4)
    inf = highspy.kHighsInf
    ri = np.repeat(np.arange(len(rows)), [len(r[0]) for r in rows])
    a = sp.csc_matrix(
        (np.concatenate([r[1] for r in rows]), (ri, np.concatenate([r[0] for r in rows]))),
        shape=(len(rows), md.n),
    )
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = md.n, len(rows)
    lp.col_cost_, lp.sense_ = c, highspy.ObjSense.kMaximize
    lo, hi = np.zeros(md.n), md.ub.astype(float).copy()
    if fix_z is not None:
        lo[md.z0 : md.y0] = hi[md.z0 : md.y0] = fix_z
    lp.col_lower_, lp.col_upper_ = lo, hi
    lp.row_lower_ = np.array([-inf if math.isinf(r[2]) else r[2] for r in rows])
    lp.row_upper_ = np.array([inf if math.isinf(r[3]) else r[3] for r in rows])
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_, lp.a_matrix_.index_, lp.a_matrix_.value_ = a.indptr, a.indices, a.data
    h.passModel(lp)
    t = time.perf_counter()
    h.run()
    return {"lp": h.getInfo().objective_function_value, "lp_s": time.perf_counter() - t}


def optimum(md: ModelData, c: Array, v0: Array) -> tuple[float, Array]:
    rb = RouteBranching(md, Budget())
    rb.set_objective(c)
    res = rb.solve(600.0, v0, 1e-7, 1e-13)
    assert res.values is not None
    return float(c @ res.values), res.values


def dominance(name: str) -> dict[str, Any]:
    """Candidates c whose covered (positive-weight) elements are a subset of another candidate's
    of the same slot with P_D no smaller (ties: the higher index goes)."""
    _, md, _, _ = master(name)
    lt = md.lt
    nc = lt.n_cands
    rows = np.repeat(np.arange(nc), np.diff(lt.cov_ptr))
    keep = lt.w[lt.cov_el] > 0
    a = sp.csr_matrix(
        (np.ones(int(keep.sum())), (rows[keep], lt.cov_el[keep])), shape=(nc, len(lt.w))
    )
    size = np.asarray(a.sum(1)).ravel()
    m = (a @ a.T).tocoo()
    cs = lt.cand_slot
    same = (cs[m.row] == cs[m.col]) & (m.row != m.col)
    i, j, v = m.row[same], m.col[same], m.data[same]
    sub = (v == size[i]) & (lt.cand_pd[i] <= lt.cand_pd[j])
    tie = (size[i] == size[j]) & (lt.cand_pd[i] == lt.cand_pd[j])
    dom = np.unique(i[sub & (~tie | (j < i))])
    return {"instance": name, "candidates": nc, "dominated": len(dom)}


def lp_bounds(name: str) -> dict[str, Any]:
    """Root LP with and without the J9 rows, and the first-look rows for the m-th look (m <= 3)."""
    pr, md, c, v0 = master(name)
    base = [r for r in md.rows if not is_j9(md, r)]
    out: dict[str, Any] = {"instance": name, "j9_rows": len(md.rows) - len(base)}
    out["optimum"], _ = optimum(md, c, v0)
    out["without_j9"] = lp_bound(md, c, base)
    out["with_j9"] = lp_bound(md, c, md.rows)
    # M-th look rows: sum_{m<=M} u_gm <= sum_leaves min(K, M) z (valid, tested as dropped)

    k = route_looks(md.lt, [g[0] for g in md.groups], md.leaf_agent, md.leaf_route)
    extra: list[Row] = []
    for gi, (_, _, j, kg) in enumerate(md.groups):
        if j < 0 or md.kind[j] != U:
            continue
        for mm in range(2, min(kg, 3) + 1):
            cap = np.minimum(k[gi], mm)
            if sum(cap[md.leaf_agent == a].min() for a in range(pr.n_agents)) >= mm:
                continue
            nz = np.flatnonzero(cap)
            extra.append(
                (
                    np.concatenate([np.arange(j, j + mm), md.z0 + nz]),
                    np.concatenate([np.ones(mm), -cap[nz].astype(float)]),
                    -math.inf,
                    0.0,
                )
            )
    out["mth_look_rows"] = len(extra)
    out["with_j9_and_mth_look"] = lp_bound(md, c, md.rows + extra)
    return out


def route_fixed_lp(name: str) -> dict[str, Any]:
    """The LP with the optimal plan's routes fixed against that plan's value (the gap left)."""
    _, md, c, v0 = master(name)
    val, v = optimum(md, c, v0)
    return {"instance": name, "optimum": val, **lp_bound(md, c, md.rows, v[md.z0 : md.y0])}


def slew_lifting(name: str) -> dict[str, Any]:
    """Slew rows lifted to bicliques A x F (A = heads whose far set contains F): LP and time."""
    _, md, c, _ = master(name)
    lt = md.lt
    nslew = [r for r in md.rows[len(md.rows) - md.n_slew_rows :] if r[3] == 1.0]
    rest = [r for r in md.rows if not any(r is s for s in nslew)]
    groups: dict[tuple[int, int, bytes], tuple[Array, list[tuple[int, Array]]]] = {}
    for idx, coef, _, _ in nslew:
        pos, neg = idx[coef > 0], idx[coef < 0]
        key = (int(lt.cand_slot[pos[0]]), int(lt.cand_slot[pos[1]]), neg.tobytes())
        groups.setdefault(key, (neg, []))[1].append((int(pos[0]), pos[1:]))
    lifted: list[Row] = []
    for (_, sp2, _), (neg, lst) in groups.items():
        lo2 = int(lt.slot_ptr[sp2])
        far = np.zeros((len(lst), int(lt.slot_ptr[sp2 + 1]) - lo2), bool)
        for k, (_, f) in enumerate(lst):
            far[k, f - lo2] = True
        heads = np.array([h for h, _ in lst])
        sup = (far[:, None, :] | ~far[None, :, :]).all(2)
        seen = {
            (tuple(heads[sup[:, j]]), tuple(lo2 + np.flatnonzero(far[j]))) for j in range(len(lst))
        }
        for aa, bb in seen:
            idx = np.concatenate([aa, bb, neg]).astype(int)
            coef = np.concatenate([np.ones(len(aa) + len(bb)), -np.ones(len(neg))])
            lifted.append((idx, coef, -math.inf, 1.0))
    return {
        "instance": name,
        "slew_rows": len(nslew),
        "lifted_rows": len(lifted),
        "plain": lp_bound(md, c, md.rows),
        "lifted": lp_bound(md, c, rest + lifted),
        "no_slew_rows": lp_bound(md, c, rest),
    }


def highs_options(name: str) -> list[dict[str, Any]]:
    """The plain Pyomo/HiGHS MIP (no route branching) under a few option sets."""
    pr = HorizonProblem.load(INST / f"{name}.json")
    out = []
    for opts in (
        {},
        {"presolve": "off"},
        {"mip_allow_restart": False},
        {"mip_heuristic_effort": 0.3},
    ):
        t = time.perf_counter()
        r = milp.solve_with(pr, Budget(time_limit=60, options=opts))
        out.append(
            {
                "instance": name,
                "options": opts,
                "status": r.status,
                "wall_s": time.perf_counter() - t,
            }
        )
    return out


# ---- Dantzig-Wolfe master (searchopt/models/seqbound.py) ----------------------------------
def dw_bound(name: str, entries: bool, leaf: str = "all") -> dict[str, Any]:
    """The sequence bound (column generation to convergence) against the compact LP, on the
    first Dinkelbach master; ``entries`` False drops the first-look entry rows (the plain
    Dantzig-Wolfe master of look counts). ``leaf`` = "coupled": the coupled plan's routes
    fixed (a leaf of route branching)."""
    _, md, c, v0 = master(name)
    t = time.perf_counter()
    sb = SequenceBound(md, entries)
    sb.set_objective(c)
    chosen = np.flatnonzero(v0[md.z0 : md.y0] > 0.5)
    fix_z = None
    if leaf == "coupled":
        allowed = [chosen[md.leaf_agent[chosen] == a] for a in range(md.problem.n_agents)]
        fix_z = np.zeros(md.y0 - md.z0)
        fix_z[chosen] = 1.0
    else:
        allowed = [np.flatnonzero(md.leaf_agent == a) for a in range(md.problem.n_agents)]
    b = sb.bound(allowed, -math.inf, math.inf)
    out: dict[str, Any] = {"instance": name, "entries": entries, "leaf": leaf, "bound": b}
    out.update(sb.stats, s=time.perf_counter() - t)
    out["compact_lp"] = lp_bound(md, c, md.rows, fix_z)["lp"]
    if leaf == "coupled":  # the leaf's optimum: its route-fixed MIP (HiGHS, 600 s at most)
        rb = RouteBranching(md, Budget())
        rb.set_objective(c)
        combo = tuple(int(j) for j in chosen)
        t = time.perf_counter()
        val, bnd, _ = rb._mip(combo, t + 600.0, 1e-6, 1e-12)
        out.update(leaf_mip=val, leaf_mip_bound=bnd, leaf_mip_s=time.perf_counter() - t)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument(
        "what",
        choices=[
            "dominance",
            "lp-bounds",
            "slew-lifting",
            "route-fixed-lp",
            "highs-options",
            "dw-count",
            "dw-entries",
        ],
    )
    ap.add_argument("--leaf", choices=["all", "coupled"], default="all", help="dw-*: routes")
    ap.add_argument("names", nargs="*", default=["paper-4a-h3-rate", "small-1a-h4-reward"])
    a = ap.parse_args()
    fn = {
        "dominance": dominance,
        "lp-bounds": lp_bounds,
        "slew-lifting": slew_lifting,
        "route-fixed-lp": route_fixed_lp,
        "highs-options": highs_options,
        "dw-count": lambda n: dw_bound(n, False, a.leaf),
        "dw-entries": lambda n: dw_bound(n, True, a.leaf),
    }[a.what]
    for name in a.names:
        print(json.dumps(fn(name)), flush=True)


if __name__ == "__main__":
    main()
