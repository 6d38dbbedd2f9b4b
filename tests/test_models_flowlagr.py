"""The Lagrangian bound of the sequence flow (searchopt/models/flowlagr.py) on tiny slew instances.

L(y) is at least the flow LP's value for any multipliers y >= 0 (weak duality) and equals it at
the LP's own row duals; the Lagrangian fixing against an incumbent never cuts a plan above it:
the leaf's optimum (enumeration, :func:`test_models_seqbound.leaf_optima`) is at most
max(inc, L) and at most max(inc, the flow LP with the fixed arcs at 0). Route branching with the
fixing proves brute force's optimum (tests/test_models_seqflow.py, exactness; here: it is used).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.models import bruteforce, highsutil, leafsolve, milp
from searchopt.models.flowlagr import FlowLagrangian, coupling_duals
from searchopt.models.jointmodel import build_model
from searchopt.models.seqflow import LeafFlow

from .test_models_exact import tiny
from .test_models_seqbound import SLEW, leaf_optima

KEYS = (
    "mips",
    "flow_lps",
    "flow_pruned",
    "lagrangians",
    "lagr_pruned",
    "mip_fixed",
    "mip_guess_failed",
)


def _lp(lf: LeafFlow, c: np.ndarray, ub: np.ndarray | None = None) -> tuple[float, np.ndarray]:
    """(value incl. the route constant, row duals) of the flow LP (HiGHS, interior point)."""
    cost, const = lf.cost(c)
    h = highsutil.configured(Budget(), False)
    h.HandleUserInterrupt = False
    h.setOptionValue("threads", 0)
    h.setOptionValue("solver", "ipm")
    highsutil.pass_model(h, lf.rows, cost, np.ones(lf.n) if ub is None else ub)
    h.run()
    assert h.getModelStatus().name == "kOptimal"
    return h.getInfo().objective_function_value + const, np.asarray(h.getSolution().row_dual)


def _leaves(seed: int):  # type: ignore[no-untyped-def]
    """(model, objective, {leaf route tuple: leaf optimum}) of a tiny slew instance."""
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    md = build_model(pr)
    lam = best.objective if md.rate else 0.0
    c = md.c_reward - lam * md.c_time
    out = {}
    for routes, val in leaf_optima(pr, md.lt, lam).items():
        combo = tuple(
            int(np.flatnonzero((md.leaf_agent == a) & (md.leaf_route == r))[0])
            for a, r in enumerate(routes)
        )
        out[combo] = val
    return md, c, out


@pytest.mark.parametrize("seed", SLEW[:6])
def test_lagrangian_bounds_the_flow_lp_and_is_exact_at_its_duals(seed: int) -> None:
    md, c, leaves = _leaves(seed)
    rng = np.random.default_rng(seed)
    for combo in leaves:
        lf = LeafFlow(md, combo)
        fl = FlowLagrangian(lf)
        cost, const = lf.cost(c)
        lp, y = _lp(lf, c)
        tol = 1e-7 * max(1.0, abs(lp))
        at_duals = fl.value(cost, fl.multipliers(coupling_duals(lf, y)))[0] + const
        assert at_duals == pytest.approx(lp, rel=1e-6, abs=1e-9)
        for _ in range(3):
            scale = float(np.abs(cost).max())
            ym = rng.exponential(scale, len(fl.h)) * (rng.random(len(fl.h)) < 0.5)
            assert fl.value(cost, ym)[0] + const >= lp - tol
        # the per-arc "best path through it" never exceeds the longest path (and is attained)
        lag, thr = fl.through(cost, fl.multipliers(coupling_duals(lf, y)))
        ok = np.isfinite(thr)
        assert np.all(thr[ok] <= 1e-12) and np.max(thr[ok]) == pytest.approx(0.0, abs=1e-12)
        assert lag + const == pytest.approx(at_duals, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("seed", SLEW[:4])
def test_passes_over_the_live_arcs_are_the_longest_paths(seed: int) -> None:
    """With a random third of the arcs dead, L(y) and the through-arc values (the passes run
    over the live arcs only, FlowLagrangian._compress) equal the longest paths found by plain
    relaxation rounds over the live arcs (no ranks), d = c - A'y dense; dead arcs get -inf."""
    md, c, leaves = _leaves(seed)
    rng = np.random.default_rng(seed)
    for combo in leaves:
        lf = LeafFlow(md, combo)
        fl = FlowLagrangian(lf)
        cost, _ = lf.cost(c)
        y = rng.exponential(float(np.abs(cost).max()), len(fl.h)) * (rng.random(len(fl.h)) < 0.5)
        fl.dead = rng.random(len(fl.tail)) < 1 / 3
        d = cost - fl.a.toarray().T @ y
        w = d[fl.var] + np.where(fl.xh >= 0, d[np.maximum(fl.xh, 0)], 0.0)
        live = np.flatnonzero(~fl.dead)
        fwd, bwd = np.full(fl.n_nodes, -math.inf), np.full(fl.n_nodes, -math.inf)
        fwd[fl.srcs], bwd[fl.snks] = 0.0, 0.0
        for _ in range(fl.n_nodes):  # (Bellman-Ford rounds, a DAG: at most n_nodes)
            f0, b0 = fwd.copy(), bwd.copy()
            for i in live:
                t, h = fl.tail[i], fl.head[i]
                fwd[h] = max(fwd[h], fwd[t] + w[i])
                bwd[t] = max(bwd[t], bwd[h] + w[i])
            if np.array_equal(f0, fwd) and np.array_equal(b0, bwd):
                break
        ref = float(y @ fl.h) + float(np.maximum(d[fl.ucol], 0.0).sum()) + fwd[fl.snks].sum()
        with np.errstate(invalid="ignore"):  # (a route left with no path: -inf - -inf)
            lag, thr = fl.through(cost, y)
        assert fl.value(cost, y)[0] == pytest.approx(ref, rel=1e-9, abs=1e-12)
        assert lag == pytest.approx(ref, rel=1e-9, abs=1e-12)
        if not math.isfinite(ref):
            continue
        want = fwd[fl.tail] + w + bwd[fl.head] - fwd[fl.snks][fl.route[fl.tail]]
        ok = ~fl.dead & np.isfinite(want)
        assert np.allclose(thr[ok], want[ok], rtol=1e-9, atol=1e-12)
        assert np.all(~np.isfinite(thr[fl.dead]) | (thr[fl.dead] == -math.inf))


