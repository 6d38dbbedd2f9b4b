"""The tests' shared factories: tiny hand-checkable HorizonProblems, the seeded random tiny
instances of the library (``tiny_problem``), and independent (plain-Python) reference computations.

Nothing here calls the code under test to compute an expected value: routes, coverage, P_D and
rewards are recomputed from the geometry with loops, so the tests compare two implementations.
"""

from __future__ import annotations

import contextlib
import json
import math
import signal
from dataclasses import replace

import numpy as np
import pytest

from searchopt.belief import GridSpec
from searchopt.cli import main
from searchopt.graph import Graph, hex_lattice
from searchopt.library import tiny_problem
from searchopt.plan import AgentPlan, Plan
from searchopt.problem import AgentState, HorizonProblem, SensorModel

CELL = 1.5 / math.sqrt(2.0)  # grid side for a 1.5 km FOV (2.4)

# 6-vertex graph in a 4 x 4 km region (scaled by `scale`):
#
#   5 (0.5,3.5) ------------- 4 (3.5,3.5)
#      |   \                    |
#      |     3 (2,2) -----------+
#      |     |                  |
#   0 (0.5,0.5) - 1 (2,0.5) - 2 (3.5,0.5)
BASE_POS = np.array([[0.5, 0.5], [2.0, 0.5], [3.5, 0.5], [2.0, 2.0], [3.5, 3.5], [0.5, 3.5]])
BASE_EDGES = np.array([[0, 1], [1, 2], [1, 3], [2, 4], [3, 4], [3, 5], [0, 5]])


def tiny_graph(scale: float = 1.0) -> Graph:
    return Graph(BASE_POS * scale, BASE_EDGES, np.ones(len(BASE_POS), bool), "test")


def agent_states(scale: float = 1.0) -> list[AgentState]:
    s = scale
    return [
        AgentState((0.5 * s, 0.5 * s), (0,), None),  # at v0, nothing committed ahead
        AgentState((3.5 * s, 2.0 * s), (4,), 2),  # mid-edge 2 -> 4
        AgentState((1.25 * s, 0.5 * s), (1, 3), 0),  # mid-edge 0 -> 1, committed 1 -> 3
    ]


def make_problem(
    seed: int = 0,
    n_agents: int = 1,
    n_particles: int = 4,
    horizon: int = 2,
    scale: float = 1.0,
    objective: str = "reward",
    slew: float | None = None,
    falloff: float = 0.0,
    n_weighted_cells: int | None = None,
    n_fixed: int = 0,
    p_detect: float = 0.8,
    speed: float = 0.05,
    last_aim: bool = False,
) -> HorizonProblem:
    """A random tiny problem on the 6-vertex graph (step = 0.75 km: two epochs per 1.5 km)."""
    rng = np.random.default_rng(seed)
    w, h = 4.0 * scale, 4.0 * scale
    grid = GridSpec(w, h, CELL)
    cell_w = rng.random(grid.n)
    if n_weighted_cells is not None:
        keep = rng.choice(grid.n, n_weighted_cells, replace=False)
        mask = np.zeros(grid.n, bool)
        mask[keep] = True
        cell_w[~mask] = 0.0
    n_ep = int(12 * scale) + 4
    p0 = rng.random((n_particles, 2)) * [w, h]
    steps = rng.normal(0.0, 0.2, (n_ep, n_particles, 2))
    steps[0] = 0.0
    pos = np.clip(p0 + np.cumsum(steps, axis=0), 0.0, [w, h])
    part_w = rng.random(n_particles)
    tot = cell_w.sum() + part_w.sum()
    cell_w, part_w = cell_w / tot, part_w / tot
    agents = agent_states(scale)[:n_agents]
    if last_aim:
        agents = [replace(ag, last_aim=ag.position) for ag in agents]
    fe = rng.integers(0, 6, n_fixed)
    fa = rng.random((n_fixed, 2)) * [w, h]
    fp = np.full(n_fixed, 0.6)
    return HorizonProblem(
        grid=grid,
        sensor=SensorModel(0.75, 3.0, p_detect, falloff, 15.0, slew),
        speed=speed,
        horizon=horizon,
        objective=objective,
        graph=tiny_graph(scale),
        agents=tuple(agents),
        cell_w=cell_w,
        part_w=part_w,
        part_pos=pos,
        part_track=np.arange(n_particles) % 2,
        fixed_epoch=fe,
        fixed_aim=fa,
        fixed_pd=fp,
        meta={"test": seed},
    )


