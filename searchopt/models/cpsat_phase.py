"""CP-SAT's route-fixed phase on a reduced model (models/README.md, "CP-SAT parameters").

With every agent's route fixed at the hint's (:meth:`.cpsat.CpsatBackend._route_fixed`) most of
the joint model cannot be non-zero: the other routes' z, the tasks x and slot activities y of
the slots off the fixed routes (J3: y_s <= z_node(s) = 0, J2: y_s = sum x), and the looks u_gm
beyond the looks the fixed routes can put on g. CP-SAT runs without presolve
(:meth:`.cpsat.CpsatBackend.solver`), so it would keep them all in its LP and propagation; here
they are taken out before it starts (benchmarks/results/exact-tried.md, "ninth session (D)"):

* **fixing**: z at the hint's routes; bound propagation over the model's integer rows
  (activity bounds, to a fixpoint; constant P_D only, :func:`applies`) fixes what the routes
  force, e.g. y_s = 0 and its x_c = 0 off the routes; for a group g with k_g looks
  (u_g0..u_g(k-1), J4: sum_m u_gm <= sum_{c covers g} x_c) the looks m >= the number of
  distinct route slots that hold a free x covering g are 0 (at most one task per slot, J2), so
  their u are fixed at 0;
* **rows**: the fixed variables substituted (the row's domain shifted), a row whose activity
  range lies inside its domain dropped (it holds for every value); where the propagation finds
  a row that cannot hold, the full model's phase runs instead (and reports the infeasibility);
* **objective**: the scaled integer objective of the full model on the free variables, the fixed
  ones' part as its offset, so every reduced solution scores exactly what its full vector
  scores (the same rounding; gaps and values as in the full model).

Every reduced solution maps back to a full vector (fixed values, free values) that satisfies
every row of the full model: each dropped row holds for all values within the bounds, each kept
row is the full row with constants moved. The phase is a "partial" master (no bound), so only
its plans matter, and they are plans of the full model with the same scaled score.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from ortools.sat.python import cp_model, cp_model_helper

from .. import interrupt
from .common import Master
from .jointmodel import U

if TYPE_CHECKING:
    from .cpsat import CpsatBackend

Array = np.ndarray


class Reduced:
    """The route-fixed model (module docstring): ``free`` full-model indices of its variables
    (reduced variable i is full variable ``free[i]``), ``fixed`` the full vector of fixed values,
    ``offset`` the fixed variables' part of CP-SAT's (minimised) objective, ``model`` the
    reduced CpModel (None if the routes admit no plan). Constant P_D only (:func:`applies`):
    every row coefficient is then a small integer, so the propagation's int64 arithmetic is
    exact."""

    def __init__(self, b: CpsatBackend, zs: list[int]) -> None:
        md = b.md
        hi = np.concatenate([md.ub, np.ones(b.fl.n_f)]).astype(np.int64)
        lo = np.zeros(len(hi), np.int64)
        hi[md.z0 : md.y0] = 0
        lo[zs] = hi[zs] = 1
        a = _Rows(md.rows + b.fl.rows)
        self.model: cp_model.CpModel | None = None
        self.free, self.fixed, self.offset = np.zeros(0, np.int64), lo, 0
        if not a.propagate(lo, hi):
            return
        _cap_looks(b, lo, hi)
        if not a.propagate(lo, hi):
            return
        free = lo < hi
        self.free = np.flatnonzero(free)
        self.fixed = np.where(free, 0, lo)
        new = np.full(len(hi), -1, np.int64)
        new[self.free] = np.arange(len(self.free))
        m = cp_model.CpModel()
        p = m.model_proto
        dom: dict[tuple[int, int], Any] = {}
        for d in zip(lo[self.free].tolist(), hi[self.free].tolist(), strict=True):
            if d not in dom:
                dom[d] = cp_model_helper.IntegerVariableProto()
                dom[d].domain.extend(d)
            p.variables.append(dom[d])
        # each row's fixed part, and its free part's activity range
        fr = free[a.var]
        const = np.add.reduceat(np.where(fr, 0, a.coef * self.fixed[a.var]), a.ptr[:-1])
        amin, amax = a.activity(np.where(free, lo, 0), np.where(free, hi, 0))
        nfree = np.add.reduceat(fr.astype(np.int64), a.ptr[:-1])
        # the rows with free terms that some values within the bounds violate
        keep = (nfree > 0) & (
            (a.has_lo & (amin + const < a.lo)) | (a.has_hi & (amax + const > a.hi))
        )
        cons = p.constraints
        var, coef = new[a.var].tolist(), a.coef.tolist()
        frl, ptr = fr.tolist(), a.ptr.tolist()
        for i in np.flatnonzero(keep).tolist():
            lin = cons.add().linear
            ks = [k for k in range(ptr[i], ptr[i + 1]) if frl[k]]
            lin.vars.extend([var[k] for k in ks])
            lin.coeffs.extend([coef[k] for k in ks])
            lin.domain.extend(
                (
                    int(a.lo[i] - const[i]) if a.has_lo[i] else cp_model.INT_MIN,
                    int(a.hi[i] - const[i]) if a.has_hi[i] else cp_model.INT_MAX,
                )
            )
        # CP-SAT minimises -sum obj v (:meth:`.cpsat.CpsatBackend.set_objective`)
        c = -b.obj
        self.offset = int(np.dot(c, self.fixed))
        cf = c[self.free]
        nz = np.flatnonzero(cf)
        obj = p.objective
        obj.vars.extend(nz.tolist())
        obj.coeffs.extend(cf[nz].tolist())
        obj.offset = float(self.offset)
        obj.scaling_factor = -1.0
        for st0 in b.m.model_proto.search_strategy:  # the strategy on the free variables
            kept = [int(new[e.vars[0]]) for e in st0.exprs if new[e.vars[0]] >= 0]
            if kept:
                st = p.search_strategy.add()
                st.variable_selection_strategy = st0.variable_selection_strategy
                st.domain_reduction_strategy = st0.domain_reduction_strategy
                for j in kept:
                    ex = st.exprs.add()
                    ex.vars.append(j)
                    ex.coeffs.append(1)
        self.model = m

    def expand(self, solution: Any) -> Array:
        """The full (scaled) vector of a reduced solution."""
        v = self.fixed.astype(np.float64)
        v[self.free] = np.fromiter(solution, np.float64, len(self.free))
        return v


def applies(b: CpsatBackend) -> bool:
    """Whether the phase runs on the reduced model: constant P_D (no T variables, whose scaled
    rows could overflow the propagation's int64 products; :class:`Reduced`)."""
    return not np.any(b.is_t)


class _Rows:
    """The model's rows as flat int64 arrays by row (``ptr``), zero coefficients left out."""

    def __init__(self, rows: list[Any]) -> None:
        var = np.concatenate([r[0] for r in rows]).astype(np.int64)
        coef = np.rint(np.concatenate([r[1] for r in rows])).astype(np.int64)
        row = np.repeat(np.arange(len(rows)), [len(r[0]) for r in rows])
        nz = coef != 0
        var, coef, row = var[nz], coef[nz], row[nz]
        # a row whose coefficients are all zero keeps one zero entry (reduceat needs one)
        empty = np.setdiff1d(np.arange(len(rows)), row)
        if len(empty):
            var = np.concatenate([var, np.zeros(len(empty), np.int64)])
            coef = np.concatenate([coef, np.zeros(len(empty), np.int64)])
            row = np.concatenate([row, empty])
            o = np.argsort(row, kind="stable")
            var, coef, row = var[o], coef[o], row[o]
        self.var, self.coef, self.row = var, coef, row
        self.ptr = np.searchsorted(row, np.arange(len(rows) + 1))
        lo = np.array([r[2] for r in rows], np.float64)
        hi = np.array([r[3] for r in rows], np.float64)
        self.has_lo, self.has_hi = np.isfinite(lo), np.isfinite(hi)
        self.lo = np.where(self.has_lo, lo, 0).astype(np.int64)
        self.hi = np.where(self.has_hi, hi, 0).astype(np.int64)

    def activity(self, lo: Array, hi: Array) -> tuple[Array, Array]:
        """Each row's least and largest activity over the bounds ``lo``, ``hi``."""
        a, v = self.coef, self.var
        mn = np.where(a > 0, a * lo[v], a * hi[v])
        mx = np.where(a > 0, a * hi[v], a * lo[v])
        return np.add.reduceat(mn, self.ptr[:-1]), np.add.reduceat(mx, self.ptr[:-1])

    def propagate(self, lo: Array, hi: Array) -> bool:
        """Activity-bound propagation over the integer bounds ``lo``, ``hi`` (tightened in
        place) to a fixpoint: a x_j <= hi_i - (the others' least activity) and a x_j >= lo_i -
        (the others' largest activity), rounded inwards; False if a row cannot hold."""
        a, v, r = self.coef, self.var, self.row
        pos, neg = a > 0, a < 0
        sa = np.where(a == 0, 1, a)
        hh, hl = self.has_hi[r] & (a != 0), self.has_lo[r] & (a != 0)
        while True:
            mn = np.where(pos, a * lo[v], a * hi[v])
            mx = np.where(pos, a * hi[v], a * lo[v])
            amin, amax = np.add.reduceat(mn, self.ptr[:-1]), np.add.reduceat(mx, self.ptr[:-1])
            if np.any(self.has_hi & (amin > self.hi)) or np.any(self.has_lo & (amax < self.lo)):
                return False
            up = self.hi[r] - (amin[r] - mn)  # a x_j <= up
            dn = self.lo[r] - (amax[r] - mx)  # a x_j >= dn
            nhi, nlo = hi.copy(), lo.copy()
            k = hh & pos
            np.minimum.at(nhi, v[k], up[k] // sa[k])
            k = hh & neg
            np.maximum.at(nlo, v[k], -((-up[k]) // sa[k]))
            k = hl & pos
            np.maximum.at(nlo, v[k], -((-dn[k]) // sa[k]))
            k = hl & neg
            np.minimum.at(nhi, v[k], dn[k] // sa[k])
            if np.any(nlo > nhi):
                return False
            if np.array_equal(nlo, lo) and np.array_equal(nhi, hi):
                return True
            lo[:], hi[:] = nlo, nhi


def _cap_looks(b: CpsatBackend, lo: Array, hi: Array) -> None:
    """u_gm fixed at 0 for m at or beyond the distinct slots of g's free covering tasks (at most
    one task per slot, so at most that many looks at g: module docstring)."""
    md = b.md
    gs = [(c, j, k) for c, _, j, k in md.groups if j >= 0 and md.kind[j] == U]
    if not gs:
        return
    cands = np.concatenate([c for c, _, _ in gs])
    g_of = np.repeat(np.arange(len(gs)), [len(c) for c, _, _ in gs])
    live = hi[cands] > 0
    ns = len(md.lt.slot_epoch)
    pairs = np.unique(g_of[live] * ns + md.lt.cand_slot[cands[live]])
    kk = np.bincount(pairs // ns, minlength=len(gs))  # distinct live slots per group
    for (_, j, k), n in zip(gs, kk.tolist(), strict=True):
        if n < k:
            hi[j + n : j + k] = 0
            lo[j + n : j + k] = np.minimum(lo[j + n : j + k], 0)


def route_fixed(
    b: CpsatBackend, zs: list[int], start: Array, time_limit: float, rel_gap: float, abs_gap: float
) -> Master | None:
    """The route-fixed phase on the reduced model (module docstring); None where it does not
    apply or finds the routes infeasible (the caller then solves the full model, which reports
    it)."""
    if not applies(b):
        return None
    red = Reduced(b, zs)
    if red.model is None:
        return None
    m = red.model
    # the full hint (as :meth:`.cpsat.CpsatBackend.hint` writes it) on the free variables
    hint = m.model_proto.solution_hint
    hint.vars.extend(range(len(red.free)))
    hint.values.extend(b.scaled(start)[red.free].tolist())
    sol = b.solver(time_limit, rel_gap, abs_gap, bounds=False, phase=True)
    rec = b.recorder(False, red.expand)  # each solution as an event with its full values
    st = interrupt.run_waiting(lambda: sol.solve(m, rec), sol.stop_search)
    res, b.cp_status, b.cp_value, b.cp_bound = b.outcome(sol, st, red.expand)
    return res
