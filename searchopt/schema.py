"""Strict schemas of the two JSON file formats (models/README.md): HorizonProblem v1 and Plan v1.

A document is read in four stages, each refusing with a one-line ``FILE: JSON.PATH: reason``
(:class:`SchemaError`, an :class:`~searchopt.config.InputError`) before the next one can fail:

1. the bytes: a size cap (:mod:`searchopt.limits`) before reading, ``json.loads`` guarded
   against deep nesting;
2. the types (pydantic, strict): integers are JSON integers (no ``"2"``, ``2.7`` or ``true``),
   numbers are finite, ranges hold, unknown keys are refused;
3. the cross-field rules of :func:`_check`: lengths that agree, ids in range, unique cell
   indices, FOV inside FOR, positions inside the region, total mass at most 1, fixed looks
   within the predicted epochs;
4. the size of the work (:func:`searchopt.limits.check_problem`), before any array is built;
   then the route trees are derived and checked against the particle epochs and, when present,
   the file's ``derived`` section.

``python -m searchopt.schema DIR`` writes the JSON Schema of both formats (published in
``models/schema/``; a test keeps the committed files current).
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import replace
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from . import limits as lim
from .config import InputError, validation_error

PROBLEM_FORMAT = "searchopt.horizon-problem"
PLAN_FORMAT = "searchopt.plan"
VERSION = 1
MASS_TOL = 1e-6  # total element mass may exceed 1 by rounding only
POS_TOL = 1e-9  # km, relative to the region size: points on the border are inside
MAX_DEPTH_HINT = "nested too deeply"

Real = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Pos = Annotated[float, Field(strict=True, gt=0, allow_inf_nan=False)]
NonNeg = Annotated[float, Field(strict=True, ge=0, allow_inf_nan=False)]
Id = Annotated[int, Field(strict=True, ge=0)]
XY = tuple[Real, Real]


class SchemaError(InputError, ValueError):
    """A document that breaks its schema: ``file: json.path: reason``."""


class _Doc(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


# ---- HorizonProblem v1 --------------------------------------------------------------------------
class GridDoc(_Doc):
    """Occupancy grid over [0, width] x [0, height]; floor(w / cell) x floor(h / cell) cells."""

    width_km: Pos
    height_km: Pos
    cell_km: Pos


class SensorDoc(_Doc):
    """FOV/FOR discs, P_D = p_detect (1 - range_falloff min(d / r_for, 1)), slew (paper 2.4)."""

    r_fov_km: Annotated[Pos, Field(description="FOV radius; at most r_for_km")]
    r_for_km: Pos
    p_detect: Annotated[float, Field(strict=True, gt=0, le=1, allow_inf_nan=False)]
    range_falloff: Annotated[float, Field(strict=True, ge=0, lt=1, allow_inf_nan=False)] = 0.0
    period_s: Pos
    slew_km: Pos | None = None


class GraphDoc(_Doc):
    """Base vertices (inside the region), edges [i, j] between distinct active vertices."""

    kind: Annotated[str, Field(strict=True, max_length=64)]
    positions: Annotated[list[XY], Field(min_length=1)]
    edges: list[tuple[Id, Id]]
    active: list[Annotated[bool, Field(strict=True)]]


class AgentDoc(_Doc):
    """A UAV: position (inside the region), committed active vertex ids (at least one)."""

    position: XY
    committed: Annotated[list[Id], Field(min_length=1)]
    previous: Id | None = None
    last_aim: XY | None = None


class CellsDoc(_Doc):
    """Non-zero cells: unique row-major indices (< nx * ny) and their weights."""

    index: list[Id]
    weight: list[NonNeg]


class ParticlesDoc(_Doc):
    """Particles: weight, cloud id, position[epoch][particle] (inside the region)."""

    weight: list[NonNeg]
    track: list[Id]
    position: list[list[XY]]


class FixedLooksDoc(_Doc):
    """Looks of the agents not planning now (eq 15); epochs within the predicted epochs."""

    epoch: list[Id] = Field(default_factory=list)
    aim: list[XY] = Field(default_factory=list)
    p_d: list[Annotated[float, Field(strict=True, ge=0, le=1, allow_inf_nan=False)]] = Field(
        default_factory=list
    )


class DerivedDoc(_Doc):
    """Recomputed on load; when present it must agree with the recomputation."""

    candidate_paths: list[list[list[Id]]]
    route_epochs: list[list[list[Id]]]
    route_uav: list[list[list[XY]]]


class ProblemDoc(_Doc):
    """searchopt.horizon-problem, version 1 (models/README.md, "HorizonProblem JSON")."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        title="searchopt.horizon-problem v1",
        json_schema_extra={"$id": "https://searchopt/schema/horizon-problem.schema.json"},
    )

    format: Literal["searchopt.horizon-problem"]
    version: Literal[1]
    meta: dict[str, Any] = Field(default_factory=dict)
    t0_s: NonNeg = 0.0
    grid: GridDoc
    sensor: SensorDoc
    speed_km_s: Pos
    horizon: Annotated[int, Field(strict=True, ge=1)]
    objective: Literal["rate", "reward"]
    graph: GraphDoc
    agents: Annotated[list[AgentDoc], Field(min_length=1)]
    cells: CellsDoc
    particles: ParticlesDoc
    fixed_looks: FixedLooksDoc = Field(default_factory=FixedLooksDoc)
    derived: DerivedDoc | None = None


