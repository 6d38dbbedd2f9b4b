"""Cloud centres (the particle clouds' weighted centres of mass per epoch), exactly.

``HorizonProblem.cloud_centres`` reads a track stored as one run of particles as a view and
any other track through a copy, and the decoupled planner's ``pathtasks.cloud_centres`` sums
runs compiled; all must give the doubles of the plain sum over the track's particles in
particle order, divided by numpy's sum of the weights (every candidate aim, and so every plan
and mission number, rests on them).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from searchopt.config import load_scenario
from searchopt.planners import kernels
from searchopt.planners.pathtasks import centres_and_boxes, cloud_centres
from searchopt.resources import scenario_path
from searchopt.simulation import Simulator
from searchopt.world import snapshot

from .helpers import make_problem


def ref_cloud_centres(pr):
    """Python's left-to-right sum of x w over each track's particles, over numpy's sum of w."""
    tracks = np.unique(pr.part_track)
    out = np.zeros((pr.n_epochs, len(tracks), 2))
    for j, t in enumerate(tracks):
        at = np.flatnonzero(pr.part_track == t)
        wt = pr.part_w[at]
        if wt.sum() <= 0:
            continue
        for e in range(pr.n_epochs):
            for k in range(2):
                acc = 0.0
                for p in at:
                    acc = acc + float(pr.part_pos[e, p, k]) * float(pr.part_w[p])
                out[e, j, k] = acc / wt.sum()
    return out


def _problems():
    for seed in range(8):
        pr = make_problem(seed, n_particles=5 + 40 * seed)
        n = len(pr.part_w)
        rng = np.random.default_rng(seed)
        # interleaved tracks (the helper's), runs, and runs in a shuffled order
        yield pr
        runs = np.sort(rng.integers(0, 3, n))
        yield replace(pr, part_track=runs)
        yield replace(pr, part_track=runs[rng.permutation(n)])
        # spread weights over many orders of magnitude: the summation order shows
        w = pr.part_w * 10.0 ** rng.uniform(-8, 8, n)
        yield replace(pr, part_w=w, part_track=runs)


@pytest.mark.parametrize("pr", list(_problems()))
def test_cloud_centres_are_the_plain_sums(pr):
    want = ref_cloud_centres(pr)
    if kernels.AVAILABLE:  # first, while the property is not computed yet
        np.testing.assert_array_equal(cloud_centres(pr), want)
    got = pr.cloud_centres
    assert got.shape == want.shape
    np.testing.assert_array_equal(got, want)


def test_cloud_centres_of_a_track_without_weight_are_zero():
    pr = make_problem(1, n_particles=10)
    pr = replace(pr, part_track=np.repeat([0, 1], 5), part_w=np.r_[np.zeros(5), np.ones(5)])
    cc = pr.cloud_centres
    assert (cc[:, 0] == 0).all()
    np.testing.assert_array_equal(cc, ref_cloud_centres(pr))
    assert cc[0, 1, 0] == pytest.approx(pr.part_pos[0, 5:, 0].mean(), rel=1e-12)


def test_cloud_centres_on_paper_snapshots():
    sim = Simulator(load_scenario(scenario_path("paper")), planner="coupled", agents=4, seed=2)
    n = 0
    for k in range(13):
        if k % 6 == 0:
            pr = snapshot(sim.world, fixed=False)
            # one epoch of the reference (it is slow in Python): all tracks, both coordinates
            sub = replace(pr, part_pos=pr.part_pos[:2])
            np.testing.assert_array_equal(pr.cloud_centres[:2], ref_cloud_centres(sub))
            if kernels.AVAILABLE:
                np.testing.assert_array_equal(cloud_centres(sub), ref_cloud_centres(sub))
            n += pr.cloud_centres.shape[1]
        sim.step()
    assert n > 0


@pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")
@pytest.mark.parametrize("pr", list(_problems())[:12])
def test_particle_boxes_are_the_least_and_greatest_positions(pr):
    # by hand: each particle's coordinates over the epochs, one by one
    want = np.empty((2, len(pr.part_w), 2))
    for p in range(len(pr.part_w)):
        for k in range(2):
            xs = [float(pr.part_pos[e, p, k]) for e in range(pr.n_epochs)]
            want[0, p, k], want[1, p, k] = min(xs), max(xs)
    for q in (pr, replace(pr, part_track=pr.part_track.copy())):  # compiled, then property
        if q is not pr:
            _ = q.cloud_centres  # computed: the boxes come from numpy's min and max
        cc, box = centres_and_boxes(q)
        np.testing.assert_array_equal(box, want)
        np.testing.assert_array_equal(cc, ref_cloud_centres(q))


@pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")
@pytest.mark.parametrize("seed", range(4))
def test_cloud_centres_of_long_runs(seed):
    # runs longer than numpy's pairwise blocks (128, halved above): the weight totals as
    # numpy's sum, the weights spread over many orders of magnitude so that the order shows
    pr = make_problem(seed, n_particles=1400 + 300 * seed)
    n = len(pr.part_w)
    rng = np.random.default_rng(seed)
    runs = np.sort(rng.integers(0, 1 + seed, n))
    w = pr.part_w * 10.0 ** rng.uniform(-8, 8, n)
    q = replace(pr, part_w=w, part_track=runs, part_pos=pr.part_pos[:2])
    np.testing.assert_array_equal(cloud_centres(q), ref_cloud_centres(q))
