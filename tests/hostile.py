"""A hostile-input run: mutated instance and plan files through ``solve`` and ``evaluate``.

Every field of a real instance (and plan) is replaced by values a hostile or careless writer
would put there (zero, negative, NaN, inf, 1e400, strings, floats for ints, booleans, null,
huge, empty, wrong length, unknown keys, missing keys), plus whole-document faults (deep nesting,
truncation, NaN literals). Each case must end in one of two ways:

* refused: exit 2, one line ``searchopt: error: FILE: FIELD: reason`` naming the faulty file;
* accepted: exit 0 with a sane result (stdout is strict JSON; objective and reward finite,
  0 <= reward <= 1).

Anything else (a traceback, exit 1, garbage, a hang) is a failure. ``python tests/hostile.py``
prints the counts; run it with ``PYTHONPATH=/path/to/another/checkout`` to measure that code.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
import math
import signal
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
BASE = ROOT / "models" / "instances" / "tiny-2a-h1-rate.json"
CASE_TIMEOUT_S = 30
Doc = Any

_NUM = [0, -1, -0.5, "NaN", "Infinity", "1e400", "2", 2.7, True, None, 1e12, -1e12, [1], {}]
_INT = [0, -1, "2", 2.7, 1.0, True, None, 10**6, "1e400", [], {}]
_STR = [5, "", None, ["rate"], "x" * 100]


def _paths(x: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[tuple[Any, ...], Any]]:
    """Every node worth mutating: dict keys and the first item of each list."""
    yield path, x
    if isinstance(x, dict):
        for k, v in x.items():
            yield from _paths(v, (*path, k))
    elif isinstance(x, list) and x:
        yield from _paths(x[0], (*path, 0))


def _set(doc: Doc, path: tuple[Any, ...], value: Any) -> Doc:
    d = copy.deepcopy(doc)
    node = d
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    return d


def _del(doc: Doc, path: tuple[Any, ...]) -> Doc:
    d = copy.deepcopy(doc)
    node = d
    for p in path[:-1]:
        node = node[p]
    del node[path[-1]]
    return d


def _name(path: tuple[Any, ...]) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "(top)"


def mutations(doc: Doc, skip: tuple[str, ...] = ("meta",)) -> Iterator[tuple[str, str]]:
    """(case id, JSON text) for every mutation of ``doc``."""
    for path, v in _paths(doc):
        if not path or path[0] in skip:
            continue
        name = _name(path)
        if isinstance(v, bool) or v is None:
            vals: list[Any] = [0, 1, "true", None if v is not None else 0.5]
        elif isinstance(v, int):
            vals = _INT
        elif isinstance(v, float):
            vals = _NUM
        elif isinstance(v, str):
            vals = _STR
        elif isinstance(v, list):
            vals = [[], v[:-1] if v else [0], v + v[-1:] if v else [[0]], [v], "list", None]
        else:
            vals = [[], None, "x"]
        for j, val in enumerate(vals):
            if val == v and type(val) is type(v):
                continue
            yield f"{name}={j}", _dumps(_set(doc, path, val))
        if isinstance(path[-1], str):
            yield f"{name}:missing", _dumps(_del(doc, path))
        if isinstance(v, dict):
            yield f"{name}:unknown-key", _dumps({**doc, **_set(doc, path, {**v, "zz": 1})})


def _dumps(d: Doc) -> str:
    """JSON text; the strings 'NaN', 'Infinity', '1e400' become those bare literals."""
    text = json.dumps(d)
    for lit in ("NaN", "Infinity", "1e400"):
        text = text.replace(f'"{lit}"', lit)
    return text


def document_faults(doc: Doc) -> Iterator[tuple[str, str]]:
    text = json.dumps(doc)
    yield "nested-100000", "[" * 100_000 + "]" * 100_000
    yield "nested-meta-5000", text[:-1] + ', "meta": ' + "[" * 5000 + "]" * 5000 + "}"
    yield "truncated", text[: len(text) // 2]
    yield "empty", ""
    yield "not-object", "[1, 2]"
    yield "binary", "\x00\x01\x02"
    yield "nan-literal", text.replace('"p_detect": ', '"p_detect": NaN, "x": ', 1)
    yield "horizon-40", _dumps(_set(doc, ("horizon",), 40))
    yield "horizon-1e400", _dumps(_set(doc, ("horizon",), "1e400"))
    yield "width-1e12", _dumps(_set(doc, ("grid", "width_km"), 1e12))
    yield "cell-1e-9", _dumps(_set(doc, ("grid", "cell_km"), 1e-9))
    yield "period-1e12", _dumps(_set(doc, ("sensor", "period_s"), 1e12))
    yield "period-1e-6", _dumps(_set(doc, ("sensor", "period_s"), 1e-6))
    yield "fixed-epoch-999", _dumps(_set(doc, ("fixed_looks", "epoch", 0), 999))
    yield (
        "cells-index-dup",
        _dumps(
            _set(doc, ("cells", "index"), [doc["cells"]["index"][0]] * len(doc["cells"]["index"]))
        ),
    )
    yield "fov-above-for", _dumps(_set(doc, ("sensor", "r_fov_km"), 2 * doc["sensor"]["r_for_km"]))
    one = _set(doc, ("particles", "position"), doc["particles"]["position"][:1])
    yield "particles-one-epoch", _dumps(one)


class _Timeout(Exception):
    pass


def _alarm(signum: int, frame: Any) -> None:
    raise _Timeout


def run_cli(argv: list[str]) -> tuple[int | None, str, str]:
    """``searchopt.cli.main(argv)`` in-process: (exit code or None if it raised, out, err)."""
    from searchopt.cli import main

    out, err = io.StringIO(), io.StringIO()
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(CASE_TIMEOUT_S)
    code: int | None
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
    except _Timeout:
        code, err = None, io.StringIO("HANG")
    except BaseException as e:  # noqa: BLE001 - an exception escaping main is the failure
        code = None
        err.write(f"Traceback: {type(e).__name__}: {e}")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    return code, out.getvalue(), err.getvalue()


def _strict_json(text: str) -> Any:
    def no_const(c: str) -> Any:
        raise ValueError(f"non-standard JSON constant {c}")

    return json.loads(text, parse_constant=no_const)


def verdict(code: int | None, out: str, err: str, blame: str) -> str:
    """'refused', 'accepted' or the reason the case failed."""
    if "Traceback" in err or code is None:
        return f"failure: {err.strip()[-200:] or 'no exit'}"
    if code == 2:
        lines = err.strip().splitlines()
        if len(lines) != 1 or not lines[0].startswith("searchopt: error: "):
            return f"failure: not one error line: {err!r}"
        if blame not in lines[0]:
            return f"failure: error names the wrong file: {lines[0]}"
        return "refused"
    if code != 0:
        return f"failure: exit {code}: {err.strip()[-200:]}"
    try:
        res = _strict_json(out)
    except ValueError as e:
        return f"failure: stdout not strict JSON ({e})"
    obj, rew = res.get("objective"), res.get("reward", res.get("objective"))
    if not all(isinstance(x, int | float) and math.isfinite(x) for x in (obj, rew)):
        return f"failure: garbage objective {obj!r}"
    if not (-1e-12 <= rew <= 1 + 1e-9 and obj >= -1e-12):
        return f"failure: garbage value objective {obj} reward {rew}"
    return "accepted"


def run_case(f: Path, plan: Path, solvers: tuple[str, ...]) -> list[tuple[str, str]]:
    """Verdicts of one instance file through `solve` (each solver) and `evaluate`."""
    out: list[tuple[str, str]] = []
    valid = True
    for s in solvers:
        argv = ["solve", str(f), "--solver", s, "--time-limit", "10", "--json"]
        v = verdict(*run_cli(argv), blame=str(f))
        valid = valid and v == "accepted"
        out.append((f"solve {s}", v))
    # a valid instance may make the plan infeasible: then the plan is the one to blame
    code, so, se = run_cli(["evaluate", str(f), str(plan), "--json"])
    v = verdict(code, so, se, blame=str(f))
    if valid and v.startswith("failure: error names the wrong file"):
        v = verdict(code, so, se, blame=str(plan))
    out.append(("evaluate", v))
    return out


def run_all(tmp: Path, solvers: tuple[str, ...] = ("coupled", "milp")) -> dict[str, list[str]]:
    """Every case through solve (each solver) and evaluate; verdict lists by kind."""
    doc = json.loads(BASE.read_text())
    plan = tmp / "plan.json"
    code, out, err = run_cli(["solve", str(BASE), "--solver", "coupled", "--out", str(plan)])
    assert code == 0, err
    results: dict[str, list[str]] = {"refused": [], "accepted": [], "failure": []}
    cases = hostile_cases(doc)
    for k, (case, text) in enumerate(cases):
        f = tmp / f"case{k}.json"
        f.write_text(text)
        for label, v in run_case(f, plan, solvers):
            results[v.split(":")[0]].append(f"{case} {label}: {v}")
    return results


def hostile_cases(doc: Doc) -> list[tuple[str, str]]:
    """Mutations of the instance with and without its derived section (which, when present,
    catches most changes first and would hide the checks behind it), and document faults."""
    bare = {k: v for k, v in doc.items() if k != "derived"}
    return (
        list(mutations(doc, skip=("meta", "derived")))
        + [(f"noderived:{c}", t) for c, t in mutations(bare)]
        + list(document_faults(doc))
    )


def plan_mutations(plan_doc: Doc) -> Iterator[tuple[str, str]]:
    yield from mutations(plan_doc, skip=())
    yield "path-floats", _dumps(_set(plan_doc, ("agents", 0, "path"), [4.9, 1.9]))
    yield "nested", "[" * 100_000


if __name__ == "__main__":
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        res = run_all(Path(d))
    n = sum(len(v) for v in res.values())
    print(
        f"{n} runs: {len(res['refused'])} refused, {len(res['accepted'])} accepted, "
        f"{len(res['failure'])} failures"
    )
    for line in res["failure"]:
        print("  " + line[:300])
    sys.exit(1 if res["failure"] else 0)
