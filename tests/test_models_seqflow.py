"""The sequence flow (searchopt/models/seqflow.py) against brute force on tiny slew instances.

At every leaf (one route per agent) the flow LP bounds the leaf's best master value c.v from
above, and the flow MIP reaches it with a plan whose joint-model values score that value; the
leaf optima come from :func:`test_models_seqbound.leaf_optima` (enumeration, eq 12). Route
branching with the flow at its leaves (the default) ends at brute force's optimum.
"""

from __future__ import annotations

import itertools
import math

import highspy
import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.evaluate import evaluate
from searchopt.models import bruteforce, highsutil, leafsolve, milp, routebb
from searchopt.models.jointmodel import ModelData, build_model
from searchopt.models.seqflow import FarPair, LeafFlow, RouteArcs, _far_pairs

from .test_models_exact import tiny
from .test_models_seqbound import SLEW, leaf_optima


def _solve(lf: LeafFlow, c: np.ndarray, integer: bool) -> tuple[float, np.ndarray]:
    """(value incl. the route constant, local values) of the flow LP or MIP, by HiGHS."""
    cost, const = lf.cost(c)
    a, lo, hi = routebb._matrix(lf.rows, lf.n)
    h = routebb._new_highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("mip_rel_gap", 1e-9)
    h.setOptionValue("mip_abs_gap", 1e-14)
    h.setOptionValue("primal_feasibility_tolerance", 1e-9)
    n = lf.n
    h.addVars(n, np.zeros(n), np.ones(n))
    h.changeColsCost(n, np.arange(n, dtype=np.int32), cost)
    h.addRows(a.shape[0], lo, hi, a.nnz, a.indptr[:-1], a.indices, a.data)
    h.changeObjectiveSense(highspy.ObjSense.kMaximize)
    if integer:
        integral = (np.arange(n) < lf.nx).astype(np.uint8)
        h.changeColsIntegrality(n, np.arange(n, dtype=np.int32), integral)
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
    return h.getInfo().objective_function_value + const, np.asarray(h.getSolution().col_value)


@pytest.mark.parametrize("seed", SLEW)
def test_flow_bounds_and_solves_every_leaf(seed: int) -> None:
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    assert best.objective is not None
    md = build_model(pr)
    lam = best.objective if md.rate else 0.0
    c = md.c_reward - lam * md.c_time
    rb = routebb.RouteBranching(md, Budget())
    for routes, val in leaf_optima(pr, md.lt, lam).items():
        combo = tuple(
            int(np.flatnonzero((md.leaf_agent == a) & (md.leaf_route == r))[0])
            for a, r in enumerate(routes)
        )
        lf = LeafFlow(md, combo)
        lp, _ = _solve(lf, c, False)
        assert lp >= val - 1e-9 * max(1.0, abs(val))
        mip, x = _solve(lf, c, True)
        assert mip == pytest.approx(val, rel=1e-7, abs=1e-12)
        v = lf.values(x[: lf.nx])
        assert rb._feasible(v)  # every row of the joint model, J7 included
        assert float(c @ v) == pytest.approx(val, rel=1e-7, abs=1e-12)
        plan = md.decode(v)
        t = sum(pr.routes(a)[r].length_km / pr.speed for a, r in enumerate(routes))
        ev = evaluate(pr, plan).objective
        score = ev * t - lam * t if md.rate else ev
        assert score == pytest.approx(val, rel=1e-7, abs=1e-12)


def test_long_gap_slew_rows_are_exercised() -> None:
    """Some tiny leaf has a pair more than one period apart that the slew forbids (the J7 rows
    the flow keeps), so the tests above check them."""
    n = 0
    for seed in SLEW:
        md = build_model(tiny(seed))
        n += sum(len(_far_pairs(md, lf)) for lf in range(md.y0 - md.z0) if md.ub[md.z0 + lf] > 0)
    assert n > 0


