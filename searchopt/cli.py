"""Command line: ``searchopt simulate | instance | solve | evaluate | solvers``.

Every command validates its input at the boundary. Bad input (unreadable or invalid file, unknown
name, value out of range, infeasible plan) prints one line ``searchopt: error: FILE: FIELD:
REASON`` on stderr and exits 2, never a traceback. Output files are written to a temporary file in
the target directory and moved into place, so a failed run never leaves a partial file.

This module is the parser and the entry point :func:`main`; the subcommands are in
:mod:`searchopt.cli_commands`, the error line and the file helpers in :mod:`searchopt.cli_io`.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import traceback
from collections.abc import Sequence

from . import interrupt
from .cli_commands import (
    MAX_AGENTS,
    cmd_evaluate,
    cmd_instance,
    cmd_simulate,
    cmd_solve,
    cmd_solvers,
)
from .cli_io import PROG, CliError, _internal, _one_line
from .config import InputError


# ---- parser ------------------------------------------------------------------------------------
def _scenario_opts(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    p.add_argument("--agents", type=int, metavar="M", help=f"number of UAVs (1..{MAX_AGENTS})")
    p.add_argument("--seed", type=int, metavar="S", help="random seed (overrides mission.seed)")


def _version() -> str:
    from . import __version__

    return __version__


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog=PROG,
        description="Cooperative UAV target search "
        "(Collins, Riehl & Vegdahl 2007): GBMPS beside exact models.",
    )
    ap.add_argument("--version", action="version", version=f"{PROG} {_version()}")
    ap.add_argument("--debug", action="store_true", help="show the traceback of an internal error")
    ap.add_argument(
        "--no-limits",
        action="store_true",
        help="lift the resource limits (README, Limits): the run may then exhaust the machine",
    )
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("simulate", help="run one receding-horizon search mission")
    _scenario_opts(p)
    p.add_argument("--planner", metavar="P", help="planner name (see `searchopt solvers`)")
    p.add_argument("--out", metavar="DIR", help="write metrics.json, snapshot.png, cdp.png here")
    p.add_argument("--json", action="store_true", help="print the metrics as one JSON object")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--snapshot-at",
        type=float,
        metavar="SECONDS",
        help="draw snapshot.png (Figure 3) at this mission time (default: mid-mission; the "
        "end of the run if it stops earlier)",
    )
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("instance", help="dump the HorizonProblem of one planning call")
    _scenario_opts(p)
    p.add_argument("--out", metavar="FILE.json", required=True, help="problem file to write")
    p.add_argument(
        "--epoch",
        type=int,
        default=0,
        metavar="K",
        help="planning call number (0: the initial instant)",
    )
    p.set_defaults(func=cmd_instance)

    p = sub.add_parser("solve", help="solve a saved HorizonProblem")
    p.add_argument("problem", metavar="FILE.json", help="problem file")
    p.add_argument(
        "--solver", metavar="NAME", help="solver (default: milp if available, else coupled)"
    )
    p.add_argument("--time-limit", type=float, metavar="SEC", help="solver time limit (s)")
    p.add_argument(
        "--pyomo-solver",
        metavar="NAME",
        help="with --solver milp: any Pyomo solver name (default appsi_highs); "
        "an unavailable one is reported with status error",
    )
    p.add_argument(
        "--threads", type=int, metavar="N", help="solver threads (default: the backend's choice)"
    )
    p.add_argument(
        "--gap",
        type=float,
        metavar="REL",
        help="relative optimality gap (default 1e-6; the absolute gap is 1e-12, searchopt.budget)",
    )
    p.add_argument("--seed", type=int, default=0, metavar="S", help="solver random seed")
    p.add_argument("--log", action="store_true", help="show the solver's own log on stdout")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.add_argument("--out", metavar="PLAN.json", help="save the plan")
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("evaluate", help="re-score a plan against a problem")
    p.add_argument("problem", metavar="FILE.json", help="problem file")
    p.add_argument("plan", metavar="PLAN.json", help="plan file")
    p.add_argument("--json", action="store_true", help="print the scores as one JSON object")
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("solvers", help="list the registered planners and solvers")
    p.add_argument("--json", action="store_true", help="print the table as one JSON object")
    p.set_defaults(func=cmd_solvers)

    from .experiments.commands import register as register_experiments

    register_experiments(sub)  # experiment | export | report
    return ap


GLOBAL_FLAGS = ("--debug", "--no-limits")


def _hoist(argv: Sequence[str]) -> list[str]:
    """The global flags moved in front of the command, wherever the user typed them."""
    args = list(argv)
    head = [a for a in args if a in GLOBAL_FLAGS]
    return head + [a for a in args if a not in GLOBAL_FLAGS]


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit code (0 ok, 1 internal error, 2 bad input, 130 interrupted)."""
    parser = build_parser()
    argv = _hoist(sys.argv[1:] if argv is None else argv)
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else 2
    try:
        with interrupt.handlers():
            code: int = args.func(args)
        return code
    except CliError as e:
        err, code = str(e), e.code
    except InputError as e:
        err, code = str(e), 2
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (`... --json | head`): stop quietly, as cat does
        with contextlib.suppress(OSError, AttributeError):  # a stdout that is no file
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except Exception as e:  # noqa: BLE001 - the one place every other failure is turned into a line
        if args.debug:
            traceback.print_exc()
        err, code = _internal(
            e, str(getattr(args, "problem", None) or getattr(args, "scenario", "-"))
        )
    print(f"{PROG}: error: {_one_line(err)}", file=sys.stderr)
    return code
