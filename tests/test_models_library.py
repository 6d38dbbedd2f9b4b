"""Library optima, time limits and the registry's solver matrix."""

from __future__ import annotations

import csv
import dataclasses
import math
from pathlib import Path

import pytest

from searchopt.evaluate import evaluate
from searchopt.library import instances, paper_problem
from searchopt.models import bruteforce, cpsat, milp
from searchopt.problem import HorizonProblem
from searchopt.registry import Budget, get, solver_names

from .helpers import tiny_problem

INST = Path(__file__).resolve().parents[1] / "models" / "instances"
FAST = [
    "tiny-1a-h1-reward",
    "tiny-2a-h1-rate",
    "tiny-2a-h2-slew-reward",
    "tiny-3a-h1-moving-rate",
    "tiny-1a-h3-falloff-reward",
    "small-1a-h2-rate",
    "small-2a-h1-reward",
]


def optima() -> dict[str, dict[str, str]]:
    path = INST / "optima.csv"
    if not path.exists():
        return {}
    with open(path, encoding="utf-8") as f:
        return {r["instance"]: r for r in csv.DictReader(f)}


@pytest.mark.parametrize("name", FAST)
def test_known_optimum(name: str) -> None:
    rows = optima()
    if name not in rows:
        pytest.skip("models/instances not generated (python -m searchopt.library)")
    pr = HorizonProblem.load(INST / f"{name}.json")
    opt = float(rows[name]["optimal"])
    for mod in (milp, cpsat):
        r = mod.solve(pr, Budget(time_limit=30))
        assert r.status == "optimal"
        assert math.isclose(r.objective, opt, rel_tol=1e-6, abs_tol=1e-12)
        assert r.bound is not None and r.bound >= opt * (1 - 1e-6)


@pytest.fixture(scope="module")
def paper() -> HorizonProblem:
    return paper_problem(agents=4)


@pytest.mark.parametrize("mod", [milp, cpsat])
def test_time_limit_returns_incumbent_and_bound(paper: HorizonProblem, mod: object) -> None:
    r = mod.solve(paper, Budget(time_limit=0.2))  # type: ignore[attr-defined]
    assert r.status in ("time_limit", "optimal")
    assert r.plan is not None
    assert math.isclose(evaluate(paper, r.plan).objective, r.objective, rel_tol=1e-9)
    assert r.bound is not None and r.bound >= r.objective * (1 - 1e-9)


SOLVER_CASES = {"decoupled", "coupled", "sequential-exact", "milp", "cpsat"}


def test_solver_matrix_covers_registry() -> None:
    missing = set(solver_names()) - SOLVER_CASES
    assert not missing, f"registered solvers without a test case: {missing}"


@pytest.mark.parametrize("name", sorted(SOLVER_CASES))
def test_registered_solver_on_tiny(name: str) -> None:
    pr = tiny_problem(11, 2, 1, objective="rate")
    best = bruteforce.solve(pr)
    r = get(name).solve(pr, Budget(time_limit=10))
    assert r.plan is not None and r.status in ("optimal", "feasible")
    assert math.isclose(evaluate(pr, r.plan).objective, r.objective, rel_tol=1e-9)
    assert r.objective <= best.objective * (1 + 1e-6)
    if get(name).exact and name != "sequential-exact":
        assert math.isclose(r.objective, best.objective, rel_tol=1e-6)


@pytest.mark.parametrize("name", ["tiny-2a-h2-slew-reward", "small-2a-h2-rate", "paper-2a-h3-rate"])
def test_builders_reproduce_the_committed_instances(name: str, tmp_path: Path) -> None:
    """A regenerated library holds the same problems, byte for byte (the simulator, the scenario
    the paper instances are built from and the JSON writer all unchanged)."""
    instances()[name]().save(tmp_path / "x.json")
    assert (tmp_path / "x.json").read_bytes() == (INST / f"{name}.json").read_bytes()


def test_library_times_are_medians_over_repeats(monkeypatch: pytest.MonkeyPatch) -> None:
    """solve_all's MILP and CP-SAT times are the medians of ``repeat`` solves (here of a wall
    time made 3, 1, 2 s by hand), the values those of the first solve; a repeated solve that
    disagrees is an error, not a silent row."""
    import searchopt.library as library

    pr = tiny_problem(0)
    real = {n: get(n).solve(pr, Budget(time_limit=30)) for n in ("milp", "cpsat")}
    walls = {"milp": iter([3.0, 1.0, 2.0]), "cpsat": iter([0.5, 0.7, 0.1])}

    class Timed:
        def __init__(self, name: str) -> None:
            self.name = name

        def solve(self, problem: HorizonProblem, budget: Budget) -> object:
            if self.name not in walls:
                return get(self.name).solve(problem, budget)
            w = next(walls[self.name])
            return dataclasses.replace(real[self.name], build_s=0.0, solve_s=w)

    monkeypatch.setattr(library, "get", Timed)
    row = library.solve_all(pr, Budget(time_limit=30), repeat=3)
    assert row["milp_s"] == 2.0 and row["cpsat_s"] == 0.5
    assert row["optimal"] == real["milp"].objective and row["cpsat"] == real["cpsat"].objective
    # the second CP-SAT solve scores 0: the repeat disagrees with the first
    walls["milp"], walls["cpsat"] = iter([1.0, 1.0]), iter([0.5, 0.7])
    calls = {"cpsat": 0}

    class Drifting(Timed):
        def solve(self, problem: HorizonProblem, budget: Budget) -> object:
            res = super().solve(problem, budget)
            if self.name == "cpsat":
                calls["cpsat"] += 1
                if calls["cpsat"] == 2:
                    return dataclasses.replace(res, objective=0.0)  # type: ignore[type-var]
            return res

    monkeypatch.setattr(library, "get", Drifting)
    with pytest.raises(RuntimeError, match="cpsat"):
        library.solve_all(pr, Budget(time_limit=30), repeat=2)
