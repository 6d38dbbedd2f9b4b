"""Stand-ins for ``simulation.simulate`` / ``planning_instances`` on top of ``Simulator``.

Used only until the simulator module provides them (tasks.pipeline picks the real ones).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..budget import Budget
from ..config import Scenario
from ..problem import HorizonProblem
from ..simulation import Simulator


@dataclass(frozen=True)
class Result:
    _metrics: dict[str, Any]
    cdp_t: np.ndarray
    cdp: np.ndarray
    cdp_no_detection: np.ndarray
    trajectories: np.ndarray
    replan_ms: tuple[float, ...]

    def metrics(self) -> dict[str, Any]:
        return dict(self._metrics)


def simulate(
    scenario: Scenario,
    planner: str | None = None,
    agents: int | None = None,
    seed: int | None = None,
    budget: Budget | None = None,
    progress: bool = False,
) -> Result:
    sim = Simulator(scenario, planner=planner, agents=agents, seed=seed, budget=budget)
    nod = [0.0]
    tr = [[ag.position.copy() for ag in sim.agents]]
    done = False
    while not done:
        done = sim.step()
        nod.append(1.0 - sim.belief.nondetect)
        tr.append([ag.position.copy() for ag in sim.agents])
    t, c = np.array(sim.cdp).T
    return Result(
        sim.metrics(), t, c, np.array(nod), np.array(tr).transpose(1, 0, 2), tuple(sim.replan_ms)
    )


def planning_instances(
    scenario: Scenario,
    calls: list[int],
    planner: str | None = None,
    agents: int | None = None,
    seed: int | None = None,
) -> list[HorizonProblem]:
    sim = Simulator(scenario, planner=planner, agents=agents, seed=seed)
    out: list[HorizonProblem] = []
    for k in sorted(calls):
        while sim.replans < k + 1:
            if sim.step():
                return out
        out.append(sim.problem(list(range(sim.m)), fixed=False))
    return out
