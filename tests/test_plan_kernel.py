"""The decoupled planner's one compiled call per agent (``_jit_plan.agent_step``) against the
same planner kernel by kernel and against its numpy code: the same plans, value for value."""

from __future__ import annotations

import hashlib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from searchopt import jit
from searchopt.config import load_scenario
from searchopt.planners import gbmps, kernels
from searchopt.planners.gbmps import ForScorer, plan_gbmps
from searchopt.resources import scenario_path
from searchopt.routes import route_tree
from searchopt.simulation import Simulator
from searchopt.world import snapshot

from .helpers import make_problem

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")


def _three_ways(pr, monkeypatch):
    """(one call per agent, kernel by kernel, numpy) plans of the decoupled planner."""
    calls = []
    step = kernels.compiled_plan().agent_step

    def counted(*a):
        calls.append(a)
        return step(*a)

    with monkeypatch.context() as m:
        m.setattr(kernels.compiled_plan(), "agent_step", counted)
        fused = plan_gbmps(pr, "decoupled")
    assert len(calls) == (pr.n_agents if gbmps.one_call_applies(pr) else 0)
    with monkeypatch.context() as m:
        m.setattr(gbmps, "one_call_applies", lambda pr: False)
        stepwise = plan_gbmps(pr, "decoupled")
    numpy_plan = plan_gbmps(pr, ForScorer("paths", compiled=False))
    return fused, stepwise, numpy_plan


def _random_problems():
    for seed in range(16):
        pr = make_problem(
            seed,
            n_agents=3,
            n_particles=(0, 6, 20, 40)[seed % 4],  # none: every task covers one cell
            scale=1.0 + 0.5 * (seed % 3),
            objective=("rate", "reward")[seed % 2],
            n_fixed=seed % 3,
            falloff=0.3 * (seed % 5 == 4),
            horizon=2 + seed % 2,
            n_weighted_cells=3 if seed % 4 == 0 else None,
        )
        if seed % 8 == 1:  # eq 18 as written: c(P) of the new path alone
            pr = replace(pr, meta={**pr.meta, "rate": "path"})
        yield pr


@pytest.mark.parametrize("pr", list(_random_problems()), ids=lambda p: str(p.meta["test"]))
def test_one_call_per_agent_gives_the_same_plan(pr, monkeypatch):
    fused, stepwise, numpy_plan = _three_ways(pr, monkeypatch)
    assert fused == stepwise == numpy_plan


def test_some_random_problems_fall_back_to_the_assignment(monkeypatch):
    # without particles and with r_fov below a cell, tasks cover one cell each: the step says
    # so and the route is scheduled by the exact assignment, as kernel by kernel
    seen = []
    step = kernels.compiled_plan().agent_step

    def spy(*a):
        out = step(*a)
        seen.append(bool(out[1]))
        return out

    monkeypatch.setattr(kernels.compiled_plan(), "agent_step", spy)
    pr = make_problem(3, n_agents=2, n_particles=0, n_weighted_cells=3, scale=1.5)
    pr = replace(pr, sensor=replace(pr.sensor, r_fov=0.3))
    plan = plan_gbmps(pr, "decoupled")
    monkeypatch.undo()
    assert any(seen)
    assert any(x is not None for ap in plan.agents for x in ap.aims)
    monkeypatch.setattr(gbmps, "one_call_applies", lambda pr: False)
    assert plan == plan_gbmps(pr, "decoupled")


def test_one_call_on_paper_snapshots(monkeypatch):
    sim = Simulator(load_scenario(scenario_path("paper")), planner="coupled", agents=4, seed=2)
    n = 0
    for k in range(30):
        if k % 6 == 0:
            pr = snapshot(sim.world, fixed=k % 12 == 0)
            fused, stepwise, numpy_plan = _three_ways(pr, monkeypatch)
            assert fused == stepwise == numpy_plan
            n += sum(x is not None for ap in fused.agents for x in ap.aims)
        sim.step()
    assert n > 0


@pytest.mark.parametrize(
    "x",
    [[1.0, 3.0, 3.0, 2.0], [5.0], [2.0, np.nan, 9.0, np.nan], [-np.inf, -1.0, -1.0], [0.0, -0.0]],
)
def test_argmax_is_numpys(x):
    x = np.array(x)
    assert kernels.compiled_plan()._argmax(x) == int(np.argmax(x))


