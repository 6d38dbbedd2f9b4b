"""HorizonProblem: the frozen snapshot of one planning instant (DESIGN.md, "The data flow").

Every planner, heuristic or exact, reads a :class:`HorizonProblem` and returns a
:class:`~searchopt.plan.Plan`. The snapshot holds the agents and their committed waypoints, the
candidate graph G_k, the belief elements (cell weights; particles with positions predicted at
every measurement epoch by one fixed draw) and the earlier agents' fixed sensor tasks (eq 15).
Candidate paths and the UAV position at every epoch along them are derived here, by the rules
documented in ``models/README.md``, so that a JSON reader can recompute and check them.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from .belief import GridSpec
from .graph import Graph
from .sensor import Looks, SensorModel, log_nondetect

__all__ = ["AgentState", "HorizonProblem", "Route", "RouteNode", "SensorModel"]

Array = np.ndarray
FORMAT_VERSION = 1


@dataclass(frozen=True)
class AgentState:
    """A UAV at the planning instant: where it is and the waypoints it has committed to (3.1)."""

    position: tuple[float, float]
    committed: tuple[int, ...]
    previous: int | None = None
    last_aim: tuple[float, float] | None = None


@dataclass(frozen=True, eq=False)
class RouteNode:
    """A node of an agent's route tree: the committed route (root) or one prefix of a path."""

    parent: int
    prefix: tuple[int, ...]
    epochs: tuple[int, ...]
    start_km: float
    end_km: float
    uav: Array  # (len(epochs), 2) UAV positions at the node's epochs


@dataclass(frozen=True, eq=False)
class Route:
    """One candidate path P of an agent with the measurement epochs along its whole route."""

    path: tuple[int, ...]
    nodes: tuple[int, ...]
    epochs: Array
    uav: Array
    length_km: float


