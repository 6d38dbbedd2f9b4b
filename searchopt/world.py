"""The world of one mission and the pure snapshot of a planning instant (DESIGN.md, data flow).

A :class:`World` is what the receding-horizon loop changes: the belief x(k) (occupancy grid plus
particle filters, 2.1-2.3), the truth target, the UAVs and their plans, the base graph and the
current G_k (2.6, 2.7), the clock and the run's random streams. :func:`snapshot` reads a world
and returns the frozen :class:`~searchopt.problem.HorizonProblem` of one planning instant; it
changes nothing in the world and, unless the caller hands it a generator, consumes no randomness
of the run.

>>> import searchopt as so
>>> world = so.World.from_scenario(so.load_scenario(so.scenario_path("small")), seed=3)
>>> problem = so.snapshot(world)
>>> problem.n_agents, problem.t0
(2, 0.0)
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from .belief import Belief
from .config import Scenario
from .graph import Graph, hex_lattice, square_lattice
from .plan import AgentPlan
from .problem import AgentState, HorizonProblem, SensorModel, build_trees, required_epochs
from .pruning import dynamic_graph, pruning_mass

Array = np.ndarray
GraphKind = Literal["dynamic", "static"]


@dataclass
class Streams:
    """The run's independent random streams, spawned from one seed (STYLE lesson 3)."""

    belief: np.random.Generator
    truth: np.random.Generator
    detect: np.random.Generator
    plan: np.random.Generator

    @classmethod
    def from_seed(cls, seed: int) -> Streams:
        return cls(*np.random.default_rng(seed).spawn(4))


@dataclass
class Agent:
    """Runtime state of one UAV: its route polyline since its last plan and the plan itself."""

    position: Array
    committed: list[int]
    previous: int | None = None
    plan: AgentPlan | None = None
    plan_k: int = 0  # world epoch of the plan's epoch 0
    route_v: list[int] = field(default_factory=list)  # vertices ahead, in flight order
    route_pts: Array = field(default_factory=lambda: np.zeros((0, 2)))  # from plan position
    route_cum: Array = field(default_factory=lambda: np.zeros(1))  # arc length at route_pts
    route_line: tuple[Array, Array] | None = None  # routes.polyline(route_pts)
    flown: float = 0.0
    last_aim: tuple[float, float] | None = None
    route_uav: Array = field(default_factory=lambda: np.zeros((0, 2)))

    def aim_at(self, k: int) -> tuple[tuple[float, float] | None, Array]:
        """The aim the plan holds for world epoch k (None: idle) and the UAV position then."""
        j = k - self.plan_k
        if self.plan is None or not (0 <= j < len(self.plan.aims)):
            return None, self.position
        return self.plan.aims[j], self.route_uav[j]

    def state(self) -> AgentState:
        p = self.position
        return AgentState(
            (float(p[0]), float(p[1])), tuple(self.committed), self.previous, self.last_aim
        )


def sensor_model(sc: Scenario) -> SensorModel:
    """The scenario's sensor as the core's :class:`SensorModel` (2, 2.4)."""
    s = sc.sensor
    return SensorModel(sc.r_fov, sc.r_for, s.p_detect, s.range_falloff, s.period_s, s.slew_km)


def base_graph(sc: Scenario, kind: GraphKind) -> Graph:
    """The hex lattice of 3.1 step 1 ("dynamic": pruned into G_k) or the static square one."""
    w, h = sc.region.width_km, sc.region.height_km
    return square_lattice(w, h, sc.r_for) if kind == "static" else hex_lattice(w, h, sc.r_for)


