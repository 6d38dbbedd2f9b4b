"""Target state estimate x(k): occupancy grid plus particle filters (paper 2.1-2.3).

All elements are arrays: grid weights (n_c,), particle positions (n_p, 2), velocities, weights
and track ids. Undiscovered targets live on the grid (eqs 9-10); tracks are particle filters
(eqs 6-8). Grid mass + particle mass = N after every update (eq 1), every particle in R (eq 2).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import jit
from .config import Scenario
from .sensor import TOL, covers, within

Array = np.ndarray


@dataclass(frozen=True)
class GridSpec:
    """Occupancy grid C over [0, width] x [0, height] (2.2, 2.4).

    ``cell`` is the nominal side s = h / sqrt(2); the grid has floor(width / s) columns and
    floor(height / s) rows whose cells are stretched to tile R exactly (1.0714 km instead of
    1.0607 km for the paper's 75 km region, which gives the paper's 70 x 70 grid).
    """

    width: float
    height: float
    cell: float

    @cached_property  # read in every inner call of cells_within
    def nx(self) -> int:
        return max(1, int(np.floor(self.width / self.cell + 1e-9)))

    @cached_property
    def ny(self) -> int:
        return max(1, int(np.floor(self.height / self.cell + 1e-9)))

    @cached_property
    def dx(self) -> float:
        return self.width / self.nx

    @cached_property
    def dy(self) -> float:
        return self.height / self.ny

    @cached_property
    def n(self) -> int:
        return self.nx * self.ny

    def centres(self) -> Array:
        """(n, 2) cell centres x_i^p, row-major: index = iy * nx + ix."""
        gx, gy = np.meshgrid(
            (np.arange(self.nx) + 0.5) * self.dx, (np.arange(self.ny) + 0.5) * self.dy
        )
        return np.column_stack([gx.ravel(), gy.ravel()])

    def cells_within(self, points: Array, radius: float) -> tuple[Array, Array]:
        """Pairs (point index, cell index) with the cell centre within ``radius`` of the point.

        Only the window of columns/rows whose centres can lie within the radius is examined,
        floor(2 r / d) + 1 per axis, so the work is O(points * (2r/d)^2) and fully vectorised.
        """
        pts = np.asarray(points, float).reshape(-1, 2)
        reach = radius + TOL  # the window holds every centre the tolerant test accepts
        kx, ky = int(2 * reach / self.dx) + 2, int(2 * reach / self.dy) + 2
        ix = np.ceil((pts[:, 0] - reach) / self.dx - 0.5).astype(int)[:, None, None]
        iy = np.ceil((pts[:, 1] - reach) / self.dy - 0.5).astype(int)[:, None, None]
        ix = ix + np.arange(kx)[None, None, :]
        iy = iy + np.arange(ky)[None, :, None]
        ix, iy = np.broadcast_arrays(ix, iy)
        d2 = ((ix + 0.5) * self.dx - pts[:, 0, None, None]) ** 2
        d2 = d2 + ((iy + 0.5) * self.dy - pts[:, 1, None, None]) ** 2
        ok = within(d2, radius) & (ix >= 0) & (ix < self.nx) & (iy >= 0) & (iy < self.ny)
        pi = np.broadcast_to(np.arange(len(pts))[:, None, None], ok.shape)[ok]
        return pi, (iy * self.nx + ix)[ok]


@dataclass(frozen=True)
class Motion:
    """Particle motion f_p of eq (6): static, random walk or near-constant velocity (NCV)."""

    kind: str = "static"
    noise: float = 0.0
    width: float = 75.0
    height: float = 75.0

    def step(self, pos: Array, vel: Array, dt: float, rng: np.random.Generator) -> None:
        """Move positions (and velocities) in place by dt seconds, reflecting at the border of R."""
        if self.kind == "random_walk" and self.noise > 0:
            pos += rng.normal(0.0, self.noise * np.sqrt(dt), pos.shape)
        elif self.kind == "ncv":
            if self.noise > 0:
                vel += rng.normal(0.0, self.noise * np.sqrt(dt), vel.shape)
            pos += vel * dt
        self._reflect(pos, vel)

    def paths(self, pos: Array, vel: Array, offsets: Array, rng: np.random.Generator) -> Array:
        """(len(offsets), n, 2) positions at increasing time offsets, one draw, no time loop.

        The free motion (cumulated increments) is folded into R: for symmetric noise the folded
        free path has the law of the path reflected at every step (eq 2 holds by construction).
        """
        dt = np.diff(np.concatenate([[0.0], np.asarray(offsets, float)]))
        if self.kind == "random_walk" and self.noise > 0:
            sd = self.noise * np.sqrt(dt)  # eq (6): increments of sd_e^2 = noise^2 dt_e
            if jit.started() and pos.ndim == 2 and pos.shape[1] == 2:
                # the same doubles as below, folded too, in one compiled pass
                # (searchopt._jit_walk), once a compiled planner has paid numba's start
                hi = np.array([self.width, self.height], float)
                out: Array = jit.compiled_walk().walk(rng, sd, np.ascontiguousarray(pos, float), hi)
                return out
            # in place, same values bit for bit: standard_normal is normal(0, 1)'s stream
            # (0 + 1 x = x), and pos + cumsum is the sum the broadcast copy took (addition commutes)
            z = rng.standard_normal((len(dt), *pos.shape))
            if len(sd) > 1 and (sd[1:] == sd[1]).all():  # evenly spaced epochs: by a scalar
                z[0] *= sd[0]  # (the same products as the broadcast, 10 % faster)
                z[1:] *= sd[1]
            else:
                z *= sd[:, None, None]
            # cumsum over epochs as one add per epoch: the same sequential sums bit for bit,
            # without cumsum's axis-0 loop (7x slower on (epochs, particles, 2))
            for i in range(1, len(z)):
                z[i] += z[i - 1]
            z += pos
            _fold_into(z, np.array([self.width, self.height]))
            return z
        free = np.broadcast_to(pos, (len(dt), *pos.shape)).copy()
        if self.kind == "ncv":
            v = np.broadcast_to(vel, free.shape).copy()
            if self.noise > 0:
                v = v + np.cumsum(
                    rng.normal(0.0, 1.0, free.shape) * (self.noise * np.sqrt(dt))[:, None, None],
                    axis=0,
                )
            free += np.cumsum(v * dt[:, None, None], axis=0)
        return _fold(free, np.array([self.width, self.height]))

    def _reflect(self, pos: Array, vel: Array) -> None:
        # Mirror at the walls of R (containment, eq 2); a velocity flips with each crossing.
        for axis, hi in ((0, self.width), (1, self.height)):
            flips = np.floor(pos[:, axis] / hi).astype(int) % 2 == 1
            vel[flips, axis] *= -1
            pos[:, axis] = _fold(pos[:, axis], hi)


def _fold(x: Array, hi: float | Array) -> Array:
    """Reflect coordinates into [0, hi] (any number of bounces; ``hi`` broadcasts against x)."""
    out = np.array(x, float)
    _fold_into(out, hi)
    return out


def _fold_into(out: Array, hi: float | Array) -> None:
    """:func:`_fold` in place on a float array."""
    # the fold is the identity on (0, hi] bit for bit (fmod of 0 < x < 2 hi is x), and most
    # coordinates are inside: fold only the others (0 itself too: mod turns -0.0 into +0.0)
    h = np.asarray(hi, float)
    if out.size == 0 or (out.min() > 0.0 and out.max() <= h.min()):
        return  # all inside, found by two reductions (a mask against hi's (2,) is 10x slower)
    top = np.broadcast_to(h, out.shape)
    away = ~((out > 0.0) & (out <= top))
    if away.any():
        t = top[away]
        y = np.mod(out[away], 2 * t)
        out[away] = np.minimum(np.where(y > t, 2 * t - y, y), t)


@dataclass
class Belief:
    """Dual representation (2.3) with the unnormalised non-detection mass kept for the CDP."""

    grid: GridSpec
    w_grid: Array
    pos: Array
    vel: Array
    w_part: Array
    track: Array
    motion: Motion
    n_targets: float = 1.0
    # Product of the normalisation constants of eqs (8)/(10): P(no detection so far).
    nondetect: float = 1.0
    detected: bool = False
    centres: Array = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.centres = self.grid.centres()
        self.centres.setflags(write=False)  # fixed: pruning's incidence memo knows them by identity

    @classmethod
    def from_scenario(cls, sc: Scenario, rng: np.random.Generator) -> Belief:
        """Prior x(0): ``grid_mass`` uniform on the grid, the rest in Gaussian particle clusters."""
        grid = GridSpec(sc.region.width_km, sc.region.height_km, sc.cell_km)
        motion = Motion(sc.target.motion, sc.target.noise, grid.width, grid.height)
        n = float(sc.target.count)
        w_grid = np.full(grid.n, n * sc.prior.grid_mass / grid.n)
        cl = sc.prior.clusters
        total_w = sum(c.weight for c in cl) or 1.0
        pos_l, w_l, t_l = [], [], []
        for j, c in enumerate(cl):
            p = rng.normal(c.mean_km, c.sigma_km, (c.particles, 2))
            pos_l.append(p)
            w_l.append(np.full(c.particles, n * (1 - sc.prior.grid_mass) * c.weight / total_w))
            w_l[-1] /= c.particles
            t_l.append(np.full(c.particles, j))
        pos = np.concatenate(pos_l) if pos_l else np.zeros((0, 2))
        vel = _initial_velocity(len(pos), sc.target.speed_km_s, rng)
        b = cls(
            grid,
            w_grid,
            pos,
            vel,
            np.concatenate(w_l) if w_l else np.zeros(0),
            np.concatenate(t_l).astype(int) if t_l else np.zeros(0, int),
            motion,
            n,
        )
        motion._reflect(b.pos, b.vel)
        return b

    @property
    def total(self) -> float:
        return float(self.w_grid.sum() + self.w_part.sum())

    @property
    def cdp(self) -> float:
        """Cumulative detection probability: 1 - unnormalised remaining mass (N = 1)."""
        return 1.0 if self.detected else 1.0 - self.nondetect

    def propagate(self, dt: float, rng: np.random.Generator) -> None:
        """Position update (6) for the particles; grid hypotheses are static."""
        if len(self.pos):
            self.motion.step(self.pos, self.vel, dt, rng)

    def predict(self, offsets: Array, rng: np.random.Generator) -> Array:
        """(n_epochs, n_p, 2) particle positions at the given time offsets (one fixed draw)."""
        return self.motion.paths(self.pos, self.vel, offsets, rng)

    def nondetect_factors(self, aims: Array, p_d: Array, r_fov: float) -> tuple[Array, Array]:
        """Per-element products of (1 - P_D) over the looks (eqs 7, 9)."""
        aims = np.asarray(aims, float).reshape(-1, 2)
        p_d = np.broadcast_to(np.asarray(p_d, float), (len(aims),))
        fg = np.ones(self.grid.n)
        li, ci = self.grid.cells_within(aims, r_fov)
        np.multiply.at(fg, ci, 1.0 - p_d[li])
        fp = np.ones(len(self.pos))
        if len(self.pos) and len(aims):
            inside = covers(aims, self.pos, r_fov)
            fp = np.prod(np.where(inside, 1.0 - p_d[:, None], 1.0), axis=0)
        return fg, fp

    def update_no_detection(self, aims: Array, p_d: Array, r_fov: float) -> None:
        """Weight update (7)/(9) for empty dwells, then re-normalisation (8)/(10) to N."""
        before = self.total
        fg, fp = self.nondetect_factors(aims, p_d, r_fov)
        self.w_grid *= fg
        self.w_part *= fp
        after = self.total
        if not self.detected:
            self.nondetect *= after / before
        self._normalise()

    def update_detection(
        self, aim: Array, p_d: float, r_fov: float, rng: np.random.Generator, n_new: int = 300
    ) -> None:
        """A detection in FOV(aim): Bayes update, then the detected mass becomes a track (2.3).

        With no false alarms the target is inside the FOV: weights outside drop to zero, grid
        mass inside is handed to a new particle filter spread uniformly over the FOV.
        """
        aim = np.asarray(aim, float)
        _, ci = self.grid.cells_within(aim[None], r_fov)
        grid_in = float(self.w_grid[ci].sum())
        inside_p = covers(aim, self.pos, r_fov)[0]
        self.w_part = np.where(inside_p, self.w_part, 0.0)
        self.w_grid = np.zeros_like(self.w_grid)
        if grid_in > 0:
            rad = r_fov * np.sqrt(rng.random(n_new))
            ang = rng.random(n_new) * 2 * np.pi
            newp = aim + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
            newv = _initial_velocity(
                n_new, float(np.linalg.norm(self.vel[0])) if len(self.vel) else 0.0, rng
            )
            tid = int(self.track.max()) + 1 if len(self.track) else 0
            self.pos = np.concatenate([self.pos, newp])
            self.vel = np.concatenate([self.vel, newv])
            self.w_part = np.concatenate([self.w_part, np.full(n_new, grid_in / n_new)])
            self.track = np.concatenate([self.track, np.full(n_new, tid)])
            self.motion._reflect(self.pos, self.vel)
        keep = self.w_part > 0
        self.pos, self.vel = self.pos[keep], self.vel[keep]
        self.w_part, self.track = self.w_part[keep], self.track[keep]
        self.detected = True
        self._normalise()

    def _normalise(self) -> None:
        tot = self.total
        if tot > 0:
            s = self.n_targets / tot
            self.w_grid *= s
            self.w_part *= s

    def points(self) -> tuple[Array, Array]:
        """All element positions and weights (cells then particles), for graph pruning."""
        return (
            np.concatenate([self.centres, self.pos]),
            np.concatenate([self.w_grid, self.w_part]),
        )


def _initial_velocity(n: int, speed: float, rng: np.random.Generator) -> Array:
    if n == 0 or speed == 0:
        return np.zeros((n, 2))
    ang = rng.random(n) * 2 * np.pi
    return speed * np.column_stack([np.cos(ang), np.sin(ang)])
