"""One frozen SolveResult for every solver, heuristic or exact (Pyomo's results vocabulary).

Termination (why the solver stopped) and solution state (what it holds) are kept apart; ``status``
is the one-word summary that ``solve --json`` prints. A heuristic's bound is None, never a fake
one, so it is never "optimal".

>>> from searchopt.result import SolveResult
>>> r = SolveResult("milp", "time_limit", None, 0.9, 1.0, 0.1, 2.0)
>>> r.termination, r.solution, round(r.gap, 3), r.wall_s
('time_limit', 'none', 0.1, 2.1)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any

from .plan import Plan

STATUSES = ("optimal", "feasible", "time_limit", "interrupted", "infeasible", "error")
TERMINATIONS = (
    "optimal",
    "completed",
    "stalled",
    "time_limit",
    "interrupted",
    "infeasible",
    "error",
)
SOLUTIONS = ("none", "feasible", "optimal")


def rel_gap(objective: float | None, bound: float | None) -> float | None:
    """Relative gap (bound - objective) / max(|bound|, 1e-12); None without a bound."""
    if objective is None or bound is None or not math.isfinite(bound):
        return None
    return max(0.0, bound - objective) / max(abs(bound), 1e-12)


def _termination(status: str, info: dict[str, Any]) -> str:
    if status == "feasible":
        return "stalled" if str(info.get("reason", "")).startswith("stalled") else "completed"
    return status


@dataclass(frozen=True)
class SolveResult:
    """What a solver returns: the plan, its objective (by ``evaluate``), the proven bound."""

    solver: str
    status: str  # one-word summary, one of STATUSES
    plan: Plan | None
    objective: float | None  # re-scored by evaluate(problem, plan)
    bound: float | None  # proven upper bound; None for a heuristic
    build_s: float
    solve_s: float
    info: dict[str, Any] = field(default_factory=dict)
    termination: str = ""  # derived from status and info when not given
    seed: int | None = None
    versions: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, not {self.status!r}")
        if self.status == "optimal" and self.bound is None:
            raise ValueError("status optimal needs a proven bound")
        object.__setattr__(self, "info", MappingProxyType(dict(self.info)))
        object.__setattr__(self, "versions", MappingProxyType(dict(self.versions)))
        if not self.termination:
            object.__setattr__(self, "termination", _termination(self.status, dict(self.info)))
        if self.termination not in TERMINATIONS:
            raise ValueError(f"termination must be one of {TERMINATIONS}")

    @property
    def solution(self) -> str:
        """none | feasible | optimal."""
        if self.plan is None:
            return "none"
        return "optimal" if self.status == "optimal" else "feasible"

    @property
    def gap(self) -> float | None:
        return rel_gap(self.objective, self.bound)

    @property
    def wall_s(self) -> float:
        return self.build_s + self.solve_s

    def with_info(self, **extra: Any) -> SolveResult:
        """A copy with more ``info`` keys."""
        return replace(self, info={**self.info, **extra})

    def summary(self) -> dict[str, Any]:
        """The flat record of ``solve --json``."""
        return {
            "solver": self.solver,
            "status": self.status,
            "termination": self.termination,
            "solution": self.solution,
            "objective": self.objective,
            "bound": self.bound,
            "gap": self.gap,
            "build_s": self.build_s,
            "solve_s": self.solve_s,
            "wall_s": self.wall_s,
            "seed": self.seed,
            "versions": dict(self.versions),
            **self.info,
        }

    def __repr__(self) -> str:
        obj = "-" if self.objective is None else f"{self.objective:.6g}"
        bnd = "-" if self.bound is None else f"{self.bound:.6g}"
        return (
            f"SolveResult({self.solver}: {self.status}, objective {obj}, bound {bnd}, "
            f"wall {self.wall_s:.3f} s)"
        )
