"""Scenario files: TOML validated into typed, frozen objects at the edge.

The core never sees a raw dict. Every bad value becomes an :class:`InputError` that names the
file, the field and the reason on one line (the CLI turns it into exit code 2).
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

Pos = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNeg = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Prob = Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)]
Coord = Annotated[float, Field(allow_inf_nan=False)]


class InputError(Exception):
    """Bad user input: ``file: field: reason`` on one line."""

    def __init__(self, file: str | Path, field: str, reason: str) -> None:
        self.file, self.field, self.reason = str(file), field, reason
        super().__init__(f"{file}: {field}: {reason}")


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Region(_Model):
    """The search region R: an axis-aligned rectangle (km)."""

    width_km: Pos = 75.0
    height_km: Pos = 75.0


class SensorConfig(_Model):
    """Gimbaled sensor (paper 2, 2.4): circular FOV inside a circular FOR, one task per period."""

    for_diameter_km: Pos = 6.0
    fov_diameter_km: Pos = 1.5
    p_detect: Prob = 0.8
    # P_D(d) = p_detect * (1 - range_falloff * d / r_for), d = ground range UAV -> aim point.
    range_falloff: Annotated[float, Field(ge=0, lt=1, allow_inf_nan=False)] = 0.0
    period_s: Pos = 15.0
    # Maximum ground distance between consecutive aim points per period; omit for no slew limit.
    slew_km: Pos | None = None

    @model_validator(mode="after")
    def _fov_inside_for(self) -> SensorConfig:
        if self.fov_diameter_km > self.for_diameter_km:
            raise ValueError(
                "fov_diameter_km must not exceed for_diameter_km (FOV lies inside FOR)"
            )
        return self


class UavConfig(_Model):
    speed_km_s: Pos = 0.05
    # Start positions (km); agent j starts at the base vertex nearest starts[j % len(starts)].
    starts: list[tuple[Coord, Coord]] = Field(default_factory=lambda: [(2.0, 2.0)], min_length=1)
    agents: Annotated[int, Field(ge=1, le=16)] = 1


class Cluster(_Model):
    """One Gaussian component of the prior, carried by a particle filter (2.1, 2.3)."""

    mean_km: tuple[Coord, Coord]
    sigma_km: Pos
    weight: Pos = 1.0
    particles: Annotated[int, Field(ge=1, le=100_000)] = 500


class PriorConfig(_Model):
    """Target prior: a uniform share on the occupancy grid plus Gaussian particle clusters."""

    grid_mass: Annotated[float, Field(ge=0, le=1, allow_inf_nan=False)] = 1.0
    clusters: list[Cluster] = Field(default_factory=list)

    @model_validator(mode="after")
    def _some_mass(self) -> PriorConfig:
        if self.grid_mass < 1.0 and not self.clusters:
            raise ValueError("grid_mass < 1 needs at least one [[prior.clusters]] entry")
        if self.grid_mass == 0.0 and not self.clusters:
            raise ValueError("the prior has no mass")
        return self


class TargetConfig(_Model):
    """Truth target(s) and the particle motion model f_p of eq (6)."""

    count: Annotated[int, Field(ge=1, le=1)] = 1
    motion: Literal["static", "random_walk", "ncv"] = "static"
    # random_walk: position noise km per sqrt(s); ncv: acceleration noise km/s^2 per sqrt(s).
    noise: NonNeg = 0.0
    # ncv: initial speed of truth and particles (km/s), random heading.
    speed_km_s: NonNeg = 0.0
    # Where a truth drawn from a grid cell sits: "uniform" inside the cell (a continuous world)
    # or at its "centre", the point the belief's cell hypothesis stands for (2.2), so that a
    # look is credited exactly when it can detect. The same draws either way (paired seeds).
    truth_in_cell: Literal["uniform", "centre"] = "uniform"


class PlannerConfig(_Model):
    name: str = "coupled"
    horizon: Annotated[int, Field(ge=1, le=6)] = 3
    objective: Literal["rate", "reward"] = "rate"
    # What the GBMPS planners divide by under objective "rate" (DECISIONS.md, "Objective rate"):
    # "route": the reward of the whole route over its planned flight time (committed stretch
    # plus path, the project's rule); "path": eq 18 as written, r(P) / c(P) of the new path
    # P = (v_{i+2}, ..., v_{i+l}) alone. The exact models and the scorer always use "route".
    rate: Literal["route", "path"] = "route"
    # Dynamic graph (2.7): prune vertices whose mass within the FOR is below this threshold.
    prune_threshold: NonNeg = 1e-3
    min_vertices: Annotated[int, Field(ge=4)] = 12
    # Regenerate G_k every this many replans.
    regenerate_every: Annotated[int, Field(ge=1)] = 1
    # "event": only the agents at a waypoint replan, conditioned on the others' schedules (paper);
    # "team": all agents replan at every event.
    replan: Literal["event", "team"] = "event"
    # Time limit of one exact solve when an exact planner (exact-milp, exact-cpsat) is simulated.
    time_limit_s: Pos = 10.0


class MissionConfig(_Model):
    duration_s: Pos = 3600.0
    seed: Annotated[int, Field(ge=0)] = 0
    # What the first detection does: "search" records T* and the team keeps searching as though
    # the dwell had been empty (the final CDP then measures the search plan); "track" turns the
    # target into a particle filter and the team goes on; "stop" ends the run at T*.
    after_detection: Literal["search", "track", "stop"] = "search"


class Scenario(_Model):
    name: str = "scenario"
    region: Region = Field(default_factory=Region)
    sensor: SensorConfig = Field(default_factory=SensorConfig)
    uav: UavConfig = Field(default_factory=UavConfig)
    prior: PriorConfig = Field(default_factory=PriorConfig)
    target: TargetConfig = Field(default_factory=TargetConfig)
    planner: PlannerConfig = Field(default_factory=PlannerConfig)
    mission: MissionConfig = Field(default_factory=MissionConfig)

    @property
    def r_for(self) -> float:
        return self.sensor.for_diameter_km / 2.0

    @property
    def r_fov(self) -> float:
        return self.sensor.fov_diameter_km / 2.0

    @property
    def cell_km(self) -> float:
        """Grid side s = h / sqrt(2), h the FOV's smallest ground dimension (2.4)."""
        return self.sensor.fov_diameter_km / math.sqrt(2.0)

    @model_validator(mode="after")
    def _inside_region(self) -> Scenario:
        w, h = self.region.width_km, self.region.height_km
        for j, (x, y) in enumerate(self.uav.starts):
            if not (0 <= x <= w and 0 <= y <= h):
                raise ValueError(f"uav.starts[{j}] = ({x}, {y}) lies outside the region")
        for j, c in enumerate(self.prior.clusters):
            if not (0 <= c.mean_km[0] <= w and 0 <= c.mean_km[1] <= h):
                raise ValueError(f"prior.clusters[{j}].mean_km lies outside the region")
        if self.sensor.for_diameter_km > min(w, h):
            raise ValueError("sensor.for_diameter_km is larger than the region")
        return self

    def with_overrides(self, **sections: dict[str, Any]) -> Scenario:
        """A copy with some fields of some sections replaced (validated again)."""
        data = self.model_dump()
        for sec, values in sections.items():
            data[sec] = {**data[sec], **values}
        return Scenario.model_validate(data)


