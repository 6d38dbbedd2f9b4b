"""The sensing kernel: sensor model, looks, FOV coverage, non-detection log, slew (paper 2, 2.4).

Every layer that asks "does this look see that element", "what is log(1 - P_D)" or "can the
gimbal slew from there to here in time" calls this module: the belief update (eqs 7, 9), the
scorer (eq 16), the candidate tables, the schedulers, brute force and the exact models' slew
rows. So heuristics, exact models and the scorer cannot disagree by construction.

One geometric tolerance, :data:`TOL` (km), is added to every distance test: a point at distance
exactly ``r`` (up to rounding) from an aim is inside the FOV disc, an aim exactly ``r_for`` from
the UAV is inside the FOR, a slew of exactly ``slew_km * gap`` is allowed.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

Array = np.ndarray

TOL = 1e-9  # km: the one tolerance of every distance test (FOV, FOR, region, slew)
PD_MAX = 1.0 - 1e-15  # P_D clamp so that log(1 - P_D) stays finite


def within(d2: ArrayLike, radius: ArrayLike) -> Array:
    """Squared distances ``d2`` that lie in the closed disc of ``radius`` (plus :data:`TOL`)."""
    return np.asarray(d2) <= (np.asarray(radius) + TOL) ** 2


def within_sq(radius: float) -> float:
    """The squared radius :func:`within` compares with, the same double (for compiled loops)."""
    return float((np.asarray(radius) + TOL) ** 2)


def covers(aims: ArrayLike, points: ArrayLike, radius: float) -> Array:
    """(L, n) mask: point j lies in the disc of ``radius`` about aim l (FOV(q) of eqs 7, 9, 11).

    ``points`` is (n, 2) (the same points for every aim) or (L, n, 2) (per-look positions, e.g.
    particles predicted at each look's epoch).
    """
    q = np.asarray(aims, float).reshape(-1, 2)
    p = np.asarray(points, float)
    p = p[None] if p.ndim == 2 else p
    dx, dy = p[..., 0] - q[:, 0, None], p[..., 1] - q[:, 1, None]
    return within(dx * dx + dy * dy, radius)


def log_miss(p_d: ArrayLike) -> Array:
    """log(1 - P_D) of each look, with P_D clamped below 1 (eq 12 in log form)."""
    return np.log1p(-np.minimum(np.asarray(p_d, float), PD_MAX))


class Cells(Protocol):
    """What the kernel needs of an occupancy grid: the (look, cell) pairs within a radius."""

    @property
    def n(self) -> int: ...

    def cells_within(self, points: Array, radius: float) -> tuple[Array, Array]: ...


@dataclass(frozen=True)
class SensorModel:
    """FOV/FOR discs, P_D and slew (paper 2, 2.4)."""

    r_fov: float
    r_for: float
    p_detect: float
    range_falloff: float = 0.0
    period: float = 15.0
    slew_km: float | None = None

    def p_d(self, uav: Array, aim: Array) -> Array:
        """P_D of a task aimed at ``aim`` from ``uav``: p * (1 - falloff * ground range / r_for)."""
        if self.range_falloff == 0.0:
            return np.full(np.shape(aim)[:-1], self.p_detect)
        d = np.linalg.norm(np.asarray(aim) - np.asarray(uav), axis=-1)
        return self.p_detect * (1.0 - self.range_falloff * np.minimum(d / self.r_for, 1.0))

    @property
    def constant_pd(self) -> bool:
        return self.range_falloff == 0.0

    def in_for(self, uav: ArrayLike, aims: ArrayLike) -> Array:
        """Aims inside the FOR disc of the UAV position(s) ``uav`` (2.4)."""
        d2 = ((np.asarray(aims, float) - np.asarray(uav, float)) ** 2).sum(-1)
        return within(d2, self.r_for)

    def slew_ok(self, aims: ArrayLike, last: ArrayLike | None, gap: ArrayLike) -> Array:
        """The gimbal can move from ``last`` to each of ``aims`` in ``gap`` periods (2.4).

        True everywhere without a slew limit or without a previous aim. Broadcasts: ``aims``
        (..., 2) against ``last`` (..., 2) and ``gap``.
        """
        q, g = np.asarray(aims, float), np.asarray(gap, float)
        if self.slew_km is None or last is None:
            # the shape a limit would give: a pairwise call (aims (n, 1, 2) against last
            # (1, m, 2)) gets its whole (n, m) table, not one column of it
            shapes = [q.shape[:-1], g.shape]
            if last is not None:
                shapes.append(np.shape(last)[:-1])
            return np.ones(np.broadcast_shapes(*shapes), bool)
        d2 = ((q - np.asarray(last, float)) ** 2).sum(-1)
        return within(d2, self.slew_km * g)


@dataclass(frozen=True, eq=False)
class Looks:
    """Sensor tasks as arrays (a schedule S, eq 15): epochs (L,), aims (L, 2), P_D (L,).

    Unpacks as ``epochs, aims, p_d = looks``.
    """

    epochs: Array = field(default_factory=lambda: np.zeros(0, int))
    aims: Array = field(default_factory=lambda: np.zeros((0, 2)))
    p_d: Array = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        object.__setattr__(self, "epochs", np.asarray(self.epochs, int).reshape(-1))
        object.__setattr__(self, "aims", np.asarray(self.aims, float).reshape(-1, 2))
        object.__setattr__(self, "p_d", np.asarray(self.p_d, float).reshape(-1))
        if not len(self.epochs) == len(self.aims) == len(self.p_d):
            raise ValueError("looks: epochs, aims and p_d must have the same length")

    def __len__(self) -> int:
        return len(self.epochs)

    def __iter__(self) -> Iterator[Array]:
        return iter((self.epochs, self.aims, self.p_d))

    @staticmethod
    def concat(*parts: Looks) -> Looks:
        if not parts:
            return Looks()
        return Looks(
            np.concatenate([p.epochs for p in parts]),
            np.concatenate([p.aims for p in parts]),
            np.concatenate([p.p_d for p in parts]),
        )


def log_nondetect(
    grid: Cells, part_pos: Array, r_fov: float, looks: Looks, n_particles: int | None = None
) -> Array:
    """sum over looks covering element i of log(1 - P_D): cells first, then particles (eq 12).

    ``part_pos`` holds the particles' predicted positions per epoch, (n_epochs, n_p, 2).
    """
    n_p = part_pos.shape[1] if n_particles is None else n_particles
    out = np.zeros(grid.n + n_p)
    if len(looks) == 0:
        return out
    lg = log_miss(looks.p_d)
    li, ci = grid.cells_within(looks.aims, r_fov)
    np.add.at(out, ci, lg[li])
    if n_p:
        if int(looks.epochs.max()) >= part_pos.shape[0]:
            raise ValueError(f"epoch {int(looks.epochs.max())} has no predicted particle positions")
        inside = covers(looks.aims, part_pos[looks.epochs], r_fov)
        out[grid.n :] = (inside * lg[:, None]).sum(0)
    return out
