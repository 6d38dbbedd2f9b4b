"""Belief (2.1-2.3, eqs 1-10): grid, motion, no-detection / detection updates, CDP."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from searchopt.belief import Belief, GridSpec, Motion
from searchopt.config import Scenario
from searchopt.world import sensor_model

CELL = 1.5 / math.sqrt(2.0)
W, H = 6.0, 4.0


def ref_centres(g: GridSpec):
    nx = max(1, math.floor(g.width / g.cell + 1e-9))
    ny = max(1, math.floor(g.height / g.cell + 1e-9))
    dx, dy = g.width / nx, g.height / ny
    return [((ix + 0.5) * dx, (iy + 0.5) * dy) for iy in range(ny) for ix in range(nx)]


def make_belief(
    seed: int,
    kind: str = "random_walk",
    noise: float = 0.01,
    n_p: int = 30,
    speed: float = 0.0,
    grid_mass: float = 0.4,
) -> Belief:
    rng = np.random.default_rng(seed)
    g = GridSpec(W, H, CELL)
    w_grid = np.full(g.n, grid_mass / g.n)
    pos = rng.random((n_p, 2)) * [W, H]
    ang = rng.random(n_p) * 2 * np.pi
    vel = speed * np.column_stack([np.cos(ang), np.sin(ang)])
    w_part = np.full(n_p, (1 - grid_mass) / n_p)
    return Belief(g, w_grid, pos, vel, w_part, np.arange(n_p) % 2, Motion(kind, noise, W, H))


# ---- grid -------------------------------------------------------------------------------------
def test_grid_geometry():
    g = GridSpec(4.0, 4.0, CELL)
    assert (g.nx, g.ny, g.n) == (3, 3, 9)  # floor(4 / 1.0607) = 3 stretched cells of 4/3 km
    np.testing.assert_allclose(g.centres(), ref_centres(g))
    assert GridSpec(75.0, 75.0, CELL).n == 70 * 70  # the paper's 70 x 70 grid (2.4)


@settings(max_examples=60, deadline=None)
@given(st.floats(0, W), st.floats(0, H), st.floats(0.1, 3.5))
def test_cells_within_matches_brute_force(x, y, r):
    g = GridSpec(W, H, CELL)
    pi, ci = g.cells_within(np.array([[x, y]]), r)
    want = {i for i, c in enumerate(ref_centres(g)) if math.dist(c, (x, y)) <= r}
    got = set(ci.tolist())
    assert len(got) == len(ci)  # no duplicates
    # exact up to centres lying on the circle
    assert (
        {i for i in want if math.dist(ref_centres(g)[i], (x, y)) < r - 1e-9}
        <= got
        <= {i for i, c in enumerate(ref_centres(g)) if math.dist(c, (x, y)) <= r + 1e-9}
    )
    assert np.all(pi == 0)


# ---- motion (eq 6) and containment (eq 2) -------------------------------------------------
def test_reflection_by_hand():
    m = Motion("ncv", 0.0, 4.0, 4.0)
    pos = np.array([[0.1, 2.0], [3.9, 3.95]])
    vel = np.array([[-0.02, 0.0], [0.0, 0.01]])
    m.step(pos, vel, 10.0, np.random.default_rng(0))
    # x = 0.1 - 0.2 = -0.1 -> mirrored to 0.1, vx flips; y = 3.95 + 0.1 = 4.05 -> 3.95, vy flips
    np.testing.assert_allclose(pos, [[0.1, 2.0], [3.9, 3.95]])
    np.testing.assert_allclose(vel, [[0.02, 0.0], [0.0, -0.01]])
    pos2, vel2 = pos.copy(), vel.copy()
    Motion("static", 1.0, 4.0, 4.0).step(pos2, vel2, 100.0, np.random.default_rng(0))
    np.testing.assert_array_equal(pos2, pos)


@settings(max_examples=40, deadline=None)
@given(
    st.sampled_from(["static", "random_walk", "ncv"]),
    st.floats(0.0, 0.5),
    st.floats(0.0, 0.3),
    st.integers(0, 10_000),
    st.lists(st.floats(1.0, 200.0), min_size=1, max_size=6),
)
def test_particles_stay_in_region(kind, noise, speed, seed, dts):
    b = make_belief(seed, kind, noise, speed=speed)
    rng = np.random.default_rng(seed)
    for dt in dts:
        b.propagate(dt, rng)
        assert np.all((b.pos >= 0) & (b.pos <= [W, H]))
    pred = b.predict(np.array([0.0, 15.0, 30.0, 300.0]), rng)
    assert pred.shape == (4, len(b.pos), 2)
    assert np.all((pred >= 0) & (pred <= [W, H]))
    np.testing.assert_array_equal(pred[0], b.pos)  # offset 0 is "now"; b itself is untouched


def test_predict_is_one_fixed_draw():
    b = make_belief(1, "random_walk", 0.05)
    p1 = b.predict(np.arange(5) * 15.0, np.random.default_rng(7))
    p2 = b.predict(np.arange(5) * 15.0, np.random.default_rng(7))
    np.testing.assert_array_equal(p1, p2)
    assert not np.allclose(p1[1], p1[4])


# ---- no-detection updates (eqs 7-10) and CDP --------------------------------------------------
looks = st.lists(
    st.tuples(st.floats(0, W), st.floats(0, H), st.floats(0.05, 1.0)), min_size=0, max_size=3
)


@settings(max_examples=50, deadline=None)
@given(
    st.sampled_from(["static", "random_walk", "ncv"]),
    st.integers(0, 10_000),
    st.lists(st.tuples(looks, st.floats(0.0, 60.0)), min_size=1, max_size=6),
)
def test_no_detection_updates(kind, seed, ops):
    b = make_belief(seed, kind, 0.02, speed=0.01)
    rng = np.random.default_rng(seed)
    r = 0.75
    cen = ref_centres(b.grid)
    # unnormalised weights tracked independently: multiply by (1 - P_D) inside each FOV
    ug, up = b.w_grid.copy(), b.w_part.copy()
    n0 = b.total
    cdp = [b.cdp]
    for lk, dt in ops:
        aims = np.array([[x, y] for x, y, _ in lk]).reshape(-1, 2)
        pds = np.array([p for _, _, p in lk])
        for x, y, p in lk:
            for i, c in enumerate(cen):
                if math.dist(c, (x, y)) <= r:
                    ug[i] *= 1 - p
            for j in range(len(up)):
                if math.dist(tuple(b.pos[j]), (x, y)) <= r:
                    up[j] *= 1 - p
        b.update_no_detection(aims, pds, r)
        tot = ug.sum() + up.sum()
        assert b.total == pytest.approx(n0, rel=1e-9)  # eq (1)
        np.testing.assert_allclose(b.w_grid, ug * n0 / tot, rtol=1e-8, atol=1e-15)  # (9)-(10)
        np.testing.assert_allclose(b.w_part, up * n0 / tot, rtol=1e-8, atol=1e-15)  # (7)-(8)
        assert b.cdp == pytest.approx(1 - tot / n0, abs=1e-9)  # unnormalised mass
        cdp.append(b.cdp)
        b.propagate(dt, rng)
        assert np.all((b.pos >= 0) & (b.pos <= [W, H]))
    assert all(0.0 <= c <= 1.0 for c in cdp)
    assert all(c2 >= c1 - 1e-12 for c1, c2 in zip(cdp[:-1], cdp[1:], strict=True))


def test_no_detection_by_hand():
    g = GridSpec(4.0, 4.0, CELL)  # 3 x 3 cells
    b = Belief(
        g,
        np.full(9, 0.5 / 9),
        np.array([[0.7, 0.7], [3.0, 3.0]]),
        np.zeros((2, 2)),
        np.array([0.25, 0.25]),
        np.array([0, 1]),
        Motion(),
    )
    b.update_no_detection(np.array([[2 / 3, 2 / 3]]), np.array([0.8]), 0.75)
    # removed mass: 0.8 * (0.5/9 + 0.25) = 0.24444; remaining 0.75556
    rem = 1 - 0.8 * (0.5 / 9 + 0.25)
    assert b.cdp == pytest.approx(1 - rem)
    assert b.w_part[0] == pytest.approx(0.25 * 0.2 / rem)
    assert b.w_grid[0] == pytest.approx(0.5 / 9 * 0.2 / rem)
    assert b.w_grid[1] == pytest.approx(0.5 / 9 / rem)


# ---- detection ---------------------------------------------------------------------------------
@settings(max_examples=30, deadline=None)
@given(
    st.integers(0, 10_000),
    st.floats(0, W),
    st.floats(0, H),
    st.one_of(st.just(0.0), st.floats(1e-6, 1.0)),
)
def test_update_detection(seed, x, y, grid_mass):
    b = make_belief(seed, "random_walk", 0.01, n_p=40, grid_mass=grid_mass)
    rng = np.random.default_rng(seed)
    r = 0.75
    aim = np.array([x, y])
    cen = ref_centres(b.grid)
    grid_in = sum(b.w_grid[i] for i, c in enumerate(cen) if math.dist(c, (x, y)) <= r)
    part_in = sum(b.w_part[j] for j in range(len(b.pos)) if math.dist(b.pos[j], aim) <= r)
    old_tracks = set(b.track.tolist())
    n_old_in = sum(
        1 for j in range(len(b.pos)) if math.dist(b.pos[j], aim) <= r and b.w_part[j] > 0
    )
    b.update_detection(aim, 0.8, r, rng, n_new=50)
    if grid_in + part_in == 0:  # nothing could have been seen: only check the flags
        assert b.detected and b.cdp == 1.0
        return
    assert b.total == pytest.approx(1.0)
    assert np.all(b.w_grid == 0)  # all mass now in tracks inside FOV
    assert np.all(np.hypot(*(b.pos - aim).T) <= r + 1e-9)
    assert np.all((b.pos >= 0) & (b.pos <= [W, H]))
    assert b.detected and b.cdp == 1.0
    new = sorted(set(b.track.tolist()) - old_tracks)
    if grid_in > 0:
        assert len(new) == 1 and new[0] > max(old_tracks)  # a new track from the grid mass
        m = b.track == new[0]
        assert m.sum() == 50
        assert b.w_part[m].sum() == pytest.approx(grid_in / (grid_in + part_in))
    else:
        assert new == []
    assert len(b.pos) == n_old_in + (50 if grid_in > 0 else 0)


def test_from_scenario_mass_and_containment():
    sc = Scenario.model_validate(
        {
            "region": {"width_km": 20.0, "height_km": 20.0},
            "prior": {
                "grid_mass": 0.3,
                "clusters": [
                    {"mean_km": [19.5, 19.5], "sigma_km": 3.0, "weight": 1.0, "particles": 200},
                    {"mean_km": [2.0, 5.0], "sigma_km": 1.0, "weight": 3.0, "particles": 100},
                ],
            },
            "uav": {"starts": [[1.0, 1.0]]},
        }
    )
    b = Belief.from_scenario(sc, np.random.default_rng(0))
    assert b.total == pytest.approx(1.0)
    assert b.w_grid.sum() == pytest.approx(0.3)
    assert b.w_part[b.track == 0].sum() == pytest.approx(0.7 * 0.25)
    assert b.w_part[b.track == 1].sum() == pytest.approx(0.7 * 0.75)
    assert np.all((b.pos >= 0) & (b.pos <= 20.0))
    assert b.cdp == 0.0
    pts, w = b.points()
    assert pts.shape == (b.grid.n + 300, 2) and w.sum() == pytest.approx(1.0)
    assert sensor_model(sc).r_fov == pytest.approx(0.75)


def _far_from_walls(kind: str, noise: float, speed: float, n: int = 20_000):
    rng = np.random.default_rng(11)
    pos = np.full((n, 2), 500.0)
    ang = rng.random(n) * 2 * np.pi
    vel = speed * np.column_stack([np.cos(ang), np.sin(ang)])
    return Motion(kind, noise, 1000.0, 1000.0), pos, vel, rng


def test_random_walk_spread_is_noise_sqrt_t():
    # eq (6) random walk: displacement per axis ~ N(0, noise^2 t); noise 0.01 km/sqrt(s)
    m, pos, vel, rng = _far_from_walls("random_walk", 0.01, 0.0)
    pred = m.paths(pos, vel, np.array([0.0, 100.0, 400.0]), rng)
    np.testing.assert_array_equal(pred[0], pos)
    for j, t in ((1, 100.0), (2, 400.0)):
        sd = (pred[j] - 500.0).std(axis=0)
        np.testing.assert_allclose(sd, 0.01 * math.sqrt(t), rtol=0.03)
    # increments are independent: Var(x(400) - x(100)) = noise^2 * 300
    np.testing.assert_allclose((pred[2] - pred[1]).std(axis=0), 0.01 * math.sqrt(300), rtol=0.03)
    p2, v2 = pos.copy(), vel.copy()
    for _ in range(4):
        m.step(p2, v2, 100.0, rng)
    np.testing.assert_allclose((p2 - 500.0).std(axis=0), 0.2, rtol=0.03)


def test_ncv_motion():
    m, pos, vel, rng = _far_from_walls("ncv", 0.0, 0.02, n=50)
    pred = m.paths(pos, vel, np.array([0.0, 15.0, 150.0]), rng)
    np.testing.assert_allclose(pred[2], pos + 150.0 * vel)  # no noise: straight lines
    m2, pos, vel, rng = _far_from_walls("ncv", 1e-4, 0.0)
    v = vel.copy()
    m2.step(pos, v, 400.0, rng)  # velocity noise ~ N(0, q^2 t)
    np.testing.assert_allclose(v.std(axis=0), 1e-4 * 20.0, rtol=0.03)
    # reflected NCV prediction by hand: x = 0.1 - 0.02 * 10 = -0.1 -> 0.1
    m3 = Motion("ncv", 0.0, 4.0, 4.0)
    pred = m3.paths(
        np.array([[0.1, 2.0]]),
        np.array([[-0.02, 0.0]]),
        np.array([10.0, 30.0]),
        np.random.default_rng(0),
    )
    np.testing.assert_allclose(pred[:, 0], [[0.1, 2.0], [0.5, 2.0]])


def _fold_everywhere(x, hi):
    """The textbook fold, applied to every coordinate (no inside shortcut)."""
    y = np.mod(x, 2 * hi)
    return np.minimum(np.where(y > hi, 2 * hi - y, y), hi)


@pytest.mark.parametrize("even", [False, True])
@pytest.mark.parametrize("start", ["inside", "walls", "top"])
def test_random_walk_paths_equal_the_plain_draw_cumsum_and_fold(start, even):
    # Motion.paths (epoch-by-epoch cumulation, fold skipped when all inside, evenly spaced
    # epochs scaled by a scalar) gives the floats of normal draws scaled, np.cumsum over
    # epochs, added to the start and folded everywhere
    w, h = 6.0, 4.0  # unequal sides: the all-inside test must use each axis's own side
    rng = np.random.default_rng(5)
    pos = rng.random((300, 2)) * [w, h]
    if start == "walls":
        pos[:4] = [[0.0, 1.0], [w, h], [1e-300, 2.0], [5.5, 3.999]]
    if start == "top":  # every coordinate in (0, w], some y beyond h: folded all the same
        pos[:, 0], pos[:, 1] = 1.0 + 4.0 * pos[:, 0] / w, h - 1e-3
    m = Motion("random_walk", {"inside": 1e-4, "top": 0.01, "walls": 0.3}[start], w, h)
    off = np.arange(7) * 15.0 if even else np.array([0.0, 15.0, 30.0, 60.0, 75.0])
    got = m.paths(pos, np.zeros_like(pos), off, np.random.default_rng(9))
    r = np.random.default_rng(9)
    dt = np.diff(np.concatenate([[0.0], off]))
    z = r.normal(0.0, 1.0, (len(off), *pos.shape)) * (m.noise * np.sqrt(dt))[:, None, None]
    want = _fold_everywhere(pos + np.cumsum(z, axis=0), np.array([w, h]))
    np.testing.assert_array_equal(got, want)
    assert (got[:, :, 0] <= w).all() and (got[:, :, 1] <= h).all() and (got >= 0).all()
    if start != "inside":
        assert (got[-1] != pos + np.cumsum(z, axis=0)[-1]).any()  # some were folded
    else:
        assert got.min() > 0 and got[..., 0].max() <= w  # the shortcut's case