@pytest.mark.parametrize("seed", SLEW)
def test_fixing_never_cuts_a_plan_above_the_incumbent(seed: int) -> None:
    """Start multipliers from one leaf's flow LP, then fixing at every other leaf against
    incumbents below, at and above the leaf's optimum: its optimum stays at most max(inc, L)
    and max(inc, the LP with the dead arcs fixed); and some arcs are fixed in the run."""
    md, c, leaves = _leaves(seed)
    combos = list(leaves)
    _, y0 = _lp(LeafFlow(md, combos[0]), c)
    known = coupling_duals(LeafFlow(md, combos[0]), y0)
    fixed = 0
    for combo, opt in leaves.items():
        lf = LeafFlow(md, combo)
        cost, const = lf.cost(c)
        lp, _ = _lp(lf, c)
        for inc in (opt - 0.1 * abs(opt) - 1e-9, opt - 1e-6 * abs(opt), opt, 0.5 * (opt + lp)):
            fl = FlowLagrangian(lf)
            lag, dead = fl.fix(cost, const, fl.multipliers(known), inc)
            tol = 1e-9 * max(1.0, abs(opt))
            assert max(inc, lag) >= opt - tol
            if lag == -math.inf:
                continue
            ub = np.ones(lf.n)
            ub[dead] = 0.0
            red, _ = _lp(lf, c, ub)
            assert max(inc, red) >= opt - tol
            fixed += int(dead.sum())
    assert fixed > 0


