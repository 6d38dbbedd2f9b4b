"""CP-SAT's master split by the agents' routes, each part floored at the incumbent.

Under slew the compact LP mixes routes (models/README.md, "Known limitations"), and CP-SAT's
one LP-search worker spends its time on the bound, not on the optimum: on paper-4a-h3-slew-rate
the master started from the optimum itself, with lambda at its rate, took 58.7 deterministic
seconds to prove it (the whole master from the route-fixed phase: 55.8). With one agent's route
fixed the LP mixes less, so the master is solved as route branching over CP-SAT solves
(benchmarks/results/exact-tried.md, "CP-SAT within 3x, seventh session"):

* the parts are the routes r of the agent with the most routes (z_ar's domain [1, 1]); a part
  not closed within :data:`SPLIT_DTIME` deterministic seconds is split again by the next agent's
  routes (agents by falling route count), the last agent's parts without a limit;
* every part is floored at the incumbent: the scaled objective sum_j round(S c_j) v_j must be at
  least V + 1, V that of the best plan so far (the hint's, raised by every solution found), so
  CP-SAT looks for better plans only; INFEASIBLE then proves every plan of the part at most V;
* the master's bound is the largest part bound: V at the part's solve when it is refuted, else
  max(V, CP-SAT's bound) (plans below the floor are at most V), each unscaled as in
  :mod:`.cpsat` (+ E, / S). The parts cover the master (every plan flies one route of each
  agent), so that maximum bounds the master; a part left unsolved at the time limit has no
  bound, and the master's bound is then none.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import numpy as np
from ortools.sat.python import cp_model

from .common import Master
from .jointmodel import ModelData, T

if TYPE_CHECKING:
    from .cpsat import CpsatBackend

Array = np.ndarray
SPLIT_AFTER = 1.0  # split the master when the route-fixed phase took more deterministic time
# a part open after this much deterministic time is split again (fitted on the slew instance:
# 0.5 / 1 / 2 / 4 gave 28.9 / 27.4 / 32.1 / 39.5 deterministic time, seed 0)
SPLIT_DTIME = 1.0


def default_split(md: ModelData) -> bool:
    """Two or more agents, slew rows and constant P_D (OA rounds need the master's own
    solution, which a floored part does not return)."""
    return md.problem.n_agents >= 2 and md.n_slew_rows > 0 and not np.any(md.kind == T)


def split_master(
    b: CpsatBackend, time_limit: float, start: Array, rel_gap: float, abs_gap: float
) -> Master:
    """The master solved part by part (module docstring); ``start`` is the incumbent."""
    md = b.md
    order = np.argsort(-np.bincount(md.leaf_agent), kind="stable").tolist()
    hv = np.concatenate([start, b.fl.fill(start)])
    var, dom = b.m.model_proto.variables, b.m.model_proto.objective.domain
    deadline = time.perf_counter() + time_limit
    st: dict[str, Any] = {"best": int(np.dot(b.obj, np.rint(hv).astype(np.int64)))}
    st.update(values=None, stop="")

    def part(fixed: list[int], depth: int) -> float | None:
        """The scaled bound of the master with the z in ``fixed`` at 1 (None: not proven)."""
        left = deadline - time.perf_counter()
        if st["stop"] or left <= 0:
            st["stop"] = st["stop"] or "time_limit"
            return None
        floor = int(st["best"])
        dom.extend([cp_model.INT_MIN, -(floor + 1)])  # CP-SAT minimises -sum round(S c) v
        for j in fixed:
            var[j].domain[0] = 1
        last = depth == len(order)
        try:
            res = b._run(
                left,
                start if all(hv[j] > 0.5 for j in fixed) else None,
                rel_gap,
                abs_gap,
                bounds=False,
                dtime=None if last else SPLIT_DTIME,
            )
        finally:
            for j in fixed:
                var[j].domain[0] = 0
            dom.clear()
        if res.values is not None and b.cp_value > st["best"]:
            st["best"], st["values"] = int(round(b.cp_value)), res.values
        if b.cp_status == cp_model.INFEASIBLE:
            return float(floor)
        if b.cp_status == cp_model.OPTIMAL:
            return max(float(floor), b.cp_bound)
        if res.status in ("interrupted", "error") or last:
            st["stop"] = "interrupted" if res.status == "interrupted" else "time_limit"
            return None
        leaves = np.flatnonzero(md.leaf_agent == order[depth])
        return _top([part([*fixed, md.z0 + int(r)], depth + 1) for r in leaves])

    top = _top([part([md.z0 + int(r)], 1) for r in np.flatnonzero(md.leaf_agent == order[0])])
    if top is None:
        return Master(st["stop"] or "time_limit", st["values"], None)
    return Master("optimal", st["values"], b.unscale(top))


def _top(bounds: list[float | None]) -> float | None:
    """The bound of a set of parts covering a node: their maximum, none if one is open."""
    return None if any(x is None for x in bounds) else max(x for x in bounds if x is not None)
