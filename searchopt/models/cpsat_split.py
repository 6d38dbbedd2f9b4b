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
* a part first gets the bound of its LP (:mod:`.cpsat_lp`: OR-Tools' glop on the same rows,
  routes fixed, warm-started part to part, or the reduced-cost bound of its parent's LP): a
  part whose bound is below V + 1 is refuted without a CP-SAT start (the same claim as an
  INFEASIBLE, its bound V); any other part of an agent before the last is split at once (a
  CP-SAT try there was mostly stopped and thrown away), so CP-SAT solves only route
  combinations of all agents the LP leaves open, without a limit. Without an LP bound (varying
  P_D, or glop not optimal) a part gets its CP-SAT try as above. The route combinations are
  solved with CP-SAT's presolve (:data:`LEAF_PRESOLVE`). On paper-4a-h3-slew-rate (seeds 0-2)
  101 of 111 parts were refuted or split by their LP, CP-SAT solved 10 route combinations, and
  the loop's deterministic time fell from 92.3 to 51.9, with the presolve to 32.3 (CP-SAT 23.5-
  25.2 s wall against 50.2 s; exact-tried.md, "CP-SAT within 3x, ninth session (C)");
* the parts are independent given their floors, so with ``Budget.threads`` = k they run k at
  a time (threads; CP-SAT releases the GIL), each on its own model copy with one LP-search
  worker, instead of one part on CP-SAT's k-worker portfolio (which took 14.2 s wall for the
  8.5 s one-worker route-fixed phase). A part's floor is the V known when it starts (a plan
  found by a running part raises the floors of the parts started after it), so its
  refutation proves it at most that V, which is at most the final one; the parts of a part
  split are queued first, as the one-at-a-time order (depth first) has them. While every
  slot is busy the LP work of the queued parts goes on (the first part in the queue that is
  not left to CP-SAT: refuted, split, or its LP solved), out of that order. The default is
  one part at a time (:func:`jobs`), while HiGHS runs one thread.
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
from .cpsat_lp import part_lp
from .jointmodel import ModelData, T

if TYPE_CHECKING:
    from .cpsat import CpsatBackend

Array = np.ndarray
SPLIT_AFTER = 1.0  # split the master when the route-fixed phase took more deterministic time
# a part open after this much deterministic time is split again (fitted on the slew instance:
# 0.5 / 1 / 2 / 4 gave 28.9 / 27.4 / 32.1 / 39.5 deterministic time, seed 0)
SPLIT_DTIME = 1.0
# CP-SAT's presolve (probing still off) on the parts with every agent's route fixed: it removes
# the other routes' variables and rows (the slew instance's ten such parts, seeds 0-2: see
# exact-tried.md, "ninth session (C)"); elsewhere off, as fitted in :mod:`.cpsat`
LEAF_PRESOLVE = True
PART_LP = True  # the parts' LP bounds (:mod:`.cpsat_lp`); a part the LP does not refute is
# split at once, CP-SAT solving only the last agent's parts: on the slew instance (seeds 0-2)
# 51.9 dtime against 55.5 with a CP-SAT try where the LP bound was within 0.05 or 0.1 (of the
# largest reward coefficient) of the floor (exact-tried.md, "ninth session (C)")


def default_split(md: ModelData) -> bool:
    """Two or more agents, slew rows and constant P_D (OA rounds need the master's own
    solution, which a floored part does not return)."""
    return md.problem.n_agents >= 2 and md.n_slew_rows > 0 and not np.any(md.kind == T)


