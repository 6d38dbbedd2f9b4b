"""Decoupled GBMPS builds its chosen paths' tasks from one table or from a table per path,
compiled or with numpy: the same plans every way, and the cost model that picks one."""

from __future__ import annotations

import pytest

from searchopt.planners.gbmps import FIXED_SLOTS, ForScorer, one_table_cheaper, plan_gbmps

from .helpers import make_problem


@pytest.mark.parametrize("slew", [None, 1.0])
@pytest.mark.parametrize("objective", ["rate", "reward"])
@pytest.mark.parametrize("seed", range(5))
def test_one_table_and_path_tables_give_one_plan(seed, objective, slew):
    pr = make_problem(
        seed,
        n_agents=3,
        n_particles=12,
        scale=2.0,
        objective=objective,
        slew=slew,
        n_fixed=seed % 2,
        falloff=0.3 * (seed % 3 == 2),
    )
    scorers = [ForScorer(t, c) for t in ("paths", "one", "auto") for c in (True, False)]
    plans = [plan_gbmps(pr, sc) for sc in scorers]  # compiled and numpy paths, one table
    assert all(p == plans[0] for p in plans[1:])
    # something was scheduled: the comparison is not vacuous
    assert any(x is not None for ap in plans[0].agents for x in ap.aims)


def test_cost_model_by_hand():
    pr = make_problem(1, n_agents=3, n_particles=4, scale=2.0)
    every = sum(len(n.epochs) for a in range(3) for n in pr.nodes(a))
    mean_path = [sum(len(r.epochs) for r in pr.routes(a)) / len(pr.routes(a)) for a in range(3)]
    assert one_table_cheaper(pr) == (every - sum(mean_path) <= FIXED_SLOTS * 2)
    one = make_problem(1, n_agents=1, n_particles=4, scale=2.0)
    # one agent with several routes: its one path always has fewer slots than its whole tree
    assert len(one.routes(0)) > 1
    assert not one_table_cheaper(one)


def test_numba_switched_off_by_environment_gives_the_same_plan():
    """SEARCHOPT_NUMBA=0: the decoupled planner runs the numpy code, never imports numba, and
    plans what the default (compiled where numba is installed) plans."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    from searchopt.problem import HorizonProblem

    root = Path(__file__).resolve().parents[1]
    inst = root / "models" / "instances" / "paper-2a-h3-rate.json"
    code = (
        "import sys; from searchopt.problem import HorizonProblem; "
        "from searchopt.planners import kernels; from searchopt.planners.gbmps import plan_gbmps; "
        f"p = plan_gbmps(HorizonProblem.load({str(inst)!r}), 'decoupled'); "
        "print(kernels.AVAILABLE, 'numba' in sys.modules); print(repr(p))"
    )
    env = dict(os.environ, SEARCHOPT_NUMBA="0", PYTHONPATH=str(root))
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, cwd=root, capture_output=True, text=True, check=True
    ).stdout.splitlines()
    assert out[0] == "False False"
    assert out[1] == repr(plan_gbmps(HorizonProblem.load(inst), "decoupled"))
