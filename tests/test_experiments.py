"""The experiments layer: spec validation and expansion, the store, statistics worked out by
hand, route fixing for the gap split, and the three subcommands end to end."""

from __future__ import annotations

import json
import math
import shutil
import sqlite3
from pathlib import Path

import numpy as np
import pytest

from searchopt.budget import Budget
from searchopt.config import InputError, load_scenario
from searchopt.evaluate import evaluate
from searchopt.experiments import apply_overrides, load, load_spec, stats
from searchopt.experiments.store import open_store
from searchopt.experiments.tasks import FixedRoutes, run_task
from searchopt.models import bruteforce, milp
from searchopt.registry import get

from .helpers import assert_bad, run, tiny_problem

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "experiments" / "scenarios" / "small.toml"
SPECS = ROOT / "experiments" / "specs"


def write_spec(tmp: Path, body: str, name: str = "spec.toml") -> Path:
    shutil.copy(SMALL, tmp / "small.toml")
    p = tmp / name
    p.write_text(body, encoding="utf-8")
    return p


MISSION = """kind = "mission"
scenarios = ["small.toml"]
[grid]
planner = ["decoupled", "coupled"]
agents = [1, 2]
seeds = 3
"""


# ---- spec --------------------------------------------------------------------------------------
def test_grid_expands_to_the_cartesian_product_with_stable_ids(tmp_path: Path) -> None:
    p = write_spec(tmp_path, MISSION + '[grid.overrides]\n"sensor.p_detect" = [0.6, 0.9]\n')
    spec = load_spec(p)
    assert len(spec.tasks) == 2 * 2 * 3 * 2
    combos = {
        (
            t.factors["planner"],
            t.factors["agents"],
            t.factors["seed"],
            t.payload["scenario"]["sensor"]["p_detect"],
        )
        for t in spec.tasks
    }
    assert len(combos) == 24
    assert len({t.id for t in spec.tasks}) == 24
    # same content elsewhere -> the same ids and hash; a changed scenario value -> new ids
    other = tmp_path / "copy"
    other.mkdir()
    again = load_spec(write_spec(other, p.read_text()))
    assert [t.id for t in again.tasks] == [t.id for t in spec.tasks]
    assert again.hash == spec.hash
    (other / "small.toml").write_text(SMALL.read_text().replace("noise = 0.002", "noise = 0.003"))
    changed = load_spec(other / "spec.toml")
    assert not {t.id for t in changed.tasks} & {t.id for t in spec.tasks}
    assert changed.hash != spec.hash


def test_overrides_reach_nested_fields_and_seeds_list(tmp_path: Path) -> None:
    body = (
        MISSION.replace("seeds = 3", "seeds = [5, 9]")
        + '[grid.overrides]\n"uav.speed_km_s" = [0.04]\n'
    )
    spec = load_spec(write_spec(tmp_path, body))
    assert sorted({t.factors["seed"] for t in spec.tasks}) == [5, 9]
    assert {t.payload["scenario"]["uav"]["speed_km_s"] for t in spec.tasks} == {0.04}
    sc = apply_overrides(load_scenario(SMALL), {"sensor.p_detect": 0.5, "mission.duration_s": 30.0})
    assert sc.sensor.p_detect == 0.5 and sc.mission.duration_s == 30.0
    assert sc.sensor.fov_diameter_km == load_scenario(SMALL).sensor.fov_diameter_km


VARIANTS = """[[grid.variants]]
name = "base"
[[grid.variants]]
name = "far base"
set = {"uav.starts" = [[2.0, 2.0]], "mission.duration_s" = 300.0}
"""


