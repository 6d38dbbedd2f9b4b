"""The command boundary: the one-line error, reading the input files, writing the outputs.

Bad input is a :class:`CliError` (``FILE: FIELD: REASON``; :func:`searchopt.cli.main` prints it
as ``searchopt: error: ...`` and exits 2); an exception escaping a command becomes one line too
(:func:`_internal`). Output files are written to a temporary file in the target directory and
moved into place, so a failed run never leaves a partial file.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

PROG = "searchopt"


class CliError(Exception):
    """Bad input at the command boundary: ``file: field: reason``."""

    def __init__(self, file: str | Path, field: str, reason: str, code: int = 2) -> None:
        self.code = code
        super().__init__(f"{file}: {field}: {_one_line(reason)}")


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _internal(exc: BaseException, file: str) -> tuple[str, int]:
    """What an exception escaping a command means: (one line, exit code).

    OverflowError, RecursionError and MemoryError come from sizes the input asked for (the
    limits are meant to refuse those first): exit 2. Anything else is a bug: exit 1.
    """
    msg = _one_line(str(exc)) or type(exc).__name__
    if isinstance(exc, MemoryError):
        return f"{file}: (memory): out of memory ({msg}); a smaller input or fewer agents", 2
    if isinstance(exc, RecursionError):
        return f"{file}: (input): nested too deeply ({msg})", 2
    if isinstance(exc, OverflowError):
        return f"{file}: (input): a number is too large ({msg})", 2
    return f"internal error: {type(exc).__name__}: {msg} (--debug for the traceback)", 1


def _limits(args: argparse.Namespace) -> Any:
    """The resource limits of this run (None with --no-limits)."""
    from .limits import DEFAULT

    return None if getattr(args, "no_limits", False) else DEFAULT


def _load_problem(path: str, args: argparse.Namespace) -> Any:
    """The validated problem file (searchopt.schema; an InputError names file and JSON path)."""
    from .problem import HorizonProblem

    return HorizonProblem.load(path, limits=_limits(args))


def _load_plan(path: str, args: argparse.Namespace) -> Any:
    from .plan import Plan
    from .schema import read_json

    return Plan.from_doc(read_json(path, _limits(args)), path)


def _atomic_write(path: str | Path, write: Callable[[str], None]) -> None:
    """Call ``write(tmp)`` and move the result into place (searchopt.output.write_file)."""
    from .output import write_file

    p = Path(path)
    if p.is_dir():
        raise CliError(p, "(file)", "is a directory")
    try:
        write_file(p, write)
    except OSError as e:
        raise CliError(p, "(file)", f"cannot write: {e.strerror or e}") from None


def _dump_json(path: str | Path, obj: Any) -> None:
    Path(path).write_text(
        json.dumps(obj, indent=1, default=_jsonable, allow_nan=False) + "\n", encoding="utf-8"
    )


def _jsonable(x: Any) -> Any:
    """json.dumps fallback for numpy scalars and arrays."""
    if hasattr(x, "tolist"):
        return x.tolist()
    if isinstance(x, set | tuple):
        return list(x)
    return str(x)


def _print_json(obj: Any) -> None:
    print(json.dumps(obj, default=_jsonable))


def _fmt(x: float | None, spec: str = ".6g") -> str:
    return "-" if x is None else format(x, spec)