@pytest.mark.parametrize("seed", SLEW)
def test_route_branching_with_the_flow_is_exact(seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(leafsolve, "COMPACT_FIRST_S", 0.0)  # every leaf MIP goes to the flow
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    res = milp.solve(pr, Budget(time_limit=60))
    assert res.status == "optimal"
    assert res.objective == pytest.approx(best.objective, rel=1e-6, abs=1e-12)
    off = milp.solve(pr, Budget(time_limit=60), leaf_flow=False)
    assert off.objective == pytest.approx(res.objective, rel=1e-6, abs=1e-12)
    assert math.isfinite(res.bound or math.nan)


def test_route_branching_reaches_the_flow(monkeypatch: pytest.MonkeyPatch) -> None:
    """The flow is used on these instances (some leaf of route branching has a fractional LP)
    once the compact MIP gets no time of its own."""
    monkeypatch.setattr(leafsolve, "COMPACT_FIRST_S", 0.0)
    used = [milp.solve(tiny(s), Budget(time_limit=60)).info["flow_lps"] for s in SLEW]
    assert sum(int(u) for u in used) > 0  # type: ignore[call-overload]


def test_compact_first_mip_given_up_stays_exact(monkeypatch: pytest.MonkeyPatch) -> None:
    """Once the compact-first MIP has failed to close COMPACT_GIVE_UP leaves of a solve (and
    more often than it closed one) later leaves go straight to the flow: some tiny slew
    instance skips it, and every one still ends at brute force's optimum."""
    monkeypatch.setattr(leafsolve, "COMPACT_FIRST_S", 0.0)  # every compact MIP fails to close
    monkeypatch.setattr(leafsolve, "COMPACT_GIVE_UP", 1)
    assert _exact_on_every_slew_instance("compact_skipped") > 0


def _exact_on_every_slew_instance(stat: str) -> int:
    """Route branching proves brute force's optimum on every tiny slew instance, with a valid
    bound; the sum of its ``stat`` counts over them (how often the rule under test ran)."""
    used = 0
    for seed in SLEW:
        pr = tiny(seed)
        best = bruteforce.solve(pr)
        res = milp.solve(pr, Budget(time_limit=60))
        assert res.status == "optimal"
        assert res.objective == pytest.approx(best.objective, rel=1e-6, abs=1e-12)
        assert res.bound is not None and res.bound >= best.objective * (1 - 1e-6) - 1e-12
        used += int(res.info[stat])  # type: ignore[call-overload]
    return used


def test_waiting_flow_mips_and_requeued_leaves_are_exercised(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """With every leaf sent to the flow, some flow MIP waits in the heap behind its flow LP's
    bound, some route-integral node goes back with its own bound, some child is pruned by its
    parent's duals and some leaf is not pushed, its problem solved or waiting (routebb.py; the
    exactness of those solves is checked by test_route_branching_with_the_flow_is_exact and
    the failing-MIP test below). The first flow MIP waits too (else it runs at once)."""
    monkeypatch.setattr(leafsolve, "COMPACT_FIRST_S", 0.0)
    monkeypatch.setattr(leafsolve, "FIRST_FLOW_MIP_AT_ONCE", False)
    infos = [milp.solve(tiny(s), Budget(time_limit=60)).info for s in SLEW]
    assert sum(int(i["flow_waiting"]) for i in infos) > 0  # type: ignore[call-overload]
    assert sum(int(i["requeued"]) for i in infos) > 0  # type: ignore[call-overload]
    assert sum(int(i["dual_pruned"]) for i in infos) > 0  # type: ignore[call-overload]
    assert sum(int(i["leaf_skipped"]) for i in infos) > 0  # type: ignore[call-overload]


@pytest.mark.parametrize("seed", SLEW)
def test_failing_flow_mips_never_claim_a_wrong_optimum(
    seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every flow MIP fails (no plan, its bound only the flow LP's): the bound stays at or
    above brute force's optimum, and "optimal" is claimed only at that optimum."""
    monkeypatch.setattr(leafsolve, "COMPACT_FIRST_S", 0.0)

    def fail(
        self: leafsolve.RouteFixed, pend: leafsolve.Pending, *_: object
    ) -> tuple[float, float, None]:
        self.stats["mips"] += 1
        return -math.inf, pend.bound, None

    monkeypatch.setattr(leafsolve.RouteFixed, "flow_mip", fail)
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    assert best.objective is not None
    res = milp.solve(pr, Budget(time_limit=60))
    assert res.bound is not None and res.bound >= best.objective * (1 - 1e-6) - 1e-12
    if res.status == "optimal":
        assert res.objective == pytest.approx(best.objective, rel=1e-6, abs=1e-12)


@pytest.mark.parametrize("seed", SLEW[:4])
def test_flow_lp_bound_is_the_unscaled_lp(seed: int) -> None:
    """RouteFixed.flow_lp hands HiGHS the costs scaled to at most 1 and reports the bound in
    the master's units: it equals the flow LP solved on the plain costs, at every leaf."""
    pr = tiny(seed)
    md = build_model(pr)
    c = md.c_reward - (0.5 * md.c_time if md.rate else 0.0)
    rf = leafsolve.RouteFixed(md, Budget(), True, {"flow_lps": 0, "flow_pruned": 0})
    rf.set_objective(c)
    la = md.leaf_agent
    routes = [np.flatnonzero((la == a) & (md.ub[md.z0 : md.y0] > 0)) for a in range(pr.n_agents)]
    for combo in itertools.product(*routes):
        combo = tuple(int(j) for j in combo)
        lp, _ = _solve(LeafFlow(md, combo), c, False)
        b, pend = rf.flow_lp(combo, math.inf, -math.inf, 1e-6, 1e-12)
        assert pend is not None and pend.scale > 0
        assert b == pytest.approx(lp, rel=1e-7, abs=1e-12)


@pytest.mark.parametrize("seed", SLEW[:5])
def test_dual_bounds_of_children_bound_their_lps(seed: int) -> None:
    """routebb's weak-duality bound of a child node, from the row duals of the root LP, of a
    leaf's LP or of random multipliers, is at least the child's own LP value (HiGHS)."""
    md = build_model(tiny(seed))
    rb = routebb.RouteBranching(md, Budget())
    rb.set_objective(md.c_reward)
    n_ag = md.problem.n_agents
    la = md.leaf_agent
    routes = [[int(j) for j in np.flatnonzero((la == a) & (rb.fixed.zub > 0))] for a in range(n_ag)]
    kids = [tuple(r) for r in itertools.product(*routes)]  # every leaf
    kids += [(j,) + (-1,) * (n_ag - 1) for j in routes[0]]  # agent 0's routes fixed only
    b0, _ = rb._lp((-1,) * n_ag, math.inf)
    ys = [rb._duals()]
    rb._lp(kids[0], math.inf)
    ys.append(rb._duals())
    rng = np.random.default_rng(seed)
    ys.append(rng.normal(0.0, 0.1, len(ys[0])))
    lps = np.array([rb._lp(k, math.inf)[0] for k in kids])
    for y in ys:
        db = rb._dual_bounds(y, kids)
        ok = np.isinf(lps) & (lps < 0) | (db >= lps - 1e-9 * np.maximum(1.0, np.abs(lps)))
        assert np.all(ok)
    # at the root's own duals the bound of the root's children is at most the root LP + slack
    assert rb._dual_bounds(ys[0], [(-1,) * n_ag])[0] == pytest.approx(b0, rel=1e-6, abs=1e-9)


def _node_lp_reference(
    seed: int,
) -> tuple[ModelData, routebb.RouteBranching, highspy.Highs, list[list[int]]]:
    """(model, route branching, a second HiGHS object of the joint model with the reward
    objective, each agent's routes) for one tiny slew instance: node LPs against one solved
    from scratch."""
    md = build_model(tiny(seed))
    rb = routebb.RouteBranching(md, Budget())
    rb.set_objective(md.c_reward)
    ref = highsutil.joint(md, False, Budget())
    ref.HandleUserInterrupt = False  # run() here, not through searchopt.interrupt
    ref.setOptionValue("threads", 0)  # (another test's plain Highs set up the scheduler)
    ref.changeColsCost(md.n, np.arange(md.n, dtype=np.int32), md.c_reward)
    la = md.leaf_agent
    n_ag = md.problem.n_agents
    routes = [[int(j) for j in np.flatnonzero((la == a) & (rb.fixed.zub > 0))] for a in range(n_ag)]
    return md, rb, ref, routes


@pytest.mark.parametrize("seed", SLEW[:5])
def test_columns_forced_to_zero_leave_node_lps_unchanged(seed: int) -> None:
    """routebb's node LP under the flow, with the columns its route bounds force to 0 fixed
    there (``_dead``), has the optimum of the same LP with the route bounds alone (a second
    HiGHS object of the joint model, solved from scratch); and some columns are so fixed."""
    md, rb, ref, routes = _node_lp_reference(seed)
    assert rb.flow
    n_ag = md.problem.n_agents
    fixes = [tuple(r) for r in itertools.product(*routes)]
    fixes += [(j,) + (-1,) * (n_ag - 1) for j in routes[0]] + [(-1,) * n_ag]
    idx = np.arange(md.z0, md.y0, dtype=np.int32)
    n_dead = 0
    for fx in fixes:
        b, _ = rb._lp(fx, math.inf)
        lo, hi = rb.fixed.zbounds(fx)
        ref.clearSolver()
        ref.changeColsBounds(len(idx), idx, lo, hi)
        assert ref.run() == highspy.HighsStatus.kOk, ref.getModelStatus()
        if ref.getModelStatus() == highspy.HighsModelStatus.kInfeasible:
            assert b == -math.inf
            continue
        assert ref.getModelStatus() == highspy.HighsModelStatus.kOptimal
        want = ref.getInfo().objective_function_value
        assert b == pytest.approx(want, rel=1e-7, abs=1e-10)
        n_dead += int(np.sum(rb.cur[1] < md.ub)) - int(np.sum(hi < rb.fixed.zub))
    assert n_dead > 0


def _cutoff_stops(seed: int) -> int:
    """Node LPs of one tiny instance stopped at a cutoff (asserting each is valid)."""
    md, rb, ref, routes = _node_lp_reference(seed)
    n_ag = md.problem.n_agents
    fixes = [(-1,) * n_ag] + [(j,) + (-1,) * (n_ag - 1) for j in routes[0]]
    fixes += [tuple(r) for r in itertools.product(*routes)]
    idx = np.arange(md.z0, md.y0, dtype=np.int32)
    stopped = 0
    for k, fx in enumerate(fixes):
        lo, hi = rb.fixed.zbounds(fx)
        ref.clearSolver()
        ref.changeColsBounds(len(idx), idx, lo, hi)
        assert ref.run() == highspy.HighsStatus.kOk
        if ref.getModelStatus() == highspy.HighsModelStatus.kInfeasible:
            continue
        want = ref.getInfo().objective_function_value
        for shift in (-1e-3, 1e-3, 0.5) if k else (math.inf,):  # the root: no cutoff
            cut = want + shift * max(1.0, abs(want))
            rb._lp(fixes[-1 - k % 3], math.inf)  # the warm start: another node's optimum
            b, v = rb._lp(fx, math.inf, cut)
            if v is None:  # stopped: a valid bound below the cutoff
                assert shift > 0
                assert want - 1e-9 * max(1.0, abs(want)) <= b < cut
                stopped += 1
            else:
                assert b == pytest.approx(want, rel=1e-7, abs=1e-10)
    return stopped


def test_node_lp_stopped_at_a_cutoff_bounds_it() -> None:
    """routebb's node LP with a cutoff (the dual simplex stopped at ``objective_bound``) ends
    either at the LP optimum of a second HiGHS object solved from scratch, or with a bound b
    below the cutoff and at least that optimum; cutoffs above the optimum stop some LPs (the
    tiny LPs take a few iterations: not every instance's)."""
    assert sum(_cutoff_stops(seed) for seed in SLEW[:6]) > 0


def test_integral_agents_branched_first_stay_exact(monkeypatch: pytest.MonkeyPatch) -> None:
    """Under the flow, a node branches first on an agent whose route its LP has integral
    (routebb.INT_FIRST_FREE free agents or more; 1 here, so the rule runs on these tiny
    instances): it does on some, and every one still ends at brute force's optimum."""
    monkeypatch.setattr(routebb, "INT_FIRST_FREE", 1)
    assert _exact_on_every_slew_instance("int_first") > 0


@pytest.mark.parametrize("seed", SLEW[:5])
def test_first_lp_from_the_start_stays_exact(seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """The first node LP starts from the warm start's values (routebb.START_LP_AGENTS agents or
    more; 1 here): the same root LP optimum as from scratch, and brute force's optimum at the
    end."""
    pr = tiny(seed)
    best = bruteforce.solve(pr)
    lp = routebb.RouteBranching._lp
    roots: list[float] = []

    def first(self: routebb.RouteBranching, *a: object, **k: object) -> tuple[float, object]:
        out = lp(self, *a, **k)  # type: ignore[arg-type]
        if self.stats["lps"] == 1:
            roots.append(out[0])
        return out

    monkeypatch.setattr(routebb.RouteBranching, "_lp", first)
    for agents in (99, 1):
        monkeypatch.setattr(routebb, "START_LP_AGENTS", agents)
        res = milp.solve(pr, Budget(time_limit=60))
        assert res.status == "optimal"
        assert res.objective == pytest.approx(best.objective, rel=1e-6, abs=1e-12)
    assert len(roots) == 2 and roots[1] == pytest.approx(roots[0], rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("seed", SLEW[:4])
def test_leaf_flows_from_shared_route_pieces_are_the_same(seed: int) -> None:
    """LeafFlow with the route pieces of one solve shared (route branching's cache) builds the
    same rows, row kinds and keys and path arrays as from scratch, leaf after leaf."""
    pr = tiny(seed)
    md = build_model(pr)
    la = md.leaf_agent
    routes = [np.flatnonzero((la == a) & (md.ub[md.z0 : md.y0] > 0)) for a in range(pr.n_agents)]
    cache: dict[int, tuple[RouteArcs, list[FarPair]]] = {}
    for combo in itertools.product(*routes):
        combo = tuple(int(j) for j in combo)
        a, b = LeafFlow(md, combo, cache), LeafFlow(md, combo)
        assert a.n == b.n and len(a.rows) == len(b.rows)
        for r, s in zip(a.rows, b.rows, strict=True):
            assert np.array_equal(r[0], s[0]) and np.array_equal(r[1], s[1]) and r[2:] == s[2:]
        assert np.array_equal(a.kinds, b.kinds) and np.array_equal(a.keys, b.keys)
        for p, q in zip(a.paths, b.paths, strict=True):
            assert all(np.array_equal(u, v) for u, v in zip(p, q, strict=True))
    assert len(cache) > 0