def test_tree_rows_are_the_nodes_along_each_path(monkeypatch):
    # the rows against the candidate paths and the nodes: a path's nodes are those whose
    # prefixes start it, its slots their epochs and positions in turn
    pr = make_problem(2, n_agents=3, n_particles=4, scale=2.0, horizon=3)
    kernels.compiled_plan()  # numba started: the problem's trees are the compiled ones
    pr = replace(pr, trees=())
    assert jit.started()
    numpy_trees = []
    with monkeypatch.context() as m:
        m.setattr(jit, "started", lambda: False)
        for t in pr.trees:
            numpy_trees.append(route_tree(t.graph, t.agent, t.horizon, t.step))
    for a in range(pr.n_agents):
        for tree in (pr.trees[a], numpy_trees[a]):
            nodes = tree.nodes
            of = {n.prefix: i for i, n in enumerate(nodes)}
            paths = pr.candidate_paths(a)
            chains = [[of[p[1 : j + 1]] for j in range(len(p))] for p in paths]
            edges = np.full((len(nodes), 2), -1)
            for p, c in zip(paths, chains, strict=True):
                for j in range(1, len(p)):
                    edges[c[j]] = p[j - 1], p[j]
            by_hand = (
                np.cumsum([0] + [sum(len(nodes[n].epochs) for n in c) for c in chains]),
                np.concatenate([[k for n in c for k in nodes[n].epochs] for c in chains]),
                np.concatenate([nodes[n].uav for c in chains for n in c]),
                np.array([nodes[c[-1]].end_km for c in chains]),
                np.array(chains),
                np.array(paths),
                edges,
            )
            for got, want in zip(tree.rows, by_hand, strict=True):
                np.testing.assert_array_equal(got, want)
                assert got.dtype == want.dtype or got.dtype.kind == "f"
            assert tree.committed_km == nodes[0].end_km
            assert tree.n_epochs == 1 + max(max(n.epochs, default=0) for n in nodes)
            for r, route in enumerate(tree.routes):  # made from the rows, once
                assert route is tree.route(route.path)
                assert route.path == paths[r] and route.nodes == tuple(chains[r])


def test_a_changed_dependency_resets_the_disk_cache():
    # a stamp that is not the digest of _jit.py and _jit_tasks.py: numba's index of the step
    # is emptied (its next load compiles afresh) and the stamp rewritten
    mod = kernels.compiled_plan()
    k = mod.agent_step
    if not Path(k.stats.cache_path).is_dir():
        pytest.skip("numba keeps no disk cache here")
    stamp = Path(k.stats.cache_path) / "_jit_plan.agent_step.deps"
    mod._drop_stale((k,))
    good = stamp.read_text()
    deps = b"".join(
        (Path(mod.__file__).parent / f).read_bytes() for f in ("_jit.py", "_jit_tasks.py")
    )
    assert good == hashlib.sha256(deps).hexdigest()
    plan_gbmps(make_problem(1, n_agents=2, n_particles=6, scale=2.0), "decoupled")
    assert k._cache._cache_file._load_index()  # the step's machine code, saved
    stamp.write_text("stale")
    mod._drop_stale((k,))
    assert stamp.read_text() == good
    assert k._cache._cache_file._load_index() == {}  # numba's index, reset


@pytest.mark.parametrize("own", [0, 1])
def test_route_segments_are_forpaths(own):
    from searchopt.planners import forpath

    for pr in list(_random_problems())[:6]:
        (node_ptr, node_seg, first), _ = forpath.for_nodes(pr)
        for a in range(pr.n_agents):
            nodes = node_ptr[first[a] : first[a + 1] + 1]
            got = kernels.compiled_plan()._route_segments(
                nodes, node_seg, pr.trees[a].rows.chains, own
            )
            want = forpath._routes(pr, a, bool(own))
            for x, y in zip(got, want, strict=True):
                np.testing.assert_array_equal(x, y)
            assert len(want[1]) >= len(pr.routes(a))  # every route flies some segment
