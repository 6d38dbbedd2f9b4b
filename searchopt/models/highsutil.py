"""HiGHS helpers shared by route branching (:mod:`searchopt.models.routebb`) and its
route-fixed problems (:mod:`searchopt.models.leafsolve`): quiet seeded single-thread objects,
column-wise models, time limits, and runs a signal can stop (:mod:`searchopt.interrupt`)."""

from __future__ import annotations

import math
import os
import sys
import time
from typing import Any

import highspy
import numpy as np
import scipy.sparse as sp

from .. import interrupt
from ..budget import Budget
from .jointmodel import ModelData, Row, X, Z

Array = np.ndarray
INF = highspy.kHighsInf
FEAS_TOL = 1e-9  # the OA rows need it (milp.FEAS_TOL)


def matrix(rows: list[Row], n: int) -> tuple[sp.csr_matrix, Array, Array]:
    """(A, lo, hi) of the rows lo <= A v <= hi, HiGHS's infinity for open sides."""
    if not rows:
        return sp.csr_matrix((0, n)), np.zeros(0), np.zeros(0)
    ri = np.repeat(np.arange(len(rows)), [len(r[0]) for r in rows])
    ci = np.concatenate([r[0] for r in rows]).astype(np.int64)
    v = np.concatenate([r[1] for r in rows]).astype(float)
    a = sp.csr_matrix((v, (ri, ci)), shape=(len(rows), n))
    lo = np.array([-INF if math.isinf(r[2]) else r[2] for r in rows], float)
    hi = np.array([INF if math.isinf(r[3]) else r[3] for r in rows], float)
    return a, lo, hi


def new_highs() -> highspy.Highs:
    """A Highs object; the banner its first construction prints on fd 1 goes to /dev/null
    (stdout carries `solve --json`)."""
    sys.stdout.flush()
    saved, null = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        h = highspy.Highs()
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)
    h.HandleUserInterrupt = True  # cancelSolve() (a signal, searchopt.interrupt) stops a run
    return h


def run(h: highspy.Highs) -> None:
    """h.run() in a worker thread so that a signal stops it (searchopt.interrupt)."""
    interrupt.run_waiting(h.run, h.cancelSolve)


def configured(budget: Budget, mip: bool) -> highspy.Highs:
    """A quiet, single-thread Highs with the budget's seed and the feasibility tolerances."""
    h = new_highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("random_seed", budget.seed)
    h.setOptionValue("threads", 1)
    h.setOptionValue("primal_feasibility_tolerance", FEAS_TOL)
    if mip:
        h.setOptionValue("mip_feasibility_tolerance", FEAS_TOL)
    return h


def pass_model(
    h: highspy.Highs,
    rows: list[Row],
    cost: Array,
    ub: Array,
    integrality: list[highspy.HighsVarType] | None = None,
) -> None:
    """max cost.v over 0 <= v <= ub and the rows, handed to ``h`` as one column-wise model."""
    n = len(cost)
    a, lo, hi = matrix(rows, n)
    a = a.tocsc()
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, a.shape[0]
    lp.col_cost_, lp.sense_ = cost, highspy.ObjSense.kMaximize
    lp.col_lower_, lp.col_upper_ = np.zeros(n), ub
    lp.row_lower_, lp.row_upper_ = lo, hi
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_, lp.a_matrix_.index_, lp.a_matrix_.value_ = a.indptr, a.indices, a.data
    if integrality is not None:
        lp.integrality_ = integrality
    h.passModel(lp)


def joint(md: ModelData, integer: bool, budget: Budget) -> highspy.Highs:
    """The joint model (objective 0 until set) as an LP, or as a MIP over x and z."""
    h = configured(budget, integer)
    h.setOptionValue("presolve", "off" if not integer else "choose")
    integrality = None
    if integer:
        ik, ck = highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous
        integrality = [ik if k in (X, Z) else ck for k in md.kind]
    pass_model(h, md.rows, np.zeros(md.n), md.ub.astype(float), integrality)
    return h


def option(h: highspy.Highs, name: str, val: Any) -> None:
    """One of ``Budget.options`` set on ``h``; an unknown name or a bad value is refused."""
    if h.setOptionValue(name, val) != highspy.HighsStatus.kOk:
        raise ValueError(f"options: {name}: not a HiGHS option, or {val!r} is not a valid value")


def limit(h: highspy.Highs, deadline: float, mip: bool = False) -> None:
    """HiGHS's LP time limit counts from the object's creation (add the run time so far), its
    MIP time limit from the start of each run (measured, HiGHS 1.16: adding the run time there
    let the third route-fixed MIP of the slew instance run 12 s on a 3 s budget)."""
    left = max(deadline - time.perf_counter(), 1e-3)
    h.setOptionValue("time_limit", left if mip else h.getRunTime() + left)
