"""Receding-horizon simulation of the team (paper 3.1 steps 2-6, section 4).

The :class:`Simulator` is the loop only. Each measurement period every agent executes the sensor
task its plan holds for that epoch, detections are drawn against the truth (Bernoulli P_D inside
the FOV), the belief is updated (eqs 7-12), agents and targets move, and every agent that reached
a waypoint commits the next one and replans (steps 4-6) on the regenerated G_k (2.7),
conditioned on the other agents' schedules (eq 15). The state lives in a
:class:`~searchopt.world.World`; each replan solves :func:`~searchopt.world.snapshot` of it. A
run returns a frozen :class:`SimulationResult`.

>>> import searchopt as so
>>> res = so.simulate(so.load_scenario(so.scenario_path("small")), seed=1)
>>> res.planner, res.agents, res.trajectories.shape[0], 0.0 <= res.reward <= 1.0
('coupled', 2, 2, True)
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np

from . import interrupt
from .budget import Budget
from .config import Scenario
from .graph import Graph
from .problem import HorizonProblem
from .registry import PlannerPreset
from .registry import planner as preset_named
from .routes import along, polyline, segment_lengths
from .world import Agent, World, snapshot

Array = np.ndarray


@dataclass(frozen=True, eq=False)
class Frame:
    """What the search display (Figure 3) shows at one instant of a run."""

    t: float
    scenario: str
    planner: str
    region: tuple[float, float]
    grid_shape: tuple[int, int]  # (ny, nx)
    w_grid: Array
    particles: Array  # (n, 2)
    w_part: Array
    graph: Graph
    agents: Array  # (M, 2) UAV positions
    waypoints: tuple[Array, ...]  # per agent, the waypoints still ahead
    aims: tuple[Array, ...]  # per agent, the aims scheduled on the edge being flown
    truth: Array
    r_for: float
    r_fov: float
    cdp: float
    t_detect: float | None


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """The outcome of one mission: metrics, the CDP series, flown trajectories, replan timings."""

    scenario: str
    planner: str
    agents: int
    seed: int
    t_detect_s: float | None
    cdp_t: Array  # (n + 1,) s: 0, T, 2T, ...
    cdp: Array  # (n + 1,) the model's CDP after each period (1 after a detection it saw)
    cdp_no_detection: Array  # (n + 1,) 1 - unnormalised non-detection mass
    trajectories: Array  # (M, n + 1, 2) UAV positions at the start of every epoch, and the end
    replan_ms: tuple[float, ...]
    timing: tuple[Mapping[str, float], ...]
    looks: tuple[tuple[int, int, tuple[float, float]], ...]  # (epoch, agent, aim)
    graph_vertices: int
    frame: Frame | None = None
    replan_status: tuple[str, ...] = ()  # the planner's SolveResult.status at every replan

    @property
    def detected(self) -> bool:
        return self.t_detect_s is not None

    @property
    def reward(self) -> float:
        """Final CDP, Table 2's "reward"."""
        return float(self.cdp[-1])

    @property
    def replans(self) -> int:
        return len(self.replan_ms)

    def metrics(self) -> dict[str, Any]:
        """The flat record of ``simulate --json``."""
        return {
            "scenario": self.scenario,
            "planner": self.planner,
            "agents": self.agents,
            "seed": self.seed,
            "detected": self.detected,
            "t_detect_s": self.t_detect_s,
            "reward": self.reward,
            "cdp_no_detection": float(self.cdp_no_detection[-1]),
            "mission_s": float(self.cdp_t[-1]),
            "replans": self.replans,
            "replan_ms_median": float(np.median(self.replan_ms)) if self.replan_ms else None,
            "graph_vertices": self.graph_vertices,
            # an exact planner proves its horizon optimal (within the budget) at this many
            # replans; a heuristic at none
            "replans_optimal": sum(st == "optimal" for st in self.replan_status),
        }

    def __repr__(self) -> str:
        det = f"T* = {self.t_detect_s:.0f} s" if self.detected else "not detected"
        return (
            f"SimulationResult({self.scenario}: {self.planner}, M = {self.agents}, "
            f"seed {self.seed}, {det}, CDP {self.reward:.4f})"
        )


