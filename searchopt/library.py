"""Benchmark library of horizon instances with certified optima (models/README.md, "Library").

``python -m searchopt.library [--out models/instances] [--repeat 3]`` regenerates every instance
as HorizonProblem JSON plus the MILP as MPS, and ``optima.csv`` with the values of every solver
and the MILP's and CP-SAT's wall times (medians over ``--repeat`` solves).
:func:`tiny_problem` builds the seeded random tiny instances of the tests.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from .belief import GridSpec
from .budget import Budget
from .config import load_scenario
from .graph import Graph
from .problem import AgentState, HorizonProblem, SensorModel
from .registry import get
from .resources import instance_dir, scenario_path
from .simulation import Simulator
from .world import snapshot


def tiny_problem(
    seed: int,
    agents: int = 1,
    horizon: int = 1,
    slew: float | None = None,
    objective: str = "reward",
    moving: bool = False,
    falloff: float = 0.0,
) -> HorizonProblem:
    """A seeded random problem small enough for brute force (4 x 4 km, 16 cells)."""
    rng = np.random.default_rng(seed)
    grid = GridSpec(4.0, 4.0, 1.06)
    nv = 5
    pos = rng.uniform(0.6, 3.4, (nv, 2))
    edges = [(i, i + 1) for i in range(nv - 1)]
    for i in range(nv):
        d = np.linalg.norm(pos - pos[i], axis=1)
        d[i] = np.inf
        edges.append((i, int(np.argmin(d))))
    edges = [(min(a, b), max(a, b)) for a, b in edges if a != b]
    graph = Graph(pos, np.array(edges), np.ones(nv, bool), "tiny")
    sensor = SensorModel(0.5, 0.9, float(rng.uniform(0.5, 0.9)), falloff, 10.0, slew)
    states = []
    for _ in range(agents):
        v = int(rng.integers(nv))
        last = None
        if slew:
            q = pos[v] + rng.uniform(-0.5, 0.5, 2)
            last = (float(q[0]), float(q[1]))
        states.append(AgentState((float(pos[v, 0]), float(pos[v, 1])), (v,), None, last))
    cell_w = np.where(rng.random(grid.n) < 0.5, rng.random(grid.n), 0.0) * 0.05
    npart = 6
    part_w = rng.random(npart) * 0.1
    track = (np.arange(npart) % 2).astype(int)
    p0 = rng.uniform(0.5, 3.5, (npart, 2))
    fe, fa, fp = np.zeros(0, int), np.zeros((0, 2)), np.zeros(0)
    if rng.random() < 0.3:
        fe, fa, fp = np.array([0]), p0[:1].copy(), np.array([0.5])
    pr = HorizonProblem(
        grid,
        sensor,
        0.05,
        horizon,
        objective,
        graph,
        tuple(states),
        cell_w,
        part_w,
        p0[None],
        track,
        fe,
        fa,
        fp,
        meta={"seed": seed, "kind": "tiny"},
    )
    n_ep = max(pr.required_epochs, 1)
    steps = rng.normal(0, 0.15 if moving else 0.0, (n_ep, npart, 2))
    steps[0] = 0
    pp = np.clip(p0[None] + np.cumsum(steps, axis=0), 0.0, 4.0)
    return replace(pr, part_pos=pp)


def scenario_problem(
    name: str, agents: int, steps: int = 0, seed: int = 0, **overrides: dict[str, object]
) -> HorizonProblem:
    """The HorizonProblem of a shipped scenario after ``steps`` simulator steps (coupled)."""
    sc = load_scenario(scenario_path(name))
    if overrides:
        sc = sc.with_overrides(**overrides)
    sim = Simulator(sc, planner="coupled", agents=agents, seed=seed)
    for _ in range(steps):
        if sim.step():
            break
    return snapshot(sim.world, fixed=False, meta={"planner": "coupled", "steps": steps})


def paper_problem(
    slew: float | None = None, agents: int = 4, steps: int = 40, objective: str = "rate"
) -> HorizonProblem:
    """Paper scale: 75 km, 70 x 70 grid, horizon 3, from paper-uncalibrated.toml: the paper
    scenario as the library was first built on it (issue 10 later set paper.toml's grid mass to
    0), so that a regenerated library holds the same instances and its times stay comparable."""
    sensor: dict[str, object] = {} if slew is None else {"slew_km": slew}
    planner: dict[str, object] = {"objective": objective}
    return scenario_problem("paper-uncalibrated", agents, steps, sensor=sensor, planner=planner)


def instances() -> dict[str, Callable[[], HorizonProblem]]:
    """The library: name -> builder, from tiny to the paper's scale."""
    out: dict[str, Callable[[], HorizonProblem]] = {
        "tiny-1a-h1-reward": lambda: tiny_problem(1, 1, 1),
        "tiny-2a-h1-rate": lambda: tiny_problem(2, 2, 1, objective="rate"),
        "tiny-2a-h2-slew-reward": lambda: tiny_problem(3, 2, 2, slew=0.6),
        "tiny-3a-h1-moving-rate": lambda: tiny_problem(4, 3, 1, objective="rate", moving=True),
        "tiny-1a-h3-falloff-reward": lambda: tiny_problem(5, 1, 3, falloff=0.5),
        "small-1a-h2-rate": lambda: scenario_problem("small", 1, 8),
        "small-2a-h2-rate": lambda: scenario_problem("small", 2, 8),
        "small-2a-h1-reward": lambda: scenario_problem(
            "small", 2, 16, planner={"horizon": 1, "objective": "reward"}
        ),
        "small-2a-h2-slew-rate": lambda: scenario_problem("small", 2, 8, sensor={"slew_km": 3.0}),
        "small-1a-h4-reward": lambda: scenario_problem(
            "small", 1, 8, planner={"horizon": 4, "objective": "reward"}
        ),
        "paper-1a-h3-rate": lambda: paper_problem(agents=1),
        "paper-2a-h3-rate": lambda: paper_problem(agents=2),
        "paper-4a-h3-rate": lambda: paper_problem(agents=4),
        "paper-4a-h3-slew-rate": lambda: paper_problem(slew=3.0, agents=4),
    }
    return out


