"""The split's part LP (models/cpsat_lp.py): on seeded tiny instances (slew and not, one to three
agents, constant P_D) its bound of every route prefix, and the reduced-cost bounds of the prefix
extended by each of the next agent's routes, and the bound of every other route prefix from the
same LP's duals (``reuse``), are at least the best scaled integer objective round(S c).v over
the plans brute force enumerates with those routes; and the bound is the LP's
optimum (scipy's linprog on the same rows, within its tolerance), not just any upper bound."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.sparse import csr_matrix

from searchopt.budget import Budget
from searchopt.models import bruteforce, cpsat, cpsat_lp, jointmodel
from searchopt.plan import AgentPlan, Plan

from .test_models_exact import config, tiny

SEEDS = [
    s for s in range(60) if not config(s)["falloff"] and bruteforce.count(tiny(s), 3_000) <= 3_000
][:10]


def _best_by_routes(md: jointmodel.ModelData, obj: np.ndarray) -> dict[tuple[int, ...], int]:
    """The largest obj.v of the plans flying each route combination (z indices, agent order)."""
    pr, lt = md.problem, md.lt
    scheds = [bruteforce.agent_schedules(lt, a) for a in range(pr.n_agents)]
    best: dict[tuple[int, ...], int] = {}
    for pick in itertools.product(*scheds):
        agents = [
            AgentPlan(
                pr.routes(a)[r].path,
                tuple(
                    None if c < 0 else (float(lt.cand_aim[c][0]), float(lt.cand_aim[c][1]))
                    for c in ch
                ),
            )
            for a, (r, ch) in enumerate(pick)
        ]
        v = md.encode(Plan(tuple(agents)))
        assert v is not None
        zs = tuple(int(j) for j in md.z0 + np.flatnonzero(v[md.z0 : md.y0] > 0.5))
        val = int(np.dot(obj, np.rint(v).astype(np.int64)))
        best[zs] = max(best.get(zs, val), val)
    return best


def test_enough_instances() -> None:
    assert len(SEEDS) >= 8
    assert any(config(s)["slew"] for s in SEEDS) and any(
        int(config(s)["agents"]) >= 2 for s in SEEDS
    )  # type: ignore[call-overload]


@pytest.mark.parametrize("seed", SEEDS)
def test_part_bounds_hold_every_plan(seed: int) -> None:
    pr = tiny(seed)
    md = jointmodel.build_model(pr)
    be = cpsat.CpsatBackend(md, Budget(time_limit=5))
    lam = 0.0 if not md.rate else float(bruteforce.solve(pr).objective) * 0.9
    be.set_objective(md.c_reward - lam * md.c_time)
    lp = cpsat_lp.part_lp(be)
    assert lp is not None
    lp.set_objective(be.obj)
    assert lp.reuse(()) == np.inf  # no duals for a new objective
    best = _best_by_routes(md, be.obj)
    routes = [(md.z0 + np.flatnonzero(md.leaf_agent == a)).tolist() for a in range(pr.n_agents)]
    for k in range(pr.n_agents + 1):
        for prefix in itertools.product(*routes[:k]):
            nxt = routes[k] if k < pr.n_agents else []
            bound, kids = lp.bound(prefix, nxt)
            here = [v for zs, v in best.items() if zs[:k] == prefix]
            if here:
                assert bound >= max(here), (prefix, bound, max(here))
            for j, kb in zip(nxt, kids, strict=True):
                under = [v for zs, v in best.items() if zs[: k + 1] == (*prefix, j)]
                if under:
                    assert kb >= max(under), ((*prefix, j), kb, max(under))
                assert kb <= bound
            assert bound <= lp.reuse(prefix) <= bound + 1e-6 * abs(bound) + 1.0
            for q in range(pr.n_agents + 1):  # this LP's duals bound every other part too
                for other in itertools.product(*routes[:q]):
                    there = [v for zs, v in best.items() if zs[:q] == other]
                    if there:
                        assert lp.reuse(other) >= max(there), (prefix, other)


def _lp_optimum(lp: cpsat_lp.PartLP, fixed: tuple[int, ...]) -> float:
    """max obj.v over the part's LP by scipy (an independent LP solver)."""
    a = csr_matrix((lp.coef, (lp.row, lp.var)), shape=(len(lp.lo), lp.n))
    up, dn = np.isfinite(lp.hi), np.isfinite(lp.lo)
    lb = np.zeros(lp.n)
    lb[list(fixed)] = 1.0
    res = linprog(
        -lp.c,
        A_ub=csr_matrix(np.vstack([a[up].toarray(), -a[dn].toarray()])),
        b_ub=np.concatenate([lp.hi[up], -lp.lo[dn]]),
        bounds=np.column_stack([lb, lp.ub]),
        method="highs",
    )
    return -float(res.fun) if res.status == 0 else -np.inf


@pytest.mark.parametrize("seed", SEEDS[:5])
def test_part_bound_is_the_lp_optimum(seed: int) -> None:
    pr = tiny(seed)
    md = jointmodel.build_model(pr)
    be = cpsat.CpsatBackend(md, Budget(time_limit=5))
    be.set_objective(md.c_reward)
    lp = cpsat_lp.part_lp(be)
    assert lp is not None
    lp.set_objective(be.obj)
    routes = [(md.z0 + np.flatnonzero(md.leaf_agent == a)).tolist() for a in range(pr.n_agents)]
    for fixed in [(), *((r,) for r in routes[0])]:
        want = _lp_optimum(lp, fixed)
        got, _ = lp.bound(fixed)
        assert want <= got <= want + 1e-6 * max(1.0, abs(want)) + 2.0, (fixed, got, want)