def jobs(b: CpsatBackend) -> int:
    """How many parts run at once: the budget's threads (default one, as CP-SAT's workers).

    Two at a time on this 2-core machine shared with other jobs (load 2.4-4.7) cost more wall
    time than one: CP-SAT 80.2 / 60.8 and 108.2 / 98.9 s against 61.9 / 65.0 and 76.8 / 75.9 s
    (exact-tried.md, "eighth session (B)"), so the cores are not taken by default. With the
    part LPs (run in the calling thread, beside the two CP-SAT parts) two at a time still gave
    no gain there while they waited for a free slot (23.9 / 20.2 / 17.7 s against 17.2 / 19.8
    / 18.9 s on the split of the slew instance's seeds 0-2); with the LP work going on while
    both slots are busy the split took 12.9 / 12.3 / 10.7 s against 21.2 / 18.6 / 16.7 s one at
    a time (load 1.4-1.9; "ninth session (C)"). Not the default: the MILP runs one thread."""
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
    lp = part_lp(b) if PART_LP else None
    if lp is not None:
        lp.set_objective(b.obj)
    # parts to solve, the next first: (routes fixed, a bound or None, whose LP was solved)
    todo: collections.deque[tuple[tuple[int, ...], float | None, bool]] = collections.deque()
    kid_bounds: dict[tuple[int, ...], list[float]] = {}  # reduced-cost bounds of a part's parts

    def nxt(fixed: tuple[int, ...]) -> list[int]:
        """The z indices of the next agent's routes below a part (none below the last agent)."""
        if len(fixed) == len(order):
            return []
        return (md.z0 + np.flatnonzero(md.leaf_agent == order[len(fixed)])).tolist()

    def children(fixed: tuple[int, ...], at: int = 0) -> None:
        """The part's parts by the next agent's routes, queued at ``at`` (first: depth first;
        leaf order), each with the reduced-cost bound of the part's LP."""
        kb = kid_bounds.pop(fixed, None)
        for i, j in enumerate(nxt(fixed)):
            todo.insert(at + i, ((*fixed, j), None if kb is None else kb[i], False))

    def refutes(lb: float | None) -> bool:
        """Whether a part's LP bound proves it holds no plan above the incumbent (cpsat_lp: the
        scaled objective is integral, so below V + 1 means at most V)."""
        return lb is not None and lb < best + 1

    def needs_cpsat(t: tuple[tuple[int, ...], float | None, bool]) -> bool:
        """Whether a queued part is left to CP-SAT: its LP solved (or none) and not refuting
        it, and of the last agent or without a finite bound."""
        fixed, lb, solved = t
        if refutes(lb):
            return False
        if lp is not None and not solved:
            return False
        return lb is None or not math.isfinite(lb) or len(fixed) == len(order)

    def settle(i: int) -> bool:
        """todo[i] by its LP where it can be: refuted (dropped) or split (its parts in its
        place), True; else False, its LP bound kept with it for CP-SAT."""
        nonlocal top
        fixed, lb, solved = todo[i]
        if lp is not None and not solved and not refutes(lb):
            again = lp.reuse(fixed)  # the last LP's duals may refute it already
            if refutes(again):
                lb = again
            else:
                lb = part_bound(fixed)
                todo[i] = (fixed, lb, True)
        if refutes(lb):
            del todo[i]
            kid_bounds.pop(fixed, None)
            note(fixed, best, True, 0.0, lb, False)
            top = max(top, float(best))
            return True
        if lb is not None and math.isfinite(lb) and len(fixed) < len(order):
            del todo[i]
            note(fixed, best, False, 0.0, lb, False)
            children(fixed, i)  # a CP-SAT try here was mostly stopped and thrown away
            return True
        return False

    def part_bound(fixed: tuple[int, ...]) -> float:
        assert lp is not None
        t = time.perf_counter()
        lp.s.SetTimeLimit(max(1, int(1000 * (deadline - t))))  # stopped: no bound, no claim
        lb, kid_bounds[fixed] = lp.bound(fixed, nxt(fixed))
        b.lp_s += time.perf_counter() - t
        return lb

    if lp is not None:
        part_bound(())  # the root LP: the first agent's parts' reduced-cost bounds
    children(())
    running: dict[
        Future[tuple[Master, Any, float, float]], tuple[tuple[int, ...], int, float | None]
    ] = {}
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

    def note(
        fixed: tuple[int, ...], floor: int, closed: bool, dt: float, lb: float | None, cp: bool
    ) -> None:
        """A part in ``b.parts``: by CP-SAT (``cpsat``), else refuted or split by its LP."""
        b.parts.append(
            {"fixed": fixed, "floor": floor, "closed": closed, "dtime": dt, "lp": lb, "cpsat": cp}
        )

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
                    if settle(0):
                        continue
                    fixed, lb, _ = todo.popleft()
                    last = len(fixed) == len(order)
                    m = models.get()
                    b.hint(m, start if all(hv[j] > 0.5 for j in fixed) else None)
                    sol = b.solver(
                        left, rel_gap, abs_gap, False, None if last else SPLIT_DTIME, workers=1
                    )
                    if last and LEAF_PRESOLVE:  # every route fixed: presolve drops the others'
                        sol.parameters.cp_model_presolve = True
                    f = pool.submit(run, m, sol, fixed, best)
                    running[f], solvers[f] = (fixed, best, lb), sol
                if not running:
                    break
                # every slot busy: the LP work of the parts queued goes on meanwhile (k > 1)
                more = n_jobs > 1 and not stop and len(running) == n_jobs
                i = next((i for i, t in enumerate(todo) if not needs_cpsat(t)), -1) if more else -1
                done, _ = wait(
                    running,
                    timeout=0.0 if i >= 0 else interrupt.POLL_S,
                    return_when=FIRST_COMPLETED,
                )
                if not done and i >= 0:
                    settle(i)
                    continue
                for f in done:
                    (fixed, floor, lb), sol = running.pop(f), solvers.pop(f)
                    res, st, value, bound = f.result()
                    closed = st in (cp_model.INFEASIBLE, cp_model.OPTIMAL)
                    dt = sol.response_proto.deterministic_time
                    note(fixed, floor, closed, dt, lb, True)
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
                        children(fixed)
                    if closed:
                        kid_bounds.pop(fixed, None)
                if stop:
                    todo.clear()
        except BaseException:
            cancel()  # the running parts end before the pool waits for them
            raise
    if stop or not math.isfinite(top):
        return Master(stop or "time_limit", values, None)
    return Master("optimal", values, b.unscale(top))