def test_route_branching_uses_the_fixing(monkeypatch: pytest.MonkeyPatch) -> None:
    """With every leaf sent to the flow, some tiny slew solve runs the Lagrangian fixing
    (the first flow MIP's plan as the incumbent) and still ends at brute force's optimum."""
    monkeypatch.setattr(leafsolve, "COMPACT_FIRST_S", 0.0)
    used = 0
    for seed in SLEW:
        pr = tiny(seed)
        res = milp.solve(pr, Budget(time_limit=60))
        assert res.status == "optimal"
        best = bruteforce.solve(pr).objective
        assert res.objective == pytest.approx(best, rel=1e-6, abs=1e-12)
        used += int(res.info["lagrangians"])  # type: ignore[call-overload]
    assert used > 0


def test_fixed_flow_mips_reach_every_leaf_optimum_above_the_incumbent() -> None:
    """RouteFixed.flow_lp with the fixing (start duals from another leaf's flow LP) against an
    incumbent below each leaf's optimum, then its flow MIP with one just below it (more arcs
    fixed at the LP's own duals): the MIP still finds the enumerated leaf optimum and its
    bound is at least it, on 6 tiny slew instances; some MIP fixes arcs."""
    stats = dict.fromkeys(KEYS, 0)
    for seed in SLEW[:6]:
        md, c, leaves = _leaves(seed)
        rf = leafsolve.RouteFixed(md, Budget(), True, stats)
        rf.set_objective(c)
        combos = list(leaves)
        rf.flow_lp(combos[0], math.inf, -math.inf, 1e-6, 1e-12)  # the start duals
        for combo in combos[1:]:
            opt = leaves[combo]
            tol = 1e-7 * max(1.0, abs(opt))
            lo, hi = opt - 0.05 * abs(opt) - 1e-6, opt - 1e-7 * max(1.0, abs(opt))
            b, pend = rf.flow_lp(combo, math.inf, lo, 1e-6, 1e-12)
            assert b >= opt - tol
            if pend is None:  # (a bound within the tolerance of lo would be below opt)
                continue
            val, bnd, vals = rf.flow_mip(pend, math.inf, 1e-9, 1e-14, hi)
            assert vals is not None and val == pytest.approx(opt, rel=1e-6, abs=1e-10)
            assert bnd >= opt - tol
    assert stats["lagrangians"] > 0
    assert stats["mip_fixed"] > 0


@pytest.mark.parametrize("guess", [(leafsolve.GUESS, leafsolve.GUESS_GROWTH), (1e-7, 10.0)])
def test_flow_mips_fixed_against_a_guess_solve_every_leaf(
    monkeypatch: pytest.MonkeyPatch, guess: tuple[float, float]
) -> None:
    """RouteFixed.flow_mip after an unfixed flow LP, its arcs fixed at the LP's own duals
    against the guess max(inc, LP - delta): with no incumbent and with one 5 % below the
    leaf's optimum, every leaf of 6 tiny slew instances ends at its enumerated optimum with
    a bound within the tolerance of it; with a tiny first delta (growing 10x) the guess is
    above the optimum at first on some leaves, and the retries still reach it."""
    monkeypatch.setattr(leafsolve, "GUESS", guess[0])
    monkeypatch.setattr(leafsolve, "GUESS_GROWTH", guess[1])
    stats = dict.fromkeys(KEYS, 0)
    for seed in SLEW[:6]:
        md, c, leaves = _leaves(seed)
        rf = leafsolve.RouteFixed(md, Budget(), True, stats)
        rf.set_objective(c)
        for combo, opt in leaves.items():
            tol = 1e-6 * max(1.0, abs(opt))
            for inc in (-math.inf, opt - 0.05 * abs(opt) - 1e-6):
                b, pend = rf.flow_lp(combo, math.inf, -math.inf, 1e-6, 1e-12)
                assert b >= opt - tol
                if pend is None:
                    continue
                val, bnd, vals = rf.flow_mip(pend, math.inf, 1e-9, 1e-14, inc)
                assert vals is not None and val == pytest.approx(opt, rel=1e-6, abs=1e-10)
                assert rf.c @ vals == pytest.approx(val, rel=1e-12, abs=1e-15)
                assert opt - tol <= bnd <= opt + tol
    assert stats["mip_fixed"] > 0
    assert stats["mip_guess_failed"] > 0 or guess[0] > 1e-6
