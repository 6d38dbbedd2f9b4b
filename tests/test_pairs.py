"""Paired comparisons by seed and gaps split by the run's planner (experiments/pairs.py), checked
against values worked out by hand on tiny frames."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from searchopt.experiments import load_spec, pairs

T2, T1 = 4.302652729749464, 12.706204736174698  # Student t 0.975 quantiles, 2 and 1 dof


def _mission() -> pd.DataFrame:
    rows = []
    # M = 1: exact beats coupled by 0.1, 0.2, 0.3; decoupled flew seeds 0, 1 only
    for seed, (c, e) in enumerate([(0.4, 0.5), (0.5, 0.7), (0.6, 0.9)]):
        rows += [("coupled", 1, seed, c), ("exact-milp", 1, seed, e)]
    rows += [("decoupled", 1, 0, 0.4), ("decoupled", 1, 1, 0.4)]
    # M = 2: equal, equal, 0.3 below
    for seed, (c, e) in enumerate([(0.5, 0.5), (0.5, 0.5), (0.5, 0.2)]):
        rows += [("coupled", 2, seed, c), ("exact-milp", 2, seed, e)]
    df = pd.DataFrame(rows, columns=["planner", "agents", "seed", "reward"])
    return df.assign(setting="small.toml")


def test_paired_diffs_by_hand() -> None:
    df = pairs.paired_diffs(_mission(), "coupled").set_index(["M", "planner"])
    assert len(df) == 3
    e1 = df.loc[(1, "exact-milp")]
    # d = 0.1, 0.2, 0.3: mean 0.2, sd 0.1, half-width t_2 * 0.1 / sqrt(3)
    assert e1["pairs"] == 3 and e1["mean diff"] == pytest.approx(0.2)
    assert e1["hi"] - e1["mean diff"] == pytest.approx(T2 * 0.1 / 3**0.5)
    assert e1["relative"] == pytest.approx(0.2 / 0.5)
    assert (e1["above"], e1["equal"], e1["below"]) == (3, 0, 0)
    # only the seeds both flew: d = 0, -0.1 against coupled 0.4, 0.5
    d1 = df.loc[(1, "decoupled")]
    assert d1["pairs"] == 2 and d1["mean diff"] == pytest.approx(-0.05)
    assert d1["mean diff"] - d1["lo"] == pytest.approx(T1 * 0.1 / 2**0.5 / 2**0.5)
    assert d1["relative"] == pytest.approx(-0.05 / 0.45)
    assert (d1["above"], d1["equal"], d1["below"]) == (0, 1, 1)
    # d = 0, 0, -0.3: mean -0.1, sd sqrt(0.03)
    e2 = df.loc[(2, "exact-milp")]
    assert e2["mean diff"] == pytest.approx(-0.1)
    assert e2["hi"] - e2["lo"] == pytest.approx(2 * T2 * 0.03**0.5 / 3**0.5)
    assert (e2["above"], e2["equal"], e2["below"]) == (0, 2, 1)


def test_reference_is_coupled_when_flown() -> None:
    assert pairs.reference(["exact-milp", "coupled", "decoupled"]) == "coupled"
    assert pairs.reference(["static-lattice", "decoupled"]) == "decoupled"


def test_gap_by_run_by_hand() -> None:
    gf = pd.DataFrame(
        {
            "setting": "small.toml",
            "task_id": ["a", "a", "b", "b", "b", "c", "c", "d", "e"],
            "planner": ["coupled"] * 5 + ["exact-milp"] * 4,
            "agents": 1,
            "ref": [1.0, 2.0, 4.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
            "proven": [True, True, True, True, False, True, True, True, True],
            "obj:coupled": [0.9, 2.0, 3.0, 0.95, 0.0, 1.0, 0.5, 0.8, 0.9],
        }
    )
    df = pairs.gap_by_run(gf, ["coupled"]).set_index("run planner")
    # coupled runs: a has gaps 0.1, 0; b has 0.25, 0.05 (its unproven instance is left out).
    # Equal counts: the interval is the t-interval of the run means 0.05, 0.15
    c = df.loc["coupled"]
    assert (c["runs"], c["proven instances"]) == (2, 4)
    assert c["coupled gap"] == pytest.approx(0.1)
    assert c["coupled h"] == pytest.approx(T1 * 0.05)
    assert c["coupled optimal"] == pytest.approx(1 / 4)
    # exact-milp runs: c has gaps 0, 0.5; d 0.2; e 0.1: mean 0.8 / 4 = 0.2; residuals
    # (sum - 0.2 n) / (4/3) = 0.075, 0, -0.075 with sd 0.075 over 3 runs
    e = df.loc["exact-milp"]
    assert e["coupled gap"] == pytest.approx(0.2)
    assert e["coupled h"] == pytest.approx(T2 * 0.075 / 3**0.5)
    assert e["coupled optimal"] == pytest.approx(0.25)


def _tasks(planners: list[str]) -> pd.DataFrame:
    return pd.DataFrame(
        {
            "id": [f"t{j}" for j in range(len(planners))],
            "scenario_file": "small.toml",
            "planner": planners,
            "agents": 1,
            "seed": 0,
        }
    )


def test_sections_need_two_planners() -> None:
    mi = _mission().drop(columns="setting")  # the report adds it from the tasks table
    mi = mi.assign(task_id=[f"t{j}" for j in range(len(mi))])
    tasks = pd.DataFrame(
        {"id": mi["task_id"], "scenario_file": "small.toml", "planner": mi["planner"]}
    )
    sec = pairs.mission_pairs({"mission": mi, "tasks": tasks})
    assert sec is not None and sec.title == "Paired by seed: final CDP against coupled"
    table = sec.blocks[1]
    assert list(table["planner"]) == ["decoupled", "exact-milp", "exact-milp"]
    assert (
        table["95% CI"].iloc[1] == f"[{0.2 - T2 * 0.1 / 3**0.5:.4f}, {0.2 + T2 * 0.1 / 3**0.5:.4f}]"
    )
    one = mi[mi["planner"] == "coupled"]
    assert pairs.mission_pairs({"mission": one, "tasks": tasks}) is None
    # two planners that never flew the same seed: a section that says so, not a crash
    apart = mi[mi["planner"].isin(["coupled", "decoupled"])]
    apart = apart.assign(seed=apart["seed"] + 10 * (apart["planner"] == "decoupled"))
    sec = pairs.mission_pairs({"mission": apart, "tasks": tasks})
    assert sec is not None and "nothing to pair" in sec.blocks[-1]
    inst = pd.DataFrame(
        {
            "task_id": ["t0", "t0"],
            "call": 0,
            "solver": ["coupled", "milp"],
            "objective": [0.5, 1.0],
            "status": ["feasible", "optimal"],
            "bound": [None, 1.0],
        }
    )
    assert pairs.gap_run_section({"instances": inst, "tasks": _tasks(["coupled"])}) is None
    two = pd.concat([inst, inst.assign(task_id="t1", objective=[1.0, 1.0])])
    sec = pairs.gap_run_section({"instances": two, "tasks": _tasks(["coupled", "exact-milp"])})
    assert sec is not None
    assert list(sec.blocks[1]["coupled gap"]) == ["0.5000", "0.0000"]
    assert list(sec.blocks[1]["coupled optimal"]) == [0.0, 1.0]


SPECS = Path(__file__).resolve().parents[1] / "experiments" / "specs"


def test_optimal_pays_specs_cover_issue_10_part_4() -> None:
    """The committed specs ask what the issue asks: >= 30 seeds, exact against the heuristics at
    small M = 1..4 and paper M = 1..2, l = 1..4, gaps along exact and coupled runs."""
    specs = {p.stem: load_spec(p) for p in sorted(SPECS.glob("optimal-pays*.toml"))}
    assert set(specs) >= {"optimal-pays", "optimal-pays-horizon", "optimal-pays-paper"}

    def axis(name: str, key: str) -> set[object]:
        return {t.factors[key] for t in specs[name].tasks}

    for name, spec in specs.items():
        assert len(axis(name, "seed")) >= 30, name
        assert {t.payload["budget"]["threads"] for t in spec.tasks} == {1}, name
    small, horizon, paper = "optimal-pays", "optimal-pays-horizon", "optimal-pays-paper"
    assert axis(small, "agents") == {1, 2, 3, 4}
    assert {"exact-milp", "exact-cpsat", "coupled", "decoupled", "sequential-exact"} <= axis(
        small, "planner"
    )
    assert axis(horizon, "override.planner.horizon") == {1, 2, 3, 4}
    assert {"exact-milp", "coupled"} <= axis(horizon, "planner")
    assert axis(paper, "agents") == {1, 2} and {"exact-milp", "coupled"} <= axis(paper, "planner")
    assert axis(paper, "scenario") == {"paper"}
    gaps = specs["optimal-pays-gaps"]
    assert gaps.kind == "gap" and axis("optimal-pays-gaps", "planner") == {"coupled", "exact-milp"}
    assert "milp" in gaps.tasks[0].payload["solvers"]