OnPlan = Callable[["Simulator", int], None]


class Simulator:
    """The receding-horizon loop over a :class:`World` (3.1 steps 2-6)."""

    def __init__(
        self,
        sc: Scenario,
        planner: str | None = None,
        agents: int | None = None,
        seed: int | None = None,
        budget: Budget | None = None,
        on_plan: OnPlan | None = None,
    ) -> None:
        self.sc = sc
        self.preset: PlannerPreset = preset_named(planner or sc.planner.name)
        self.solver = self.preset.entry
        self.budget = budget or Budget(time_limit=sc.planner.time_limit_s)
        self.world = World.from_scenario(sc, agents, seed, self.preset.graph)
        self.on_plan = on_plan
        self.calls = 0
        self.replan_ms: list[float] = []
        self.timing: list[dict[str, float]] = []
        self.status: list[str] = []
        self.t_detect: float | None = None
        self.cdp: list[tuple[float, float, float]] = [(0.0, 0.0, 0.0)]
        self.looks: list[tuple[int, int, tuple[float, float]]] = []
        self.track: list[Array] = [self._positions()]
        self.frame: Frame | None = None
        self._replan(list(range(len(self.world.agents))), regenerated=True)

    @property
    def m(self) -> int:
        return len(self.world.agents)

    def _positions(self) -> Array:
        return np.array([ag.position for ag in self.world.agents], float).reshape(-1, 2)

    # ---- planning ----------------------------------------------------------------------------
    def _replan(self, planning: list[int], regenerated: bool = False) -> None:
        w = self.world
        t0 = time.perf_counter()
        if not regenerated and self.calls % self.sc.planner.regenerate_every == 0:
            w.regenerate_graph()
        if self.on_plan is not None:
            self.on_plan(self, self.calls)
        t1 = time.perf_counter()
        # the planner's prediction draw is the run's own (the plan stream); any other snapshot
        # of this instant draws from a copy and leaves the run unchanged
        pr = snapshot(w, planning, rng=w.streams.plan, meta={"planner": self.preset.name})
        t2 = time.perf_counter()
        res = self.solver.load()(pr, self.budget)
        self.timing.append(
            {
                "graph_ms": 1e3 * (t1 - t0),
                "problem_ms": 1e3 * (t2 - t1),
                "looks_ms": 1e3 * res.build_s,
                "plan_ms": 1e3 * res.solve_s,
                "agents": len(planning),
            }
        )
        self.status.append(res.status)
        if res.plan is None:
            raise RuntimeError(f"{self.preset.name} returned no plan ({res.status})")
        for i, a in enumerate(planning):
            ag, ap = w.agents[a], res.plan.agents[i]
            ag.plan, ag.plan_k = ap, w.k
            ag.route_uav = pr.route_for(i, ap.path).uav
            ag.route_v = list(ag.committed) + list(ap.path[1:])
            ag.route_pts = np.array([ag.position] + [w.graph.positions[v] for v in ag.route_v])
            seg = segment_lengths(ag.route_pts)  # once per plan, for both tables
            ag.route_cum = np.concatenate([[0.0], np.cumsum(seg)])
            ag.route_line = polyline(ag.route_pts, seg)
            ag.flown = 0.0
        self.replan_ms.append(1e3 * (time.perf_counter() - t0))
        self.calls += 1

    # ---- one period --------------------------------------------------------------------------
    def step(self, snapshot_at: float | None = None) -> bool:
        """Advance one measurement period; True when the run is over."""
        w = self.world
        T = w.sensor.period
        if snapshot_at is not None and self.frame is None and w.t >= snapshot_at:
            self.frame = self.capture()
        aims, pds = [], []
        for j, ag in enumerate(w.agents):
            q, uav = ag.aim_at(w.k)
            if q is not None:
                aims.append(q)
                pds.append(float(w.sensor.p_d(uav, np.asarray(q))))
                self.looks.append((w.k, j, q))
            ag.last_aim = q if q is not None else ag.last_aim
        hit = None
        for q, p in zip(aims, pds, strict=True):
            if np.hypot(*(w.truth - q)) <= w.sensor.r_fov and w.streams.detect.random() < p:
                hit = (q, p)
                break
        t = w.t
        mode = self.sc.mission.after_detection
        if hit is not None and self.t_detect is None:
            self.t_detect = t
        b = w.belief
        if hit is not None and mode != "search":
            b.update_detection(np.asarray(hit[0]), hit[1], w.sensor.r_fov, w.streams.belief)
        elif aims:
            # "search" mode treats a detection like an empty dwell: the team keeps searching,
            # so the final CDP measures the search plan itself
            b.update_no_detection(np.asarray(aims), np.asarray(pds), w.sensor.r_fov)
        self.cdp.append((t + T, b.cdp, 1.0 - b.nondetect))
        over = (w.k + 1) * T >= self.sc.mission.duration_s
        if over or (self.t_detect is not None and mode == "stop"):
            self.track.append(self._positions())
            return True
        self._move(T)
        w.k += 1
        events = [j for j, ag in enumerate(w.agents) if self._advance(ag)]
        self.track.append(self._positions())
        if events:
            self._replan(list(range(self.m)) if self.sc.planner.replan == "team" else events)
        return False

    def _move(self, T: float) -> None:
        w = self.world
        w.belief.propagate(T, w.streams.belief)
        x, v = w.truth[None].copy(), w.truth_vel[None].copy()
        w.belief.motion.step(x, v, T, w.streams.truth)
        w.truth, w.truth_vel = x[0], v[0]

    def _advance(self, ag: Agent) -> bool:
        """Fly one period along the route; on reaching a waypoint commit the next one (3.1.4)."""
        ag.flown += self.sc.uav.speed_km_s * self.world.sensor.period
        ag.position = along(ag.route_pts, np.array([ag.flown]), ag.route_line)[0]
        passed = int(np.searchsorted(ag.route_cum[1:], ag.flown + 1e-9, side="right"))
        ahead = ag.route_v[passed:]
        if passed == 0:
            return False
        ag.previous = ag.route_v[passed - 1]
        ag.committed = ahead[:2] if len(ahead) >= 2 else ahead or [ag.route_v[-1]]
        return True

    # ---- the run -----------------------------------------------------------------------------
    def run(self, progress: bool = False, snapshot_at: float | None = None) -> SimulationResult:
        """Run to the end of the mission; ``snapshot_at`` (s) picks the Frame's instant."""
        n = int(np.ceil(self.sc.mission.duration_s / self.world.sensor.period))
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n, desc=f"{self.preset.name} M={self.m}", unit="epoch", leave=False)
        done = False
        while not done:
            done = self.step(snapshot_at)
            # a signal's KeyboardInterrupt can be lost (raised inside a weakref callback or a
            # __del__, where Python only prints it); the flag its handler set is not
            interrupt.check()
            if bar is not None:
                bar.update(1)
        if bar is not None:
            bar.close()
        return self.result()

    def result(self) -> SimulationResult:
        w = self.world
        c = np.asarray(self.cdp, float)
        return SimulationResult(
            scenario=self.sc.name,
            planner=self.preset.name,
            agents=self.m,
            seed=w.seed,
            t_detect_s=self.t_detect,
            cdp_t=c[:, 0],
            cdp=c[:, 1],
            cdp_no_detection=c[:, 2],
            trajectories=np.stack(self.track, axis=1),
            replan_ms=tuple(self.replan_ms),
            timing=tuple(MappingProxyType(d) for d in self.timing),
            looks=tuple(self.looks),
            graph_vertices=int(w.graph.active.sum()),
            frame=self.frame if self.frame is not None else self.capture(),
            replan_status=tuple(self.status),
        )

    def capture(self) -> Frame:
        """The search display's content now (Figure 3)."""
        w, sc = self.world, self.sc
        b = w.belief
        way, aims = zip(*(self._immediate(ag) for ag in w.agents), strict=True)
        return Frame(
            t=float(self.cdp[-1][0]),
            scenario=sc.name,
            planner=self.preset.name,
            region=(sc.region.width_km, sc.region.height_km),
            grid_shape=(b.grid.ny, b.grid.nx),
            w_grid=b.w_grid.copy(),
            particles=b.pos.copy(),
            w_part=b.w_part.copy(),
            graph=w.graph,
            agents=self._positions(),
            waypoints=tuple(way),
            aims=tuple(aims),
            truth=w.truth.copy(),
            r_for=sc.r_for,
            r_fov=sc.r_fov,
            cdp=float(b.cdp),
            t_detect=self.t_detect,
        )

    def _immediate(self, ag: Agent) -> tuple[Array, Array]:
        """Waypoints still ahead (V, 2) and the aims scheduled on the edge being flown (L, 2)."""
        w = self.world
        pts = np.asarray(ag.route_pts, float).reshape(-1, 2)
        if len(pts) < 2 or ag.plan is None:
            way = w.graph.positions[list(ag.committed)]
            return np.asarray(way, float).reshape(-1, 2), np.zeros((0, 2))
        cum = ag.route_cum
        nxt = min(int(np.searchsorted(cum, ag.flown + 1e-9, side="right")), len(pts) - 1)
        step = self.sc.uav.speed_km_s * w.sensor.period
        j0 = max(w.k - ag.plan_k, 0)
        aims = [
            q
            for j, q in enumerate(ag.plan.aims)
            if j >= j0 and q is not None and j * step < cum[nxt] - 1e-9
        ]
        return pts[nxt:], np.asarray(aims, float).reshape(-1, 2)


