"""The solver budget and the one pair of optimality tolerances (models/README.md, "Solve loop").

Every backend (HiGHS, any Pyomo solver, CP-SAT) and the outer Dinkelbach / cut loop read the
same two numbers from a :class:`Budget`: a plan is *optimal* when the proven bound B and the
evaluated objective f satisfy

    B - f <= max(abs_gap, rel_gap * |B|)                                   (gap test)

The absolute part matters for objectives far below 1 (a rate is ~1e-4 per second), where a
relative test alone is what HiGHS's default absolute gap of 1e-6 can never let pass.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

REL_GAP = 1e-6
ABS_GAP = 1e-12
DEFAULT_TIME_LIMIT = 300.0  # s: no solve runs forever
STALL_ROUNDS = 5  # outer rounds without bound or incumbent progress before the loop gives up


def gap_tolerance(bound: float, rel_gap: float = REL_GAP, abs_gap: float = ABS_GAP) -> float:
    """The largest bound - objective that still counts as closed: max(abs, rel |B|)."""
    return max(abs_gap, rel_gap * abs(bound))


def gap_closed(
    objective: float, bound: float, rel_gap: float = REL_GAP, abs_gap: float = ABS_GAP
) -> bool:
    """The gap test above."""
    return bound - objective <= gap_tolerance(bound, rel_gap, abs_gap)


@dataclass(frozen=True)
class Budget:
    """One solver configuration shared by every backend.

    Examples
    --------
    >>> from searchopt.budget import Budget
    >>> b = Budget(time_limit=10, threads=2)
    >>> b.closed(objective=0.5 - 1e-7, bound=0.5), b.closed(objective=0.49, bound=0.5)
    (True, False)

    ``threads`` None is each backend's own choice (HiGHS 1 thread; CP-SAT one LP-branching
    worker, models/README.md "CP-SAT parameters"; where CP-SAT's master is split by routes,
    ``threads`` parts at once, one worker each). ``options`` are passed to the backend as
    they are (HiGHS or CP-SAT parameter names).
    """

    time_limit: float = DEFAULT_TIME_LIMIT
    threads: int | None = None
    seed: int = 0
    rel_gap: float = REL_GAP
    abs_gap: float = ABS_GAP
    log: bool = False
    options: dict[str, Any] = field(default_factory=dict, hash=False, compare=False)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.time_limit) and self.time_limit > 0):
            raise ValueError(
                f"time_limit: must be a positive number of seconds, got {self.time_limit}"
            )
        for name in ("rel_gap", "abs_gap"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{name}: must be a finite number >= 0, got {v}")
        if self.threads is not None and self.threads < 1:
            raise ValueError(f"threads: must be >= 1, got {self.threads}")

    def closed(self, objective: float, bound: float) -> bool:
        return gap_closed(objective, bound, self.rel_gap, self.abs_gap)

    def tolerance(self, bound: float) -> float:
        return gap_tolerance(bound, self.rel_gap, self.abs_gap)
