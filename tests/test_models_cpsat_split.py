"""CP-SAT's master split by routes (models/cpsat_split.py): on seeded tiny instances with two or
more agents (slew and not, constant P_D) the loop with every master split proves brute force's
optimum, with parts split down to the last agent (no deterministic time for a part) as well as
at the default limit; the parts cover every route of the split agent; the default rule splits
only the slew instances with two or more agents and constant P_D."""

from __future__ import annotations

import pytest
from ortools.sat.python import cp_model

from searchopt.budget import Budget
from searchopt.models import bruteforce, common, cpsat, cpsat_split, jointmodel
from searchopt.problem import HorizonProblem

from .test_models_exact import close, config, tiny

SEEDS = [
    s
    for s in range(80)
    if int(config(s)["agents"]) >= 2  # type: ignore[call-overload]
    and not config(s)["falloff"]
    and bruteforce.count(tiny(s), 20_000) <= 20_000
][:12]


def test_enough_instances() -> None:
    assert len(SEEDS) >= 10
    assert any(config(s)["slew"] for s in SEEDS) and any(not config(s)["slew"] for s in SEEDS)


def _solve(pr: HorizonProblem) -> tuple[object, cpsat.CpsatBackend]:
    budget = Budget(time_limit=30)
    return common.solve_exact(
        pr,
        budget,
        "cpsat",
        lambda md, start: cpsat.CpsatBackend(
            md, budget, md.encode(start), route_phase=False, split=True
        ),
    )


@pytest.mark.parametrize("deep", [False, True])
@pytest.mark.parametrize("seed", SEEDS)
def test_split_master_matches_bruteforce(seed: int, deep: bool, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    if deep:  # every part but the last agent's stopped at once: split down to route combinations
        monkeypatch.setattr(cpsat_split, "SPLIT_DTIME", 0.0)
    # per part: how many routes it fixes (z lower bounds at 1) and whether CP-SAT closed it
    depths: list[int] = []
    closed: list[bool] = []
    run = cpsat.CpsatBackend._run

    def counted(self, *a, **k):  # type: ignore[no-untyped-def]
        z = self.m.model_proto.variables
        depths.append(sum(z[j].domain[0] == 1 for j in range(self.md.z0, self.md.y0)))
        out = run(self, *a, **k)
        closed.append(self.cp_status in (cp_model.INFEASIBLE, cp_model.OPTIMAL))
        return out

    monkeypatch.setattr(cpsat.CpsatBackend, "_run", counted)
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    res, be = _solve(pr)
    assert res.status == "optimal", res.summary()  # type: ignore[attr-defined]
    assert close(res.objective, best)  # type: ignore[attr-defined]
    assert res.bound is not None and res.bound >= best * (1 - 1e-6)  # type: ignore[attr-defined]
    md = be.md
    routes = [int((md.leaf_agent == a).sum()) for a in range(pr.n_agents)]
    masters = int(res.info["iterations"])  # type: ignore[attr-defined]
    assert len(be.solves) >= masters * max(routes)  # a part per route of the first agent
    assert min(depths) >= 1 and max(depths) <= pr.n_agents
    # a part is split further exactly when it is open and not of the last agent: the parts
    # below a split one follow it; deep, every part but the last agent's that is open is split
    for i, (d, c) in enumerate(zip(depths, closed, strict=True)):
        nxt = depths[i + 1] if i + 1 < len(depths) else 0
        assert (nxt == d + 1) == (not c and d < pr.n_agents), (depths, closed)
        assert c or d == pr.n_agents or not deep or nxt == d + 1


def test_default_split_rule() -> None:
    """Split: two or more agents, slew rows, constant P_D (by the instances' configurations)."""
    for s in range(30):
        cf = config(s)
        md = jointmodel.build_model(tiny(s))
        want = int(cf["agents"]) >= 2 and md.n_slew_rows > 0 and not cf["falloff"]  # type: ignore[call-overload]
        assert cpsat_split.default_split(md) == want, (s, cf)


def test_split_master_out_of_time_has_no_bound() -> None:
    """A part left unsolved at the time limit leaves the master without a bound (never
    "optimal"); with time, the same master is optimal with a bound at least brute force's."""
    pr = tiny(SEEDS[0])
    md = jointmodel.build_model(pr)
    start = common.warm_start(pr, md.lt)
    budget = Budget(time_limit=30)
    be = cpsat.CpsatBackend(md, budget, md.encode(start), route_phase=False, split=True)
    lam = 0.0 if not md.rate else float(bruteforce.solve(pr).objective) * 0.5
    be.set_objective(md.c_reward - lam * md.c_time)
    gaps = common.master_gaps(md, budget, lam)
    out = cpsat_split.split_master(be, 0.0, md.encode(start), *gaps)
    assert out.status == "time_limit" and out.bound is None and not be.solves
    full = cpsat_split.split_master(be, 30.0, md.encode(start), *gaps)
    assert full.status == "optimal" and full.bound is not None
    # the master's optimum over brute force's plans: max c.v = R - lam T at the best plan
    best = bruteforce.solve(pr)
    assert best.plan is not None
    v = md.encode(best.plan)
    assert v is not None
    assert full.bound >= float((md.c_reward - lam * md.c_time) @ v) - 1e-9
