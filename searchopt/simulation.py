"""Receding-horizon simulation of the team (paper 3.1 steps 2-6, section 4).

Time advances in measurement periods. Each period every agent executes the sensor task its plan
holds for that epoch, detections are drawn against the truth (Bernoulli P_D inside the FOV), the
belief is updated (eqs 7-12), agents and targets move, and every agent that reached a waypoint
commits the next one and replans (step 4-6) on the regenerated graph G_k (2.7), conditioned on
the other agents' schedules (eq 15). One ``numpy.random.Generator`` seeds everything.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .belief import Belief
from .config import Scenario
from .graph import Graph, dynamic_graph, hex_lattice, square_lattice, vertex_mass
from .plan import AgentPlan
from .problem import AgentState, HorizonProblem, SensorModel, _along
from .registry import Budget, get

Array = np.ndarray


@dataclass
class Agent:
    """Runtime state of one UAV: its route polyline since its last plan and the plan itself."""

    position: Array
    committed: list[int]
    previous: int | None = None
    plan: AgentPlan | None = None
    plan_k: int = 0  # sim epoch of the plan's epoch 0
    route_v: list[int] = field(default_factory=list)  # vertices ahead, in flight order
    route_pts: Array = field(default_factory=lambda: np.zeros((0, 2)))  # from plan position
    flown: float = 0.0
    last_aim: tuple[float, float] | None = None
    route_uav: Array = field(default_factory=lambda: np.zeros((0, 2)))

    def aim_at(self, k: int) -> tuple[tuple[float, float] | None, Array]:
        j = k - self.plan_k
        if self.plan is None or not (0 <= j < len(self.plan.aims)):
            return None, self.position
        return self.plan.aims[j], self.route_uav[j]


def sensor_model(sc: Scenario) -> SensorModel:
    s = sc.sensor
    return SensorModel(sc.r_fov, sc.r_for, s.p_detect, s.range_falloff, s.period_s, s.slew_km)


def base_graph(sc: Scenario, kind: str) -> Graph:
    w, h = sc.region.width_km, sc.region.height_km
    return square_lattice(w, h, sc.r_for) if kind == "static" else hex_lattice(w, h, sc.r_for)


class Simulator:
    def __init__(
        self,
        sc: Scenario,
        planner: str | None = None,
        agents: int | None = None,
        seed: int | None = None,
        budget: Budget | None = None,
    ) -> None:
        self.sc = sc
        self.spec = get(planner or sc.planner.name)
        self.budget = budget or Budget(time_limit=sc.planner.time_limit_s)
        self.m = agents or sc.uav.agents
        self.seed = sc.mission.seed if seed is None else seed
        root = np.random.default_rng(self.seed)
        self.rng_belief, self.rng_truth, self.rng_detect, self.rng_plan = root.spawn(4)
        self.sensor = sensor_model(sc)
        self.base = base_graph(sc, self.spec.graph)
        self.graph = self.base
        self.belief = Belief.from_scenario(sc, self.rng_belief)
        self.truth = self._draw_truth()
        self.truth_vel = np.zeros(2)
        if sc.target.motion == "ncv" and sc.target.speed_km_s > 0:
            ang = self.rng_truth.random() * 2 * np.pi
            self.truth_vel = sc.target.speed_km_s * np.array([np.cos(ang), np.sin(ang)])
        self.k = 0
        self.replans = 0
        self.replan_ms: list[float] = []
        self.timing: list[dict[str, float]] = []
        self.t_detect: float | None = None
        self.cdp: list[tuple[float, float]] = [(0.0, 0.0)]
        self.looks: list[tuple[int, int, tuple[float, float]]] = []
        starts = [np.asarray(sc.uav.starts[j % len(sc.uav.starts)], float) for j in range(self.m)]
        self.agents = []
        for p in starts:
            v = int(
                np.argmin(
                    np.where(
                        self.base.active, np.linalg.norm(self.base.positions - p, axis=1), np.inf
                    )
                )
            )
            self.agents.append(Agent(self.base.positions[v].copy(), [v]))
        self._regenerate()
        self._replan(list(range(self.m)))

    # ---- truth -------------------------------------------------------------------------------
    def _draw_truth(self) -> Array:
        """The truth target drawn from the prior x(0) itself: a cell (uniform inside it) or a
        particle, with probability equal to its weight, so that the belief is calibrated."""
        b, rng = self.belief, self.rng_truth
        pts, w = b.points()
        i = int(rng.choice(len(w), p=w / w.sum()))
        if i >= b.grid.n:
            return pts[i].copy()
        return pts[i] + (rng.random(2) - 0.5) * np.array([b.grid.dx, b.grid.dy])

    # ---- planning ----------------------------------------------------------------------------
    def _regenerate(self) -> None:
        if self.spec.graph == "static":
            return
        pts, w = self.belief.points()
        # never prune a vertex some agent has committed to or still plans to fly through
        keep = sorted({v for ag in self.agents for v in ag.committed + ag.route_v})
        mass = vertex_mass(self.base, pts, w, self.sc.r_for)
        self.graph = dynamic_graph(
            self.base, mass, self.sc.planner.prune_threshold, keep, self.sc.planner.min_vertices
        )

    def problem(self, planning: list[int], fixed: bool = True) -> HorizonProblem:
        """The HorizonProblem of the agents ``planning`` now, conditioned on the others' plans."""
        sc = self.sc
        states = tuple(
            AgentState(
                (float(self.agents[a].position[0]), float(self.agents[a].position[1])),
                tuple(self.agents[a].committed),
                self.agents[a].previous,
                self.agents[a].last_aim,
            )
            for a in planning
        )
        fe, fa, fp = [], [], []
        if fixed:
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
        b = self.belief
        pr = HorizonProblem(
            grid=b.grid,
            sensor=self.sensor,
            speed=sc.uav.speed_km_s,
            horizon=sc.planner.horizon,
            objective=sc.planner.objective,
            graph=self.graph,
            agents=states,
            cell_w=b.w_grid.copy(),
            part_w=b.w_part.copy(),
            part_pos=np.zeros((0, len(b.pos), 2)),
            part_track=b.track.copy(),
            fixed_epoch=np.asarray(fe, int),
            fixed_aim=np.asarray(fa, float).reshape(-1, 2),
            fixed_pd=np.asarray(fp, float),
            t0=self.k * self.sensor.period,
            meta={
                "scenario": sc.name,
                "seed": self.seed,
                "epoch": self.k,
                "planner": self.spec.name,
                "agents": list(planning),
            },
        )
        n_ep = max(pr.required_epochs, int(pr.fixed_epoch.max()) + 1 if len(fe) else 0)
        pos = b.predict(np.arange(n_ep) * self.sensor.period, self.rng_plan)
        return pr.with_particles(pos)

    def _replan(self, planning: list[int]) -> None:
        t0 = time.perf_counter()
        if self.replans % self.sc.planner.regenerate_every == 0:
            self._regenerate()
        t1 = time.perf_counter()
        pr = self.problem(planning)
        t2 = time.perf_counter()
        res = self.spec.solve(pr, self.budget)
        self.timing.append(
            {
                "graph_ms": 1e3 * (t1 - t0),
                "problem_ms": 1e3 * (t2 - t1),
                "looks_ms": 1e3 * res.build_s,
                "plan_ms": 1e3 * res.solve_s,
                "agents": len(planning),
            }
        )
        if res.plan is None:
            raise RuntimeError(f"{self.spec.name} returned no plan ({res.status})")
        for i, a in enumerate(planning):
            ag = self.agents[a]
            ap = res.plan.agents[i]
            route = pr.route_for(i, ap.path)
            ag.plan, ag.plan_k = ap, self.k
            ag.route_uav = route.uav
            ag.route_v = list(ag.committed) + list(ap.path[1:])
            ag.route_pts = np.array([ag.position] + [self.graph.positions[v] for v in ag.route_v])
            ag.flown = 0.0
        self.replan_ms.append(1e3 * (time.perf_counter() - t0))
        self.replans += 1

    # ---- one period --------------------------------------------------------------------------
    def step(self) -> bool:
        """Advance one measurement period; True when the run is over."""
        T = self.sensor.period
        aims, pds = [], []
        for j, ag in enumerate(self.agents):
            q, uav = ag.aim_at(self.k)
            if q is not None:
                aims.append(q)
                pds.append(float(self.sensor.p_d(uav, np.asarray(q))))
                self.looks.append((self.k, j, q))
            ag.last_aim = q if q is not None else ag.last_aim
        hit = None
        for q, p in zip(aims, pds, strict=True):
            if np.hypot(*(self.truth - q)) <= self.sensor.r_fov and self.rng_detect.random() < p:
                hit = (q, p)
                break
        t = self.k * T
        mode = self.sc.mission.after_detection
        if hit is not None and self.t_detect is None:
            self.t_detect = t
        if hit is not None and mode != "search":
            self.belief.update_detection(
                np.asarray(hit[0]), hit[1], self.sensor.r_fov, self.rng_belief
            )
        elif aims:
            # "search" mode treats a detection like an empty dwell: the team keeps searching,
            # so the final CDP measures the search plan itself
            self.belief.update_no_detection(np.asarray(aims), np.asarray(pds), self.sensor.r_fov)
        self.cdp.append((t + T, self.belief.cdp))
        over = (self.k + 1) * T >= self.sc.mission.duration_s
        if over or (self.t_detect is not None and mode == "stop"):
            return True
        self._move(T)
        self.k += 1
        events = [j for j, ag in enumerate(self.agents) if self._advance(ag)]
        if events:
            self._replan(list(range(self.m)) if self.sc.planner.replan == "team" else events)
        return False

    def _move(self, T: float) -> None:
        self.belief.propagate(T, self.rng_belief)
        x, v = self.truth[None].copy(), self.truth_vel[None].copy()
        self.belief.motion.step(x, v, T, self.rng_truth)
        self.truth, self.truth_vel = x[0], v[0]

    def _advance(self, ag: Agent) -> bool:
        """Fly one period along the route; on reaching a waypoint commit the next one (3.1.4)."""
        ag.flown += self.sc.uav.speed_km_s * self.sensor.period
        seg = np.linalg.norm(np.diff(ag.route_pts, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        ag.position = _along(list(ag.route_pts), np.array([ag.flown]))[0]
        passed = int(np.searchsorted(cum[1:], ag.flown + 1e-9, side="right"))
        ahead = ag.route_v[passed:]
        if passed == 0:
            return False
        ag.previous = ag.route_v[passed - 1]
        ag.committed = ahead[:2] if len(ahead) >= 2 else ahead or [ag.route_v[-1]]
        return True

    def run(self, progress: bool = False) -> dict[str, Any]:
        n = int(np.ceil(self.sc.mission.duration_s / self.sensor.period))
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n, desc=f"{self.spec.name} M={self.m}", unit="epoch", leave=False)
        done = False
        while not done:
            done = self.step()
            if bar is not None:
                bar.update(1)
        if bar is not None:
            bar.close()
        return self.metrics()

    def metrics(self) -> dict[str, Any]:
        return {
            "scenario": self.sc.name,
            "planner": self.spec.name,
            "agents": self.m,
            "seed": self.seed,
            "detected": self.t_detect is not None,
            "t_detect_s": self.t_detect,
            "reward": self.belief.cdp,
            "cdp_no_detection": 1.0 - self.belief.nondetect,
            "mission_s": self.cdp[-1][0],
            "replans": self.replans,
            "replan_ms_median": float(np.median(self.replan_ms)) if self.replan_ms else None,
            "graph_vertices": int(self.graph.active.sum()),
        }
