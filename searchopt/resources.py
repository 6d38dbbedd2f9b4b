"""The shipped scenarios and instances, found through package data (``importlib.resources``).

A built wheel carries ``searchopt/data/scenarios`` and the instance library's JSON files and
``optima.csv`` (``searchopt/data/instances``); in the source tree ``experiments/scenarios`` and
``models/instances`` are links to them.

>>> import searchopt as so
>>> so.scenario_path("paper").name
'paper.toml'
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

_SOURCE = Path(__file__).resolve().parents[1]


def _data(kind: str) -> Path:
    return Path(str(files("searchopt") / "data" / kind))


def scenario_path(name: str) -> Path:
    """The shipped scenario ``name`` ("paper", "small")."""
    p = _data("scenarios") / f"{name}.toml"
    if not p.is_file():
        have = sorted(q.stem for q in _data("scenarios").glob("*.toml"))
        raise FileNotFoundError(f"no shipped scenario {name!r}; have {', '.join(have)}")
    return p


def instance_dir() -> Path:
    """Where the instance library is: package data if shipped, else the source tree."""
    packaged = _data("instances")
    return packaged if packaged.is_dir() else _SOURCE / "models" / "instances"


def instance_path(name: str) -> Path:
    """The library instance ``name`` (e.g. "paper-4a-h3-rate") as HorizonProblem JSON."""
    p = instance_dir() / f"{name}.json"
    if not p.is_file():
        raise FileNotFoundError(f"no library instance {name!r} in {instance_dir()}")
    return p