# ---- independent reference implementations ---------------------------------------------------
def ref_centres(pr: HorizonProblem) -> list[tuple[float, float]]:
    """floor(W / s) x floor(H / s) cells stretched to tile R exactly; row-major centres."""
    g = pr.grid
    nx = max(1, math.floor(g.width / g.cell + 1e-9))
    ny = max(1, math.floor(g.height / g.cell + 1e-9))
    dx, dy = g.width / nx, g.height / ny
    return [((ix + 0.5) * dx, (iy + 0.5) * dy) for iy in range(ny) for ix in range(nx)]


def ref_polyline(pr: HorizonProblem, a: int, path: tuple[int, ...]) -> list[tuple[float, float]]:
    ag = pr.agents[a]
    vs = list(ag.committed) + list(path[1:])
    return [tuple(ag.position)] + [tuple(map(float, pr.graph.positions[v])) for v in vs]


def ref_length(pts: list[tuple[float, float]]) -> float:
    return sum(math.dist(p, q) for p, q in zip(pts[:-1], pts[1:], strict=True))


def ref_point_at(pts: list[tuple[float, float]], d: float) -> tuple[float, float]:
    for p, q in zip(pts[:-1], pts[1:], strict=True):
        seg = math.dist(p, q)
        if d <= seg and seg > 0:
            t = d / seg
            return (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))
        d -= seg
    return pts[-1]


def ref_route(pr: HorizonProblem, a: int, path: tuple[int, ...]):
    """Epochs 0..K-1 with k * step inside the whole route [0, L), and the UAV there."""
    pts = ref_polyline(pr, a, path)
    length = ref_length(pts)
    step = pr.speed * pr.sensor.period
    epochs = []
    k = 0
    while k * step < length - 1e-9 * step:
        epochs.append(k)
        k += 1
    return epochs, [ref_point_at(pts, k * step) for k in epochs], length


def ref_pd(pr: HorizonProblem, uav, aim) -> float:
    s = pr.sensor
    d = math.dist(uav, aim)
    return s.p_detect * (1.0 - s.range_falloff * min(d / s.r_for, 1.0))


def ref_covered(pr: HorizonProblem, epoch: int, aim) -> list[int]:
    """Element indices (cells first, then particles) inside the FOV of a look."""
    r = pr.sensor.r_fov
    out = [i for i, c in enumerate(ref_centres(pr)) if math.dist(c, aim) <= r + 1e-9]
    nc = pr.grid.n
    for j in range(len(pr.part_w)):
        if math.dist(tuple(pr.part_pos[epoch, j]), aim) <= r + 1e-9:
            out.append(nc + j)
    return out


def ref_weights(pr: HorizonProblem) -> list[float]:
    """w_i conditioned on the fixed looks (eq 15), by looping over the fixed looks."""
    w = [float(x) for x in pr.cell_w] + [float(x) for x in pr.part_w]
    for e, q, p in zip(pr.fixed_epoch, pr.fixed_aim, pr.fixed_pd, strict=True):
        for i in ref_covered(pr, int(e), tuple(q)):
            w[i] *= 1.0 - float(p)
    return w


def ref_evaluate(pr: HorizonProblem, plan: Plan) -> tuple[float, list[float], float]:
    """(team reward, sequential agent rewards eq 16, total flight time) by plain loops (eq 12)."""
    u = ref_weights(pr)
    agent_r = []
    time = 0.0
    for a, ap in enumerate(plan.agents):
        epochs, uavs, length = ref_route(pr, a, ap.path)
        time += length / pr.speed
        got = 0.0
        for k, q in enumerate(ap.aims):
            if q is None:
                continue
            p = ref_pd(pr, uavs[k], q)
            for i in ref_covered(pr, epochs[k], q):
                got += p * u[i]  # task reward (11)
                u[i] *= 1.0 - p  # update (12)
        agent_r.append(got)
    return sum(agent_r), agent_r, time


