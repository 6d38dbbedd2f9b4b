"""The fit-to-the-paper section (issue 10): quantities worked out by hand on a tiny store."""

from __future__ import annotations

import pandas as pd
import pytest

from searchopt.experiments.calibration import applies, fit_frame, model_rmst

REWARD = {"static-lattice": (0.30, 0.34), "decoupled": (0.74, 0.76), "coupled": (0.77, 0.79)}
# coupled's predicted CDP rises linearly from 0 to 1 over T_M seconds and then stays at 1, so
# its E[min(T*, D)] is T_M / 2 (D = 1000 s >= T_M)
T_M = {1: 1000.0, 2: 740.0, 3: 610.0, 4: 580.0}


def tiny_store() -> tuple[pd.DataFrame, pd.DataFrame]:
    mi, cdp = [], []
    for planner, (r0, r1) in REWARD.items():
        for m in (1, 2, 3, 4):
            for seed, r in enumerate((r0, r1)):
                tid = f"{planner}-{m}-{seed}"
                mi.append(
                    {
                        "task_id": tid,
                        "setting": "s",
                        "planner": planner,
                        "agents": m,
                        "seed": seed,
                        "reward": r,
                        "detected": True,
                        "t_detect_s": 100.0 * m,
                        "mission_s": 1000.0,
                    }
                )
                t_end = T_M[m] if planner == "coupled" else 1000.0
                for t in (0.0, t_end, 1000.0):
                    cdp.append(
                        {
                            "task_id": tid,
                            "t_s": t,
                            "cdp_no_detection": t / t_end if t <= t_end else 1.0,
                        }
                    )
    return pd.DataFrame(mi), pd.DataFrame(cdp)


def test_model_rmst_by_hand() -> None:
    _, cdp = tiny_store()
    r = model_rmst(cdp)
    assert r["coupled-1-0"] == pytest.approx(500.0)
    assert r["coupled-4-1"] == pytest.approx(290.0)
    late = pd.DataFrame(
        {"task_id": ["x", "x"], "t_s": [10.0, 20.0], "cdp_no_detection": [0.0, 0.0]}
    )
    assert model_rmst(late)["x"] == pytest.approx(20.0)  # S = 1 before the first sample


def test_fit_frame_by_hand() -> None:
    mi, cdp = tiny_store()
    assert not applies(mi)  # one setting: nothing to compare
    assert applies(pd.concat([mi, mi.assign(setting="t")]))
    row = fit_frame(mi, cdp).iloc[0]
    assert row["static-lattice"] == pytest.approx(0.32)
    assert row["coupled"] == pytest.approx(0.78)
    assert row["static/coupled"] == pytest.approx(0.32 / 0.78)
    assert row["gain"] == pytest.approx(0.03 / 0.75)  # paired differences are 0.03 and 0.03
    assert row["gain_h"] == pytest.approx(0.0)
    for m in (2, 3, 4):
        assert row[f"r{m}_model"] == pytest.approx(T_M[m] / 1000.0)
        assert row[f"r{m}_km"] == pytest.approx(m)  # every run detects at 100 M s
    assert row["t1_dev"] == pytest.approx(0.0, abs=1e-12)
    assert row["t2_ok"] and row["t1_ok"]
    worse = fit_frame(
        mi.assign(reward=mi["reward"].where(mi["planner"] != "static-lattice", 0.7)), cdp
    )
    assert not worse.iloc[0]["t2_ok"]  # static 0.7 is not at most half of coupled
