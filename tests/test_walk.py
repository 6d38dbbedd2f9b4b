"""The compiled random-walk prediction (searchopt._jit_walk) against belief.Motion.paths' numpy
code: the same positions bit for bit and the plan stream left in the same state."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from searchopt import jit
from searchopt.belief import Motion

pytestmark = pytest.mark.skipif(not jit.AVAILABLE, reason="numba is not installed")
if jit.AVAILABLE:
    jit.compiled_walk()  # imports numba: jit.started()

BIT_GENERATORS = (np.random.PCG64, np.random.PCG64DXSM, np.random.MT19937, np.random.Philox)


def _paths(
    monkeypatch: pytest.MonkeyPatch, compiled: bool, bg: type, offsets: np.ndarray, pos: np.ndarray
) -> tuple[np.ndarray, np.random.Generator]:
    monkeypatch.setattr(jit, "AVAILABLE", compiled)
    assert jit.started() == compiled
    rng = np.random.Generator(bg(11))
    out = Motion("random_walk", 0.9, 10.0, 8.0).paths(pos, np.zeros_like(pos), offsets, rng)
    return out, rng


@pytest.mark.parametrize("bg", BIT_GENERATORS)
@pytest.mark.parametrize("even", [True, False])
def test_compiled_walk_is_numpys_bit_for_bit(
    monkeypatch: pytest.MonkeyPatch, bg: type, even: bool
) -> None:
    g = np.random.default_rng(3)
    # particles on and near the borders too, so that the fold into R is exercised
    pos = np.concatenate([g.uniform(0, 10, (200, 1)), g.uniform(0, 8, (200, 1))], axis=1)
    pos[:20] = [0.0, 8.0]
    offsets = np.arange(13) * 15.0 if even else np.cumsum(g.uniform(0, 30, 9))
    a, ra = _paths(monkeypatch, True, bg, offsets, pos)
    b, rb = _paths(monkeypatch, False, bg, offsets, pos)
    assert a.shape == b.shape == (len(offsets), 200, 2)
    assert np.array_equal(a, b) and np.array_equal(np.signbit(a), np.signbit(b))
    assert ((a >= 0) & (a <= [10.0, 8.0])).all() and (a != pos).any()
    assert np.array_equal(ra.random(5), rb.random(5))  # the stream goes on the same
    assert _same(ra.bit_generator.state, rb.bit_generator.state)


def _same(a: object, b: object) -> bool:
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return bool(np.array_equal(a, b))  # type: ignore[arg-type]


def test_compiled_walk_by_hand() -> None:
    """Two epochs, one particle well inside R (so the fold leaves it): pos + sd_0 n_0, then
    that + sd_1 n_1, with the normals of the same seed drawn by numpy."""
    sd = np.array([0.5, 2.0])
    pos = np.array([[10.0, 20.0]])
    hi = np.array([100.0, 100.0])
    n = np.random.default_rng(7).standard_normal((2, 1, 2))
    got = jit.compiled_walk().walk(np.random.default_rng(7), sd, pos, hi)
    want = np.empty((2, 1, 2))
    want[0] = pos + 0.5 * n[0]
    want[1] = pos + (2.0 * n[1] + 0.5 * n[0])
    assert ((want > 0) & (want <= hi)).all()  # inside: no fold to account for
    assert np.array_equal(got, want)


def test_compiled_fold_is_fold_into() -> None:
    """The walk with sd = 0 folds the start positions: belief._fold's doubles, at 0, -0.0,
    the borders, their multiples and beyond, and at random far outside."""
    from searchopt.belief import _fold

    hi = np.array([10.0, 8.0])
    edge = [0.0, -0.0, 1e-300, -1e-300, 10.0, 8.0, 20.0, 16.0, -10.0, -8.0, 30.0, 24.0]
    vals = np.array(edge + list(np.random.default_rng(2).uniform(-100, 100, 4000)))
    pos = np.column_stack([vals, vals[::-1]])
    got = jit.compiled_walk().walk(np.random.default_rng(0), np.zeros(1), pos, hi)[0]
    want = _fold(pos, hi)
    assert got.tobytes() == want.tobytes()  # signs of zeros too
    assert ((got >= 0) & (got <= hi)).all() and (got == pos).any() and (got != pos).any()


@pytest.mark.parametrize(("planner", "compiled"), [("coupled", False), ("decoupled", True)])
def test_the_walk_is_compiled_only_where_a_compiled_planner_started_numba(
    planner: str, compiled: bool
) -> None:
    """A coupled mission (numpy planner) never imports numba for the walk alone; a decoupled
    one (compiled planner) draws through the compiled walk."""
    root = Path(__file__).resolve().parents[1]
    code = (
        "import sys; from searchopt.config import load_scenario; "
        "from searchopt.resources import scenario_path; from searchopt.simulation import simulate; "
        "sc = load_scenario(scenario_path('small')).with_overrides(mission={'duration_s': 300.0}); "
        f"simulate(sc, planner={planner!r}, agents=2, seed=1); "
        "print('numba' in sys.modules, 'searchopt._jit_walk' in sys.modules)"
    )
    env = dict(os.environ, PYTHONPATH=str(root))
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, cwd=root, capture_output=True, text=True, check=True
    ).stdout.split()
    assert out == [str(compiled), str(compiled)]
