"""The sequence bound (searchopt/models/seqbound.py) against brute force on tiny slew instances.

Validity: at the root and at every leaf (one route per agent) the bound is at least the best
plan's master value c.v, c = reward - lambda time (lambda = the optimal rate, or 0 for
"reward"), the plans enumerated by :func:`bruteforce.agent_schedules` and scored here by the
log of non-detection (eq 12). Route branching with the bound ends at brute force's optimum.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.models import bruteforce, milp
from searchopt.models.jointmodel import build_model
from searchopt.models.seqbound import SequenceBound, applies
from searchopt.sensor import log_miss

from .test_models_exact import SEEDS, config, tiny

SLEW = [s for s in SEEDS if config(s)["slew"] and not config(s)["falloff"]][:10]


def leaf_optima(pr, lt, lam):  # type: ignore[no-untyped-def]
    """{(route of agent 0, ..): max over plans on those routes of R - lam T}, by enumeration."""
    lg = log_miss(lt.cand_pd)
    per = []
    for a in range(pr.n_agents):
        rows = []
        for r, ch in bruteforce.agent_schedules(lt, a):
            m = np.zeros(len(lt.w))
            for c in ch:
                if c >= 0:
                    m[lt.covered(c)] += lg[c]
            rows.append((r, m, pr.routes(a)[r].length_km / pr.speed))
        per.append(rows)
    out: dict[tuple[int, ...], float] = {}
    for combo in itertools.product(*per):
        val = float((-np.expm1(sum(m for _, m, _ in combo))) @ lt.w)
        val -= lam * sum(t for _, _, t in combo)
        key = tuple(r for r, _, _ in combo)
        out[key] = max(out.get(key, -np.inf), val)
    return out


def test_enough_slew_instances() -> None:
    assert len(SLEW) >= 5


@pytest.mark.parametrize("seed", SLEW)
def test_bound_is_valid_at_root_and_leaves(seed: int) -> None:
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    assert best.objective is not None
    md = build_model(pr)
    assert applies(md)
    lam = best.objective if md.rate else 0.0
    opt = leaf_optima(pr, md.lt, lam)
    sb = SequenceBound(md)
    sb.set_objective(md.c_reward - lam * md.c_time)
    la = md.leaf_agent
    root = sb.bound([np.flatnonzero(la == a) for a in range(pr.n_agents)], -np.inf, np.inf)
    assert root >= max(opt.values()) - 1e-12
    for routes, val in opt.items():
        leaves = [np.flatnonzero((la == a) & (md.leaf_route == r)) for a, r in enumerate(routes)]
        assert sb.bound(leaves, -np.inf, np.inf) >= val - 1e-12


@pytest.mark.parametrize("seed", SLEW)
def test_route_branching_with_the_bound_is_exact(seed: int) -> None:
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    res = milp.solve(pr, Budget(time_limit=60), sequence_bound=True)
    assert res.status == "optimal"
    assert res.objective == pytest.approx(best.objective, rel=1e-6, abs=1e-12)
    assert "dw_nodes" in res.info  # the bound was on (used where the LP did not close)
