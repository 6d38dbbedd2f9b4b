"""The solvers and the simulation presets, keyed by name (STYLE lessons 2 and 10).

A solver is any callable ``(problem, budget) -> SolveResult`` (:class:`Solver`). Each entry
declares what it is (heuristic or exact, whether it proves a bound) and which modules it needs;
availability is known from ``importlib.util.find_spec`` without importing the backend, and the
callable is imported on first use. A simulation preset (:class:`PlannerPreset`) is a solver plus
the graph the receding-horizon loop runs it on. The CLI's choices, the simulator, the experiments
layer and the test matrix all read these two tables.

>>> from searchopt.registry import get, planner
>>> get("cpsat").kind, get("cpsat").proves_bound, planner("static-lattice").solver
('exact', True, 'decoupled')
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
from dataclasses import dataclass, replace
from functools import cache
from typing import Literal, Protocol

from .budget import Budget
from .problem import HorizonProblem
from .result import SolveResult

Kind = Literal["heuristic", "exact"]


class Solver(Protocol):
    """What a solver is: a callable from a HorizonProblem and a Budget to a SolveResult."""

    def __call__(self, problem: HorizonProblem, budget: Budget) -> SolveResult: ...


@dataclass(frozen=True)
class SolverEntry:
    """One registered solver: a lazily imported callable and its capabilities."""

    name: str
    target: str  # "module:function"
    kind: Kind
    proves_bound: bool  # returns a proven upper bound (and so "optimal" can be claimed)
    description: str
    requires: tuple[str, ...] = ()  # distributions that must be installed (module names)

    @property
    def exact(self) -> bool:
        return self.kind == "exact"

    def available(self) -> bool:
        """True when every required module and the target module can be found (not imported)."""
        mods = (*self.requires, self.target.split(":")[0])
        try:
            return all(importlib.util.find_spec(m) is not None for m in mods)
        except (ImportError, ValueError):
            return False

    def load(self) -> Solver:
        mod, fn = self.target.split(":")
        solver: Solver = getattr(importlib.import_module(mod), fn)
        return solver

    def solve(self, problem: HorizonProblem, budget: Budget | None = None) -> SolveResult:
        """Run the solver; the result records the budget's seed and the solver versions."""
        budget = budget or Budget()
        res = self.load()(problem, budget)
        return replace(res, seed=budget.seed, versions=versions(self.requires))


@dataclass(frozen=True)
class PlannerPreset:
    """A receding-horizon planner for ``simulate``: a solver run on a kind of graph."""

    name: str
    solver: str
    graph: Literal["dynamic", "static"]
    description: str

    @property
    def entry(self) -> SolverEntry:
        return get(self.solver)


@cache
def versions(requires: tuple[str, ...]) -> dict[str, str]:
    """Installed versions of searchopt and of the given distributions."""
    out = {}
    for name in ("searchopt", *requires):
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = "unknown"
    return out


_H = "searchopt.planners.entry"
SOLVERS: dict[str, SolverEntry] = {
    s.name: s
    for s in (
        SolverEntry(
            "decoupled",
            f"{_H}:decoupled",
            "heuristic",
            False,
            "GBMPS method 1: paths scored by FOR(P) (eq 17), schedule afterwards",
        ),
        SolverEntry(
            "coupled",
            f"{_H}:coupled",
            "heuristic",
            False,
            "GBMPS method 2: paths scored by an optimised schedule (eq 16)",
        ),
        SolverEntry(
            "sequential-exact",
            "searchopt.models.sequential:solve",
            "heuristic",
            False,
            "each agent's subproblem solved exactly (MILP) in order 1..M (eq 15); no joint bound",
            ("pyomo", "highspy"),
        ),
        SolverEntry(
            "milp",
            "searchopt.models.milp:solve",
            "exact",
            True,
            "joint MILP of all agents (Pyomo; HiGHS by default)",
            ("pyomo", "highspy"),
        ),
        SolverEntry(
            "cpsat",
            "searchopt.models.cpsat:solve",
            "exact",
            True,
            "joint CP-SAT model of all agents (OR-Tools), integer-scaled rewards",
            ("ortools",),
        ),
    )
}

PLANNERS: dict[str, PlannerPreset] = {
    p.name: p
    for p in (
        *(PlannerPreset(n, n, "dynamic", f"{s.description}, on G_k") for n, s in SOLVERS.items()),
        PlannerPreset(
            "static-lattice",
            "decoupled",
            "static",
            "decoupled GBMPS on a static square lattice (Table 2 baseline)",
        ),
        PlannerPreset(
            "exact-milp",
            "milp",
            "dynamic",
            "receding-horizon planner solving the joint MILP at every replan",
        ),
        PlannerPreset(
            "exact-cpsat",
            "cpsat",
            "dynamic",
            "receding-horizon planner solving the joint CP-SAT model at every replan",
        ),
    )
}


def get(name: str) -> SolverEntry:
    """The solver registered as ``name`` (KeyError naming the choices otherwise)."""
    if name not in SOLVERS:
        raise KeyError(f"unknown solver {name!r}; choose from {', '.join(SOLVERS)}")
    return SOLVERS[name]


def planner(name: str) -> PlannerPreset:
    """The simulation preset ``name`` (KeyError naming the choices otherwise)."""
    if name not in PLANNERS:
        raise KeyError(f"unknown planner {name!r}; choose from {', '.join(PLANNERS)}")
    return PLANNERS[name]


def solver_names() -> list[str]:
    return list(SOLVERS)


def planner_names() -> list[str]:
    return list(PLANNERS)


def solve(
    problem: HorizonProblem, solver: str = "coupled", budget: Budget | None = None
) -> SolveResult:
    """Solve ``problem`` with the registered solver ``solver`` under ``budget``.

    >>> import searchopt as so
    >>> pr = so.snapshot(so.World.from_scenario(so.load_scenario(so.scenario_path("small"))))
    >>> res = so.solve(pr, "coupled")
    >>> res.status, res.bound is None, res.objective == so.evaluate(pr, res.plan).objective
    ('feasible', True, True)
    """
    return get(solver).solve(problem, budget)
