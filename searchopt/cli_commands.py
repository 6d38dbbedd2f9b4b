"""The subcommands ``simulate | instance | solve | evaluate | solvers`` (parsed by searchopt.cli).

Each validates its input at the boundary (a :class:`~searchopt.cli_io.CliError` names file,
field and reason) before any work, runs, and prints its result (``--json``: one JSON object).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from . import interrupt
from .cli_io import (
    PROG,
    CliError,
    _atomic_write,
    _dump_json,
    _fmt,
    _limits,
    _load_plan,
    _load_problem,
    _one_line,
    _print_json,
)
from .config import Scenario, load_scenario, validation_error

MAX_AGENTS = 16
OUT_FILES = ("metrics.json", "snapshot.png", "cdp.png")


def _usable(name: str) -> bool:
    """True if the solver behind solver or planner ``name`` can run here."""
    from .registry import PLANNERS, SOLVERS

    entry = SOLVERS.get(name) or SOLVERS[PLANNERS[name].solver]
    return entry.available()


def _scenario(args: argparse.Namespace) -> Scenario:
    """The scenario file with the command line's --planner/--agents/--seed applied."""
    from .registry import planner_names

    sc = load_scenario(args.scenario)
    f = args.scenario
    if args.agents is not None and not 1 <= args.agents <= MAX_AGENTS:
        raise CliError(f, "--agents", f"must be between 1 and {MAX_AGENTS}, got {args.agents}")
    if args.seed is not None and args.seed < 0:
        raise CliError(f, "--seed", f"must be >= 0, got {args.seed}")
    planner = getattr(args, "planner", None)
    name = planner or sc.planner.name
    field = "--planner" if planner else "planner.name"
    if name not in planner_names():
        raise CliError(
            f, field, f"unknown planner {name!r}; choose from {', '.join(planner_names())}"
        )
    if not _usable(name):
        raise CliError(f, field, f"planner {name!r} is not available (backend not installed)")
    over: dict[str, dict[str, Any]] = {"planner": {"name": name}}
    if args.agents is not None:
        over["uav"] = {"agents": args.agents}
    if args.seed is not None:
        over["mission"] = {"seed": args.seed}
    try:
        sc = sc.with_overrides(**over)
    except ValidationError as e:
        raise validation_error(f, e) from None
    from .limits import LimitError, check_scenario

    try:
        check_scenario(sc, _limits(args))
    except LimitError as e:
        raise CliError(f, e.field, e.reason) from None
    return sc


def cmd_simulate(args: argparse.Namespace) -> int:
    """Run one receding-horizon mission; print its metrics, optionally save plots."""
    from .simulation import simulate

    sc = _scenario(args)
    # mid-mission by default, as the paper's Figure 3 (at the end the clouds are searched out)
    at = sc.mission.duration_s / 2 if args.snapshot_at is None else args.snapshot_at
    if not (math.isfinite(at) and at >= 0):
        raise CliError(args.scenario, "--snapshot-at", f"must be a time >= 0 s, got {at}")
    out = Path(args.out) if args.out else None
    outset = None
    if out is not None:
        from .output import OutputSet

        outset = OutputSet(out, OUT_FILES)
        outset.prepare()  # checked before the run: never a whole mission for nothing
    try:
        progress = not args.json and not args.no_progress and sys.stderr.isatty()
        res = simulate(sc, progress=progress, snapshot_at=at)
        metrics = res.metrics()
        if outset is not None:
            from . import plots

            outset.commit(
                {
                    "metrics.json": lambda p: _dump_json(p, metrics),
                    "snapshot.png": lambda p: plots.save(plots.snapshot(res), p),
                    "cdp.png": lambda p: plots.save(plots.cdp_plot(res), p),
                }
            )
    finally:
        if outset is not None:
            outset.release()
    if args.json:
        _print_json(metrics)
        return 0
    det = metrics["detected"]
    print(
        f"{sc.name}: planner {metrics['planner']}, {metrics['agents']} agent(s), "
        f"seed {metrics['seed']}"
    )
    print(
        f"  detected  {'yes' if det else 'no'}"
        + (f" at T* = {metrics['t_detect_s']:.0f} s" if det else "")
    )
    print(f"  CDP       {metrics['reward']:.4f} after {metrics['mission_s']:.0f} s")
    print(
        f"  replans   {metrics['replans']} (median {_fmt(metrics['replan_ms_median'], '.1f')} ms)"
    )
    if out is not None:
        print(f"  wrote     {out / 'metrics.json'}, {out / 'snapshot.png'}, {out / 'cdp.png'}")
    return 0


