"""CP-SAT's master split by routes (models/cpsat_split.py): on seeded tiny instances with two or
more agents (slew and not, constant P_D) the loop with every master split proves brute force's
optimum, with parts split down to the last agent (no deterministic time for a part) as well as
at the default limit, one part at a time and two at once, with the parts' LP bounds (cpsat_lp)
and without; each master's parts form the rule's route tree; an open part of the last agent
leaves the master without a bound; the default rule splits only the slew instances with two or
more agents and constant P_D."""

from __future__ import annotations

import math

import numpy as np
import pytest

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


def _check_tree(parts: list[dict[str, object]], routes: list[list[int]], order: list[int]) -> None:
    """The parts of one split master form the route tree of the rule: the first agent's routes,
    and below a part exactly when it is open and not of the last agent, one part per route of
    the next agent (``order``: agents by falling route count)."""
    fixed = [tuple(p["fixed"]) for p in parts]  # type: ignore[call-overload]
    assert len(set(fixed)) == len(fixed)
    assert {f for f in fixed if len(f) == 1} == {(r,) for r in routes[order[0]]}
    have = set(fixed)
    for p, f in zip(parts, fixed, strict=True):
        assert all(f[i] in routes[order[i]] for i in range(len(f)))
        kids = {(*f, r) for r in routes[order[len(f)]]} if len(f) < len(order) else set()
        split = not p["closed"] and len(f) < len(order)
        assert kids <= have if split else not kids & have, (f, p["closed"])


@pytest.mark.parametrize("lp", [True, False])
@pytest.mark.parametrize("jobs", [1, 2])
@pytest.mark.parametrize("deep", [False, True])
@pytest.mark.parametrize("seed", SEEDS)
def test_split_master_matches_bruteforce(
    seed: int, deep: bool, jobs: int, lp: bool, monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(cpsat_split, "PART_LP", lp)  # the parts' LP bounds (cpsat_lp) or none
    if deep:  # every part but the last agent's stopped at once: split down to route combinations
        monkeypatch.setattr(cpsat_split, "SPLIT_DTIME", 0.0)
    monkeypatch.setattr(cpsat_split, "jobs", lambda b: jobs)  # parts one at a time, or two
    masters: list[tuple[int, int]] = []  # each split master's slice of backend.parts
    split = cpsat.split_master

    def counted(b, *a, **k):  # type: ignore[no-untyped-def]
        n = len(b.parts)
        out = split(b, *a, **k)
        masters.append((n, len(b.parts)))
        return out

    monkeypatch.setattr(cpsat, "split_master", counted)
    pr = tiny(seed)
    best = bruteforce.solve(pr).objective
    res, be = _solve(pr)
    assert res.status == "optimal", res.summary()  # type: ignore[attr-defined]
    assert close(res.objective, best)  # type: ignore[attr-defined]
    assert res.bound is not None and res.bound >= best * (1 - 1e-6)  # type: ignore[attr-defined]
    md = be.md
    routes = [(md.z0 + np.flatnonzero(md.leaf_agent == a)).tolist() for a in range(pr.n_agents)]
    order = sorted(range(pr.n_agents), key=lambda a: -len(routes[a]))
    assert masters and masters[-1][1] == len(be.parts)
    assert sum(p["cpsat"] for p in be.parts) == len(be.solves)  # the others: the LP's
    assert lp or all(p["cpsat"] for p in be.parts)
    for p in be.parts:  # with the LP, CP-SAT tries a part of an agent before the last only
        # when glop gave no bound; an LP-refuted part's bound is below its floor + 1
        if lp and p["cpsat"] and len(p["fixed"]) < pr.n_agents:
            assert p["lp"] == math.inf, p
        if not p["cpsat"] and p["closed"]:
            assert p["lp"] < p["floor"] + 1, p
    assert len(masters) == int(res.info["iterations"])  # type: ignore[attr-defined]
    for i, j in masters:
        _check_tree(be.parts[i:j], routes, order)


def test_split_master_open_leaf_has_no_bound(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """A part of the last agent left open (here: every part given no deterministic time) ends
    the master with status time_limit and no bound, with one part at a time and with two."""
    pr = tiny(SEEDS[0])
    md = jointmodel.build_model(pr)
    start = common.warm_start(pr, md.lt)
    budget = Budget(time_limit=30)
    monkeypatch.setattr(cpsat_split, "PART_LP", False)  # (the LP could refute every part)
    for jobs in (1, 2):
        be = cpsat.CpsatBackend(md, budget, md.encode(start), route_phase=False, split=True)
        monkeypatch.setattr(cpsat_split, "jobs", lambda b, n=jobs: n)
        make = be.solver

        def stopped(*a, make=make, **k):  # type: ignore[no-untyped-def]
            sol = make(*a, **k)
            sol.parameters.max_deterministic_time = 0.0
            return sol

        monkeypatch.setattr(be, "solver", stopped)
        be.set_objective(md.c_reward)
        gaps = common.master_gaps(md, budget, 0.0)
        out = cpsat_split.split_master(be, 30.0, md.encode(start), *gaps)
        assert any(not p["closed"] and len(p["fixed"]) == pr.n_agents for p in be.parts)
        assert out.status == "time_limit" and out.bound is None, (jobs, out)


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


def test_jobs_follow_the_threads() -> None:
    """One part at a time by default (the old solves), ``threads`` parts with ``threads`` set."""
    md = jointmodel.build_model(tiny(SEEDS[0]))
    for threads, want in ((None, 1), (1, 1), (3, 3)):
        be = cpsat.CpsatBackend(md, Budget(time_limit=5, threads=threads), split=True)
        assert cpsat_split.jobs(be) == want


def test_lp_work_while_parts_run(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Two parts at once with every slot taken: the queued parts' LP work goes on out of order
    (here forced: a poll never sees a part finish while LP work is left, and every part but the
    last agent's gets a CP-SAT limit of 0, so two run at once); brute force's optimum and a
    valid bound hold, and the out-of-order path ran."""
    monkeypatch.setattr(cpsat_split, "SPLIT_DTIME", 0.0)
    monkeypatch.setattr(cpsat_split, "jobs", lambda b: 2)
    real = cpsat_split.wait
    polls = []

    def busy(fs, timeout=None, return_when=None):  # type: ignore[no-untyped-def]
        if timeout == 0.0:
            polls.append(1)
            return set(), set(fs)
        return real(fs, timeout=timeout, return_when=return_when)

    monkeypatch.setattr(cpsat_split, "wait", busy)
    for seed in SEEDS[:6]:
        pr = tiny(seed)
        best = bruteforce.solve(pr).objective
        res, be = _solve(pr)
        assert res.status == "optimal", (seed, res.summary())  # type: ignore[attr-defined]
        assert close(res.objective, best)  # type: ignore[attr-defined]
        assert res.bound is not None and res.bound >= best * (1 - 1e-6)  # type: ignore[attr-defined]
        assert sum(p["cpsat"] for p in be.parts) == len(be.solves)
    assert polls