@dataclass
class World:
    """Everything the receding-horizon loop of 3.1 reads and changes.

    Build one with :meth:`from_scenario`; the simulator mutates it, :func:`snapshot` reads it.

    Examples
    --------
    >>> import searchopt as so
    >>> w = so.World.from_scenario(so.load_scenario(so.scenario_path("paper")), agents=2)
    >>> len(w.agents), w.t, w.belief.grid.nx, round(w.belief.total, 12)
    (2, 0.0, 70, 1.0)
    """

    scenario: Scenario
    seed: int
    graph_kind: GraphKind
    streams: Streams
    sensor: SensorModel
    base: Graph
    graph: Graph
    belief: Belief
    truth: Array
    truth_vel: Array
    agents: list[Agent]
    k: int = 0

    @classmethod
    def from_scenario(
        cls,
        sc: Scenario,
        agents: int | None = None,
        seed: int | None = None,
        graph: GraphKind = "dynamic",
    ) -> World:
        """The world at t = 0: prior x(0), a truth drawn from it, UAVs at their base vertices.

        ``agents`` and ``seed`` default to the scenario's ``uav.agents`` and ``mission.seed``.
        """
        seed = sc.mission.seed if seed is None else seed
        m = sc.uav.agents if agents is None else agents
        streams = Streams.from_seed(seed)
        base = base_graph(sc, graph)
        belief = Belief.from_scenario(sc, streams.belief)
        truth = draw_truth(belief, streams.truth, sc.target.truth_in_cell == "centre")
        vel = np.zeros(2)
        if sc.target.motion == "ncv" and sc.target.speed_km_s > 0:
            ang = streams.truth.random() * 2 * np.pi
            vel = sc.target.speed_km_s * np.array([np.cos(ang), np.sin(ang)])
        starts = [np.asarray(sc.uav.starts[j % len(sc.uav.starts)], float) for j in range(m)]
        dist = np.linalg.norm(base.positions[None] - np.asarray(starts)[:, None], axis=2)
        near = np.argmin(np.where(base.active[None], dist, np.inf), axis=1)
        fleet = [Agent(base.positions[v].copy(), [int(v)]) for v in near]
        world = cls(
            sc, seed, graph, streams, sensor_model(sc), base, base, belief, truth, vel, fleet
        )
        world.regenerate_graph()
        return world

    @property
    def t(self) -> float:
        """Mission time at the start of epoch k (s)."""
        return self.k * self.sensor.period

    def regenerate_graph(self) -> None:
        """G_k from the base lattice and the belief (2.7); the static lattice never changes.

        A vertex some agent has committed to or still plans to fly through is never pruned.
        """
        if self.graph_kind == "static":
            return
        b, pl = self.belief, self.scenario.planner
        keep = sorted({v for ag in self.agents for v in ag.committed + ag.route_v})
        mass = pruning_mass(
            self.base,
            b.centres,
            b.w_grid,
            b.pos,
            b.w_part,
            self.scenario.r_for,
            pl.prune_threshold,
            keep,
            pl.min_vertices,
        )
        self.graph = dynamic_graph(self.base, mass, pl.prune_threshold, keep, pl.min_vertices)

    def fixed_looks(self, planning: list[int]) -> tuple[Array, Array, Array]:
        """The remaining scheduled looks of the agents not planning now (eq 15), epochs from k."""
        fe, fa, fp = [], [], []
        for j, ag in enumerate(self.agents):
            if j in planning or ag.plan is None:
                continue
            off = self.k - ag.plan_k
            for i in range(max(off, 0), len(ag.plan.aims)):
                q = ag.plan.aims[i]
                if q is not None:
                    fe.append(i - off)
                    fa.append(q)
                    fp.append(float(self.sensor.p_d(ag.route_uav[i], np.asarray(q))))
        return np.asarray(fe, int), np.asarray(fa, float).reshape(-1, 2), np.asarray(fp, float)


def draw_truth(belief: Belief, rng: np.random.Generator, centre: bool = False) -> Array:
    """The truth target drawn from the prior x(0) as represented (docs/DECISIONS.md, Truth).

    A cell (then uniform inside it, or at its centre with ``centre``) or a particle, with
    probability equal to its weight, so the belief is calibrated by construction up to the
    cell-centre point model of a look (2.2). The offset is drawn in both cases, so a seed gives
    the same cell and the same later draws either way.
    """
    pts, w = belief.points()
    i = int(rng.choice(len(w), p=w / w.sum()))
    if i >= belief.grid.n:
        return pts[i].copy()
    off = (rng.random(2) - 0.5) * np.array([belief.grid.dx, belief.grid.dy])
    return pts[i] + (0.0 if centre else off)