def cmd_instance(args: argparse.Namespace) -> int:
    """Save the HorizonProblem met at planning call number --epoch of a simulated run."""
    from .simulation import planning_instances

    if args.epoch < 0:
        raise CliError(args.scenario, "--epoch", f"must be >= 0, got {args.epoch}")
    sc = _scenario(args)
    got = planning_instances(sc, [args.epoch])
    if not got:
        raise CliError(
            args.scenario,
            "--epoch",
            f"the run ended before planning call {args.epoch}; it never happens",
        )
    pr = got[0]
    _atomic_write(args.out, pr.save)
    n_paths = sum(len(pr.routes(a)) for a in range(pr.n_agents))
    n_el = int((pr.cell_w != 0).sum()) + len(pr.part_w)
    print(
        f"wrote {args.out}: {pr.n_agents} agent(s), {n_paths} candidate paths, "
        f"{pr.n_epochs} epochs, {n_el} elements (planning call {args.epoch}, "
        f"t = {pr.t0:.0f} s)"
    )
    return 0


def _budget(args: argparse.Namespace) -> Any:
    """The Budget of ``solve``'s --time-limit, --threads, --gap, --seed, --log."""
    from .budget import DEFAULT_TIME_LIMIT, REL_GAP, Budget

    f = args.problem
    tl = DEFAULT_TIME_LIMIT if args.time_limit is None else args.time_limit
    if not (math.isfinite(tl) and tl > 0):
        raise CliError(f, "--time-limit", f"must be a positive number, got {tl}")
    if args.threads is not None and args.threads < 1:
        raise CliError(f, "--threads", f"must be >= 1, got {args.threads}")
    gap = REL_GAP if args.gap is None else args.gap
    if not (math.isfinite(gap) and 0 <= gap < 1):
        raise CliError(f, "--gap", f"must be a relative gap in [0, 1), got {gap}")
    if args.seed < 0:
        raise CliError(f, "--seed", f"must be >= 0, got {args.seed}")
    return Budget(time_limit=tl, threads=args.threads, seed=args.seed, rel_gap=gap, log=args.log)


def cmd_solve(args: argparse.Namespace) -> int:
    """Solve one saved HorizonProblem with one registered solver."""
    from .budget import DEFAULT_TIME_LIMIT
    from .registry import PLANNERS, SOLVERS, solver_names

    names = solver_names()
    if args.solver is None:
        name = "milp" if "milp" in names and _usable("milp") else "coupled"
    else:
        name = args.solver
        if name not in names:
            why = "runs only inside `simulate`" if name in PLANNERS else "is not a solver"
            raise CliError(
                args.problem, "--solver", f"{name!r} {why}; choose from {', '.join(names)}"
            )
        if not _usable(name):
            raise CliError(
                args.problem,
                "--solver",
                f"solver {name!r} is not available (backend not installed)",
            )
    budget = _budget(args)
    if args.pyomo_solver is not None and name == "milp":
        _check_pyomo_solver(args.problem, args.pyomo_solver)  # before any work
    pr = _load_problem(args.problem, args)
    if args.time_limit is None and SOLVERS[name].exact:
        print(
            f"{PROG}: time limit {DEFAULT_TIME_LIMIT:g} s (the default; --time-limit SEC to "
            "change)",
            file=sys.stderr,
        )
    if args.pyomo_solver is not None:
        if name != "milp":
            raise CliError(args.problem, "--pyomo-solver", "goes with --solver milp only")
        from .models.milp import solve_with

        with interrupt.collecting():
            res = solve_with(pr, budget, args.pyomo_solver)
    else:
        with interrupt.collecting():
            res = SOLVERS[name].solve(pr, budget)
    summary = res.summary()
    if args.out:
        if res.plan is None:
            raise CliError(
                args.out, "(plan)", f"{name} returned no plan (status {res.status})", code=1
            )
        _atomic_write(args.out, res.plan.save)
    if args.json:
        _print_json(summary)
        return _solve_code(args.problem, res)
    print(f"{args.problem}: {summary['solver']} {summary['status']}")
    print(
        f"  objective {_fmt(summary['objective'])}   bound {_fmt(summary['bound'])}   "
        f"gap {_fmt(summary['gap'], '.3%') if summary['gap'] is not None else '-'}"
    )
    print(
        f"  build {summary['build_s']:.3f} s   solve {summary['solve_s']:.3f} s   "
        f"wall {summary['wall_s']:.3f} s"
    )
    if args.out:
        print(f"  wrote {args.out}")
    return _solve_code(args.problem, res)