def random_aim(pr: HorizonProblem, rng: np.random.Generator, uav) -> tuple[float, float]:
    """A uniformly random point of FOR(uav) inside R (rejection sampling)."""
    r = pr.sensor.r_for
    while True:
        q = np.asarray(uav) + rng.uniform(-r, r, 2)
        if (
            math.dist(q, uav) <= r * 0.999
            and 0 <= q[0] <= pr.grid.width
            and 0 <= q[1] <= pr.grid.height
        ):
            return (float(q[0]), float(q[1]))


def random_plan(
    pr: HorizonProblem, rng: np.random.Generator, p_idle: float = 0.3, on_elements: bool = True
) -> Plan:
    """Random feasible plan (no slew limit): random path, aims at elements or random points."""
    agents = []
    centres = ref_centres(pr)
    for a in range(pr.n_agents):
        paths = pr.candidate_paths(a)
        path = paths[int(rng.integers(len(paths)))]
        epochs, uavs, _ = ref_route(pr, a, path)
        aims = []
        for k, uav in enumerate(uavs):
            if rng.random() < p_idle:
                aims.append(None)
                continue
            opts = [c for c in centres if math.dist(c, uav) <= pr.sensor.r_for * 0.999]
            opts += [
                tuple(map(float, pr.part_pos[epochs[k], j]))
                for j in range(len(pr.part_w))
                if math.dist(pr.part_pos[epochs[k], j], uav) <= pr.sensor.r_for * 0.999
            ]
            if on_elements and opts and rng.random() < 0.7:
                aims.append(opts[int(rng.integers(len(opts)))])
            else:
                aims.append(random_aim(pr, rng, uav))
        agents.append(AgentPlan(tuple(path), tuple(aims)))
    return Plan(tuple(agents))


# ---- the command line through main([...]) -----------------------------------------------
def run(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys: pytest.CaptureFixture[str], *argv: object) -> dict:
    code, out, err = run(capsys, *argv)
    assert code == 0, err
    assert out.count("\n") == 1  # one JSON object on one line
    return json.loads(out)


def assert_bad(capsys: pytest.CaptureFixture[str], argv: list[object], *needles: str) -> str:
    code, out, err = run(capsys, *argv)
    assert code == 2, (out, err)
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("searchopt: error: ")
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


__all__ = [
    "CELL",
    "assert_bad",
    "run",
    "run_json",
    "make_problem",
    "random_plan",
    "ref_evaluate",
    "tiny_graph",
    "tiny_problem",
]


def lose_a_sigint() -> None:
    """A real SIGINT whose KeyboardInterrupt is swallowed, as Python does when the handler raises
    inside a weakref callback or a ``__del__`` (seen once in CI): only the handler's flag stays."""
    with contextlib.suppress(KeyboardInterrupt):
        signal.raise_signal(signal.SIGINT)


def mass_inputs(
    rng: np.random.Generator, n_parts: int, r_for: float
) -> tuple[Graph, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Random inputs of pruning_mass / vertex_mass: a 30 x 20 km hex lattice for ``r_for``,
    300 cells at random (about half with weight 0) and ``n_parts`` particles at random:
    (graph, cell centres, cell weights, particles, particle weights)."""
    g = hex_lattice(30.0, 20.0, r_for)
    cells = np.column_stack([rng.uniform(0, 30, 300), rng.uniform(0, 20, 300)])
    cw = rng.random(300) * (rng.random(300) < 0.5)
    parts = np.column_stack([rng.uniform(0, 30, n_parts), rng.uniform(0, 20, n_parts)])
    return g, cells, cw, parts, rng.random(n_parts)
