"""The ``experiment``, ``export`` and ``report`` subcommands (registered by searchopt.cli).

Bad input raises :class:`~searchopt.config.InputError`; the CLI prints it as one line and
exits 2. ``experiment`` exits 1 with a summary on stderr when any task failed.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..config import InputError


def default_store(spec_path: str) -> Path:
    return Path("runs") / f"{Path(spec_path).stem}.sqlite"


def cmd_experiment(args: argparse.Namespace) -> int:
    from . import executors, runner
    from .spec import load_spec

    spec = load_spec(args.spec)
    if args.workers is not None and args.workers < 1:
        raise InputError(args.spec, "--workers", f"must be >= 1, got {args.workers}")
    if args.scheduler is not None and args.executor != "dask":
        raise InputError(args.spec, "--scheduler", "goes with --executor dask only")
    store = Path(args.store) if args.store else default_store(args.spec)
    workers = args.workers or executors.default_workers()
    if args.dry_run:
        info = runner.plan(spec, store, workers)
        if args.json:
            print(json.dumps(info))
        else:
            print(
                f"{spec.name} ({spec.kind}): {info['tasks']} tasks, {info['missing']} to run "
                f"into {store}; about {info['estimate_s']:.0f} s on {workers} worker(s) "
                f"({info['estimate_basis']})"
            )
        return 0
    progress = not args.no_progress
    s = runner.run(
        spec,
        store,
        executor=args.executor,
        workers=workers,
        scheduler=args.scheduler,
        resume=args.resume,
        progress=progress,
    )
    line = (
        f"{spec.name}: {s.done} done, {len(s.failed)} failed, {s.skipped} already in {store} "
        f"({s.total} tasks, {s.wall_s:.1f} s)"
    )
    if s.failed:
        print(line, file=sys.stderr)
        for tid, err in s.failed[:10]:
            print(f"  failed {tid}: {err}", file=sys.stderr)
        if len(s.failed) > 10:
            print(f"  ... and {len(s.failed) - 10} more (see the tasks table)", file=sys.stderr)
        return 1
    print(line)
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    from .export import export

    files = export(args.store, args.format, args.out)
    print(f"wrote {len(files)} files to {args.out}: " + ", ".join(f.name for f in files))
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from .report import write_report

    md, html = write_report(args.store, args.out)
    print(f"wrote {md} and {html}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the three subcommands to the top-level parser's subparsers."""
    p = sub.add_parser("experiment", help="run an experiment spec into a store")
    p.add_argument("spec", metavar="SPEC.toml", help="experiment spec")
    p.add_argument("--store", metavar="FILE.sqlite", help="result store (default runs/SPEC.sqlite)")
    p.add_argument("--executor", choices=("local", "dask"), default="local")
    p.add_argument("--workers", type=int, metavar="N", help="workers (default: one per core)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="with --executor dask: a cluster")
    p.add_argument("--resume", action="store_true", help="run what the store is missing")
    p.add_argument("--dry-run", action="store_true", help="print the task count and an estimate")
    p.add_argument("--json", action="store_true", help="with --dry-run: one JSON object")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_experiment)

    p = sub.add_parser("export", help="write a store's tables as Parquet or CSV")
    p.add_argument("store", metavar="STORE", help="result store")
    p.add_argument("--format", choices=("parquet", "csv"), default="parquet")
    p.add_argument("--out", metavar="DIR", required=True, help="output directory")
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("report", help="report.md and a self-contained report.html of a store")
    p.add_argument("store", metavar="STORE", help="result store")
    p.add_argument("--out", metavar="DIR", required=True, help="output directory")
    p.set_defaults(func=cmd_report)
