"""The point-model cost section (issue 10 part 2): paired differences worked out by hand."""

from __future__ import annotations

import pandas as pd
import pytest

from searchopt.experiments.belief import FACTOR, applies, discretisation_frame


def test_paired_detection_difference_by_hand() -> None:
    # seed:            0  1  2  3
    uniform_detected = [1, 1, 0, 0]
    centre_detected = [1, 0, 0, 0]  # seed 1 detects only with the truth anywhere in its cell
    tasks, mission = [], []
    for arm, det in (("uniform", uniform_detected), ("centre", centre_detected)):
        for seed, d in enumerate(det):
            tid = f"{arm}{seed}"
            tasks.append({"id": tid, FACTOR: arm, "planner": "coupled", "agents": 1, "seed": seed})
            mission.append({"task_id": tid, "detected": bool(d), "cdp_no_detection": 0.4})
    t, m = pd.DataFrame(tasks), pd.DataFrame(mission)
    assert applies(t) and not applies(t[t[FACTOR] == "uniform"])
    row = discretisation_frame(m, t).iloc[0]
    assert row["pairs"] == 4 and row["runs that differ"] == 1
    assert row["detected, uniform"] == 0.5 and row["detected, centre"] == 0.25
    assert row["centre - uniform"] == pytest.approx(-0.25)
    # differences (0, -1, 0, 0): sd 0.5, t(0.975, 3) = 3.182 -> half-width 3.182 * 0.5 / 2
    assert row["ci"] == pytest.approx(3.182446 * 0.5 / 2, rel=1e-5)
    assert row["predicted final CDP"] == pytest.approx(0.4)