def test_variants_are_one_axis_of_named_override_sets(tmp_path: Path) -> None:
    """Each variant crosses the other factors once; its set reaches list-valued fields too."""
    p = write_spec(
        tmp_path, MISSION + '[grid.overrides]\n"sensor.p_detect" = [0.6, 0.9]\n' + VARIANTS
    )
    spec = load_spec(p)
    assert len(spec.tasks) == 2 * 2 * 3 * 2 * 2
    far = [t for t in spec.tasks if t.factors["variant"] == "far base"]
    base = [t for t in spec.tasks if t.factors["variant"] == "base"]
    assert len(far) == len(base) == 24
    assert {tuple(map(tuple, t.payload["scenario"]["uav"]["starts"])) for t in far} == {
        ((2.0, 2.0),)
    }
    assert {t.payload["scenario"]["mission"]["duration_s"] for t in far} == {300.0}
    plain = load_scenario(SMALL)
    assert {t.payload["scenario"]["mission"]["duration_s"] for t in base} == {
        plain.mission.duration_s
    }
    # a spec without variants keeps the ids it had: the base variant gives the same payloads
    flat = load_spec(
        write_spec(
            tmp_path, MISSION + '[grid.overrides]\n"sensor.p_detect" = [0.6, 0.9]\n', "flat.toml"
        )
    )
    assert {t.id for t in flat.tasks} == {t.id for t in base}
    assert "variant" not in flat.tasks[0].factors


@pytest.mark.parametrize(
    ("body", "field", "reason"),
    [
        (
            MISSION + '[[grid.variants]]\nname = "a"\n[[grid.variants]]\nname = "a"\n',
            "grid.variants",
            "distinct names",
        ),
        (
            MISSION + '[[grid.variants]]\nname = "a"\nset = {"uav.spede" = 1.0}\n',
            "grid.variants[0].set.uav.spede",
            "unknown scenario key",
        ),
        (
            MISSION + '[[grid.variants]]\nname = "a"\nset = {"sensor.p_detect" = 1.5}\n',
            "grid.variants[0].set: sensor.p_detect",
            "less than or equal to 1",
        ),
        (
            MISSION
            + '[grid.overrides]\n"sensor.p_detect" = [0.6]\n'
            + '[[grid.variants]]\nname = "a"\nset = {"sensor.p_detect" = 0.5}\n',
            "grid.variants[0].set",
            "also in grid.overrides",
        ),
        ('kind = "mission"\nscenarios = ["small.toml"\n', "(toml)", "invalid TOML"),
        ('kind = "sweep"\nscenarios = ["small.toml"]\n', "kind", "Input should be"),
        ('scenarios = ["small.toml"]\n', "kind", "Field required"),
        (MISSION + "colour = 1\n", "grid.colour", "unknown key"),
        (MISSION.replace('kind = "mission"', 'kind = "mission"\nfoo = 2'), "foo", "unknown key"),
        (
            MISSION + '[grid.overrides]\n"sensor.p_detecx" = [0.5]\n',
            "grid.overrides.sensor.p_detecx",
            "unknown scenario key",
        ),
        (
            MISSION + '[grid.overrides]\n"nosuch.key" = [0.5]\n',
            "grid.overrides.nosuch.key",
            "unknown scenario key",
        ),
        (
            MISSION + '[grid.overrides]\n"sensor.p_detect" = [2.0]\n',
            "sensor.p_detect",
            "less than or equal to 1",
        ),
        (MISSION + '[grid.overrides]\n"sensor.p_detect" = []\n', "grid.overrides", "non-empty"),
        (
            MISSION.replace('"coupled"]', '"coupled", "greedy"]'),
            "grid.planner",
            "unknown name 'greedy'",
        ),
        (MISSION.replace("seeds = 3", "seeds = -1"), "grid.seeds", ""),
        (
            MISSION.replace("agents = [1, 2]", "agents = [0]"),
            "grid.agents[0]",
            "greater than or equal to 1",
        ),
        (MISSION.replace("agents = [1, 2]", "agents = [1, 1]"), "grid.agents", "without repeats"),
        (MISSION.replace("small.toml", "missing.toml"), "scenarios[0]", "no such file"),
        (MISSION.replace("[grid]", '[grid]\nsolvers = ["milp"]'), "grid.solvers", "not used"),
        ('kind = "gap"\nscenarios = ["small.toml"]\n', "grid.solvers", "needs at least one solver"),
        (
            'kind = "gap"\nscenarios = ["small.toml"]\n[grid]\nsolvers = ["exact-milp"]\n',
            "grid.solvers",
            "unknown name",
        ),
        ('kind = "solvers"\n[grid]\nsolvers = ["milp"]\n', "instances", "needs at least one"),
        (
            'kind = "solvers"\ninstances = ["nope/*.json"]\n[grid]\nsolvers = ["milp"]\n',
            "instances[0]",
            "no such file",
        ),
        (MISSION + "[budget]\ntime_limit = -1\n", "budget.time_limit", "greater than 0"),
        (
            MISSION.replace("[grid]", "task_time_limit_s = 0\n[grid]"),
            "task_time_limit_s",
            "greater than 0",
        ),
    ],
)
def test_spec_mutations_are_one_line_errors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], body: str, field: str, reason: str
) -> None:
    p = write_spec(tmp_path, body)
    with pytest.raises(InputError) as e:
        load_spec(p)
    assert e.value.field.startswith(field) or field in str(e.value), str(e.value)
    assert reason in str(e.value)
    store = tmp_path / "s.sqlite"
    line = assert_bad(capsys, ["experiment", p, "--store", store, "--no-progress"], str(p))
    assert field.split(".")[0].split("[")[0] in line
    assert not store.exists()


