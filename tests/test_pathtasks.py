"""The compiled task builder of one path against build_looks: the same table, field by field."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from searchopt.config import load_scenario
from searchopt.looks import build_looks
from searchopt.planners import kernels
from searchopt.planners.pathtasks import path_table
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot

from .helpers import make_problem

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")

FIELDS = ("slot_agent", "slot_node", "slot_epoch", "slot_uav", "slot_ptr", "cand_aim", "cand_pd")
FIELDS += ("cov_ptr", "cov_el", "w")


def _assert_same(want, got):
    for f in FIELDS:
        x, y = getattr(want, f), getattr(got, f)
        assert x.dtype == y.dtype, f
        np.testing.assert_array_equal(y, x, err_msg=f)  # exactly: the same doubles
    for p, q in zip(want.node_slots, got.node_slots, strict=True):
        assert len(p) == len(q)
        for u, v in zip(p, q, strict=True):
            np.testing.assert_array_equal(v, u)


def _problems():
    for seed in range(12):
        pr = make_problem(
            seed,
            n_agents=3,
            n_particles=20 + 15 * (seed % 4),
            scale=1.0 + 0.5 * (seed % 3),
            falloff=0.3 * (seed % 2),
            horizon=2 + seed % 2,
            n_weighted_cells=None if seed % 3 else 3,
        )
        if seed % 4 == 3:  # fast movers: the per-epoch particle index of looks.py
            rng = np.random.default_rng(seed)
            pr = replace(pr, part_pos=rng.random(pr.part_pos.shape) * [pr.grid.width, 4.0])
        if seed == 5:  # dead particles are no candidates' coverage
            pr = replace(pr, part_w=np.where(np.arange(len(pr.part_w)) % 3 == 0, 0.0, pr.part_w))
        yield pr


@pytest.mark.parametrize("pr", list(_problems()), ids=lambda p: f"{len(p.part_w)}p")
def test_path_table_is_build_looks_of_the_path(pr):
    n = 0
    for a in range(pr.n_agents):
        for r in range(len(pr.routes(a))):
            want = build_looks(pr, {a: pr.routes(a)[r].nodes})
            got = path_table(pr, a, r)
            _assert_same(want, got)
            n += got.n_cands
    assert n > 0


def test_path_table_on_paper_snapshots():
    sim = Simulator(load_scenario(scenario_path("paper")), planner="coupled", agents=4, seed=1)
    for k in range(25):
        if k % 8 == 0:
            pr = snapshot(sim.world, fixed=False)
            for a in range(pr.n_agents):
                for r in range(len(pr.routes(a))):
                    _assert_same(build_looks(pr, {a: pr.routes(a)[r].nodes}), path_table(pr, a, r))
        sim.step()


def test_path_table_by_hand():
    # one particle 0.5 km east of the UAV at the route's first epoch: the aims are the cell
    # centres in the FOR within r_fov = 0.75 of it, and the cloud centre (the particle itself)
    pr = make_problem(0, n_agents=1, n_particles=1, scale=2.0, n_weighted_cells=0)
    uav = np.asarray(pr.routes(0)[0].uav[0], float)
    x0 = uav + [0.5, 0.0]
    pr = replace(pr, part_pos=np.broadcast_to(x0, pr.part_pos.shape).copy(), part_w=np.ones(1))
    lt = path_table(pr, 0, 0)
    g = pr.grid
    cx, cy = (np.arange(g.n) % g.nx + 0.5) * g.dx, (np.arange(g.n) // g.nx + 0.5) * g.dy
    s0 = lt.route_slots(0, 0)[0]
    lo, hi = lt.slot_ptr[s0], lt.slot_ptr[s0 + 1]
    near = np.hypot(cx - x0[0], cy - x0[1]) <= 0.75 + 1e-9
    in_for = np.hypot(cx - uav[0], cy - uav[1]) <= 3.0 + 1e-9
    expect = {(float(cx[i]), float(cy[i])) for i in np.flatnonzero(near & in_for)}
    aims = [tuple(map(float, q)) for q in lt.cand_aim[lo:hi]]
    assert aims[-1] == tuple(map(float, x0))  # the cloud centre comes after the cells
    assert set(aims[:-1]) == expect and len(expect) > 0
    for c in range(lo, hi):
        assert lt.covered(c)[-1] == g.n  # the particle, after the (weightless) cells
