"""Experiment spec files: TOML validated into a typed, frozen :class:`Spec`, expanded into tasks.

A spec names a ``kind`` (mission, gap or solvers), the scenario or instance files it runs on, a
grid of factors whose cartesian product is the task list, and the solver :class:`Budget`. Every
task has a stable content-hash id (the spec's files enter by their content, not their path), so
the same spec gives the same ids on any machine and a resumed sweep knows what is missing.
Errors are one line ``file: field: reason`` (:class:`~searchopt.config.InputError`).
"""

from __future__ import annotations

import glob
import hashlib
import itertools
import json
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from ..config import InputError, Scenario, load_scenario, validation_error

SPEC_FORMAT = 1  # bump when the task dictionary a kind produces changes meaning

PosF = Annotated[float, Field(gt=0, allow_inf_nan=False)]
Scalar = bool | int | float | str


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class BudgetSpec(_Model):
    """The :class:`~searchopt.budget.Budget` of every solve (and of exact mission planners)."""

    time_limit: PosF = 10.0
    threads: Annotated[int, Field(ge=1)] | None = None
    seed: Annotated[int, Field(ge=0)] = 0
    rel_gap: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1e-6
    abs_gap: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1e-12


class Variant(_Model):
    """One named setting of a one-at-a-time design: dotted scenario keys and their values (any
    TOML value, lists too: ``set = {"uav.starts" = [[2.0, 2.0]]}``)."""

    name: Annotated[str, Field(min_length=1, max_length=80)]
    set: dict[str, Any] = Field(default_factory=dict)


class Grid(_Model):
    """Factors; each list is one axis of the cartesian product (``variants`` is one axis too:
    a list of named override sets, for designs that vary one value at a time)."""

    planner: list[str] | None = None  # mission: planners simulated; gap: the run's planner
    agents: list[Annotated[int, Field(ge=1, le=16)]] | None = None
    seeds: Annotated[int, Field(ge=1, le=1_000_000)] | list[Annotated[int, Field(ge=0)]] = 1
    overrides: dict[str, list[Scalar]] = Field(default_factory=dict)
    variants: list[Variant] | None = None
    # gap and solvers
    solvers: list[str] = Field(default_factory=list)
    # gap: planning calls K of each run whose HorizonProblem is solved
    calls: list[Annotated[int, Field(ge=0)]] = Field(default_factory=lambda: [0])
    # solvers: settings axes
    threads: list[Annotated[int, Field(ge=1)]] | None = None
    time_limit: list[PosF] | None = None

    @field_validator("planner", "agents", "solvers", "calls", "threads", "time_limit")
    @classmethod
    def _nonempty_unique(cls, v: list[Any] | None) -> list[Any] | None:
        if v is not None and (not v or len(set(v)) != len(v)):
            raise ValueError("must be a non-empty list without repeats")
        return v

    @field_validator("variants")
    @classmethod
    def _named_once(cls, v: list[Variant] | None) -> list[Variant] | None:
        if v is not None:
            names = [x.name for x in v]
            if not v or len(set(names)) != len(names):
                raise ValueError("must be a non-empty list of distinct names")
        return v

    @field_validator("overrides")
    @classmethod
    def _levels(cls, v: dict[str, list[Scalar]]) -> dict[str, list[Scalar]]:
        for k, levels in v.items():
            if not levels or len({json.dumps(x) for x in levels}) != len(levels):
                raise ValueError(f"{k}: must be a non-empty list without repeats")
        return v


class SpecModel(_Model):
    kind: Literal["mission", "gap", "solvers"]
    name: str | None = None
    description: str = ""
    scenarios: list[str] = Field(default_factory=list)
    instances: list[str] = Field(default_factory=list)  # solvers: files or glob patterns
    budget: BudgetSpec = Field(default_factory=BudgetSpec)
    task_time_limit_s: PosF = 3600.0  # a task still running after this is stored as failed
    record_trajectories: bool = True  # mission: store every UAV position per period
    grid: Grid = Field(default_factory=Grid)


@dataclass(frozen=True)
class Task:
    """One unit of work: ``payload`` is everything the worker needs (plain, picklable data)."""

    id: str
    factors: dict[str, Any]
    payload: dict[str, Any]


@dataclass(frozen=True)
class Spec:
    path: Path
    text: str
    model: SpecModel
    hash: str
    tasks: tuple[Task, ...]

    @property
    def name(self) -> str:
        return self.model.name or self.path.stem

    @property
    def kind(self) -> str:
        return self.model.kind


