"""Simulator: determinism per seed, consistency of its metrics and CDP series (3.1, 4)."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from searchopt.config import load_scenario
from searchopt.evaluate import check_plan, evaluate
from searchopt.registry import get
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator, planning_instances, simulate
from searchopt.world import snapshot

SMALL = scenario_path("small")
REGRESSION = Path(__file__).parent / "data" / "regression_metrics.json"
PINNED_PAPER = Path(__file__).parent / "data" / "paper-pinned.toml"  # paper.toml before issue 10


@pytest.fixture(scope="module")
def small():
    return load_scenario(SMALL)


def _run(sc, seed, planner=None, agents=None):
    sim = Simulator(sc, planner=planner, agents=agents, seed=seed)
    return sim, sim.run().metrics()


@pytest.mark.parametrize("planner", ["coupled", "decoupled", "static-lattice"])
def test_same_seed_same_run(small, planner):
    s1, m1 = _run(small, 3, planner)
    s2, m2 = _run(small, 3, planner)
    drop = {"replan_ms_median"}  # wall clock
    assert {k: v for k, v in m1.items() if k not in drop} == {
        k: v for k, v in m2.items() if k not in drop
    }
    assert s1.cdp == s2.cdp
    assert s1.looks == s2.looks
    np.testing.assert_array_equal(s1.world.truth, s2.world.truth)


def test_different_seeds_differ(small):
    runs = [_run(small, s) for s in (0, 1, 2)]
    series = [tuple(sim.cdp) for sim, _ in runs]
    truths = [tuple(sim.world.truth) for sim, _ in runs]
    assert len(set(series)) == 3 and len(set(truths)) == 3


@pytest.mark.parametrize("seed", [0, 1, 4])
def test_metrics_consistent(small, seed):
    sim, m = _run(small, seed)
    assert m["seed"] == seed and m["agents"] == small.uav.agents
    assert m["planner"] == "coupled"
    t = [t for t, _, _ in sim.cdp]
    c = [c for _, c, _ in sim.cdp]
    assert t == sorted(t) and t[0] == 0.0
    assert all(0.0 <= x <= 1.0 for x in c)
    assert all(b >= a - 1e-12 for a, b in zip(c[:-1], c[1:], strict=True))  # CDP monotone
    assert m["reward"] == pytest.approx(c[-1])
    assert m["mission_s"] == t[-1] <= small.mission.duration_s + 1e-9
    if m["detected"]:
        assert m["t_detect_s"] is not None and m["t_detect_s"] < m["mission_s"]
    else:
        assert m["t_detect_s"] is None
    if small.mission.after_detection == "search" or not m["detected"]:
        # detections are treated as empty dwells: the run lasts the mission, CDP = 1 - P(miss)
        assert m["mission_s"] == pytest.approx(small.mission.duration_s)
        assert m["reward"] == pytest.approx(m["cdp_no_detection"])
        assert not sim.world.belief.detected
    assert m["replans"] >= 1 and m["replan_ms_median"] > 0
    assert sim.world.belief.total == pytest.approx(1.0)
    assert np.all((sim.world.belief.pos >= 0) & (sim.world.belief.pos <= 20.0))


def test_first_problem_is_valid_and_plan_feasible(small):
    sim = Simulator(small, seed=5)
    pr = snapshot(sim.world, fixed=False)
    assert pr.n_agents == 2 and pr.n_epochs >= pr.required_epochs
    assert pr.cell_w.sum() + pr.part_w.sum() == pytest.approx(1.0)
    plan = get("coupled").solve(pr).plan
    assert check_plan(pr, plan) == []
    assert evaluate(pr, plan).reward > 0
    # the looks the agents execute first are the plan's first aims
    for ag in sim.world.agents:
        assert ag.plan is not None and ag.plan_k == 0


def test_other_agents_schedules_become_fixed_looks(small):
    sim = Simulator(small, seed=2)
    for _ in range(3):
        sim.step()
    other = sim.world.agents[1]
    off = sim.world.k - other.plan_k
    want = [(i - off, q) for i, q in enumerate(other.plan.aims) if i >= off and q is not None]
    pr = snapshot(sim.world, [0])
    assert pr.n_agents == 1
    assert pr.fixed_epoch.tolist() == [e for e, _ in want]
    np.testing.assert_allclose(pr.fixed_aim, np.array([q for _, q in want]).reshape(-1, 2))
    np.testing.assert_allclose(pr.fixed_pd, small.sensor.p_detect)
    assert pr.n_epochs >= max([e for e, _ in want], default=-1) + 1
    assert len(snapshot(sim.world, [0, 1]).fixed_epoch) == 0


@pytest.mark.parametrize("mode", ["stop", "track"])
def test_after_detection_modes(small, mode):
    sc = small.with_overrides(mission={"after_detection": mode})
    for seed in range(12):
        sim, m = _run(sc, seed)
        if m["detected"]:
            break
    else:
        pytest.skip("no detection in 12 seeds")
    assert m["reward"] == 1.0 and sim.world.belief.detected
    assert sim.world.belief.total == pytest.approx(1.0)
    if mode == "stop":
        assert m["mission_s"] == pytest.approx(m["t_detect_s"] + small.sensor.period_s)
    else:
        assert m["mission_s"] == pytest.approx(small.mission.duration_s)


def test_snapshot_is_pure(small):
    """A snapshot changes nothing in the world and consumes no randomness of the run."""
    sim = Simulator(small, seed=4)
    for _ in range(5):
        sim.step()
    state = sim.world.streams.plan.bit_generator.state
    a, b = snapshot(sim.world), snapshot(sim.world)
    assert sim.world.streams.plan.bit_generator.state == state
    np.testing.assert_array_equal(a.part_pos, b.part_pos)
    assert [r.path for r in a.routes(0)] == [r.path for r in b.routes(0)]
    # the draw is the one the run would take next (from a deep copy of its stream)
    c = snapshot(sim.world, rng=copy.deepcopy(sim.world.streams.plan))
    assert a.part_pos.tobytes() == c.part_pos.tobytes()


@pytest.mark.parametrize("kind", ["PCG64", "PCG64DXSM", "MT19937", "Philox", "SFC64"])
def test_snapshot_draws_what_the_stream_would_and_puts_it_back(small, kind):
    """The default draw of a snapshot (the stream's own, its state put back; SFC64 a copy's)."""
    sim = Simulator(small, seed=4)
    sim.step()
    rng = np.random.Generator(getattr(np.random, kind)(5))
    rng.standard_normal(3)
    rng.random()  # PCG64 keeps a spare 32-bit word: it must be put back too
    rng.integers(0, 2**31, dtype=np.uint32)
    sim.world.streams.plan = rng
    ref = copy.deepcopy(rng)
    a = snapshot(sim.world)
    b = snapshot(sim.world, rng=copy.deepcopy(ref))
    assert a.part_pos.tobytes() == b.part_pos.tobytes()
    assert rng.standard_normal(20).tobytes() == ref.standard_normal(20).tobytes()
    assert (
        rng.integers(0, 2**31, 9, dtype=np.uint32).tolist()
        == ref.integers(0, 2**31, 9, dtype=np.uint32).tolist()
    )


def test_dumping_instances_mid_run_leaves_the_run_identical(small):
    calls = [0, 2, 5]
    got = planning_instances(small, calls, seed=6)
    assert [p.meta["epoch"] for p in got] == sorted(p.meta["epoch"] for p in got)
    assert len(got) == 3 and all(p.n_agents == small.uav.agents for p in got)
    plain = simulate(small, seed=6)
    # the same run, with a dump at every planning call
    sim = Simulator(
        small, seed=6, on_plan=lambda s, c: snapshot(s.world, fixed=False).save("/dev/null")
    )
    dumped = sim.run()
    drop = {"replan_ms_median"}
    m1, m2 = plain.metrics(), dumped.metrics()
    assert {k: m1[k] for k in m1 if k not in drop} == {k: m2[k] for k in m2 if k not in drop}
    np.testing.assert_array_equal(plain.cdp, dumped.cdp)
    np.testing.assert_array_equal(plain.trajectories, dumped.trajectories)


def test_result_series_and_trajectories(small):
    res = simulate(small, seed=1)
    n = len(res.cdp_t)
    assert res.trajectories.shape == (small.uav.agents, n, 2)
    assert res.cdp_t[0] == 0.0 and res.cdp[0] == 0.0
    # the UAVs fly at their speed: one period moves each at most speed x period
    hop = np.linalg.norm(np.diff(res.trajectories, axis=1), axis=2)
    assert hop.max() <= small.uav.speed_km_s * small.sensor.period_s + 1e-9
    assert res.replans == len(res.replan_ms) == res.metrics()["replans"]
    assert res.frame is not None and res.frame.t == res.cdp_t[-1]
    with pytest.raises(AttributeError):
        res.seed = 3  # type: ignore[misc]


def test_same_numbers_as_before_the_pipeline(small):
    """Regression: metrics pinned from the Simulator before the World/snapshot split."""
    want = json.loads(REGRESSION.read_text())
    for key, exp in want.items():
        scen, planner, m, seed = key.split("/")
        if scen != "small":
            continue
        got = simulate(small, planner, int(m), int(seed)).metrics()
        got.pop("replan_ms_median")
        assert got.pop("replans_optimal") == 0, key  # a heuristic proves no horizon optimal
        assert got == exp, key


@pytest.mark.parametrize("planner", ["coupled", "decoupled", "static-lattice"])
def test_same_numbers_as_before_paper_scale(planner):
    want = json.loads(REGRESSION.read_text())[f"paper/{planner}/4/0"]
    got = simulate(load_scenario(PINNED_PAPER), planner, 4, 0).metrics()
    got.pop("replan_ms_median")
    assert got.pop("replans_optimal") == 0  # a heuristic proves no horizon optimal
    assert got == want


def test_replans_optimal_counts_the_proven_replans(small):
    """An exact planner proves every horizon of a short run optimal; a heuristic proves none."""
    short = small.model_copy(
        update={"mission": small.mission.model_copy(update={"duration_s": 120})}
    )
    exact = simulate(short, "exact-milp", agents=1, seed=2)
    heur = simulate(short, "coupled", agents=1, seed=2)
    assert exact.replans >= 2 and set(exact.replan_status) == {"optimal"}
    assert exact.metrics()["replans_optimal"] == exact.replans
    assert len(heur.replan_status) == heur.replans and heur.metrics()["replans_optimal"] == 0


def test_truth_in_cell_centre_is_the_cell_centre_of_the_same_draw(small):
    """target.truth_in_cell = "centre" puts a grid truth on its cell's centre; the cell and every
    later draw are those of the default "uniform" run with the same seed (paired seeds)."""
    grid_only = small.model_copy(
        update={"prior": small.prior.model_copy(update={"grid_mass": 1.0, "clusters": []})}
    )
    centre = grid_only.model_copy(
        update={"target": grid_only.target.model_copy(update={"truth_in_cell": "centre"})}
    )
    for seed in range(6):
        a, b = Simulator(grid_only, seed=seed), Simulator(centre, seed=seed)
        g = a.world.belief.grid
        ia = np.floor(a.world.truth / [g.dx, g.dy])
        np.testing.assert_array_equal(ia, np.floor(b.world.truth / [g.dx, g.dy]))
        np.testing.assert_allclose(b.world.truth, (ia + 0.5) * [g.dx, g.dy], atol=1e-12)
        ra, rb = a.run(), b.run()
        # detections do not change the plans (after_detection = "search"): same predicted CDP
        np.testing.assert_array_equal(ra.cdp_no_detection, rb.cdp_no_detection)
