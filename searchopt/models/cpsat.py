"""Joint model of all agents in OR-Tools CP-SAT, integer-scaled (models/README.md, "CP-SAT").

Same variables and rows as the MILP (:mod:`searchopt.models.jointmodel`). x, z, y and u are
Booleans (u is integral at an optimum, README proof 1); a varying-P_D group value t_g becomes the
integer T_g = S t_g and its cut rows are rounded *outwards* (coefficients of x up, right-hand side
up), so the scaled model stays a relaxation. Objective coefficients are rounded to the nearest
integer of S c_j; for every 0/1 solution v

    c.v <= (round(S c).v + E) / S,   E = sum_j max(0, S c_j - round(S c_j)) + n_T <= n_terms,

(n_T = the T_g in the objective: an integer T_g can sit up to 1 below S t_g), so bound =
(CP-SAT bound + E) / S is a proven upper bound. The status is "optimal" only when
that bound and the evaluated objective agree within the tolerance (README, "CP-SAT rounding").
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
from ortools.sat.python import cp_model, cp_model_helper

from .. import interrupt
from ..budget import Budget
from ..problem import HorizonProblem
from ..result import SolveResult
from .common import Event, Master, solve_exact
from .cpsat_cuts import FirstLooks, first_look_rows
from .cpsat_phase import route_fixed
from .cpsat_split import SPLIT_AFTER, default_split, split_master
from .jointmodel import ModelData, Row, T, U

if TYPE_CHECKING:
    from .cpsat_lp import PartLP

Array = np.ndarray
Expand = Callable[[Any], Array]  # a reduced model's solution -> the full scaled vector
SCALE = 1e9  # S = SCALE / max |c_j|: E / S <= n_terms * max|c| / (2 SCALE)
ROUTE_PHASE = 0.2  # at most this share of the first master's time for the route-fixed phase
# all rows in CP-SAT's LP from the start (not lazily) up to this many route combinations (the
# product of the agents' route counts), constant P_D and no slew rows (:class:`CpsatBackend`);
# fitted: paper-2a-h3-rate's 30 gain, paper-4a-h3-rate's 540 lose (:func:`eager_rows`)
EAGER_COMBOS = 32
PHASE_HORIZON = 3  # the route-fixed phase without slew: one agent, at least this horizon


def _option(p: Any, k: str, v: Any) -> None:
    """One of ``Budget.options`` set on the CP-SAT parameters ``p``; bad names and values are
    refused with the option's name (CP-SAT's own errors do not name it)."""
    if not hasattr(p, k):
        raise ValueError(f"options: {k}: not a CP-SAT parameter")
    try:
        if isinstance(v, list):
            getattr(p, k).extend(v)
        elif k == "search_branching" and isinstance(v, str):
            setattr(p, k, getattr(cp_model, v))
        else:
            setattr(p, k, v)
    except (TypeError, ValueError, AttributeError) as e:
        raise ValueError(f"options: {k}: {v!r} is not a valid value") from e


class _Recorder(cp_model.CpSolverSolutionCallback):
    """Each improving solution as an :data:`~searchopt.models.common.Event` (unscaled values)."""

    def __init__(
        self, backend: CpsatBackend, bounds: bool = True, expand: Expand | None = None
    ) -> None:
        super().__init__()
        self.b, self.bounds, self.expand = backend, bounds, expand

    def on_solution_callback(self) -> None:
        b = self.b
        b.events.append(
            (
                time.perf_counter(),
                b.values(self.response_proto, self.expand),
                b.unscale(self.best_objective_bound) if self.bounds else None,
            )
        )


class CpsatBackend:
    """A :class:`~searchopt.models.common.Backend` over CP-SAT.

    The model is written straight into the proto, not through CpModel's expression API (which
    cost 2-3x the MILP's whole solve on the small instances; benchmarks/results/exact-tried.md):
    the variables copied from one proto per distinct domain, the decision strategy as compact
    proto text, the rows into the repeated fields. Variable j of
    :class:`~searchopt.models.jointmodel.ModelData` is proto variable j; with ``first_looks``
    the J10 rows' f variables follow (:mod:`.cpsat_cuts`, opt-in: slower in CP-SAT although its
    LP is tighter).

    ``route_phase`` (default: :func:`default_route_phase`): the first solve is the master with the
    hint's routes fixed, a "partial" master whose best plan the loop takes as its incumbent,
    lambda and next hint (:meth:`_route_fixed`; models/README.md "CP-SAT parameters"); with
    ``reduced_phase`` (default) on the model reduced to the fixed routes (:mod:`.cpsat_phase`,
    constant P_D).

    ``eager`` (default: :func:`eager_rows`): every row in CP-SAT's LP from its first solve
    (``add_lp_constraints_lazily`` false) instead of rows added as the LP violates them.

    ``root_cuts`` (default: :func:`default_root_cuts`): CP-SAT's cuts (``cut_level`` 1) or none
    (0).

    ``inprocessing`` (default: :func:`sat_inprocessing`): CP-SAT's SAT inprocessing (probing,
    vivification and clause minimisation at the root) on or off.

    ``split`` (default: after a route-fixed phase of more than
    :data:`~searchopt.models.cpsat_split.SPLIT_AFTER` deterministic seconds, where
    :func:`~searchopt.models.cpsat_split.default_split` allows it): the masters are solved part by
    part over the agents' routes, each part floored at the incumbent, ``Budget.threads`` parts
    at once (:func:`~searchopt.models.cpsat_split.jobs`; :mod:`.cpsat_split`).
    """

    def __init__(
        self,
        md: ModelData,
        budget: Budget,
        hint: Array | None = None,
        first_looks: bool = False,
        route_phase: bool | None = None,
        eager: bool | None = None,
        split: bool | None = None,
        inprocessing: bool | None = None,
        root_cuts: bool | None = None,
        reduced_phase: bool = True,
    ) -> None:
        self.md, self.budget = md, budget
        self.eager = eager_rows(md) if eager is None else eager
        self.inprocessing = sat_inprocessing(md) if inprocessing is None else inprocessing
        # the route-fixed first phase (:meth:`_route_fixed`)
        self.route_phase = default_route_phase(md) if route_phase is None else route_phase
        self.reduced_phase = reduced_phase  # the phase on the reduced model (.cpsat_phase)
        # decided before the phase runs (``route_phase`` is cleared once it has)
        self.root_cuts = (
            default_root_cuts(self.eager, self.route_phase) if root_cuts is None else root_cuts
        )
        # the hint phase (CP-SAT walks the hint before its search) off with two or more agents,
        # all rows at once and no route phase: there the LP search's first dive found the
        # optimum, and the walk cost a quarter of CP-SAT's time (small-2a-h2-rate, ten seeds:
        # deterministic time 0.046 -> 0.035; exact-tried.md, "sixth session"; paper-2a-h3-rate
        # with all rows, seeds 0-9: CPU 7.17 s with the walk, 5.09 without, eighth session). It
        # pays where the hint is a route phase's optimum (paper-1a-h3-rate: 0.065 -> 0.524
        # without it) and on the long searches with rows lazily (paper-4a-h3-rate)
        multi = md.problem.n_agents >= 2
        self.hint_limit = 0 if self.eager and multi and not self.route_phase else 1
        self.m = cp_model.CpModel()
        big = float(np.max(np.abs(md.c_reward))) if md.n else 0.0
        self.S = SCALE / (big if big > 0 else 1.0)
        # the J10 rows' variables f follow the joint model's (cpsat_cuts.py)
        self.fl = first_look_rows(md) if first_looks else FirstLooks(0, [], [])
        self.kind = np.concatenate([md.kind, np.full(self.fl.n_f, U)])
        self.is_t = self.kind == T
        ub = np.where(md.kind == T, np.ceil(self.S * md.ub), md.ub).astype(np.int64)
        ub = np.concatenate([ub, np.ones(self.fl.n_f, np.int64)])
        # the variables copied from one IntegerVariableProto per distinct domain (in C++: a
        # third of the time of parsing their text), the strategy as compact text
        dom: dict[int, Any] = {}
        for u in np.unique(ub).tolist():
            dom[u] = cp_model_helper.IntegerVariableProto()
            dom[u].domain.extend((0, u))
        self.m.model_proto.variables.extend([dom[u] for u in ub.tolist()])
        self.m.model_proto.merge_text_format(self._strategy(hint))
        self.add_rows(md.rows + self.fl.rows)
        self.err = 0.0
        self.obj = np.zeros(len(self.kind), np.int64)
        self.cp_status: Any = None
        self.cp_value = self.cp_bound = 0.0  # CP-SAT's last objective and bound (scaled, max)
        # the master split by routes after a long route-fixed phase (:mod:`.cpsat_split`)
        self.split = self.route_phase and default_split(md) if split is None else split
        self.split_auto = split is None  # then only after a long phase
        self.events: list[Event] = []
        self.solves: list[dict[str, float]] = []  # CP-SAT's own account of each master solve
        self.parts: list[dict[str, Any]] = []  # the split's parts (:mod:`.cpsat_split`)
        self.part_lp: PartLP | None = None  # the split's part LP, built on its first master
        self.lp_s = 0.0  # wall time in the split's part LPs (:mod:`.cpsat_lp`)

    def _strategy(self, hint: Array | None) -> str:
        """Decision order: the routes first (the LP is near-integral once they are fixed; README
        "Route branching"), each agent's hinted route before its others; then the tasks, hinted
        ones first, then by single-look reward (a greedy dive). Putting the look values u last
        (largest first) made no difference under LP branching.

        The default search (one LP-search worker, no options) never reaches the task part: its
        deterministic time was identical to the last digit with and without it (7 library
        instances x 3 seeds, exact-tried.md), so there the strategy lists the routes only (its
        text cost 1-8 ms); with more workers or any option (a fixed search, say) it is kept."""
        md = self.md
        zs = np.arange(md.z0, md.y0)
        pref = np.zeros(len(zs)) if hint is None else -hint[md.z0 : md.y0]
        order = zs[np.lexsort((pref, md.leaf_agent))]
        if (self.budget.threads or 1) > 1 or self.budget.options:
            gain = md.lt.gains(md.lt.w, 0, md.lt.n_cands)
            hx = np.zeros(len(gain)) if hint is None else hint[: md.lt.n_cands]
            order = np.concatenate([order, np.lexsort((-gain, -hx))])
        exprs = "".join(f"exprs{{vars:{j} coeffs:1}}" for j in order.tolist())
        return (
            "search_strategy{variable_selection_strategy:CHOOSE_FIRST "
            f"domain_reduction_strategy:SELECT_MAX_VALUE {exprs}}}"
        )

    def unscale(self, b: float) -> float:
        """A CP-SAT bound of the scaled objective as a bound of c.v (module docstring)."""
        return (b + self.err) / self.S

    def values(self, response: cp_model.CpSolverResponse, expand: Expand | None = None) -> Array:
        """The unscaled solution vector of a CP-SAT response; ``expand`` maps a reduced model's
        solution to the full scaled vector first (:mod:`.cpsat_phase`)."""
        s = response.solution
        return self.unscaled(np.fromiter(s, np.float64) if expand is None else expand(s))

    def unscaled(self, v: Array) -> Array:
        """The model's variables of a scaled proto vector ``v`` (T_g / S back to t_g)."""
        v = v[: self.md.n].copy()
        v[self.is_t[: self.md.n]] /= self.S
        return v

    def add_rows(self, rows: list[Row]) -> None:
        """Rows written into the proto's repeated fields: indices and (integer) coefficients of
        all rows become Python ints in one pass (per-row numpy calls and the text parser cost
        2.5x more on paper-2a-h3-rate); the rows of a T variable are scaled and rounded outwards
        (module docstring)."""
        if not rows:
            return
        kind, cons = self.kind, self.m.model_proto.constraints
        ptr = np.concatenate([[0], np.cumsum([len(r[0]) for r in rows])]).tolist()
        is_t = (kind[np.array([r[0][0] for r in rows])] == T).tolist()
        var = np.concatenate([r[0] for r in rows]).tolist()
        coef = np.rint(np.concatenate([r[1] for r in rows])).astype(np.int64).tolist()
        for i, (_, c, lo, hi) in enumerate(rows):
            lin = cons.add().linear
            lin.vars.extend(var[ptr[i] : ptr[i + 1]])
            if is_t[i]:  # t - sum a x <= b  ->  T - sum ceil(S a) x <= ceil(S b)
                lin.coeffs.extend([1, *np.floor(self.S * c[1:]).astype(np.int64).tolist()])
                lin.domain.extend((cp_model.INT_MIN, int(math.ceil(self.S * hi))))
            else:
                lin.coeffs.extend(coef[ptr[i] : ptr[i + 1]])
                lin.domain.extend(
                    (
                        cp_model.INT_MIN if math.isinf(lo) else int(lo),
                        cp_model.INT_MAX if math.isinf(hi) else int(hi),
                    )
                )

    def set_objective(self, c: Array) -> None:
        c = np.concatenate([c, np.zeros(self.fl.n_f)])
        sc = np.where(self.is_t, c, self.S * c)
        ic = np.rint(sc)
        # x, z, y, u: the rounding of S c_j; each integer T_g can sit up to 1 below S t_g (the
        # largest integer under its outward-rounded rows), so it adds |coefficient| to E
        self.err = float(np.maximum(sc - ic, 0.0)[~self.is_t].sum()) + float(
            np.abs(ic[self.is_t]).sum()
        )
        self.obj = ic.astype(np.int64)  # the scaled objective (maximised), for floors
        nz = np.flatnonzero(ic)
        self.m.clear_objective()
        obj = self.m.model_proto.objective
        obj.vars.extend(nz.tolist())
        obj.coeffs.extend((-ic[nz]).astype(np.int64).tolist())  # CP-SAT minimises: -max
        obj.scaling_factor = -1.0

    def solve(
        self, time_limit: float, start: Array | None, rel_gap: float, abs_gap: float
    ) -> Master:
        if self.route_phase and start is not None:
            self.route_phase = False  # once, on the first master's hint
            res = self._route_fixed(start, ROUTE_PHASE * time_limit, rel_gap, abs_gap)
            # a short phase says the master is short too: its parts would each pay a start
            if self.split_auto:
                self.split = self.split and self.solves[-1]["dtime"] > SPLIT_AFTER
            return res
        if self.split and start is not None:
            return split_master(self, time_limit, start, rel_gap, abs_gap)
        return self._run(time_limit, start, rel_gap, abs_gap)

    def _route_fixed(
        self, start: Array, time_limit: float, rel_gap: float, abs_gap: float
    ) -> Master:
        """The master with every agent's route fixed at the hint's (z's domain [1, 1]): a
        "partial" master (:class:`~searchopt.models.common.Master`), its solutions plans of the
        full model at least as good as the hint, its bound none (it is not one of the full
        master); the loop then solves the master again from its best plan."""
        zs = (self.md.z0 + np.flatnonzero(start[self.md.z0 : self.md.y0] > 0.5)).tolist()
        if self.reduced_phase:
            red = route_fixed(self, zs, start, time_limit, rel_gap, abs_gap)
            if red is not None:
                if red.status in ("error", "infeasible", "interrupted"):
                    return red
                return Master("partial", red.values, None)
        var = self.m.model_proto.variables
        for j in zs:
            var[j].domain[0] = 1
        try:
            res = self._run(time_limit, start, rel_gap, abs_gap, bounds=False, phase=True)
        finally:
            for j in zs:
                var[j].domain[0] = 0
        if res.status in ("error", "infeasible", "interrupted"):
            return res
        return Master("partial", res.values, None)

    def _run(
        self,
        time_limit: float,
        start: Array | None,
        rel_gap: float,
        abs_gap: float,
        bounds: bool = True,
        dtime: float | None = None,
        phase: bool = False,
    ) -> Master:
        """One CP-SAT solve of the model as it stands (its objective domain and variable
        domains included), at most ``dtime`` deterministic time; CP-SAT's own status is kept in
        ``self.cp_status`` (INFEASIBLE is a proof under an objective floor, :mod:`.cpsat_split`)."""
        self.hint(self.m, start)
        sol = self.solver(time_limit, rel_gap, abs_gap, bounds, dtime, phase=phase)
        rec = _Recorder(self, bounds)
        st = interrupt.run_waiting(lambda: sol.solve(self.m, rec), sol.stop_search)
        res, self.cp_status, self.cp_value, self.cp_bound = self.outcome(sol, st)
        return res

    def hint(self, m: cp_model.CpModel, start: Array | None) -> None:
        """``start`` (unscaled) as the solution hint of ``m`` (this model or a clone of it)."""
        m.clear_hints()  # (a reference taken before a clear is detached from the model)
        hint = m.model_proto.solution_hint  # (present, if empty, as CP-SAT has always had it)
        if start is not None:
            hv = self.scaled(start)
            hint.vars.extend(range(len(hv)))
            hint.values.extend(hv.tolist())

    def scaled(self, start: Array) -> Array:
        """``start`` (unscaled, the joint model's variables) as this proto's integer vector: the
        J10 variables filled in, each T_g = round(S t_g) (the inverse of :meth:`unscaled`)."""
        full = np.concatenate([start, self.fl.fill(start)])
        return np.rint(np.where(self.is_t, full * self.S, full)).astype(np.int64)

    def solver(
        self,
        time_limit: float,
        rel_gap: float,
        abs_gap: float,
        bounds: bool = True,
        dtime: float | None = None,
        workers: int | None = None,
        phase: bool = False,
    ) -> cp_model.CpSolver:
        """A CpSolver with the fitted parameters (``workers``: default the budget's threads;
        ``phase``: the route-fixed phase's, :meth:`_route_fixed`)."""
        sol = cp_model.CpSolver()
        p = sol.parameters
        p.num_workers = workers or self.budget.threads or 1
        if phase and self.md.n_slew_rows:
            # under slew the phase runs one worker whatever the threads: CP-SAT's 2-worker
            # portfolio took 14.2 s wall against 8.5 s on paper-4a-h3-slew-rate's phase (seed 0,
            # exact-tried.md, "eighth session (B)"), and with ``Budget.threads`` = k the split
            # after it runs k parts at once (:mod:`.cpsat_split`)
            p.num_workers = 1
        # fitted to the model (benchmarks/results/exact-tried.md, "CP-SAT"): one worker by
        # default, branching on the LP solution (the LP is near-integral once the routes are
        # fixed, so its dives find the optimum) over the full LP; no presolve (its probing
        # spent 4.8 s of a 5 s solve adding 1.4 M binary clauses; without probing it still took
        # half of the small instances' time and gained no search speed); the coupled plan's
        # hint completed briefly (it only gives F(lambda) = 0)
        p.linearization_level = 2
        p.cp_model_presolve = False
        p.cp_model_probing_level = 0
        if p.num_workers == 1:
            p.search_branching = cp_model.LP_SEARCH
            if phase:
                # with the routes fixed the search is a hunt for the phase's optimum (its bound
                # is near from the root on): branching by pseudo-costs reached and proved it in
                # fewer deterministic seconds on every slew seed tried (paper-4a-h3-slew-rate,
                # seeds 0-5: 37.8 -> 18.8 on the reduced model, 0-2 on the full one 16.5 ->
                # 11.7) and on the library's other phases (ten seeds each: tiny-2a-h2-slew-
                # reward 0.130 -> 0.075, small-2a-h2-slew-rate 0.205 -> 0.180, the one-agent
                # ones equal; exact-tried.md, "ninth session (D)")
                p.search_branching = cp_model.PSEUDO_COST_SEARCH
            # without presolve its one worker never uses the symmetries CP-SAT detects (same
            # deterministic time on the 13 library instances that close): 1-5 ms saved
            p.symmetry_level = 0
        elif "subsolvers" not in self.budget.options:
            # CP-SAT's portfolio workers lost to the one LP-branching worker (exact-tried.md):
            # that worker first, the other workers CP-SAT's LNS (which improve its incumbent)
            p.merge_text_format(
                'subsolver_params { name: "lp_search" search_branching: LP_SEARCH } '
                'subsolvers: "lp_search"'
            )
        p.add_lp_constraints_lazily = not self.eager
        p.use_sat_inprocessing = self.inprocessing
        if not self.root_cuts:
            p.cut_level = 0
        p.hint_conflict_limit = self.hint_limit
        p.relative_gap_limit = rel_gap
        p.absolute_gap_limit = abs_gap * self.S  # the objective is scaled by S
        p.random_seed = self.budget.seed
        p.log_search_progress = self.budget.log
        p.max_time_in_seconds = max(time_limit, 1e-3)
        p.catch_sigint_signal = False  # its own handler aborts when the solve runs in a thread
        for k, v in self.budget.options.items():
            _option(p, k, v)
        if dtime is not None:
            p.max_deterministic_time = dtime
        if bounds:
            sol.best_bound_callback = lambda b: self.events.append(
                (time.perf_counter(), None, self.unscale(b))
            )
        return sol

    def recorder(
        self, bounds: bool = True, expand: Expand | None = None
    ) -> cp_model.CpSolverSolutionCallback:
        """The callback that records each improving solution as an event (``expand``: as in
        :meth:`values`)."""
        return _Recorder(self, bounds, expand)

    def outcome(
        self, sol: cp_model.CpSolver, st: Any, expand: Expand | None = None
    ) -> tuple[Master, Any, float, float]:
        """A finished solve as a Master with CP-SAT's status, objective and bound (scaled,
        maximised); CP-SAT's own account of it appended to ``self.solves``; ``expand`` maps a
        reduced model's solution to the full scaled vector (:mod:`.cpsat_phase`)."""
        r = sol.response_proto
        self.solves.append(
            {
                "wall_s": r.wall_time,
                "dtime": r.deterministic_time,
                "branches": r.num_branches,
                "lp_iterations": r.num_lp_iterations,
                "inprocessing": float(sol.parameters.use_sat_inprocessing),
                "cut_level": float(sol.parameters.cut_level),
            }
        )
        cp = (st, r.objective_value, r.best_objective_bound)
        if st == cp_model.INFEASIBLE:
            return (Master("infeasible", None, None, "the CP-SAT model is infeasible"), *cp)
        if st not in (cp_model.OPTIMAL, cp_model.FEASIBLE, cp_model.UNKNOWN):
            return (Master("error", None, None, f"CP-SAT ended with {sol.status_name(st)}"), *cp)
        vals = self.values(r, expand) if st != cp_model.UNKNOWN else None
        bound = self.unscale(r.best_objective_bound) if st != cp_model.UNKNOWN else None
        status = "optimal" if st == cp_model.OPTIMAL else "time_limit"
        return (Master("interrupted" if interrupt.requested() else status, vals, bound), *cp)