def _loc(err: dict[str, Any]) -> str:
    parts = [str(p) for p in err.get("loc", ()) if not str(p).startswith("function-after")]
    out = ""
    for p in parts:
        out += f"[{p}]" if p.isdigit() else (f".{p}" if out else p)
    return out or "(top level)"


def validation_error(file: str | Path, exc: ValidationError) -> InputError:
    """The first pydantic error as a one-line :class:`InputError`."""
    err = exc.errors()[0]
    msg = str(err.get("msg", "invalid value")).removeprefix("Value error, ")
    if err.get("type") == "extra_forbidden":
        msg = "unknown key"
    return InputError(file, _loc(dict(err)), msg)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario TOML file.

    Parameters
    ----------
    path : str or Path
        A scenario file (``searchopt.scenario_path("paper")`` for the shipped ones).

    Returns
    -------
    Scenario
        Frozen and validated; ``with_overrides`` gives a changed copy, validated again.

    Raises
    ------
    InputError
        On any problem, with ``file``, ``field`` and ``reason`` (one line).

    Examples
    --------
    >>> import searchopt as so
    >>> sc = so.load_scenario(so.scenario_path("paper"))
    >>> sc.uav.agents, sc.region.width_km, sc.sensor.fov_diameter_km
    (4, 75.0, 1.5)
    >>> sc.with_overrides(uav={"agents": 2}).uav.agents
    2
    """
    p = Path(path)
    try:
        raw = tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(p, "(file)", "no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(p, "(file)", f"cannot read: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise InputError(p, "(toml)", f"invalid TOML: {e}") from None
    try:
        return Scenario.model_validate(raw)
    except ValidationError as e:
        raise validation_error(p, e) from None