# ---- Plan v1 ------------------------------------------------------------------------------------
class AgentPlanDoc(_Doc):
    """Path (first vertex = last committed) and one aim [x, y] or null per route epoch."""

    path: Annotated[list[Id], Field(min_length=1)]
    aims: list[XY | None]


class PlanDoc(_Doc):
    """searchopt.plan, version 1 (models/README.md, "Plan JSON")."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        title="searchopt.plan v1",
        json_schema_extra={"$id": "https://searchopt/schema/plan.schema.json"},
    )

    format: Literal["searchopt.plan"]
    version: Literal[1]
    agents: Annotated[list[AgentPlanDoc], Field(min_length=1)]


# ---- reading ------------------------------------------------------------------------------------
def read_json(path: str | Path, limits: lim.Limits | None = lim.DEFAULT) -> Any:
    """The parsed JSON of ``path``: size-capped before reading, depth-guarded while parsing."""
    p = Path(path)
    try:
        size = p.stat().st_size
        if limits is not None and size > limits.max_file_bytes:
            raise SchemaError(
                p,
                "(file)",
                f"{size:,} bytes, more than the limit of {limits.max_file_bytes:,} "
                "(--no-limits to override)",
            )
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SchemaError(p, "(file)", "no such file") from None
    except IsADirectoryError:
        raise SchemaError(p, "(file)", "is a directory") from None
    except UnicodeDecodeError:
        raise SchemaError(p, "(file)", "not UTF-8 text") from None
    except OSError as e:
        raise SchemaError(p, "(file)", f"cannot read: {e.strerror or e}") from None
    return parse_json(text, p)


def parse_json(text: str, file: str | Path) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise SchemaError(
            file, "(json)", f"invalid JSON: {e.msg} (line {e.lineno}, column {e.colno})"
        ) from None
    except RecursionError:
        raise SchemaError(file, "(json)", f"invalid JSON: {MAX_DEPTH_HINT}") from None


def _validate(model: type[_Doc], d: Any, file: str | Path, fmt: str) -> Any:
    if not isinstance(d, dict):
        raise SchemaError(file, "(top level)", f"not a {fmt} document (expected a JSON object)")
    if d.get("format") != fmt:
        raise SchemaError(file, "format", f"not a {fmt} document (format must be {fmt!r})")
    v = d.get("version")
    if not (type(v) is int and v == VERSION):
        raise SchemaError(file, "version", f"unsupported version {v!r} (this reader: {VERSION})")
    try:
        return model.model_validate(d)
    except ValidationError as e:
        err = validation_error(file, e)
        raise SchemaError(err.file, err.field, err.reason) from None
    except RecursionError:
        raise SchemaError(file, "(json)", MAX_DEPTH_HINT) from None


def validate_problem(
    d: Any, file: str | Path = "(problem)", limits: lim.Limits | None = lim.DEFAULT
) -> tuple[ProblemDoc, int]:
    """Stages 2-4 before any array is built: (the document, its number of epochs)."""
    doc: ProblemDoc = _validate(ProblemDoc, d, file, PROBLEM_FORMAT)
    n_epochs = _check(doc, file)
    if limits is not None:
        est = lim.estimate_problem(doc)
        try:
            limits.check(est)
        except lim.LimitError as e:
            raise SchemaError(file, e.field, e.reason) from None
    return doc, n_epochs


def validate_plan(d: Any, file: str | Path = "(plan)") -> PlanDoc:
    """A validated plan document (or :class:`SchemaError`)."""
    doc: PlanDoc = _validate(PlanDoc, d, file, PLAN_FORMAT)
    return doc


# ---- cross-field rules --------------------------------------------------------------------------
def _inside(xy: tuple[float, float], w: float, h: float) -> bool:
    tol = POS_TOL * max(w, h, 1.0)
    return -tol <= xy[0] <= w + tol and -tol <= xy[1] <= h + tol


def _check(doc: ProblemDoc, file: str | Path) -> int:
    """The cross-field rules (module docstring, stage 3); returns the number of epochs."""

    def bad(path: str, reason: str) -> SchemaError:
        return SchemaError(file, path, reason)

    w, h = doc.grid.width_km, doc.grid.height_km
    s = doc.sensor
    if s.r_fov_km > s.r_for_km:
        raise bad(
            "sensor.r_fov_km", f"{s.r_fov_km} exceeds r_for_km {s.r_for_km} (FOV lies inside FOR)"
        )
    nc = lim.n_cells(doc.grid.width_km, doc.grid.height_km, doc.grid.cell_km)
    if nc > lim.HARD_MAX_CELLS:
        raise bad(
            "grid.cell_km",
            f"a {w:g} x {h:g} km grid of {doc.grid.cell_km:g} km cells would have {nc:.3g} "
            f"cells (at most {lim.HARD_MAX_CELLS:.3g}, even with --no-limits)",
        )
    g = doc.graph
    nv = len(g.positions)
    if len(g.active) != nv:
        raise bad("graph.active", f"has {len(g.active)} entries, graph.positions has {nv}")
    for i, xy in enumerate(g.positions):
        if not _inside(xy, w, h):
            raise bad(f"graph.positions[{i}]", f"{list(xy)} lies outside the region")
    for i, (u, v) in enumerate(g.edges):
        for x in (u, v):
            if x >= nv:
                raise bad(
                    f"graph.edges[{i}]", f"vertex {x} is not in graph.positions (0..{nv - 1})"
                )
        if u == v:
            raise bad(f"graph.edges[{i}]", f"joins vertex {u} to itself")
        if not (g.active[u] and g.active[v]):
            raise bad(f"graph.edges[{i}]", f"joins an inactive vertex ({u}, {v})")
    for a, ag in enumerate(doc.agents):
        if not _inside(ag.position, w, h):
            raise bad(f"agents[{a}].position", f"{list(ag.position)} lies outside the region")
        for k, v in enumerate(ag.committed):
            if v >= nv or not g.active[v]:
                raise bad(f"agents[{a}].committed[{k}]", f"vertex {v} is not an active vertex")
        if ag.previous is not None and ag.previous >= nv:
            raise bad(f"agents[{a}].previous", f"vertex {ag.previous} is not in graph.positions")
        if ag.last_aim is not None and not _inside(ag.last_aim, w, h):
            raise bad(f"agents[{a}].last_aim", f"{list(ag.last_aim)} lies outside the region")
    c = doc.cells
    if len(c.index) != len(c.weight):
        raise bad("cells.weight", f"has {len(c.weight)} entries, cells.index has {len(c.index)}")
    seen: dict[int, int] = {}
    for k, i in enumerate(c.index):
        if i >= nc:
            raise bad(f"cells.index[{k}]", f"cell {i} is not in the grid (0..{int(nc) - 1})")
        if i in seen:
            raise bad(f"cells.index[{k}]", f"cell {i} appears twice (also cells.index[{seen[i]}])")
        seen[i] = k
    p = doc.particles
    n_p = len(p.weight)
    if len(p.track) != n_p:
        raise bad("particles.track", f"has {len(p.track)} entries, particles.weight has {n_p}")
    for e, row in enumerate(p.position):
        if len(row) != n_p:
            raise bad(
                f"particles.position[{e}]", f"has {len(row)} particles, particles.weight has {n_p}"
            )
    if n_p and not p.position:
        raise bad("particles.position", "no epoch of predicted positions")
    for e, row in enumerate(p.position):
        arr = np.asarray(row, float).reshape(-1, 2)
        tol = POS_TOL * max(w, h, 1.0)
        out = np.flatnonzero(
            (arr[:, 0] < -tol) | (arr[:, 0] > w + tol) | (arr[:, 1] < -tol) | (arr[:, 1] > h + tol)
        )
        if len(out):
            raise bad(f"particles.position[{e}][{out[0]}]", "lies outside the region")
    mass = math.fsum(c.weight) + math.fsum(p.weight)
    if mass > 1.0 + MASS_TOL:
        raise bad("cells.weight", f"cells and particles carry a total mass {mass:.9g} > 1")
    f = doc.fixed_looks
    if not (len(f.epoch) == len(f.aim) == len(f.p_d)):
        raise bad(
            "fixed_looks",
            f"epoch, aim and p_d have {len(f.epoch)}, {len(f.aim)}, {len(f.p_d)} entries",
        )
    n_ep = len(p.position)
    for k, q in enumerate(f.aim):
        if not _inside(q, w, h):
            raise bad(f"fixed_looks.aim[{k}]", f"{list(q)} lies outside the region")
    return n_ep


# ---- building -----------------------------------------------------------------------------------
def finish_problem(pr: Any, doc: ProblemDoc, file: str | Path, n_ep: int) -> Any:
    """Stage 4 on the built problem (its route trees): every agent has a candidate path, the
    particles are predicted for every epoch the routes need, the derived section agrees.
    Returns the problem (with an empty particle array of the needed epochs if it has none)."""
    fl = doc.fixed_looks
    pw = pr.part_w
    for a in range(pr.n_agents):
        if not pr.routes(a):
            v = doc.agents[a].committed[-1]
            raise SchemaError(
                file, f"agents[{a}].committed", f"vertex {v} has no edge: no candidate path"
            )
    need = max(
        (
            int(r.epochs.max()) + 1
            for a in range(pr.n_agents)
            for r in pr.routes(a)
            if len(r.epochs)
        ),
        default=0,
    )
    if need == 0:
        raise SchemaError(
            file,
            "sensor.period_s",
            f"no measurement epoch lies on any candidate route (the UAV flies "
            f"{pr.step_km:.6g} km per period)",
        )
    if len(pw) == 0:
        # no particles: nothing was predicted, so the epochs the routes need are all there
        n_ep = max(need, n_ep)
        pr = replace(pr, part_pos=np.zeros((n_ep, 0, 2)))
    elif n_ep < need:
        raise SchemaError(
            file,
            "particles.position",
            f"predicted for {n_ep} epochs, the candidate routes need {need} (epochs 0..{need - 1})",
        )
    for k, e in enumerate(fl.epoch):
        if e >= n_ep:
            raise SchemaError(
                file,
                f"fixed_looks.epoch[{k}]",
                f"epoch {e} is beyond the predicted epochs 0..{n_ep - 1}",
            )
    if doc.derived is not None:
        _check_derived(pr, doc.derived, file)
    return pr


def _check_derived(pr: Any, d: DerivedDoc, file: str | Path) -> None:
    """The file's derived section must be what the rules of problem.py derive."""
    for name in ("candidate_paths", "route_epochs", "route_uav"):
        got = getattr(d, name)
        if len(got) != pr.n_agents:
            raise SchemaError(
                file, f"derived.{name}", f"has {len(got)} agents, the problem has {pr.n_agents}"
            )
    for a in range(pr.n_agents):
        routes = pr.routes(a)
        mine = [list(r.path) for r in routes]
        if [list(x) for x in d.candidate_paths[a]] != mine:
            raise SchemaError(
                file,
                f"derived.candidate_paths[{a}]",
                f"disagrees with the {len(mine)} paths that graph, committed and horizon give",
            )
        for r, route in enumerate(routes):
            if d.route_epochs[a][r : r + 1] != [route.epochs.tolist()]:
                raise SchemaError(
                    file,
                    f"derived.route_epochs[{a}][{r}]",
                    f"disagrees with the derived epochs {route.epochs.tolist()}",
                )
            uav = np.asarray(d.route_uav[a][r] if r < len(d.route_uav[a]) else [], float)
            if uav.reshape(-1, 2).shape != route.uav.shape or not np.allclose(
                uav.reshape(-1, 2), route.uav, rtol=0.0, atol=1e-6
            ):
                raise SchemaError(
                    file,
                    f"derived.route_uav[{a}][{r}]",
                    "disagrees with the derived UAV positions (more than 1e-6 km)",
                )


# ---- JSON Schema files --------------------------------------------------------------------------
SCHEMA_FILES: dict[str, type[BaseModel]] = {
    "horizon-problem.schema.json": ProblemDoc,
    "plan.schema.json": PlanDoc,
}


def json_schemas() -> dict[str, str]:
    """File name -> JSON Schema text of each format (what ``models/schema/`` holds)."""
    return {
        name: json.dumps(model.model_json_schema(), indent=1, sort_keys=True) + "\n"
        for name, model in SCHEMA_FILES.items()
    }


def main(argv: list[str] | None = None) -> int:
    """``python -m searchopt.schema DIR``: write the JSON Schema files into DIR."""
    args = sys.argv[1:] if argv is None else argv
    out = Path(args[0] if args else "models/schema")
    out.mkdir(parents=True, exist_ok=True)
    for name, text in json_schemas().items():
        (out / name).write_text(text, encoding="utf-8")
        print(f"wrote {out / name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