def eager_rows(md: ModelData) -> bool:
    """Whether CP-SAT gets every row in its LP at once: constant P_D, no slew rows and at most
    :data:`EAGER_COMBOS` route combinations. With rows added lazily the root LP is solved 30-40
    times as its violated rows come in (50 at a time); on short searches one LP with all rows
    costs less (the one-agent instances' CP-SAT deterministic time about halves; sixth
    session). Without SAT inprocessing (:func:`sat_inprocessing`) paper-2a-h3-rate's search
    (30 combinations) became short enough too: with all rows and no cuts
    (:func:`default_root_cuts`) its CPU time over seeds 0-19 fell from 12.04 to 7.43 s, lower
    in 19 of the 20 seeds. Where the search stays long (paper-4a-h3-rate's 540 combinations:
    three times the CPU time with all rows, seeds 0-3), under slew for its thousands of slew
    rows, and with varying P_D for re-solving each OA round, every node LP or round pays for
    the full row set; the threshold between paper-2a and paper-4a is fitted
    (benchmarks/results/exact-tried.md, "CP-SAT within 3x, eighth session (A)")."""
    if md.n_slew_rows or np.any(md.kind == T):
        return False
    return int(np.prod(np.bincount(md.leaf_agent).astype(float))) <= EAGER_COMBOS