@dataclass(frozen=True, eq=False)
class HorizonProblem:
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

    def with_particles(self, part_pos: Array) -> HorizonProblem:
        """The same instant with particle positions per epoch attached.

        The route trees do not depend on the particles, so the copy keeps the ones already
        derived (they fix how many epochs of predictions are needed in the first place).
        """
        out = replace(self, part_pos=part_pos)
        if "trees" in self.__dict__:
            out.__dict__["trees"] = self.__dict__["trees"]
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
        return w * np.exp(self.log_nondetect(self.fixed_looks))

    @cached_property
    def step_km(self) -> float:
        """Ground distance flown per measurement period."""
        return self.speed * self.sensor.period

    # ---- candidate paths and route trees (3.1 step 5) ----------------------------------------
    def candidate_paths(self, a: int) -> list[tuple[int, ...]]:
        """All l-edge walks on G_k from the last committed waypoint, no immediate U-turns.

        A U-turn is allowed only at a dead end (a vertex whose only neighbour is the one it came
        from), so every agent has at least one candidate path on a connected graph.
        """
        ag = self.agents[a]
        prev = ag.committed[-2] if len(ag.committed) > 1 else ag.previous
        paths: list[tuple[int, ...]] = [(ag.committed[-1],)]
        prevs: list[int | None] = [prev]
        for _ in range(self.horizon):
            nxt: list[tuple[int, ...]] = []
            nprev: list[int | None] = []
            for p, pv in zip(paths, prevs, strict=True):
                nb = [int(u) for u in self.graph.neighbors(p[-1])]
                fwd = [u for u in nb if u != pv] or nb
                for u in fwd:
                    nxt.append((*p, u))
                    nprev.append(p[-1])
            paths, prevs = nxt, nprev
        return paths

    @cached_property
    def trees(self) -> tuple[tuple[tuple[RouteNode, ...], tuple[Route, ...]], ...]:
        """Per agent: (route-tree nodes, routes). Node 0 is the committed route."""
        return tuple(self._tree(a) for a in range(self.n_agents))

    def routes(self, a: int) -> tuple[Route, ...]:
        return self.trees[a][1]

    def nodes(self, a: int) -> tuple[RouteNode, ...]:
        return self.trees[a][0]

    def route_for(self, a: int, path: tuple[int, ...]) -> Route:
        for r in self.routes(a):
            if r.path == tuple(path):
                return r
        raise KeyError(path)

    def _polyline(self, a: int) -> list[Array]:
        ag = self.agents[a]
        return [np.asarray(ag.position, float)] + [self.graph.positions[v] for v in ag.committed]

    def _tree(self, a: int) -> tuple[tuple[RouteNode, ...], tuple[Route, ...]]:
        pts = self._polyline(a)
        seg = [float(np.linalg.norm(q - p)) for p, q in zip(pts[:-1], pts[1:], strict=True)]
        lc = float(sum(seg))
        step = self.step_km
        nodes: list[RouteNode] = []
        index: dict[tuple[int, ...], int] = {}

        def epochs_in(s: float, e: float) -> tuple[int, ...]:
            first = int(np.ceil(s / step - 1e-9))
            return tuple(k for k in range(first, int(np.ceil(e / step - 1e-9))) if k * step < e)

        ep0 = epochs_in(0.0, lc)
        nodes.append(RouteNode(-1, (), ep0, 0.0, lc, _along(pts, np.asarray(ep0) * step)))
        index[()] = 0
        routes: list[Route] = []
        pos = self.graph.positions
        for path in self.candidate_paths(a):
            chain, start = [0], lc
            for j in range(1, len(path)):
                pre = path[1 : j + 1]
                p, q = pos[path[j - 1]], pos[path[j]]
                end = start + float(np.linalg.norm(q - p))
                if pre not in index:
                    index[pre] = len(nodes)
                    ep = epochs_in(start, end)
                    f = (np.asarray(ep) * step - start) / max(end - start, 1e-12)
                    uav = p + f[:, None] * (q - p) if ep else np.zeros((0, 2))
                    nodes.append(RouteNode(index[path[1:j]], pre, ep, start, end, uav))
                chain.append(index[pre])
                start = end
            ep_all = np.array([e for n in chain for e in nodes[n].epochs], dtype=int)
            uav_all = np.concatenate([nodes[n].uav for n in chain]).reshape(-1, 2)
            routes.append(Route(tuple(path), tuple(chain), ep_all, uav_all, start))
        return tuple(nodes), tuple(routes)

    def flight_time(self, a: int, path: tuple[int, ...]) -> float:
        """Planned flight time of agent a along its committed route and path (s)."""
        return self.route_for(a, path).length_km / self.speed

    @cached_property
    def required_epochs(self) -> int:
        return max(
            int(r.epochs.max()) + 1
            for a in range(self.n_agents)
            for r in self.routes(a)
            if len(r.epochs)
        )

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
    def from_dict(cls, d: dict[str, Any]) -> HorizonProblem:
        if d.get("format") != "searchopt.horizon-problem":
            raise ValueError("format: not a searchopt.horizon-problem document")
        if d.get("version") != FORMAT_VERSION:
            raise ValueError(f"version: unsupported version {d.get('version')!r}")
        g, s = d["grid"], d["sensor"]
        grid = GridSpec(float(g["width_km"]), float(g["height_km"]), float(g["cell_km"]))
        cell_w = np.zeros(grid.n)
        cell_w[np.asarray(d["cells"]["index"], int)] = np.asarray(d["cells"]["weight"], float)
        p = d["particles"]
        pw = np.asarray(p["weight"], float)
        pp = np.asarray(p["position"], float).reshape(-1, len(pw), 2)
        fl = d.get("fixed_looks", {"epoch": [], "aim": [], "p_d": []})
        return cls(
            grid=grid,
            sensor=SensorModel(
                float(s["r_fov_km"]),
                float(s["r_for_km"]),
                float(s["p_detect"]),
                float(s.get("range_falloff", 0.0)),
                float(s["period_s"]),
                None if s.get("slew_km") is None else float(s["slew_km"]),
            ),
            speed=float(d["speed_km_s"]),
            horizon=int(d["horizon"]),
            objective=d["objective"],
            graph=Graph.from_dict(d["graph"]),
            agents=tuple(
                AgentState(
                    tuple(ag["position"]),
                    tuple(int(v) for v in ag["committed"]),
                    ag.get("previous"),
                    None if ag.get("last_aim") is None else tuple(ag["last_aim"]),
                )
                for ag in d["agents"]
            ),
            cell_w=cell_w,
            part_w=pw,
            part_pos=pp,
            part_track=np.asarray(p["track"], int),
            fixed_epoch=np.asarray(fl["epoch"], int),
            fixed_aim=np.asarray(fl["aim"], float).reshape(-1, 2),
            fixed_pd=np.asarray(fl["p_d"], float),
            t0=float(d.get("t0_s", 0.0)),
            meta=dict(d.get("meta", {})),
        )

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict()), encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path) -> HorizonProblem:
        return cls.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))


def _along(points: list[Array], dist: Array) -> Array:
    """Positions at arc lengths ``dist`` along the polyline through ``points``."""
    pts = np.asarray(points, float)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 0])  # np.interp needs increasing abscissae
    pts, seg = pts[keep], seg[seg > 0]
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    if len(dist) == 0:
        return np.zeros((0, 2))
    return np.column_stack([np.interp(dist, cum, pts[:, 0]), np.interp(dist, cum, pts[:, 1])])
