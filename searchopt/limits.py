"""Bounded resources: the size of the work, estimated before anything is built.

Every command estimates from the validated input alone (no array of the size in question is
allocated) how large its work will be, and refuses with exit 2 and the estimate when a number
exceeds its documented limit (:data:`DEFAULT`; ``--no-limits`` lifts them):

* grid cells, nx * ny with nx = floor(w / cell) (GridSpec's rule);
* candidate paths of one agent: the exact number of l-edge walks without immediate U-turns
  (``HorizonProblem.candidate_paths``' rule), counted by a transfer matrix over the directed
  edges, l matrix-vector products, never enumerated;
* measurement epochs of one route, L / (speed * period);
* look-table entries (slot, candidate, covered element) and model rows of the exact models;
* the memory those need, and, for a scenario, the epochs of the whole mission.

The estimates are upper-ish, within a small factor of the real sizes on the library instances
(``tests/test_limits.py`` checks that against the built objects).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.sparse import csr_matrix

if TYPE_CHECKING:
    from .config import Scenario

HARD_MAX_CELLS = 2**31 - 1  # cell indices are int32-safe; never overridable
BYTES_PER_LOOK = 48  # cov_el, the sort keys and the bincount scratch of build_looks
BYTES_PER_ROW = 400  # one Pyomo LinearExpression row with a handful of terms


class LimitError(ValueError):
    """The work exceeds a limit: ``field: reason`` (the CLI adds the file)."""

    def __init__(self, field: str, reason: str) -> None:
        self.field, self.reason = field, reason
        super().__init__(f"{field}: {reason}")


@dataclass(frozen=True)
class Limits:
    """The documented limits (README, "Limits"); ``--no-limits`` passes ``None`` instead."""

    max_file_bytes: int = 512 * 2**20
    max_cells: int = 2_000_000
    max_paths: int = 100_000  # candidate paths of one agent
    max_route_epochs: int = 20_000  # measurement epochs along one route
    max_look_entries: int = 50_000_000
    max_model_rows: int = 5_000_000
    max_memory_bytes: int = 8 * 2**30
    max_mission_epochs: int = 100_000  # measurement periods of one simulated mission
    max_particles: int = 1_000_000

    def check(self, est: Estimate) -> None:
        """Raise :class:`LimitError` for the first estimate above its limit."""
        for name, limit_name in _CHECKS:
            value = getattr(est, name)
            limit = getattr(self, limit_name)
            if value > limit:
                raise LimitError(
                    est.blame.get(name, name),
                    f"{est.why.get(name, name)}: {_num(value)} {_UNITS[name]}, more than the "
                    f"limit of {_num(limit)} (--no-limits to override)",
                )


DEFAULT = Limits()


@dataclass
class Estimate:
    """Sizes of the work; ``blame`` names the input field, ``why`` says what was counted."""

    cells: float = 0.0
    paths: float = 0.0
    route_epochs: float = 0.0
    look_entries: float = 0.0
    model_rows: float = 0.0
    memory_bytes: float = 0.0
    mission_epochs: float = 0.0
    particles: float = 0.0
    blame: dict[str, str] = field(default_factory=dict)
    why: dict[str, str] = field(default_factory=dict)

    def as_dict(self) -> dict[str, float]:
        return {
            f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("blame", "why")
        }


_CHECKS = (
    ("cells", "max_cells"),
    ("mission_epochs", "max_mission_epochs"),
    ("particles", "max_particles"),
    ("paths", "max_paths"),
    ("route_epochs", "max_route_epochs"),
    ("look_entries", "max_look_entries"),
    ("model_rows", "max_model_rows"),
    ("memory_bytes", "max_memory_bytes"),
)
_UNITS = {
    "cells": "cells",
    "mission_epochs": "epochs",
    "particles": "particles",
    "paths": "paths",
    "route_epochs": "epochs",
    "look_entries": "entries",
    "model_rows": "rows",
    "memory_bytes": "bytes",
}


def _num(x: float) -> str:
    if not math.isfinite(x) or x >= 1e7:
        return f"{x:.3g}"
    return f"{int(round(x)):,}"


def n_cells(width: float, height: float, cell: float) -> float:
    """nx * ny of GridSpec's rule as a float: no allocation, inf if absurd."""
    nx = max(1.0, math.floor(min(width / cell + 1e-9, 1e300)))
    ny = max(1.0, math.floor(min(height / cell + 1e-9, 1e300)))
    return nx * ny


