"""One frozen SolveResult for every solver, heuristic or exact (Pyomo's results vocabulary)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from .plan import Plan

STATUSES = ("optimal", "feasible", "time_limit", "interrupted", "infeasible", "error")


def rel_gap(objective: float | None, bound: float | None) -> float | None:
    """Relative gap (bound - objective) / max(|bound|, 1e-12); None without a bound."""
    if objective is None or bound is None or not math.isfinite(bound):
        return None
    return max(0.0, bound - objective) / max(abs(bound), 1e-12)


@dataclass(frozen=True)
class SolveResult:
    solver: str
    status: str
    plan: Plan | None
    objective: float | None  # re-scored by evaluate(problem, plan)
    bound: float | None  # proven upper bound; None for a heuristic
    build_s: float
    solve_s: float
    info: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, not {self.status!r}")

    @property
    def gap(self) -> float | None:
        return rel_gap(self.objective, self.bound)

    @property
    def wall_s(self) -> float:
        return self.build_s + self.solve_s

    def summary(self) -> dict[str, Any]:
        return {
            "solver": self.solver,
            "status": self.status,
            "objective": self.objective,
            "bound": self.bound,
            "gap": self.gap,
            "build_s": self.build_s,
            "solve_s": self.solve_s,
            "wall_s": self.wall_s,
            **self.info,
        }