def simulate(
    scenario: Scenario,
    planner: str | None = None,
    agents: int | None = None,
    seed: int | None = None,
    budget: Budget | None = None,
    progress: bool = False,
    snapshot_at: float | None = None,
) -> SimulationResult:
    """Run one receding-horizon mission (3.1) and return its :class:`SimulationResult`.

    Examples
    --------
    >>> import searchopt as so
    >>> sc = so.load_scenario(so.scenario_path("small"))
    >>> a, b = so.simulate(sc, "decoupled", seed=4), so.simulate(sc, "decoupled", seed=4)
    >>> a.reward == b.reward and a.metrics()["agents"] == sc.uav.agents  # same seed, same run
    True

    ``planner``, ``agents`` and ``seed`` default to the scenario's; ``snapshot_at`` (s) is the
    instant of the Figure-3 frame (default: the end of the run).
    """
    sim = Simulator(scenario, planner, agents, seed, budget)
    return sim.run(progress=progress, snapshot_at=snapshot_at)


def planning_instances(
    scenario: Scenario,
    calls: list[int] | tuple[int, ...],
    planner: str | None = None,
    agents: int | None = None,
    seed: int | None = None,
    budget: Budget | None = None,
) -> list[HorizonProblem]:
    """The team HorizonProblems (all agents, no fixed looks) met at the given planning calls.

    Call 0 is the initial instant. Each problem is the :func:`~searchopt.world.snapshot` taken
    just before the planner's own at that call, with the same prediction draw; taking them does
    not change the run. The list is shorter when the run ends before the last call.
    """
    want = sorted(set(calls))
    got: dict[int, HorizonProblem] = {}

    def grab(sim: Simulator, call: int) -> None:
        if call in want:
            got[call] = snapshot(sim.world, fixed=False, meta={"planner": sim.preset.name})

    sim = Simulator(scenario, planner, agents, seed, budget, on_plan=grab)
    while len(got) < len(want) and not sim.step():
        pass
    return [got[c] for c in want if c in got]