def default_root_cuts(eager: bool, route_phase: bool) -> bool:
    """Whether CP-SAT adds its cuts (``cut_level`` 1): not when every row is in the LP at once
    and no route phase runs. There the search is a hunt for the optimum (its proof is
    immediate once found), and the cuts CP-SAT adds at the root changed which plans the LP
    dives reach without shortening them: paper-2a-h3-rate with all rows, seeds 0-9, CPU 5.09 ->
    3.73 s (deterministic time 2.93 -> 2.17); the cuts at the root are the ones that matter
    (only_add_cuts_at_level_zero: the same 2.93). After a route phase the master is mostly the
    proof and the cuts pay (small-1a-h4-reward, seeds 0-5: 1.41 -> 1.98 s without them). The
    other instances without a phase and with all rows spent the same deterministic time either
    way (fitted on paper-2a-h3-rate; exact-tried.md, "CP-SAT within 3x, eighth session (A)")."""
    return not eager or route_phase


def sat_inprocessing(md: ModelData) -> bool:
    """Whether CP-SAT runs its SAT inprocessing (probing, vivification, clause minimisation,
    run at the root): only under slew rows. Elsewhere the LP search returned to the root after
    about every other branch to run it (paper-2a-h3-rate seed 0: 6 174 returns in 11 680
    branches; 11 in 4 086 without it) and it bought no search: without it CP-SAT's CPU time
    over seeds 0-3 fell by 19 % on paper-2a-h3-rate and 26 % on paper-4a-h3-rate (deterministic
    time 2.00 -> 1.17, 6.51 -> 4.15); the short searches spent the same deterministic time
    (it never ran there). Under slew it stays: tiny-2a-h2-slew-reward 0.080 -> 0.106, and the
    slew instance's split masters were not re-measured (exact-tried.md, "CP-SAT within 3x,
    eighth session (A)")."""
    return md.n_slew_rows > 0


