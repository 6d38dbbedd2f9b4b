"""The registry of planners and solvers, keyed by name.

The CLI's choices, the simulator and the test matrix all read it. Backends are imported lazily,
so a missing optional solver is reported as unavailable instead of breaking the import.
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Callable
from dataclasses import dataclass

from .budget import Budget
from .problem import HorizonProblem
from .result import SolveResult


@dataclass(frozen=True)
class SolverSpec:
    name: str
    target: str  # "module:function", called as function(problem, budget) -> SolveResult
    exact: bool
    description: str
    backend: str | None = None  # module whose presence makes the solver available
    graph: str = "dynamic"  # graph the receding-horizon planner runs on
    in_solve: bool = True  # offered by `searchopt solve`

    def available(self) -> bool:
        return self.backend is None or importlib.util.find_spec(self.backend) is not None

    def load(self) -> Callable[[HorizonProblem, Budget], SolveResult]:
        mod, fn = self.target.split(":")
        return getattr(importlib.import_module(mod), fn)

    def solve(self, problem: HorizonProblem, budget: Budget | None = None) -> SolveResult:
        return self.load()(problem, budget or Budget())


REGISTRY: dict[str, SolverSpec] = {}


def register(spec: SolverSpec) -> SolverSpec:
    REGISTRY[spec.name] = spec
    return spec


def get(name: str) -> SolverSpec:
    if name not in REGISTRY:
        raise KeyError(f"unknown solver {name!r}; choose from {', '.join(REGISTRY)}")
    return REGISTRY[name]


def solver_names() -> list[str]:
    return [n for n, s in REGISTRY.items() if s.in_solve]


def planner_names() -> list[str]:
    return list(REGISTRY)


_H = "searchopt.planners.entry"
register(
    SolverSpec(
        "decoupled",
        f"{_H}:decoupled",
        False,
        "GBMPS method 1: paths scored by FOR(P) (eq 17), schedule afterwards",
    )
)
register(
    SolverSpec(
        "coupled",
        f"{_H}:coupled",
        False,
        "GBMPS method 2: paths scored by an optimised schedule (eq 16)",
    )
)
register(
    SolverSpec(
        "static-lattice",
        f"{_H}:decoupled",
        False,
        "decoupled GBMPS on a static square lattice (Table 2 baseline)",
        graph="static",
        in_solve=False,
    )
)
register(
    SolverSpec(
        "sequential-exact",
        "searchopt.models.sequential:solve",
        True,
        "each agent's subproblem solved exactly (MILP) in order 1..M (eq 15)",
        backend="highspy",
    )
)
register(
    SolverSpec(
        "milp",
        "searchopt.models.milp:solve",
        True,
        "joint MILP of all agents (Pyomo; HiGHS by default)",
        backend="pyomo",
    )
)
register(
    SolverSpec(
        "cpsat",
        "searchopt.models.cpsat:solve",
        True,
        "joint CP-SAT model of all agents (OR-Tools), integer-scaled rewards",
        backend="ortools",
    )
)
register(
    SolverSpec(
        "exact-milp",
        "searchopt.models.milp:solve",
        True,
        "receding-horizon planner solving the joint MILP at every replan",
        backend="pyomo",
        in_solve=False,
    )
)
register(
    SolverSpec(
        "exact-cpsat",
        "searchopt.models.cpsat:solve",
        True,
        "receding-horizon planner solving the joint CP-SAT model at every replan",
        backend="ortools",
        in_solve=False,
    )
)
