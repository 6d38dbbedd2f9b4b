"""Plan: per agent a vertex path and an epoch-by-epoch sensor schedule S(P) (paper 2.4, 2.6)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

FORMAT_VERSION = 1
Aim = tuple[float, float] | None


@dataclass(frozen=True)
class AgentPlan:
    """Path P = (v_committed, v_1, ..., v_l) and one aim point (or None: idle) per route epoch."""

    path: tuple[int, ...]
    aims: tuple[Aim, ...]


@dataclass(frozen=True)
class Plan:
    """Per agent a path P and its sensor schedule S(P), one aim (or None) per route epoch.

    Examples
    --------
    >>> from searchopt.plan import AgentPlan, Plan
    >>> plan = Plan((AgentPlan((3, 4), ((1.0, 2.0), None)),))
    >>> Plan.from_dict(plan.to_dict()) == plan
    True
    """

    agents: tuple[AgentPlan, ...]

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": "searchopt.plan",
            "version": FORMAT_VERSION,
            "agents": [
                {
                    "path": list(ap.path),
                    "aims": [None if q is None else [float(q[0]), float(q[1])] for q in ap.aims],
                }
                for ap in self.agents
            ],
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Plan:
        if d.get("format") != "searchopt.plan":
            raise ValueError("format: not a searchopt.plan document")
        if d.get("version") != FORMAT_VERSION:
            raise ValueError(f"version: unsupported version {d.get('version')!r}")
        agents = []
        for j, ap in enumerate(d["agents"]):
            aims: list[Aim] = []
            for k, q in enumerate(ap["aims"]):
                if q is not None and len(q) != 2:
                    raise ValueError(f"agents[{j}].aims[{k}]: an aim is [x, y] or null")
                aims.append(None if q is None else (float(q[0]), float(q[1])))
            agents.append(AgentPlan(tuple(int(v) for v in ap["path"]), tuple(aims)))
        return cls(tuple(agents))

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=1), encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path) -> Plan:
        return cls.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))