def _digest(obj: Any) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, default=str).encode()).hexdigest()


def _nested(key: str, value: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    cur = out
    parts = key.split(".")
    for p in parts[:-1]:
        cur[p] = {}
        cur = cur[p]
    cur[parts[-1]] = value
    return out


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def apply_overrides(sc: Scenario, overrides: dict[str, Any]) -> Scenario:
    """``sc`` with dotted-key overrides (``{"sensor.p_detect": 0.6}``) applied and re-validated.

    Raises ``KeyError(key)`` for a key that names no scenario field and ``ValidationError`` for
    a bad value.
    """
    data = sc.model_dump()
    for key, value in overrides.items():
        cur: Any = data
        parts = key.split(".")
        for p in parts[:-1]:
            if not isinstance(cur, dict) or not isinstance(cur.get(p), dict):
                raise KeyError(key)
            cur = cur[p]
        if not isinstance(cur, dict) or parts[-1] not in cur:
            raise KeyError(key)
        data = _merge(data, _nested(key, value))
    return Scenario.model_validate(data)


def _read(path: Path) -> dict[str, Any]:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(path, "(file)", "no such file") from None
    except IsADirectoryError:
        raise InputError(path, "(file)", "is a directory") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(path, "(file)", f"cannot read: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise InputError(path, "(toml)", f"invalid TOML: {e}") from None


def _names_ok(path: Path, field: str, names: list[str], *, in_solve: bool) -> None:
    """Every name is a registered solver (``in_solve``) or simulation planner, and usable."""
    from ..registry import PLANNERS, SOLVERS

    table = SOLVERS if in_solve else PLANNERS
    for n in names:
        if n not in table:
            raise InputError(path, field, f"unknown name {n!r}; choose from {', '.join(table)}")
        entry = SOLVERS[n] if in_solve else PLANNERS[n].entry
        if not entry.available():
            raise InputError(path, field, f"{n!r} is not available (backend not installed)")


def load_spec(path: str | Path) -> Spec:
    """Read, validate and expand a spec file; every problem is an :class:`InputError`."""
    p = Path(path)
    raw = _read(p)
    try:
        text = p.read_text(encoding="utf-8")
        model = SpecModel.model_validate(raw)
    except ValidationError as e:
        raise validation_error(p, e) from None
    base = p.resolve().parent
    g = model.grid
    if model.kind in ("mission", "gap"):
        if not model.scenarios:
            raise InputError(p, "scenarios", f"a {model.kind} spec needs at least one scenario")
        if model.instances:
            raise InputError(p, "instances", f"not used by a {model.kind} spec")
    if model.kind == "mission" and g.solvers:
        raise InputError(p, "grid.solvers", "not used by a mission spec (use grid.planner)")
    if model.kind != "solvers" and (g.threads or g.time_limit):
        field = "grid.threads" if g.threads else "grid.time_limit"
        raise InputError(p, field, f"not used by a {model.kind} spec (use [budget])")
    if model.kind in ("gap", "solvers") and not g.solvers:
        raise InputError(p, "grid.solvers", f"a {model.kind} spec needs at least one solver")
    if g.planner:
        _names_ok(p, "grid.planner", g.planner, in_solve=False)
    if g.solvers:
        _names_ok(p, "grid.solvers", g.solvers, in_solve=True)
    expand = _solver_tasks if model.kind == "solvers" else _run_tasks
    tasks = expand(p, base, model)
    ids = [t.id for t in tasks]
    if len(set(ids)) != len(ids):
        raise InputError(p, "grid", "two grid points give the same task (repeated files?)")
    dump = model.model_dump()
    if dump["grid"]["variants"] is None:  # specs written before the axis keep their hash
        del dump["grid"]["variants"]
    h = _digest({"format": SPEC_FORMAT, "spec": dump, "tasks": ids})
    return Spec(p, text, model, h[:16], tuple(tasks))


def _seeds(g: Grid) -> list[int]:
    return list(range(g.seeds)) if isinstance(g.seeds, int) else list(g.seeds)


def _run_tasks(p: Path, base: Path, model: SpecModel) -> list[Task]:
    """mission / gap: scenario x overrides x variant x planner x agents x seed."""
    g = model.grid
    scen: list[tuple[str, Scenario, str]] = []
    for j, rel in enumerate(model.scenarios):
        f = (base / rel).resolve()
        try:
            sc = load_scenario(f)
        except InputError as e:
            raise InputError(p, f"scenarios[{j}]", f"{rel}: {e.field}: {e.reason}") from None
        scen.append((rel, sc, _digest(sc.model_dump())))
    keys = list(g.overrides)
    combos = [dict(zip(keys, c, strict=True)) for c in itertools.product(*g.overrides.values())]
    variants: list[Variant | None] = [*g.variants] if g.variants else [None]
    for j, var in enumerate(variants):
        both = sorted(set(var.set) & set(keys)) if var is not None else []
        if both:
            raise InputError(p, f"grid.variants[{j}].set", f"{both[0]} is also in grid.overrides")
    tasks = []
    budget = model.budget.model_dump()
    for (rel, sc, sc_hash), over, (j, var) in itertools.product(scen, combos, enumerate(variants)):
        field = "grid.overrides" if var is None else f"grid.variants[{j}].set"
        try:
            sco = apply_overrides(sc, {**over, **(var.set if var is not None else {})})
        except KeyError as e:
            key = e.args[0]
            field = "grid.overrides" if key in over else field
            raise InputError(p, f"{field}.{key}", "unknown scenario key") from None
        except ValidationError as e:
            err = validation_error(p, e)
            raise InputError(p, f"{field}: {err.field}", err.reason) from None
        data = sco.model_dump(mode="json")
        for planner, m, seed in itertools.product(
            g.planner or [sco.planner.name], g.agents or [sco.uav.agents], _seeds(g)
        ):
            factors = {
                "scenario": sco.name,
                "scenario_file": rel,
                **({"variant": var.name} if var is not None else {}),
                **{f"override.{k}": v for k, v in over.items()},
                "planner": planner,
                "agents": m,
                "seed": seed,
            }
            payload: dict[str, Any] = {
                "kind": model.kind,
                "scenario": data,
                "planner": planner,
                "agents": m,
                "seed": seed,
                "budget": budget,
            }
            if model.kind == "mission":
                payload["trajectories"] = model.record_trajectories
            else:
                payload["calls"] = sorted(g.calls)
                payload["solvers"] = list(g.solvers)
            ident = {"format": SPEC_FORMAT, "payload": payload, "scenario_hash": sc_hash}
            tasks.append(Task(_digest(ident)[:16], factors, payload))
    return tasks


def instance_files(p: Path, base: Path, patterns: list[str]) -> list[tuple[str, Path]]:
    out: list[tuple[str, Path]] = []
    for j, pat in enumerate(patterns):
        hits = sorted(glob.glob(str(base / pat)))
        if not hits:
            raise InputError(p, f"instances[{j}]", f"{pat}: no such file")
        out += [
            (str(Path(h).relative_to(base)) if h.startswith(str(base)) else h, Path(h))
            for h in hits
        ]
    return out


def _solver_tasks(p: Path, base: Path, model: SpecModel) -> list[Task]:
    """solvers: instance file x solver x threads x time limit."""
    g = model.grid
    if not model.instances:
        raise InputError(p, "instances", "a solvers spec needs at least one instance file")
    if model.scenarios:
        raise InputError(p, "scenarios", "not used by a solvers spec (use instances)")
    tasks = []
    for rel, f in instance_files(p, base, model.instances):
        try:
            content = f.read_bytes()
        except OSError as e:
            raise InputError(p, "instances", f"{rel}: cannot read: {e.strerror or e}") from None
        inst_hash = hashlib.sha256(content).hexdigest()
        threads_axis: list[int | None] = [*g.threads] if g.threads else [model.budget.threads]
        limits: list[float] = list(g.time_limit or [model.budget.time_limit])
        for solver, threads, tl in itertools.product(g.solvers, threads_axis, limits):
            budget = {**model.budget.model_dump(), "threads": threads, "time_limit": tl}
            factors = {
                "instance": Path(rel).stem,
                "solver": solver,
                "threads": threads,
                "time_limit": budget["time_limit"],
            }
            payload = {"kind": "solvers", "instance": str(f), "solver": solver, "budget": budget}
            ident = {
                "format": SPEC_FORMAT,
                "instance_hash": inst_hash,
                "solver": solver,
                "budget": budget,
            }
            tasks.append(Task(_digest(ident)[:16], factors, payload))
    return tasks