def test_shipped_specs_validate_and_paper_tables_has_50_seeds() -> None:
    specs = {p.stem: load_spec(p) for p in sorted(SPECS.glob("*.toml"))}
    assert {"smoke-mission", "smoke-gap", "smoke-solvers", "paper-tables"} <= set(specs)
    pt = specs["paper-tables"]
    assert pt.kind == "mission" and len({t.factors["seed"] for t in pt.tasks}) >= 50
    assert {t.factors["planner"] for t in pt.tasks} == {"static-lattice", "decoupled", "coupled"}
    assert {t.factors["agents"] for t in pt.tasks} == {1, 2, 3, 4}


# ---- store -------------------------------------------------------------------------------------
def test_store_replaces_a_task_atomically(tmp_path: Path) -> None:
    st = open_store(tmp_path / "s.sqlite", {"spec_hash": "h"})
    st.record("a", "h", {"x": 1}, "failed", None, error="boom", started=1.0, ended=2.0)
    st.record("b", "h", {"x": 2}, "done", {"r": [{"v": None}, {"v": 2.5}]}, started=0.0, ended=1.0)
    st.record("a", "h", {"x": 1}, "done", {"r": [{"v": 1.0}], "q": [{"w": "s"}]})
    with pytest.raises(TypeError):  # a failing write leaves the old rows in place
        st.record("b", "h", {"x": 2}, "done", {"r": [{"v": 9.0}], "z": [{"v": object()}]})
    with pytest.raises(ValueError, match="reserved"):
        st.record("b", "h", {"x": 2}, "done", {"tasks": [{"id": 1}]})
    st.close()
    d = load(tmp_path / "s.sqlite")
    assert dict(zip(d["tasks"]["id"], d["tasks"]["status"], strict=True)) == {
        "a": "done",
        "b": "done",
    }
    assert sorted(d["r"]["v"].dropna().tolist()) == [1.0, 2.5]
    assert d["r"]["task_id"].tolist().count("b") == 2 and d["q"]["w"].tolist() == ["s"]
    assert "z" not in d
    assert d["tasks"].set_index("id").loc["b", "wall_s"] == 1.0
    assert "x" in d["tasks"].columns  # factors spread into columns


