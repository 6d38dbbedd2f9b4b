"""The compiled FOR(P) rewards against gbmps.for_scores (numpy): the same doubles."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from searchopt.config import load_scenario
from searchopt.planners import kernels
from searchopt.planners.forpath import for_rewards
from searchopt.planners.gbmps import for_scores
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot

from .helpers import make_problem

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")


def _check(pr, rng):
    for a in range(pr.n_agents):
        for own in (False, True):
            u = pr.weights * rng.uniform(0.1, 1.0, len(pr.weights))
            want = for_scores(pr, a, u, own)
            np.testing.assert_array_equal(for_rewards(pr, a, u, own), want)  # exactly


@pytest.mark.parametrize("seed", range(10))
def test_for_rewards_are_for_scores(seed):
    pr = make_problem(
        seed,
        n_agents=3,
        n_particles=15 + 10 * (seed % 4),
        scale=1.0 + 0.5 * (seed % 3),
        horizon=2 + seed % 2,
        n_weighted_cells=None if seed % 3 else 2,
    )
    if seed % 4 == 3:  # particles anywhere
        rng = np.random.default_rng(seed)
        pr = replace(pr, part_pos=rng.random(pr.part_pos.shape) * [pr.grid.width, 4.0])
    if seed == 6:  # no live particle: cells only
        pr = replace(pr, part_w=np.zeros_like(pr.part_w))
    _check(pr, np.random.default_rng(seed))


def test_for_rewards_on_paper_snapshots():
    sim = Simulator(load_scenario(scenario_path("paper")), planner="coupled", agents=4, seed=2)
    rng = np.random.default_rng(0)
    for k in range(25):
        if k % 8 == 0:
            _check(snapshot(sim.world, fixed=False), rng)
        sim.step()


def test_for_rewards_by_hand():
    # one particle of weight 1, no cell weight: the route's reward is P_D when the particle is
    # within r_for = 3 km of its flown curve at epoch 0, else 0
    pr = make_problem(0, n_agents=1, n_particles=1, scale=2.0, n_weighted_cells=0)
    pos = np.broadcast_to([4.0, 4.5], pr.part_pos.shape).copy()
    pr = replace(pr, part_pos=pos, part_w=np.ones(1))
    got = for_rewards(pr, 0, pr.weights.copy())
    xy = pr.graph.positions
    for r, route in enumerate(pr.routes(0)):
        pts = [np.asarray(pr.agents[0].position, float)] + [xy[v] for v in route.path]
        d = min(
            _seg_dist(np.array([4.0, 4.5]), p, q) for p, q in zip(pts[:-1], pts[1:], strict=True)
        )
        assert got[r] == (pr.sensor.p_detect if d <= 3.0 + 1e-9 else 0.0)
    assert set(got.tolist()) == {0.0, pr.sensor.p_detect}  # one route out of reach, one in


def _seg_dist(x, p, q):
    v = q - p
    t = 0.0 if not v.any() else min(max(float((x - p) @ v / (v @ v)), 0.0), 1.0)
    return float(np.hypot(*(x - p - t * v)))


@pytest.mark.parametrize("meet", [False, True])
def test_route_rewards_read_both_spans(meet):
    # random segments of ascending cells and particles; with ``meet`` the "particle" ids run
    # below the cells' (the one-span case): each route's reward is p * u[mark].sum() by hand
    rng = np.random.default_rng(int(meet))
    n_cells, n_el, p = 40, 100, 0.7
    cells = [np.unique(rng.integers(0, n_cells, rng.integers(0, 6))) for _ in range(8)]
    lo = 0 if meet else n_cells
    parts = [np.unique(rng.integers(lo, n_el, rng.integers(0, 9))) for _ in range(8)]
    routes = [rng.choice(8, rng.integers(1, 4), replace=False) for _ in range(12)]

    def csr(rows):
        return np.cumsum([0] + [len(x) for x in rows]), np.concatenate(rows).astype(np.int64)

    u = rng.random(n_el)
    got = kernels.compiled().route_rewards(*csr(routes), *csr(cells), *csr(parts), u, p)
    for r, segs in enumerate(routes):
        mark = np.zeros(n_el, bool)
        for s in segs:
            mark[cells[s]] = mark[parts[s]] = True
        assert got[r] == p * float(u[mark].sum())  # the same doubles
    assert (got > 0).sum() > 6


@pytest.mark.parametrize("seed", range(6))
def test_segment_cells_compiled_are_numpys(seed, monkeypatch):
    # the cells inside FOR(P) of new segments: the compiled pass and the numpy join give the
    # same arrays, on random problems and on paper snapshots (segments from the UAV included,
    # long ones cut in several pieces, ones leaving the region)
    from searchopt import forsets, jit

    rng = np.random.default_rng(seed)
    if seed < 3:
        pr = make_problem(seed, n_agents=3, n_particles=20, scale=1.0 + 0.5 * seed, horizon=3)
    else:
        sim = Simulator(load_scenario(scenario_path("paper")), "coupled", 4, seed)
        for _ in range(1 + 5 * seed):
            sim.step()
        pr = snapshot(sim.world)
    keys = forsets.flown_segments(pr)[0]
    w, h = pr.grid.width, pr.grid.height
    extra = rng.uniform([-0.2 * w, -0.2 * h] * 2, [1.2 * w, 1.2 * h] * 2, (30, 4))
    keys = keys + [tuple(x) for x in extra.tolist()] + [keys[0]]
    out = []
    for on in (True, False):
        monkeypatch.setattr(jit, "started", lambda on=on: on)
        forsets._SEG_CELLS.clear()
        out.append(forsets._segment_cells(pr, keys))
    assert sum(len(c) for c in out[1]) > 50
    for a, b in zip(*out, strict=True):
        assert a.dtype == b.dtype and a.tobytes() == b.tobytes()


@pytest.mark.parametrize("seed", range(8))
def test_compiled_flown_segments_are_flown_segments(seed):
    # the segments (end points, order of first flight) and the nodes' CSR of them, against
    # forsets.flown_segments: random problems, paper snapshots from t = 0 (every UAV at its
    # base vertex: zero-length segments, shared by the agents), agents on one spot
    from searchopt import forsets
    from searchopt.planners import forpath

    if seed < 3:
        prs = [make_problem(seed, n_agents=3, n_particles=10, scale=1.0 + 0.5 * seed, horizon=3)]
    else:
        sim = Simulator(load_scenario(scenario_path("paper")), "coupled", 4, seed)
        prs = [snapshot(sim.world)]
        for _ in range(3 * seed):
            sim.step()
        prs.append(snapshot(sim.world))
        twin = prs[-1].agents[:1] * 2 + prs[-1].agents[1:]  # two UAVs at one position
        prs.append(replace(prs[-1], agents=twin, trees=()))
    for pr in prs:
        keys, occ, first = forsets.flown_segments(pr)
        got_keys, (ptr, seg, got_first) = forpath._flown(pr)
        assert got_keys == keys and got_first == first
        assert all(type(x) is float for k in got_keys for x in k)
        want_ptr = np.searchsorted([o[0] for o in occ], np.arange(first[-1] + 1))
        assert ptr.tolist() == want_ptr.tolist()
        assert seg.tolist() == [o[1] for o in occ]
