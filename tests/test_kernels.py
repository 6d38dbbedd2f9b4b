"""The compiled scheduler loops against the numpy ones: the same doubles, the same schedules."""

from __future__ import annotations

import numpy as np
import pytest

from searchopt.looks import build_looks
from searchopt.planners import kernels
from searchopt.planners.schedule import greedy_slots, improve

from .helpers import make_problem

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")
jit = kernels.compiled() if kernels.AVAILABLE else None


def test_sums_are_reduceat_sums():
    rng = np.random.default_rng(0)
    for n in [*range(1, 300), 513, 1000, 4097]:
        x = rng.random(n) * 10.0 ** rng.uniform(-12, 3, n)  # spread exponents: order shows
        el = rng.permutation(n + 5)[:n]  # gathered through an index, as u[cov_el]
        u = np.zeros(n + 5)
        u[el] = x
        ptr, pd = np.array([0, n]), np.array([0.7])
        want = float(pd[0] * np.add.reduceat(x, [0])[0])
        assert jit._gain(u, ptr, el, pd, 0) == want  # exactly, not approximately
    # the plain sum in another order differs on such data: the test can tell orders apart
    x = rng.random(50) * 10.0 ** rng.uniform(-12, 3, 50)
    assert any(
        float(np.add.reduceat(np.roll(x, k), [0])[0]) != np.add.reduceat(x, [0])[0]
        for k in range(1, 50)
    )


def _tables():
    for seed in range(8):
        pr = make_problem(
            seed,
            n_agents=3,
            n_particles=40 + 60 * (seed % 3),
            scale=2.0,
            falloff=0.4 * (seed % 2),
            p_detect=1.0 if seed == 5 else 0.8,
            horizon=2 + seed % 2,
        )
        yield build_looks(pr)


def test_greedy_and_improve_match_numpy():
    rng = np.random.default_rng(1)
    checked = 0
    for lt in _tables():
        pr = lt.problem
        for a in range(pr.n_agents):
            for r in range(len(pr.routes(a))):
                slots = lt.route_slots(a, r)
                lo, hi = lt.slot_ptr[slots], lt.slot_ptr[slots + 1]
                arrays = (lo, hi, lt.cov_ptr, lt.cov_el, lt.cand_pd, lt.cand_miss)
                u = pr.weights * rng.uniform(0.2, 1.0, len(pr.weights))
                want = greedy_slots(lt, slots, u.copy(), None, -1)[0]
                got = jit.greedy(*arrays, u)
                np.testing.assert_array_equal(got, want)
                # improve from the greedy start and from a random start
                rand = np.array(
                    [
                        rng.integers(b, e) if e > b and rng.random() < 0.7 else -1
                        for b, e in zip(lo, hi, strict=True)
                    ],
                    np.int64,
                )
                for start in (want, rand):
                    ref = improve(lt, a, slots, start, u)
                    np.testing.assert_array_equal(jit.improve(*arrays, start, u, 4), ref)
                    checked += int((ref >= 0).sum())
                v1, v2 = u.copy(), u.copy()
                for c in want[want >= 0]:
                    lt.apply(v1, int(c))
                jit.apply_all(v2, want, lt.cov_ptr, lt.cov_el, lt.cand_miss)
                np.testing.assert_array_equal(v1, v2)
    assert checked > 100  # many tasks were compared, not empty schedules


def test_long_coverage_uses_the_halving_sums():
    # 1500 particles in a 4 x 4 km region: tasks cover more than 128 elements
    pr = make_problem(3, n_agents=1, n_particles=1500, scale=1.0)
    lt = build_looks(pr)
    assert (np.diff(lt.cov_ptr) > 128).any()
    u = pr.weights.copy()
    for c in range(lt.n_cands):
        assert jit._gain(u, lt.cov_ptr, lt.cov_el, lt.cand_pd, c) == lt.gains(u, c, c + 1)[0]