def test_store_keeps_ragged_rows_lists_and_odd_ids(tmp_path: Path) -> None:
    """Rows with different keys, list cells (JSON), one column, and an id with a quote."""
    st = open_store(tmp_path / "s.sqlite", {"spec_hash": "h"})
    rows = {
        "r": [{"a": 1, "b": [1, 2]}, {"b": None, "c": "x"}, {"c": "y", "a": 3}],
        "one": [{"v": 1.5}, {"v": 2.5}],
    }
    st.record("it's", "h", {}, "done", rows)
    st.record("it's", "h", {}, "done", rows)  # run again: replaced, not doubled
    st.close()
    d = load(tmp_path / "s.sqlite")
    r = d["r"].sort_values("c", na_position="first")
    assert r["task_id"].tolist() == ["it's"] * 3
    assert r["a"].tolist()[0] == 1 and r["b"].tolist()[0] == "[1, 2]"
    assert r["c"].tolist()[1:] == ["x", "y"] and r["a"].tolist()[2] == 3
    assert d["one"]["v"].tolist() == [1.5, 2.5]


def test_store_refuses_foreign_files_unchanged(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = write_spec(
        tmp_path,
        MISSION.replace("seeds = 3", "seeds = 1").replace("agents = [1, 2]", "agents = [1]"),
    )
    text = tmp_path / "text.sqlite"
    text.write_text("not a database at all\n" * 50)
    foreign = tmp_path / "foreign.sqlite"
    con = sqlite3.connect(foreign)
    con.execute("CREATE TABLE t (x)")
    con.execute("INSERT INTO t VALUES (1)")
    con.commit()
    con.close()
    for f, needle in (
        (text, "not a readable SQLite"),
        (foreign, "not a searchopt experiment store"),
    ):
        before = f.read_bytes()
        assert_bad(capsys, ["experiment", spec, "--store", f, "--no-progress"], str(f), needle)
        assert_bad(capsys, ["report", f, "--out", tmp_path / "rep"], needle)
        assert f.read_bytes() == before
    # a store of this spec: refused without --resume; a store of another spec: refused always
    store = tmp_path / "s.sqlite"
    assert (
        run(capsys, "experiment", spec, "--store", store, "--no-progress", "--workers", "1")[0] == 0
    )
    before = store.read_bytes()
    assert_bad(capsys, ["experiment", spec, "--store", store], "--resume")
    other = write_spec(tmp_path, MISSION.replace("seeds = 3", "seeds = 2"), "other.toml")
    for extra in ([], ["--resume"]):
        assert_bad(capsys, ["experiment", other, "--store", store, *extra], "another spec")
    assert store.read_bytes() == before
    code, out, err = run(capsys, "experiment", spec, "--store", store, "--resume", "--no-progress")
    assert code == 0 and "0 done" in out and "2 already" in out
    before = store.read_bytes()
    # a Dask address that does not answer: exit 2, the store untouched
    assert_bad(
        capsys,
        [
            "experiment",
            spec,
            "--store",
            store,
            "--resume",
            "--executor",
            "dask",
            "--scheduler",
            "tcp://127.0.0.1:9",
        ],
        "--scheduler",
        "no Dask scheduler answers",
    )
    assert store.read_bytes() == before


def test_dry_run_counts_and_estimates(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = write_spec(tmp_path, MISSION)
    store = tmp_path / "s.sqlite"
    code, out, _ = run(capsys, "experiment", spec, "--store", store, "--dry-run", "--json")
    info = json.loads(out)
    assert code == 0 and info["tasks"] == 12 and info["missing"] == 12 and info["estimate_s"] > 0
    assert not store.exists()


# ---- statistics by hand ------------------------------------------------------------------------
def test_rmst_by_hand() -> None:
    # events at 2 and 4, one run censored at 6: S = 1, 2/3, 1/3 on [0,2), [2,4), [4,6)
    r, h = stats.rmst(np.array([2.0, 4.0, 6.0]), np.array([True, True, False]), 6.0)
    assert r == pytest.approx(2 + 4 / 3 + 2 / 3)
    # Greenwood: A_1 = 2, A_2 = 2/3; Var = 4 * 1 / (3 * 2) + (4/9) * 1 / (2 * 1) = 8/9
    assert h == pytest.approx(stats.Z95 * math.sqrt(8 / 9))
    rng = np.random.default_rng(1)
    t = rng.exponential(100.0, 200)
    r, _ = stats.rmst(t, np.ones(200, bool), 80.0)
    assert r == pytest.approx(np.minimum(t, 80.0).mean())


def test_wilson_geomean_profile_by_hand() -> None:
    lo, hi = stats.wilson(np.array([0.0]), np.array([10.0]))
    assert lo[0] == pytest.approx(0.0, abs=1e-12) and hi[0] == pytest.approx(
        3.8415 / 13.8415, rel=1e-3
    )
    assert stats.shifted_geomean(np.array([0.0, 3.0])) == pytest.approx(1.0)
    rho = stats.performance_profile(
        np.array([[1.0, 2.0], [np.inf, 4.0], [3.0, 3.0]]), np.array([1.0, 2.0])
    )
    assert rho.tolist() == [[2 / 3, 2 / 3], [2 / 3, 1.0]]
    m, h = stats.mean_ci(np.array([1.0, 2.0, 3.0]))
    assert m == 2.0 and h == pytest.approx(4.302652729 * 1.0 / math.sqrt(3))


# ---- route fixing (the coupled gap split) ------------------------------------------------------
@pytest.mark.parametrize("seed", [3, 7, 11])
def test_fixed_routes_is_the_exact_schedule_on_the_heuristics_routes(seed: int) -> None:
    pr = tiny_problem(seed, agents=2, horizon=2)
    cp = get("coupled").solve(pr)
    assert cp.plan is not None
    fx = FixedRoutes(pr, cp.plan)
    for a in range(pr.n_agents):
        assert len(fx.problem.candidate_paths(a)) == 1
    brute = fx.restore(pr, bruteforce.solve(fx.problem))
    exact = fx.restore(pr, milp.solve(fx.problem, Budget(time_limit=30)))
    assert exact.plan is not None and brute.plan is not None
    assert [ap.path for ap in exact.plan.agents] == [ap.path for ap in cp.plan.agents]
    assert exact.objective == pytest.approx(brute.objective, rel=1e-7)
    assert exact.objective == pytest.approx(evaluate(pr, exact.plan).objective)
    assert cp.objective is not None and exact.objective >= cp.objective - 1e-12
    joint = milp.solve(pr, Budget(time_limit=30))
    assert joint.status == "optimal" and joint.objective is not None
    assert exact.objective <= joint.objective * (1 + 1e-7)


def test_mission_task_rows_match_the_run(tmp_path: Path) -> None:
    sc = load_scenario(SMALL)
    p = {"kind": "mission", "scenario": sc.model_dump(mode="json"), "planner": "coupled",
         "agents": 2, "seed": 4, "budget": {"time_limit": 5.0}}  # fmt: skip
    rows = run_task(p)
    m = rows["mission"][0]
    n = int(math.ceil(sc.mission.duration_s / sc.sensor.period_s))
    assert len(rows["cdp"]) == n + 1 and rows["cdp"][0]["cdp"] == 0.0
    assert rows["cdp"][-1]["cdp"] == pytest.approx(m["reward"])
    cdp = [r["cdp"] for r in rows["cdp"]]
    assert all(b >= a - 1e-12 for a, b in zip(cdp, cdp[1:], strict=False))  # CDP never falls
    assert len(rows["replans"]) == m["replans"]
    assert len(rows["trajectories"]) == 2 * (n + 1)
    again = run_task(p)
    assert again["mission"][0]["reward"] == m["reward"] and again["cdp"] == rows["cdp"]
