"""Same seed, same numbers: the paper-scenario metrics of the GBMPS planners, pinned.

The values were recorded with ``python -m searchopt simulate experiments/scenarios/paper.toml
--json --no-progress --seed S --planner P`` at commit 4dd0443, before the sensing kernel and the
heuristic speed-ups (issues 6 and 9); a refactoring or a faster heuristic must reproduce them.
They run on ``tests/data/paper-pinned.toml``, the paper scenario as it was then.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1]

# (planner, seed): (t_detect_s, reward, replans, graph_vertices)
PINNED = {
    ("coupled", 0): (2115.0, 0.8571380836310196, 84, 29),
    ("coupled", 1): (435.0, 0.8693461821648979, 111, 26),
    ("coupled", 2): (1410.0, 0.8864758783999998, 116, 21),
    ("decoupled", 0): (1995.0, 0.8880050447673467, 138, 13),
    ("decoupled", 1): (480.0, 0.8715292895608155, 94, 30),
    ("decoupled", 2): (1725.0, 0.8655982300264489, 110, 30),
    ("static-lattice", 0): (2040.0, 0.8824801116995914, 46, 196),
    ("static-lattice", 1): (570.0, 0.877654799673469, 46, 196),
    ("static-lattice", 2): (1335.0, 0.8863987563624485, 46, 196),
}


@pytest.mark.parametrize(("planner", "seed"), sorted(PINNED))
def test_paper_metrics_pinned(planner: str, seed: int) -> None:
    cmd = [sys.executable, "-m", "searchopt", "simulate", "tests/data/paper-pinned.toml"]
    cmd += ["--json", "--no-progress", "--seed", str(seed), "--planner", planner]
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=True).stdout
    m = json.loads(out)
    t_detect, reward, replans, vertices = PINNED[planner, seed]
    assert m["t_detect_s"] == t_detect
    assert m["reward"] == pytest.approx(reward, rel=1e-12)
    assert m["cdp_no_detection"] == pytest.approx(reward, rel=1e-12)
    assert (m["replans"], m["graph_vertices"]) == (replans, vertices)