# ---- counting candidate paths -------------------------------------------------------------------
def count_paths(
    n_vertices: int, edges: np.ndarray, start: int, prev: int | None, horizon: int
) -> tuple[float, float]:
    """(walks of ``horizon`` edges from ``start``, route-tree nodes) by the U-turn rule.

    State = directed edge (u -> v) just flown. From (u -> v) the walk goes on to every
    neighbour w != u of v, or back to u when v has no other neighbour (a dead end). Counts are
    floats: they overflow to inf, which any limit refuses.
    """
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    e = e[e[:, 0] != e[:, 1]]
    e = np.unique(np.sort(e, axis=1), axis=0)
    src = np.concatenate([e[:, 0], e[:, 1]])
    dst = np.concatenate([e[:, 1], e[:, 0]])
    nd = len(src)
    deg = np.bincount(src, minlength=n_vertices)
    # transitions (u -> v) => (v -> w): pairs of directed edges sharing v
    by_src = np.argsort(src, kind="stable")
    ptr = np.concatenate([[0], np.cumsum(deg)])
    rows, cols = [], []
    for d in range(nd):  # O(directed edges * degree); the graph is small next to the limits
        v = dst[d]
        nxt = by_src[ptr[v] : ptr[v + 1]]
        fwd = nxt[dst[nxt] != src[d]]
        if len(fwd) == 0:
            fwd = nxt
        rows.append(np.full(len(fwd), d))
        cols.append(fwd)
    r = np.concatenate(rows) if rows else np.zeros(0, int)
    c = np.concatenate(cols) if cols else np.zeros(0, int)
    trans = csr_matrix((np.ones(len(r)), (r, c)), shape=(nd, nd))
    first = by_src[ptr[start] : ptr[start + 1]]
    fwd0 = first[dst[first] != prev] if prev is not None else first
    if len(fwd0) == 0:
        fwd0 = first
    x = np.zeros(nd)
    x[fwd0] = 1.0
    nodes = float(x.sum())
    with np.errstate(over="ignore", invalid="ignore"):
        for _ in range(horizon - 1):
            x = trans.T @ x
            nodes += float(x.sum())
            if not math.isfinite(nodes):
                return math.inf, math.inf
    return float(x.sum()), nodes


# ---- instances ----------------------------------------------------------------------------------
def estimate_problem(doc: Any) -> Estimate:
    """The work of one HorizonProblem document (a ``schema.ProblemDoc``, already validated)."""
    g, s = doc.grid, doc.sensor
    cells = n_cells(g.width_km, g.height_km, g.cell_km)
    pos = np.asarray(doc.graph.positions, float).reshape(-1, 2)
    edges = np.asarray(doc.graph.edges, np.int64).reshape(-1, 2)
    elen = np.linalg.norm(pos[edges[:, 0]] - pos[edges[:, 1]], axis=1) if len(edges) else [0.0]
    max_edge = float(np.max(elen))
    step = doc.speed_km_s * s.period_s
    est = Estimate(cells=cells, blame={"cells": "grid.cell_km"})
    est.why = {"cells": f"a {g.width_km:g} x {g.height_km:g} km grid of {g.cell_km:g} km cells"}
    slots = 0.0
    for a, ag in enumerate(doc.agents):
        prev = ag.committed[-2] if len(ag.committed) > 1 else ag.previous
        paths, nodes = count_paths(len(pos), edges, ag.committed[-1], prev, doc.horizon)
        poly = np.vstack([np.asarray(ag.position, float)[None], pos[list(ag.committed)]])
        lc = float(np.linalg.norm(np.diff(poly, axis=0), axis=1).sum())
        ep = (lc + doc.horizon * max_edge) / step + 1
        if paths > est.paths:
            est.paths = paths
            est.blame["paths"] = "horizon"
            est.why["paths"] = f"horizon {doc.horizon} gives agents[{a}]"
        if ep > est.route_epochs:
            est.route_epochs = ep
            est.blame["route_epochs"] = "sensor.period_s"
            est.why["route_epochs"] = (
                f"a route of agents[{a}] ({lc + doc.horizon * max_edge:.4g} km at "
                f"{step:.4g} km per period)"
            )
        slots += lc / step + 1 + nodes * (max_edge / step + 1)
    n_p = len(doc.particles.weight)
    n_tracks = len(set(doc.particles.track))
    frac = 1.0
    if n_p and doc.particles.position:
        p0 = np.asarray(doc.particles.position[0], float).reshape(-1, 2)
        box = np.prod(np.maximum(p0.max(0) - p0.min(0), 2 * s.r_fov_km))
        frac = min(1.0, math.pi * s.r_fov_km**2 / box)
    _looks(
        est, cells, g.width_km * g.height_km, s.r_for_km, s.r_fov_km, slots, n_tracks, n_p * frac
    )
    est.blame.update(look_entries="horizon", model_rows="horizon", memory_bytes="horizon")
    if s.slew_km is not None:
        est.model_rows += (
            est.look_entries
            / max(1.0, est.look_entries / max(slots, 1.0))
            * min(est.route_epochs, 64)
        )
    est.memory_bytes += 8.0 * cells * 8 + 16.0 * n_p * max(len(doc.particles.position), 1)
    return est


