"""HorizonProblem: the frozen snapshot of one planning instant (DESIGN.md, "The data flow").

Every planner, heuristic or exact, reads a :class:`HorizonProblem` and returns a
:class:`~searchopt.plan.Plan`. The snapshot holds the agents and their committed waypoints, the
candidate graph G_k, the belief elements (cell weights; particles with positions predicted at
every measurement epoch by one fixed draw) and the earlier agents' fixed sensor tasks (eq 15).
Candidate paths and the UAV position at every epoch along them are derived from these fields by
:mod:`searchopt.routes`, by the rules documented in ``models/README.md``, so that a JSON reader
can recompute and check them.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from .belief import GridSpec
from .graph import Graph
from .limits import DEFAULT as DEFAULT_LIMITS
from .routes import AgentState, Route, RouteNode, RouteTree, candidate_paths, route_tree
from .sensor import Looks, SensorModel, log_nondetect

__all__ = ["AgentState", "HorizonProblem", "Route", "RouteNode", "SensorModel"]

Array = np.ndarray
FORMAT_VERSION = 1


@dataclass(frozen=True, eq=False)
class HorizonProblem:
    """One planning instant, frozen: what every planner reads (DESIGN.md, "The data flow").

    Agents and their committed waypoints, the candidate graph G_k, the belief elements (cell
    weights; particles with positions predicted per epoch), the fixed looks S_0 (eq 15), sensor
    and horizon. Route trees are derived (:mod:`searchopt.routes`). JSON: :meth:`save`,
    :meth:`load` (format documented in models/README.md).

    Examples
    --------
    >>> import searchopt as so
    >>> p = so.HorizonProblem.load(so.instance_path("tiny-2a-h1-rate"))
    >>> p.n_agents, p.horizon, p.objective, len(p.routes(0)) > 0
    (2, 1, 'rate', True)
    """

    grid: GridSpec
    sensor: SensorModel
    speed: float
    horizon: int
    objective: str
    graph: Graph
    agents: tuple[AgentState, ...]
    cell_w: Array
    part_w: Array
    part_pos: Array
    part_track: Array
    fixed_epoch: Array = field(default_factory=lambda: np.zeros(0, int))
    fixed_aim: Array = field(default_factory=lambda: np.zeros((0, 2)))
    fixed_pd: Array = field(default_factory=lambda: np.zeros(0))
    t0: float = 0.0
    meta: dict[str, Any] = field(default_factory=dict)
    # per agent; built here unless given (snapshot builds them first to size the prediction)
    trees: tuple[RouteTree, ...] = field(default=(), repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.objective not in ("rate", "reward"):
            raise ValueError(f"objective must be 'rate' or 'reward', not {self.objective!r}")
        if self.part_pos.shape[1:] != (len(self.part_w), 2):
            raise ValueError("part_pos must have shape (n_epochs, n_particles, 2)")
        for a, ag in enumerate(self.agents):
            if not ag.committed:
                raise ValueError(f"agents[{a}].committed is empty")
            for v in ag.committed:
                if not (0 <= v < len(self.graph.positions)) or not self.graph.active[v]:
                    raise ValueError(f"agents[{a}].committed vertex {v} is not in the graph")
        step = self.step_km
        given = self.trees
        ok = len(given) == self.n_agents and all(
            t.built_for(self.graph, ag, self.horizon, step)
            for t, ag in zip(given, self.agents, strict=True)
        )
        if not ok:  # also after dataclasses.replace(agents=...): the old trees are not ours
            trees = build_trees(self.graph, self.agents, self.horizon, step)
            object.__setattr__(self, "trees", trees)

    def __repr__(self) -> str:
        paths = sum(len(t.routes) for t in self.trees)
        return (
            f"HorizonProblem(t0 = {self.t0:g} s, {self.n_agents} agent(s), horizon "
            f"{self.horizon}, objective {self.objective}, {int(self.graph.active.sum())} "
            f"vertices, {paths} candidate paths, {int((self.cell_w != 0).sum())} cells + "
            f"{len(self.part_w)} particles, {self.n_epochs} epochs, "
            f"{len(self.fixed_epoch)} fixed looks)"
        )

    @property
    def n_agents(self) -> int:
        return len(self.agents)

    @property
    def n_cells(self) -> int:
        return self.grid.n

    @property
    def n_epochs(self) -> int:
        return int(self.part_pos.shape[0])

    @cached_property
    def cell_centres(self) -> Array:
        return self.grid.centres()

    @cached_property
    def cloud_centres(self) -> Array:
        """(n_epochs, n_tracks, 2) weighted centre of mass of each particle cloud per epoch.

        With the cell centres these are the candidate aims of 2.4 (models/README.md).
        """
        if len(self.part_w) == 0 or self.part_w.sum() <= 0:
            return np.zeros((self.n_epochs, 0, 2))
        tracks = np.unique(self.part_track)
        out = np.zeros((self.n_epochs, len(tracks), 2))
        by_part = self.part_pos.transpose(1, 0, 2)
        for j, t in enumerate(tracks):
            m = self.part_track == t
            wt = self.part_w[m]
            if wt.sum() > 0:
                at = np.flatnonzero(m)
                if at[-1] - at[0] + 1 == len(at):  # one run (the belief's tracks are): a view
                    x = self.part_pos[:, at[0] : at[-1] + 1]
                else:
                    # part_pos[:, m] (a boolean mask on axis 1 is slow) with its memory layout
                    x = np.take(by_part, at, 0).transpose(1, 0, 2)
                # einsum sums over p in particle order on either layout (the same doubles:
                # tests/test_cloud_centres.py compares both)
                out[:, j] = np.einsum("epk,p->ek", x, wt) / wt.sum()
        return out

    @property
    def fixed_looks(self) -> Looks:
        """The earlier agents' fixed sensor tasks S_0 (eq 15) as one record."""
        return Looks(self.fixed_epoch, self.fixed_aim, self.fixed_pd)

    def log_nondetect(self, looks: Looks) -> Array:
        """sum of log(1 - P_D) over the looks covering each element, cells then particles."""
        return log_nondetect(self.grid, self.part_pos, self.sensor.r_fov, looks)

    @cached_property
    def weights(self) -> Array:
        """Element weights w_i (cells, then particles) conditioned on the fixed looks (eq 15)."""
        w = np.concatenate([self.cell_w, self.part_w])
        if len(self.fixed_epoch) == 0:
            return w  # w exp(0) = w bit for bit
        return w * np.exp(self.log_nondetect(self.fixed_looks))

    @property
    def step_km(self) -> float:
        """Ground distance flown per measurement period."""
        return self.speed * self.sensor.period

    # ---- candidate paths and route trees (3.1 step 5) ----------------------------------------
    def candidate_paths(self, a: int) -> list[tuple[int, ...]]:
        """All l-edge walks of agent a (see :func:`searchopt.routes.candidate_paths`)."""
        return candidate_paths(self.graph, self.agents[a], self.horizon)

    def routes(self, a: int) -> tuple[Route, ...]:
        return self.trees[a].routes

    def nodes(self, a: int) -> tuple[RouteNode, ...]:
        return self.trees[a].nodes

    def route_for(self, a: int, path: tuple[int, ...]) -> Route:
        return self.trees[a].route(path)

    def flight_time(self, a: int, path: tuple[int, ...]) -> float:
        """Planned flight time of agent a along its committed route and path (s)."""
        return self.route_for(a, path).length_km / self.speed

    @cached_property  # the trees are fixed once built
    def required_epochs(self) -> int:
        """Epochs 0..n-1 that some candidate route reaches (the particle predictions needed)."""
        return required_epochs(self.trees)

    # ---- JSON ------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        s = self.sensor
        return {
            "format": "searchopt.horizon-problem",
            "version": FORMAT_VERSION,
            "meta": self.meta,
            "t0_s": self.t0,
            "grid": {
                "width_km": self.grid.width,
                "height_km": self.grid.height,
                "cell_km": self.grid.cell,
            },
            "sensor": {
                "r_fov_km": s.r_fov,
                "r_for_km": s.r_for,
                "p_detect": s.p_detect,
                "range_falloff": s.range_falloff,
                "period_s": s.period,
                "slew_km": s.slew_km,
            },
            "speed_km_s": self.speed,
            "horizon": self.horizon,
            "objective": self.objective,
            "graph": self.graph.to_dict(),
            "agents": [
                {
                    "position": list(ag.position),
                    "committed": list(ag.committed),
                    "previous": ag.previous,
                    "last_aim": None if ag.last_aim is None else list(ag.last_aim),
                }
                for ag in self.agents
            ],
            "cells": {
                "index": np.flatnonzero(self.cell_w).tolist(),
                "weight": self.cell_w[self.cell_w != 0].tolist(),
            },
            "particles": {
                "weight": self.part_w.tolist(),
                "track": self.part_track.tolist(),
                "position": self.part_pos.tolist(),
            },
            "fixed_looks": {
                "epoch": self.fixed_epoch.tolist(),
                "aim": self.fixed_aim.tolist(),
                "p_d": self.fixed_pd.tolist(),
            },
            "derived": {
                "candidate_paths": [
                    [list(r.path) for r in self.routes(a)] for a in range(self.n_agents)
                ],
                "route_epochs": [
                    [r.epochs.tolist() for r in self.routes(a)] for a in range(self.n_agents)
                ],
                "route_uav": [
                    [r.uav.tolist() for r in self.routes(a)] for a in range(self.n_agents)
                ],
            },
        }

    @classmethod
    def from_dict(
        cls, d: dict[str, Any], *, file: str | Path = "(problem)", limits: Any = DEFAULT_LIMITS
    ) -> HorizonProblem:
        """Validate a document (``searchopt.schema``: strict types, ranges, the size of the
        work against ``limits``, None: unlimited) and build it; errors name ``file``."""
        from .schema import finish_problem, validate_problem

        doc, n_ep = validate_problem(d, file, limits)
        g, s, p, fl, gd = doc.grid, doc.sensor, doc.particles, doc.fixed_looks, doc.graph
        grid = GridSpec(g.width_km, g.height_km, g.cell_km)
        cell_w = np.zeros(grid.n)
        cell_w[np.asarray(doc.cells.index, int)] = np.asarray(doc.cells.weight, float)
        pw = np.asarray(p.weight, float)
        pp = np.asarray(p.position, float).reshape(n_ep, len(pw), 2)
        graph = Graph(
            np.asarray(gd.positions, float).reshape(-1, 2),
            np.asarray(gd.edges, np.int64).reshape(-1, 2),
            np.asarray(gd.active, bool),
            gd.kind,
        )
        pr = cls(
            grid=grid,
            sensor=SensorModel(
                s.r_fov_km, s.r_for_km, s.p_detect, s.range_falloff, s.period_s, s.slew_km
            ),
            speed=doc.speed_km_s,
            horizon=doc.horizon,
            objective=doc.objective,
            graph=graph,
            agents=tuple(
                AgentState(
                    (ag.position[0], ag.position[1]), tuple(ag.committed), ag.previous, ag.last_aim
                )
                for ag in doc.agents
            ),
            cell_w=cell_w,
            part_w=pw,
            part_pos=pp,
            part_track=np.asarray(p.track, int),
            fixed_epoch=np.asarray(fl.epoch, int),
            fixed_aim=np.asarray(fl.aim, float).reshape(-1, 2),
            fixed_pd=np.asarray(fl.p_d, float),
            t0=doc.t0_s,
            meta=dict(doc.meta),
        )
        out: HorizonProblem = finish_problem(pr, doc, file, n_ep)
        return out

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict()), encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path, *, limits: Any = DEFAULT_LIMITS) -> HorizonProblem:
        """Read and validate a file; errors name it (``searchopt.schema.SchemaError``)."""
        from .schema import read_json

        return cls.from_dict(read_json(path, limits), file=path, limits=limits)


def required_epochs(trees: tuple[RouteTree, ...]) -> int:
    return max((t.n_epochs for t in trees), default=0)


def build_trees(
    graph: Graph, agents: tuple[AgentState, ...], horizon: int, step: float
) -> tuple[RouteTree, ...]:
    """The route tree of every agent (3.1 step 5), in agent order."""
    return tuple(route_tree(graph, ag, horizon, step) for ag in agents)
