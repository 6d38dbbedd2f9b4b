"""A built wheel works outside the source tree: scenarios as package data, py.typed shipped."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_ships_data_and_runs_outside_the_tree(tmp_path: Path) -> None:
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "-q", "-w", str(wheels)],
        check=True,
        cwd=tmp_path,
        capture_output=True,
    )
    (whl,) = wheels.glob("searchopt-*.whl")
    names = set(zipfile.ZipFile(whl).namelist())
    assert {
        "searchopt/py.typed",
        "searchopt/data/scenarios/paper.toml",
        "searchopt/data/instances/paper-4a-h3-rate.json",
        "searchopt/data/instances/optima.csv",
    } <= names
    assert not any(n.endswith(".mps") for n in names)  # the MPS exports stay in the tree
    site = tmp_path / "site"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--no-deps",
            "-q",
            "--target",
            str(site),
            str(whl),
        ],
        check=True,
        capture_output=True,
    )
    code = (
        "import searchopt as so, sys; sc = so.load_scenario(so.scenario_path('paper')); "
        "assert so.__file__.startswith(sys.argv[1]), so.__file__; "
        "p = so.HorizonProblem.load(so.instance_path('tiny-1a-h1-reward')); "
        "print(sc.uav.agents, p.n_agents)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(site)],
        cwd=tmp_path,
        check=True,
        capture_output=True,
        text=True,
        env={"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin"},
    )
    assert out.stdout.strip() == "4 1"