def _looks(
    est: Estimate,
    cells: float,
    area: float,
    r_for: float,
    r_fov: float,
    slots: float,
    n_tracks: int,
    particles_per_fov: float,
) -> None:
    """Look-table entries, model rows and memory from the slot count (build_looks' tables)."""
    cell_area = area / max(cells, 1.0)
    cands = min(cells, math.pi * r_for**2 / cell_area + 1) + n_tracks
    cover = min(cells, math.pi * r_fov**2 / cell_area + 1) + particles_per_fov
    est.look_entries = slots * cands * cover
    est.model_rows = 2 * slots + slots * cands
    # GridSpec.cells_within scans a square window of (2r / d + 2)^2 cells per point, whether
    # or not the cells exist: a FOR far larger than the region costs that window
    d = math.sqrt(cell_area)
    window = slots * (2 * r_for / d + 2) ** 2 + slots * cands * (2 * r_fov / d + 2) ** 2
    est.memory_bytes = (
        BYTES_PER_LOOK * est.look_entries + BYTES_PER_ROW * est.model_rows + 24 * window
    )
    est.why.update(
        look_entries=f"{_num(slots)} slots x {_num(cands)} candidate looks x {_num(cover)} "
        "covered elements",
        model_rows=f"{_num(slots)} slots x {_num(cands)} candidate looks",
        memory_bytes="the look table and model",
    )


# ---- scenarios ----------------------------------------------------------------------------------
def estimate_scenario(sc: Scenario, agents: int | None = None) -> Estimate:
    """The work of one simulated mission: grid, epochs, particles, one replan's look table."""
    w, h = sc.region.width_km, sc.region.height_km
    cell = sc.cell_km
    cells = n_cells(w, h, cell)
    period = sc.sensor.period_s
    step = sc.uav.speed_km_s * period
    m = agents or sc.uav.agents
    est = Estimate(
        cells=cells,
        mission_epochs=math.ceil(min(sc.mission.duration_s / period, 1e300)),
        particles=float(sum(c.particles for c in sc.prior.clusters)),
        blame={
            "cells": "sensor.fov_diameter_km",
            "mission_epochs": "mission.duration_s",
            "particles": "prior.clusters",
        },
        why={
            "cells": f"a {w:g} x {h:g} km region in {cell:.4g} km cells",
            "mission_epochs": f"{sc.mission.duration_s:g} s in periods of {period:g} s",
            "particles": "the prior clusters",
        },
    )
    if cell >= 0.5:  # an ordinary FOV: the region is what is large
        est.blame["cells"] = "region"
    # a lattice edge is about the FOR diameter; the hexagonal lattice branches 2 ways per step
    # (degree 3, no U-turn), the square one 3 ways
    branching = 3.0
    edge = 2.0 * sc.r_for
    hz = sc.planner.horizon
    nodes = sum(branching**k for k in range(1, hz + 1))
    est.paths = branching**hz
    est.route_epochs = (hz + 1) * edge / step + 1
    est.blame.update(paths="planner.horizon", route_epochs="sensor.period_s")
    est.why.update(
        paths=f"horizon {hz}",
        route_epochs=f"a route of {(hz + 1) * edge:.4g} km at {step:.4g} km per period",
    )
    slots = m * (edge / step + 1 + nodes * (edge / step + 1))
    n_p = est.particles
    sig = min((c.sigma_km for c in sc.prior.clusters), default=1.0)
    per_fov = min(n_p, n_p * sc.r_fov**2 / max(sig, sc.r_fov) ** 2)
    _looks(est, cells, w * h, sc.r_for, sc.r_fov, slots, len(sc.prior.clusters), per_fov)
    est.blame.update(
        look_entries="sensor.period_s", model_rows="sensor.period_s", memory_bytes="region"
    )
    predicted = est.route_epochs
    est.memory_bytes += 8.0 * cells * 8 + 16.0 * n_p * predicted
    return est


def check_scenario(sc: Scenario, limits: Limits | None, agents: int | None = None) -> Estimate:
    """Refuse what cannot run at all (always), then what exceeds the limits (unless None)."""
    step = sc.uav.speed_km_s * sc.sensor.period_s
    side = min(sc.region.width_km, sc.region.height_km)
    if step > side:
        raise LimitError(
            "sensor.period_s",
            f"the UAV flies {step:.4g} km per period of {sc.sensor.period_s:g} s, more than the "
            f"region's side ({side:g} km): no route holds a measurement epoch",
        )
    est = estimate_scenario(sc, agents)
    if limits is not None:
        limits.check(est)
    return est


def describe(limits: Limits = DEFAULT) -> dict[str, Any]:
    return {f.name: getattr(limits, f.name) for f in fields(limits)}