def default_route_phase(md: ModelData) -> bool:
    """Whether CP-SAT's first solve is the route-fixed phase: under slew, or with one agent, a
    horizon of at least :data:`PHASE_HORIZON` and every row at once (:func:`eager_rows`).

    Under slew GBMPS's schedules are far below the route-fixed optima, and CP-SAT found its own
    hint's routes' optimum in a tenth of its full solve (exact-tried.md, "CP-SAT within 3x,
    fifth session"). With one agent the hint's route is one of at most :data:`EAGER_COMBOS`,
    the phase's LP with all rows is near-integral, and its optimum as hint and lambda leaves the
    full master little but the proof (paper-1a-h3-rate's root LP is the optimum): CP-SAT's
    deterministic time over ten seeds 0.113 -> 0.065 there, small-1a-h4-reward 0.291 -> 0.134.
    Over one or two steps the coupled schedule was already the optimum (small-1a-h2-rate,
    tiny-1a-h1-reward) and the second CP-SAT start only cost 2-8 ms; with two agents it cost
    more than it saved (small-2a-h1-reward; exact-tried.md, "sixth session")."""
    if md.n_slew_rows:
        return True
    return md.problem.n_agents == 1 and md.problem.horizon >= PHASE_HORIZON and eager_rows(md)


def solve(problem: HorizonProblem, budget: Budget) -> SolveResult:
    """Registry entry: the joint model in CP-SAT with the coupled plan as hint."""
    res, backend = solve_exact(
        problem, budget, "cpsat", lambda md, start: CpsatBackend(md, budget, md.encode(start))
    )
    return res.with_info(scale=backend.S, rounding_error_bound=backend.err / backend.S)
