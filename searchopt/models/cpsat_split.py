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
  bound, and the master's bound is then none;
* the parts are independent given their floors, so with ``Budget.threads`` = k they run k at
  a time (threads; CP-SAT releases the GIL), each on its own model copy with one LP-search
  worker, instead of one part on CP-SAT's k-worker portfolio (which took 14.2 s wall for the
  8.5 s one-worker route-fixed phase). A part's floor is the V known when it starts (a plan
  found by a running part raises the floors of the parts started after it), so its
  refutation proves it at most that V, which is at most the final one; the parts of a part
  split are queued first, as the one-at-a-time order (depth first) has them. The default is
  one part at a time (:func:`jobs`), the same solves as before, while HiGHS runs one thread.
"""

from __future__ import annotations

import collections
import math
import queue
import time
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from typing import TYPE_CHECKING, Any

import numpy as np
from ortools.sat.python import cp_model

from .. import interrupt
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


def jobs(b: CpsatBackend) -> int:
    """How many parts run at once: the budget's threads (default one, as CP-SAT's workers).

    Two at a time on this 2-core machine shared with other jobs (load 2.4-4.7) cost more wall
    time than one: CP-SAT 80.2 / 60.8 and 108.2 / 98.9 s against 61.9 / 65.0 and 76.8 / 75.9 s
    (exact-tried.md, "eighth session (B)"), so the cores are not taken by default."""
    return b.budget.threads or 1


def split_master(
    b: CpsatBackend, time_limit: float, start: Array, rel_gap: float, abs_gap: float
) -> Master:
    """The master solved part by part (module docstring); ``start`` is the incumbent."""
    md = b.md
    order = np.argsort(-np.bincount(md.leaf_agent), kind="stable").tolist()
    hv = np.concatenate([start, b.fl.fill(start)])
    deadline = time.perf_counter() + time_limit
    n_jobs = max(1, jobs(b))
    # one model per running part (its own domains and hint); one CP-SAT worker each
    models: queue.SimpleQueue[cp_model.CpModel] = queue.SimpleQueue()
    for k in range(n_jobs):
        models.put(b.m if k == 0 else b.m.clone())
    best = int(np.dot(b.obj, np.rint(hv).astype(np.int64)))
    values: Array | None = None
    stop, top = "", -math.inf
    todo: collections.deque[tuple[int, ...]] = collections.deque(
        [(md.z0 + int(r),) for r in np.flatnonzero(md.leaf_agent == order[0])]
    )
    running: dict[Future[tuple[Master, Any, float, float]], tuple[tuple[int, ...], int]] = {}
    solvers: dict[Future[Any], cp_model.CpSolver] = {}

    def run(m: cp_model.CpModel, sol: cp_model.CpSolver, fixed: tuple[int, ...], floor: int) -> Any:
        var, dom = m.model_proto.variables, m.model_proto.objective.domain
        dom.extend([cp_model.INT_MIN, -(floor + 1)])  # CP-SAT minimises -sum round(S c) v
        for j in fixed:
            var[j].domain[0] = 1
        try:
            return b.outcome(sol, sol.solve(m, b.recorder(False)))
        finally:
            for j in fixed:
                var[j].domain[0] = 0
            dom.clear()
            models.put(m)

    def cancel() -> None:
        for sol in list(solvers.values()):
            sol.stop_search()

    with ThreadPoolExecutor(n_jobs) as pool, interrupt.solving(cancel):
        try:
            while todo or running:
                while todo and len(running) < n_jobs and not stop:
                    left = deadline - time.perf_counter()
                    if left <= 0 or interrupt.requested():
                        stop = "interrupted" if interrupt.requested() else "time_limit"
                        break
                    fixed = todo.popleft()
                    last = len(fixed) == len(order)
                    m = models.get()
                    b.hint(m, start if all(hv[j] > 0.5 for j in fixed) else None)
                    sol = b.solver(
                        left, rel_gap, abs_gap, False, None if last else SPLIT_DTIME, workers=1
                    )
                    f = pool.submit(run, m, sol, fixed, best)
                    running[f], solvers[f] = (fixed, best), sol
                if not running:
                    break
                done, _ = wait(running, timeout=interrupt.POLL_S, return_when=FIRST_COMPLETED)
                for f in done:
                    (fixed, floor), sol = running.pop(f), solvers.pop(f)
                    res, st, value, bound = f.result()
                    closed = st in (cp_model.INFEASIBLE, cp_model.OPTIMAL)
                    dt = sol.response_proto.deterministic_time
                    b.parts.append({"fixed": fixed, "floor": floor, "closed": closed, "dtime": dt})
                    if res.values is not None and value > best:
                        best, values = int(round(value)), res.values
                    if st == cp_model.INFEASIBLE:
                        top = max(top, float(floor))
                    elif st == cp_model.OPTIMAL:
                        top = max(top, float(floor), bound)
                    elif res.status in ("interrupted", "error") or len(fixed) == len(order):
                        stop = stop or (
                            "interrupted" if res.status == "interrupted" else "time_limit"
                        )
                        cancel()
                    elif not stop:  # open: split by the next agent's routes, solved next
                        nxt = np.flatnonzero(md.leaf_agent == order[len(fixed)])[::-1]
                        todo.extendleft((*fixed, md.z0 + int(r)) for r in nxt)
                if stop:
                    todo.clear()
        except BaseException:
            cancel()  # the running parts end before the pool waits for them
            raise
    if stop or not math.isfinite(top):
        return Master(stop or "time_limit", values, None)
    return Master("optimal", values, b.unscale(top))
