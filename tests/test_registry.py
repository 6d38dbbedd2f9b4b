"""The solver registry: capabilities, lazy availability, presets and recorded versions."""

from __future__ import annotations

from searchopt.budget import Budget
from searchopt.registry import PLANNERS, SOLVERS, SolverEntry, get, planner, solve

from .helpers import tiny_problem


def test_capabilities() -> None:
    assert {n for n, s in SOLVERS.items() if s.proves_bound} == {"milp", "cpsat"}
    assert {n for n, s in SOLVERS.items() if s.kind == "exact"} == {"milp", "cpsat"}
    assert get("sequential-exact").kind == "heuristic"  # no joint bound
    assert planner("static-lattice").graph == "static" and planner("coupled").graph == "dynamic"
    assert all(p.solver in SOLVERS for p in PLANNERS.values())
    assert set(SOLVERS) <= set(PLANNERS)


def test_availability_is_known_without_importing() -> None:
    ghost = SolverEntry(
        "ghost", "no_such_module_xyz:solve", "exact", True, "missing", ("no_such_backend_xyz",)
    )
    assert not ghost.available()
    assert all(s.available() for s in SOLVERS.values())  # everything is installed here


def test_results_record_seed_and_versions() -> None:
    pr = tiny_problem(7, 1, 1)
    r = solve(pr, "cpsat", Budget(time_limit=10, seed=5, threads=1))
    assert r.seed == 5 and set(r.versions) == {"searchopt", "ortools"}
    assert r.termination == "optimal" and r.solution == "optimal"
    h = solve(pr, "coupled")
    assert h.bound is None and h.termination == "completed" and h.solution == "feasible"
    assert "SolveResult(coupled: feasible" in repr(h)
