"""Registry entry points of the GBMPS heuristics."""

from __future__ import annotations

from ..budget import Budget
from ..problem import HorizonProblem
from ..result import SolveResult
from .gbmps import COUPLED, DECOUPLED, solve_gbmps


def decoupled(problem: HorizonProblem, budget: Budget) -> SolveResult:
    return solve_gbmps(problem, DECOUPLED, "decoupled")


def coupled(problem: HorizonProblem, budget: Budget) -> SolveResult:
    return solve_gbmps(problem, COUPLED, "coupled")
