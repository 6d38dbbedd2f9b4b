"""Plan: per agent a vertex path and an epoch-by-epoch sensor schedule S(P) (paper 2.4, 2.6)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

FORMAT_VERSION = 1
Aim = tuple[float, float] | None


@dataclass(frozen=True)
class AgentPlan:
    """Path P = (v_committed, v_1, ..., v_l) and one aim point (or None: idle) per route epoch."""

    path: tuple[int, ...]
    aims: tuple[Aim, ...]

    def looks(self) -> tuple[np.ndarray, np.ndarray]:
        """Route-epoch indices of the non-idle aims (L,) and the aims themselves (L, 2)."""
        k = np.array([j for j, q in enumerate(self.aims) if q is not None], dtype=int)
        return k, np.array([self.aims[j] for j in k], float).reshape(-1, 2)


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
        """Validate a document (``searchopt.schema``: strict ids, finite aims) and build it."""
        return cls.from_doc(d)

    @classmethod
    def from_doc(cls, d: Any, file: str | Path = "(plan)") -> Plan:
        from .schema import validate_plan

        doc = validate_plan(d, file)
        return cls(tuple(AgentPlan(tuple(ap.path), tuple(ap.aims)) for ap in doc.agents))

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=1), encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path) -> Plan:
        """Read and validate a file; errors name it (``searchopt.schema.SchemaError``)."""
        from .schema import read_json

        return cls.from_doc(read_json(path), path)
