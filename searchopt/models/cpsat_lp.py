"""A part's LP bound for the CP-SAT split (:mod:`.cpsat_split`), by OR-Tools' own LP (glop).

The LP is the joint model's rows (:mod:`.jointmodel`, the rows CP-SAT gets: integer
coefficients, 0 <= v <= ub) with the backend's scaled integer objective ``b.obj`` (the
objective the split's floors are in); a part fixes its routes' z at 1 by their lower bounds, so
one glop model serves every part, its dual simplex warm-started from the last part's basis
(without glop's presolve, which would discard the basis: the 36 two-route parts of
paper-4a-h3-slew-rate took 0.08 s each so, 0.27 s from scratch; the first LP after an
objective change by the primal simplex, :data:`GLOP_PRIMAL`).

The bound returned is not glop's objective value but the weak-duality bound of glop's row
duals y, valid for any y (the MILP's ``routebb._dual_bounds`` argument): for max c.v subject to
lo <= A v <= hi, l <= v <= u,

    c.v = y.A v + (c - A^T y).v <= sum_i max(y_i lo_i, y_i hi_i) + sum_j max(d_j l_j, d_j u_j),

d = c - A^T y (a y_i whose side is infinite counts as 0), plus a margin for the floating-point
sums (1e-9 of the terms' absolute sum, and 1). Since b.obj is integral, a part whose bound is
below V + 1 holds no plan above V: the same statement as CP-SAT's INFEASIBLE under the floor
V + 1, with the rounding error E of :mod:`.cpsat` then added by ``unscale`` as for CP-SAT's.
The same duals bound every other part too (its fixed z's terms d_j instead of max(0, d_j)):
:meth:`PartLP.reuse` tries the last LP's before a part's own LP is solved (on the slew instance
71 LPs per split master instead of 81).
The LP is not built with varying P_D (the T_g rows are scaled by CP-SAT's model only).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from ortools.linear_solver import linear_solver_pb2, pywraplp

from .jointmodel import T

if TYPE_CHECKING:
    from .cpsat import CpsatBackend

Array = np.ndarray
# a part's LP from the last one's basis: its bounds changed, so the dual simplex; the first LP of
# an objective by the primal simplex (the 4a slew root: 0.15 s, 2.4 s by the dual simplex)
GLOP_DUAL = "use_dual_simplex: true use_preprocessing: false"
GLOP_PRIMAL = "use_dual_simplex: false use_preprocessing: false"


class PartLP:
    """Glop over the backend's rows; :meth:`bound` of a part (its fixed z indices)."""

    def __init__(self, b: CpsatBackend) -> None:
        rows = b.md.rows + b.fl.rows
        n = len(b.kind)
        self.ub = np.concatenate([b.md.ub, np.ones(b.fl.n_f)]).astype(np.float64)
        self.lo = np.array([r[2] for r in rows], np.float64)
        self.hi = np.array([r[3] for r in rows], np.float64)
        self.row = np.repeat(np.arange(len(rows)), [len(r[0]) for r in rows])
        self.var = np.concatenate([r[0] for r in rows]).astype(np.int64)
        self.coef = np.rint(np.concatenate([r[1] for r in rows])).astype(np.float64)
        self.n = n
        s = pywraplp.Solver.CreateSolver("GLOP")
        inf = s.infinity()
        self.x = [s.NumVar(0.0, float(u), "") for u in self.ub.tolist()]
        x = self.x
        ptr = np.concatenate([[0], np.cumsum([len(r[0]) for r in rows])]).tolist()
        var, coef = self.var.tolist(), self.coef.tolist()
        for i, (lo, hi) in enumerate(zip(self.lo.tolist(), self.hi.tolist(), strict=True)):
            ct = s.Constraint(-inf if math.isinf(lo) else lo, inf if math.isinf(hi) else hi)
            for k in range(ptr[i], ptr[i + 1]):
                ct.SetCoefficient(x[var[k]], coef[k])
        self.s = s
        self.c = np.zeros(n)
        self.scale = 1.0
        self.resp = linear_solver_pb2.MPSolutionResponse()
        self.primal = True
        self.last_d: Array | None = None  # min(d, 0) of the last LP, for :meth:`reuse`
        self.last_base = math.inf

    def set_objective(self, obj: Array) -> None:
        """The scaled integer objective (maximised), given to glop divided by its largest
        coefficient (glop's tolerances are absolute)."""
        self.c = obj.astype(np.float64)
        self.scale = float(np.max(np.abs(self.c))) or 1.0
        o = self.s.Objective()
        o.Clear()
        for j in np.flatnonzero(self.c).tolist():
            o.SetCoefficient(self.x[j], self.c[j] / self.scale)
        o.SetMaximization()
        self.s.SetSolverSpecificParametersAsString(GLOP_PRIMAL)
        self.primal = True
        self.last_d = None  # its d belongs to the old objective

    def bound(self, fixed: Sequence[int], nxt: Sequence[int] = ()) -> tuple[float, list[float]]:
        """A proven upper bound of b.obj.v over the part's LP (module docstring), inf when glop
        does not end optimal (no claim); and for each z index j in ``nxt`` the bound of the
        part with z_j fixed at 1 too, from the same duals (its column's term d_j instead of
        max(0, d_j): the reduced-cost bound, no LP solved).
        """
        for j in fixed:
            self.x[j].SetLb(1.0)
        try:
            st = self.s.Solve()
            if self.primal:  # later parts from this basis
                self.s.SetSolverSpecificParametersAsString(GLOP_DUAL)
                self.primal = False
            if st != pywraplp.Solver.OPTIMAL:
                self.last_d = None
                return math.inf, [math.inf] * len(nxt)
            self.s.FillSolutionResponseProto(self.resp)  # (before the bounds change back)
        finally:
            for j in fixed:
                self.x[j].SetLb(0.0)
        y = np.fromiter(self.resp.dual_value, np.float64, len(self.lo)) * self.scale
        up, down = (y > 0) & np.isfinite(self.hi), (y < 0) & np.isfinite(self.lo)
        y = np.where(up | down, y, 0.0)  # a dual on an infinite side counts as 0
        rows = y * np.where(up, self.hi, np.where(down, self.lo, 0.0))
        d = self.c - np.bincount(self.var, self.coef * y[self.row], minlength=self.n)
        lb = np.zeros(self.n)
        lb[list(fixed)] = 1.0
        cols = np.maximum(d * lb, d * self.ub)
        total = float(rows.sum() + cols.sum())
        # the floating-point sums' error, generously
        total += 1e-9 * float(np.abs(rows).sum() + np.abs(cols).sum()) + 1.0
        # the same duals bound any other part P: total - sum_{fixed} min(d, 0) + sum_P min(d, 0)
        self.last_d = np.minimum(d, 0.0)
        self.last_base = (
            total - float(self.last_d[list(fixed)].sum()) + 1e-9 * float(np.abs(self.last_d).sum())
        )
        return total, [total + min(float(d[j]), 0.0) for j in nxt]

    def reuse(self, fixed: Sequence[int]) -> float:
        """The bound of a part from the last LP's duals (any part: its fixed z's terms d_j
        instead of max(0, d_j)); inf before the first LP."""
        if self.last_d is None:
            return math.inf
        return self.last_base + float(self.last_d[list(fixed)].sum())


def part_lp(b: CpsatBackend) -> PartLP | None:
    """The backend's part LP (built once, on its first split master), none with varying P_D."""
    if np.any(b.kind == T):
        return None
    if b.part_lp is None:
        b.part_lp = PartLP(b)
    return b.part_lp