FIELDS = [
    "instance",
    "agents",
    "horizon",
    "slew",
    "objective",
    "optimal",
    "milp_status",
    "milp_bound",
    "cpsat",
    "cpsat_status",
    "decoupled",
    "coupled",
    "sequential_exact",
    "milp_s",
    "cpsat_s",
]


def solve_all(pr: HorizonProblem, budget: Budget, repeat: int = 1) -> dict[str, object]:
    """Every solver's value on ``pr``; the MILP's and CP-SAT's wall times are the medians over
    ``repeat`` solves (a 0.05 s solve varies by a third from run to run on one machine, which
    moves the CP-SAT / MILP ratio of the small instances by as much). The solves repeated must
    agree on status and objective (both backends are deterministic at one thread/worker)."""
    res = {
        n: get(n).solve(pr, budget)
        for n in ("milp", "cpsat", "decoupled", "coupled", "sequential-exact")
    }
    m, c = res["milp"], res["cpsat"]
    wall = {"milp": [m.wall_s], "cpsat": [c.wall_s]}
    for _ in range(repeat - 1):
        for n, first in (("milp", m), ("cpsat", c)):
            again = get(n).solve(pr, budget)
            if (again.status, again.objective) != (first.status, first.objective):
                raise RuntimeError(
                    f"{n} on {pr.objective} instance: a repeated solve ended "
                    f"{again.status} {again.objective} against {first.status} {first.objective}"
                )
            wall[n].append(again.wall_s)
    return {
        "agents": pr.n_agents,
        "horizon": pr.horizon,
        "slew": pr.sensor.slew_km or "",
        "objective": pr.objective,
        "optimal": m.objective,
        "milp_status": m.status,
        "milp_bound": m.bound,
        "cpsat": c.objective,
        "cpsat_status": c.status,
        "decoupled": res["decoupled"].objective,
        "coupled": res["coupled"].objective,
        "sequential_exact": res["sequential-exact"].objective,
        "milp_s": round(statistics.median(wall["milp"]), 3),
        "cpsat_s": round(statistics.median(wall["cpsat"]), 3),
    }


def main(argv: list[str] | None = None) -> None:
    from .models.milp import export

    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=str(instance_dir()))
    ap.add_argument("--time-limit", type=float, default=120.0)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument(
        "--threads",
        type=int,
        default=None,
        help="CP-SAT workers (default: 1; a split master: parts at once, one worker each)",
    )
    ap.add_argument(
        "--repeat",
        type=int,
        default=3,
        help="MILP and CP-SAT solves per instance; their times are the medians (default 3)",
    )
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error(f"--repeat: must be >= 1, got {args.repeat}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name, build in instances().items():
        if args.only and name not in args.only:
            continue
        t0 = time.perf_counter()
        pr = build()
        pr.save(out / f"{name}.json")
        budget = Budget(time_limit=args.time_limit, threads=args.threads)
        row = {"instance": name, **solve_all(pr, budget, args.repeat)}
        lam = float(row["optimal"]) if pr.objective == "rate" else None  # type: ignore[arg-type]
        export(pr, out / f"{name}.mps", lam=lam)
        rows.append(row)
        print(f"{name}: {row} ({time.perf_counter() - t0:.1f} s)", flush=True)
    old: dict[str, dict[str, object]] = {}
    if args.only and (out / "optima.csv").exists():  # keep the rows not solved again
        with open(out / "optima.csv", encoding="utf-8") as f:
            old = {str(r["instance"]): dict(r) for r in csv.DictReader(f)}
    old.update({str(r["instance"]): r for r in rows})
    with open(out / "optima.csv", "w", newline="", encoding="utf-8") as f:
        wr = csv.DictWriter(f, fieldnames=FIELDS)
        wr.writeheader()
        wr.writerows(old[n] for n in instances() if n in old)


if __name__ == "__main__":
    main()
