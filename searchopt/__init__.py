"""searchopt: cooperative UAV target search with gimbaled sensors, exact versus heuristic.

The graph-based model predictive search (GBMPS) of Collins, Riehl and Vegdahl (SPIE 2007) beside
exact MILP (Pyomo + HiGHS) and CP-SAT (OR-Tools) models of the same receding-horizon problem,
every plan scored by one function, :func:`evaluate`. The pipeline, one noun at a time::

    Scenario --load_scenario--> World --snapshot--> HorizonProblem --solve--> SolveResult
                                                                 \\--evaluate(problem, plan)
    Scenario --simulate--> SimulationResult  (the receding-horizon loop of 3.1)

>>> import searchopt as so
>>> sc = so.load_scenario(so.scenario_path("small"))
>>> problem = so.snapshot(so.World.from_scenario(sc))
>>> res = so.solve(problem, "milp", so.Budget(time_limit=30))
>>> res.status, so.evaluate(problem, res.plan).objective == res.objective
('optimal', True)
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from .budget import Budget
from .config import InputError, Scenario, load_scenario
from .evaluate import Evaluation, PlanError, evaluate
from .plan import AgentPlan, Plan
from .problem import HorizonProblem
from .registry import PLANNERS, SOLVERS, SolverEntry, solve
from .resources import instance_path, scenario_path
from .result import SolveResult
from .simulation import SimulationResult, planning_instances, simulate
from .world import World, snapshot

try:
    __version__ = version("searchopt")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0+unknown"


def solvers() -> list[SolverEntry]:
    """Every registered solver with its capabilities (``.kind``, ``.proves_bound``,
    ``.available()``).

    >>> import searchopt as so
    >>> [s.name for s in so.solvers()]
    ['decoupled', 'coupled', 'sequential-exact', 'milp', 'cpsat']
    """
    return list(SOLVERS.values())


__all__ = [
    "PLANNERS",
    "AgentPlan",
    "Budget",
    "Evaluation",
    "HorizonProblem",
    "InputError",
    "Plan",
    "PlanError",
    "Scenario",
    "SimulationResult",
    "SolveResult",
    "World",
    "__version__",
    "evaluate",
    "instance_path",
    "load_scenario",
    "planning_instances",
    "scenario_path",
    "simulate",
    "snapshot",
    "solve",
    "solvers",
]