def _check_pyomo_solver(problem: str, solver: str) -> None:
    """A named Pyomo solver that cannot run here is bad input, said before any work."""
    from .models.milp import _available

    if not _available(solver):
        raise CliError(
            problem, "--pyomo-solver", f"solver {solver!r} is not available (not installed?)"
        )


def _solve_code(problem: str, res: Any) -> int:
    """Exit code of a finished solve: 130 interrupted, 1 (and the reason) on a solver error."""
    if res.status == "interrupted":
        print(f"{PROG}: interrupted: returned the incumbent", file=sys.stderr)
        return 130
    if res.status == "error":
        why = _one_line(str(res.info.get("reason", "the solver failed")))
        print(f"{PROG}: error: {problem}: (solver): {why}", file=sys.stderr)
        return 1
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    """Re-score a saved plan against a saved problem with the one scorer."""
    from .evaluate import PlanError, evaluate

    pr = _load_problem(args.problem, args)
    plan = _load_plan(args.plan, args)
    try:
        ev = evaluate(pr, plan)
    except PlanError as e:
        # a fault of the instance itself (no predictions for an epoch) names the instance
        where = args.problem if e.field.startswith("particles") else args.plan
        raise CliError(where, e.field, e.reason) from None
    out = {
        "objective": ev.objective,
        "reward": ev.reward,
        "flight_time_s": ev.flight_time_s,
        "agent_reward": list(ev.agent_reward),
        "objective_kind": pr.objective,
        "candidate_aims": not ev.off_candidate,
        "off_candidate": [list(x) for x in ev.off_candidate],
    }
    if args.json:
        _print_json(out)
        return 0
    print(f"{args.plan}: objective ({pr.objective}) {ev.objective:.9g}")
    print(
        f"  reward {ev.reward:.6g}   flight time {ev.flight_time_s:.1f} s   per agent "
        + ", ".join(f"{r:.4g}" for r in ev.agent_reward)
    )
    if ev.off_candidate:
        print(
            f"  note: {len(ev.off_candidate)} aim(s) are not candidate aims (2.4): "
            + ", ".join(f"agents[{a}].aims[{k}]" for a, k in ev.off_candidate[:5])
        )
    return 0


def cmd_solvers(args: argparse.Namespace) -> int:
    """List every registered solver and simulation preset and whether it can run here."""
    from .registry import PLANNERS, SOLVERS

    rows: list[dict[str, Any]] = []
    for name in dict.fromkeys([*SOLVERS, *PLANNERS]):
        entry = SOLVERS.get(name) or PLANNERS[name].entry
        rows.append(
            {
                "name": name,
                "kind": entry.kind,
                "proves_bound": entry.proves_bound,
                "available": entry.available(),
                "solve": name in SOLVERS,
                "simulate": name in PLANNERS,
                "solver": entry.name,
                "graph": PLANNERS[name].graph if name in PLANNERS else None,
                "requires": list(entry.requires),
                "description": PLANNERS[name].description
                if name not in SOLVERS
                else entry.description,
            }
        )
    if args.json:
        _print_json({"solvers": rows})
        return 0
    yn = {True: "yes", False: "no"}
    w = max(len(r["name"]) for r in rows)
    print(
        f"{'name':<{w}}  {'kind':<9}  {'available':<9}  {'solve':<5}  {'simulate':<8}  description"
    )
    for r in rows:
        print(
            f"{r['name']:<{w}}  {r['kind']:<9}  {yn[r['available']]:<9}  "
            f"{yn[r['solve']]:<5}  {yn[r['simulate']]:<8}  {r['description']}"
        )
    return 0