def snapshot(
    world: World,
    planning: list[int] | None = None,
    fixed: bool = True,
    rng: np.random.Generator | None = None,
    meta: dict[str, object] | None = None,
) -> HorizonProblem:
    """The HorizonProblem of the agents ``planning`` (default: all) at the world's instant.

    Examples
    --------
    >>> import searchopt as so
    >>> w = so.World.from_scenario(so.load_scenario(so.scenario_path("small")), seed=2)
    >>> p = so.snapshot(w, planning=[1])
    >>> p.n_agents, p.meta["agents"], p.n_epochs >= p.required_epochs
    (1, [1], True)

    With ``fixed`` the other agents' remaining looks are fixed tasks (eq 15). Particles are
    predicted over the horizon by one draw from ``rng``; by default the draw the world's plan
    stream would give next, the stream left as it was (the simulator passes the stream itself,
    to be consumed). The route
    trees are built once, first, because they fix how many epochs must be predicted. ``meta``
    is recorded in the problem (and its JSON) as it is.
    """
    sc = world.scenario
    planning = list(range(len(world.agents))) if planning is None else list(planning)
    states = tuple(world.agents[a].state() for a in planning)
    if fixed:
        fe, fa, fp = world.fixed_looks(planning)
    else:
        fe, fa, fp = np.zeros(0, int), np.zeros((0, 2)), np.zeros(0)
    step = sc.uav.speed_km_s * world.sensor.period
    trees = build_trees(world.graph, states, sc.planner.horizon, step)
    n_ep = max(required_epochs(trees), int(fe.max()) + 1 if len(fe) else 0)
    b = world.belief
    offsets = np.arange(n_ep) * world.sensor.period
    pos = _predict_pure(b, offsets, world.streams.plan) if rng is None else b.predict(offsets, rng)
    return HorizonProblem(
        grid=b.grid,
        sensor=world.sensor,
        speed=sc.uav.speed_km_s,
        horizon=sc.planner.horizon,
        objective=sc.planner.objective,
        graph=world.graph,
        agents=states,
        cell_w=b.w_grid.copy(),
        part_w=b.w_part.copy(),
        part_pos=pos,
        part_track=b.track.copy(),
        fixed_epoch=fe,
        fixed_aim=fa,
        fixed_pd=fp,
        t0=world.t,
        meta={
            "scenario": sc.name,
            "seed": world.seed,
            "epoch": world.k,
            # only when not the default, so that the instances of "route" runs stay as they were
            **({"rate": sc.planner.rate} if sc.planner.rate != "route" else {}),
            **(meta or {}),
            "agents": planning,
        },
        trees=trees,
    )


_BIT_GENERATORS = (np.random.PCG64, np.random.PCG64DXSM, np.random.MT19937, np.random.Philox)


def _predict_pure(belief: Belief, offsets: Array, rng: np.random.Generator) -> Array:
    """``belief.predict`` on the draws ``rng`` would give next, ``rng`` left as it was.

    A numpy bit generator draws itself and has its state put back (state dicts, a few us),
    rather than a copy drawing: a fresh generator costs its seeding and, in the compiled walk,
    numba's unboxing of a new bit generator (about 45 us in all per snapshot). The world is
    not shared between threads, so nothing else draws from it meanwhile. Other bit
    generators are deep-copied, and the copy draws.
    """
    bg = rng.bit_generator
    if type(bg) not in _BIT_GENERATORS:
        return belief.predict(offsets, copy.deepcopy(rng))
    state = bg.state
    try:
        return belief.predict(offsets, rng)
    finally:
        bg.state = state
