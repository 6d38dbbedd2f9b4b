"""HorizonProblem: candidate paths, route trees and epochs, flight time, JSON round trip."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from searchopt.evaluate import check_plan, evaluate
from searchopt.graph import Graph
from searchopt.plan import Plan
from searchopt.problem import AgentState, HorizonProblem

from .helpers import make_problem, random_plan, ref_route

S2 = math.sqrt(0.5)


def test_candidate_paths_by_hand():
    pr = make_problem(0, n_agents=3)
    # v0 (no previous): neighbours 1, 5; from 1 (came from 0): 2, 3; from 5: 3 (0 is a U-turn)
    assert pr.candidate_paths(0) == [(0, 1, 2), (0, 1, 3), (0, 5, 3)]
    # agent 1 flies 2 -> 4: going back to 2 is a U-turn; from 3 (came from 4): 1, 5
    assert pr.candidate_paths(1) == [(4, 3, 1), (4, 3, 5)]
    # agent 2 committed 1 -> 3: from 3 not back to 1 -> 4, 5; then 4 -> 2, 5 -> 0
    assert pr.candidate_paths(2) == [(3, 4, 2), (3, 5, 0)]


def test_uturn_only_at_dead_end():
    g = Graph(
        np.array([[0.5, 0.5], [2.0, 0.5], [3.5, 0.5]]),
        np.array([[0, 1], [1, 2]]),
        np.ones(3, bool),
        "line",
    )
    pr = replace(make_problem(0), graph=g, horizon=3, agents=(AgentState((0.5, 0.5), (0,), None),))
    # 0 -> 1 -> 2 is forced; 2 is a dead end so the U-turn back to 1 is the only way on
    assert pr.candidate_paths(0) == [(0, 1, 2, 1)]
    pr2 = replace(pr, horizon=2, agents=(AgentState((0.5, 0.5), (1,), 0),))
    assert pr2.candidate_paths(0) == [(1, 2, 1)]


def test_no_uturns_on_tiny_graph_horizon_3():
    pr = make_problem(0, n_agents=3, horizon=3)
    for a in range(3):
        paths = pr.candidate_paths(a)
        assert len(paths) == len(set(paths)) > 0
        for p in paths:
            assert len(p) == 4
            for u, v in zip(p[:-1], p[1:], strict=True):
                assert pr.graph.has_edge(u, v)
            for i in range(2, len(p)):
                assert p[i] != p[i - 2]  # every vertex of this graph has degree >= 2
        prev = (
            pr.agents[a].committed[-2] if len(pr.agents[a].committed) > 1 else pr.agents[a].previous
        )
        assert all(p[1] != prev for p in paths)


def test_route_epochs_and_uav_by_hand():
    pr = make_problem(0, n_agents=3)  # step = 0.05 km/s * 15 s = 0.75 km
    assert pr.step_km == pytest.approx(0.75)
    r = pr.route_for(0, (0, 1, 2))  # 3 km along y = 0.5
    assert r.epochs.tolist() == [0, 1, 2, 3]
    np.testing.assert_allclose(r.uav, [[0.5, 0.5], [1.25, 0.5], [2.0, 0.5], [2.75, 0.5]])
    assert r.length_km == pytest.approx(3.0)
    r = pr.route_for(0, (0, 5, 3))  # 3 km north, then 2.1213 km along (+1, -1)/sqrt(2)
    assert r.epochs.tolist() == list(range(7))
    np.testing.assert_allclose(
        r.uav[4:],
        [[0.5, 3.5], [0.5 + 0.75 * S2, 3.5 - 0.75 * S2], [0.5 + 1.5 * S2, 3.5 - 1.5 * S2]],
    )
    assert pr.flight_time(0, (0, 5, 3)) == pytest.approx((3.0 + 1.5 * math.sqrt(2)) / 0.05)
    # agent 2: committed polyline (1.25,.5) -> v1 -> v3 is 2.25 km: root epochs 0, 1, 2
    nodes = pr.nodes(2)
    assert nodes[0].epochs == (0, 1, 2) and nodes[0].parent == -1
    assert nodes[0].end_km == pytest.approx(2.25)
    r = pr.route_for(2, (3, 4, 2))
    # edge 3 -> 4 covers [2.25, 4.371): epochs 3, 4, 5; edge 4 -> 2 [4.371, 7.371): 6..9
    assert [nodes[n].epochs for n in r.nodes] == [(0, 1, 2), (3, 4, 5), (6, 7, 8, 9)]
    np.testing.assert_allclose(r.uav[2], [2.0, 1.25])
    np.testing.assert_allclose(r.uav[3], [2.0, 2.0])  # epoch on the vertex: outgoing edge


def test_half_open_edges_and_shared_prefixes():
    pr = make_problem(0, n_agents=1)
    nodes = pr.nodes(0)
    # agent 0 has no committed segment: the root node holds no epoch
    assert nodes[0].epochs == ()
    by_prefix = {n.prefix: n for n in nodes}
    assert set(by_prefix) == {(), (1,), (5,), (1, 2), (1, 3), (5, 3)}
    # epoch 2 lies exactly on v1 (1.5 km): it belongs to the edge leaving v1, not the one ending
    assert by_prefix[(1,)].epochs == (0, 1)
    assert by_prefix[(1, 2)].epochs == (2, 3) == by_prefix[(1, 3)].epochs
    assert by_prefix[(5,)].epochs == (0, 1, 2, 3)
    assert by_prefix[(5, 3)].epochs == (4, 5, 6)
    r12, r13 = pr.route_for(0, (0, 1, 2)), pr.route_for(0, (0, 1, 3))
    assert r12.nodes[:2] == r13.nodes[:2] and r12.nodes[2] != r13.nodes[2]


@pytest.mark.parametrize("seed", range(6))
def test_routes_match_independent_geometry(seed):
    rng = np.random.default_rng(seed)
    speed = float(rng.uniform(0.02, 0.09))
    pr = make_problem(
        seed,
        n_agents=3,
        horizon=int(rng.integers(1, 4)),
        speed=speed,
        scale=float(rng.uniform(0.8, 1.3)),
    )
    for a in range(3):
        assert [r.path for r in pr.routes(a)] == pr.candidate_paths(a)
        for r in pr.routes(a):
            ep, uav, length = ref_route(pr, a, r.path)
            assert r.epochs.tolist() == ep
            np.testing.assert_allclose(r.uav, np.array(uav).reshape(-1, 2), atol=1e-9)
            assert r.length_km == pytest.approx(length)
            assert pr.flight_time(a, r.path) == pytest.approx(length / speed)
            # node epochs partition the route's epochs, in order, along the chain of prefixes
            nodes = pr.nodes(a)
            chained = [e for n in r.nodes for e in nodes[n].epochs]
            assert chained == ep
            for j, n in enumerate(r.nodes):
                assert nodes[n].prefix == r.path[1 : j + 1]
                if j:
                    assert nodes[n].parent == r.nodes[j - 1]
                step = pr.step_km
                assert all(
                    nodes[n].start_km - 1e-9 <= e * step < nodes[n].end_km + 1e-9
                    for e in nodes[n].epochs
                )


def test_validation_errors():
    pr = make_problem(0)
    with pytest.raises(ValueError, match="objective"):
        replace(pr, objective="max")
    with pytest.raises(ValueError, match="part_pos"):
        replace(pr, part_pos=np.zeros((3, len(pr.part_w) + 1, 2)))
    with pytest.raises(ValueError, match="committed"):
        replace(pr, agents=(AgentState((0.5, 0.5), (9,), None),))
    with pytest.raises(ValueError, match="committed"):
        replace(pr, agents=(AgentState((0.5, 0.5), (), None),))


def _roundtrip(pr: HorizonProblem) -> HorizonProblem:
    return HorizonProblem.from_dict(json.loads(json.dumps(pr.to_dict())))


@pytest.mark.parametrize("seed", range(3))
def test_json_round_trip_preserves_everything(seed, tmp_path):
    pr = make_problem(
        seed, n_agents=3, n_fixed=3, slew=2.5, falloff=0.3, last_aim=True, objective="rate"
    )
    pr = replace(pr, t0=123.0)
    path = tmp_path / "p.json"
    pr.save(path)
    for q in (_roundtrip(pr), HorizonProblem.load(path)):
        assert q.grid == pr.grid and q.sensor == pr.sensor
        assert (q.speed, q.horizon, q.objective, q.t0, q.meta) == (
            pr.speed,
            pr.horizon,
            pr.objective,
            pr.t0,
            pr.meta,
        )
        assert q.agents == pr.agents
        np.testing.assert_array_equal(q.graph.positions, pr.graph.positions)
        np.testing.assert_array_equal(q.graph.edges, pr.graph.edges)
        np.testing.assert_array_equal(q.graph.active, pr.graph.active)
        assert q.graph.kind == pr.graph.kind
        np.testing.assert_array_equal(q.cell_w, pr.cell_w)
        np.testing.assert_array_equal(q.part_w, pr.part_w)
        np.testing.assert_array_equal(q.part_track, pr.part_track)
        np.testing.assert_allclose(q.part_pos, pr.part_pos, atol=1e-9)
        np.testing.assert_array_equal(q.fixed_epoch, pr.fixed_epoch)
        np.testing.assert_array_equal(q.fixed_aim, pr.fixed_aim)
        np.testing.assert_array_equal(q.fixed_pd, pr.fixed_pd)
        for a in range(3):
            for n1, n2 in zip(q.nodes(a), pr.nodes(a), strict=True):
                assert (n1.parent, n1.prefix, n1.epochs) == (n2.parent, n2.prefix, n2.epochs)
                assert (n1.start_km, n1.end_km) == (n2.start_km, n2.end_km)
            for r1, r2 in zip(q.routes(a), pr.routes(a), strict=True):
                assert (r1.path, r1.nodes) == (r2.path, r2.nodes)
                np.testing.assert_array_equal(r1.epochs, r2.epochs)
                np.testing.assert_allclose(r1.uav, r2.uav, atol=1e-12)
                assert r1.length_km == r2.length_km
    # the derived section is what a JSON reader can check against
    d = pr.to_dict()
    for a in range(3):
        for path_, ep in zip(
            d["derived"]["candidate_paths"][a], d["derived"]["route_epochs"][a], strict=True
        ):
            assert ep == ref_route(pr, a, tuple(path_))[0]


def test_json_round_trip_preserves_plan_value():
    rng = np.random.default_rng(5)
    pr = make_problem(5, n_agents=3, n_fixed=4, falloff=0.2, objective="rate")
    q = _roundtrip(pr)
    for _ in range(5):
        plan = random_plan(pr, rng)
        plan2 = Plan.from_dict(json.loads(json.dumps(plan.to_dict())))
        assert plan2 == plan
        assert check_plan(q, plan2) == []
        e1, e2 = evaluate(pr, plan), evaluate(q, plan2)
        assert e2.objective == pytest.approx(e1.objective, rel=1e-9, abs=1e-12)
        assert e2.agent_reward == pytest.approx(e1.agent_reward, rel=1e-9, abs=1e-12)


def test_from_dict_rejects_other_documents():
    d = make_problem(0).to_dict()
    with pytest.raises(ValueError, match="format"):
        HorizonProblem.from_dict({**d, "format": "x"})
    with pytest.raises(ValueError, match="version"):
        HorizonProblem.from_dict({**d, "version": 99})


@pytest.mark.parametrize("n_fixed", [0, 3])
def test_weights_are_the_prior_times_the_fixed_looks_misses(n_fixed):
    # eq 15: w_i prod over fixed looks covering i of (1 - P_D); without fixed looks the prior
    # itself (a new array), with them the product of each covering look's miss, by hand
    pr = make_problem(4, n_particles=6, n_fixed=n_fixed)
    assert len(pr.fixed_epoch) == n_fixed
    prior = np.concatenate([pr.cell_w, pr.part_w])
    miss = np.ones(len(prior))
    centres = pr.grid.centres()
    for k, q, p in zip(pr.fixed_epoch, pr.fixed_aim, pr.fixed_pd, strict=True):
        pts = np.concatenate([centres, pr.part_pos[k]])
        miss[np.hypot(*(pts - q).T) <= pr.sensor.r_fov + 1e-9] *= 1.0 - p
    np.testing.assert_allclose(pr.weights, prior * miss, rtol=1e-12, atol=0)
    if n_fixed == 0:
        np.testing.assert_array_equal(pr.weights, prior)
        assert not np.shares_memory(pr.weights, pr.cell_w)
    else:
        assert (miss < 1).any()
