"""End-to-end tests of the command line through ``main([...])``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from searchopt.cli import main
from searchopt.cli_commands import _usable
from searchopt.registry import PLANNERS, SOLVERS, solver_names

from .helpers import assert_bad, run, run_json

SMALL = Path(__file__).resolve().parents[1] / "experiments" / "scenarios" / "small.toml"
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def instance(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 2-agent problem at planning call 2 of the small scenario."""
    path = tmp_path_factory.mktemp("inst") / "problem.json"
    assert main(["instance", str(SMALL), "--out", str(path), "--epoch", "2", "--seed", "1"]) == 0
    return path


# ---- simulate ----------------------------------------------------------------------------------
def test_simulate_json_keys_types_and_determinism(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["simulate", SMALL, "--seed", "3", "--json", "--planner", "decoupled"]
    m = run_json(capsys, *argv)
    assert m["planner"] == "decoupled" and m["agents"] == 2 and m["seed"] == 3
    assert isinstance(m["detected"], bool)
    assert m["t_detect_s"] is None or isinstance(m["t_detect_s"], float)
    assert (m["t_detect_s"] is not None) == m["detected"]
    assert 0.0 <= m["reward"] <= 1.0
    assert isinstance(m["replans"], int) and m["replans"] >= 1
    assert isinstance(m["replan_ms_median"], float) and m["replan_ms_median"] > 0
    again = run_json(capsys, *argv)
    m.pop("replan_ms_median"), again.pop("replan_ms_median")  # wall-clock timing
    assert again == m
    other = run_json(capsys, "simulate", SMALL, "--seed", "1", "--json", "--agents", "1")
    assert other["agents"] == 1 and other["seed"] == 1


def test_simulate_out_writes_three_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "new" / "run"
    (tmp_path / "new").mkdir()
    keep = tmp_path / "new" / "keep.txt"
    keep.write_text("x")
    code, stdout, _ = run(capsys, "simulate", SMALL, "--seed", "2", "--out", out, "--no-progress")
    assert code == 0 and "CDP" in stdout
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["seed"] == 2
    for name in ("snapshot.png", "cdp.png"):
        assert (out / name).read_bytes()[:8] == PNG
    assert sorted(p.name for p in out.iterdir()) == ["cdp.png", "metrics.json", "snapshot.png"]
    assert keep.read_text() == "x"


# ---- instance -> solve -> evaluate -------------------------------------------------------------
def test_instance_solve_evaluate_round_trip(
    instance: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    d = json.loads(instance.read_text())
    assert d["format"] == "searchopt.horizon-problem" and len(d["agents"]) == 2
    plan = tmp_path / "plan.json"
    default = run_json(capsys, "solve", instance, "--json")["solver"]
    assert default == ("milp" if _usable("milp") else "coupled")
    for solver in [n for n in solver_names() if _usable(n)]:
        s = run_json(
            capsys,
            "solve",
            instance,
            "--solver",
            solver,
            "--json",
            "--out",
            plan,
            "--time-limit",
            "10",
        )
        for key in (
            "solver",
            "status",
            "objective",
            "bound",
            "gap",
            "build_s",
            "solve_s",
            "wall_s",
        ):
            assert key in s
        assert s["solver"] == solver and s["objective"] > 0
        assert s["seed"] == 0 and "searchopt" in s["versions"]
        if SOLVERS[solver].proves_bound:  # joint exact models prove a bound
            assert s["status"] in ("optimal", "time_limit")
            assert s["bound"] >= s["objective"] - 1e-9
        else:  # heuristics, sequential-exact among them: no joint bound, never "optimal"
            # (sequential-exact runs exact subproblems: on a loaded machine it may meet the limit)
            assert s["status"] in ("feasible", "time_limit") and s["bound"] is None
            assert s["solution"] == "feasible"
            if s["status"] == "feasible":
                assert s["termination"] == "completed"
        ev = run_json(capsys, "evaluate", instance, plan, "--json")
        assert ev["objective"] == pytest.approx(s["objective"], rel=0, abs=1e-9)
        assert ev["reward"] == pytest.approx(sum(ev["agent_reward"]), abs=1e-12)
    code, out, _ = run(capsys, "evaluate", instance, plan)
    assert code == 0 and "objective" in out


def test_instance_summary_and_unreachable_epoch(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "p.json"
    code, out, _ = run(capsys, "instance", SMALL, "--out", path, "--agents", "1", "--seed", "0")
    assert code == 0 and "1 agent(s)" in out and "candidate paths" in out
    assert len(json.loads(path.read_text())["agents"]) == 1
    bad = tmp_path / "never.json"
    assert_bad(capsys, ["instance", SMALL, "--out", bad, "--epoch", "10000"], "--epoch")
    assert not bad.exists() and list(tmp_path.iterdir()) == [path]


def test_solvers_lists_registry(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solvers")
    assert code == 0
    names = list(dict.fromkeys([*SOLVERS, *PLANNERS]))
    for name in names:
        assert name in out
    rows = run_json(capsys, "solvers", "--json")["solvers"]
    assert [r["name"] for r in rows] == names
    kinds = {r["name"]: r["kind"] for r in rows}
    assert kinds["coupled"] == kinds["sequential-exact"] == kinds["static-lattice"] == "heuristic"
    assert kinds["milp"] == kinds["exact-cpsat"] == "exact"
    assert {r["name"] for r in rows if r["solve"]} == set(SOLVERS)
    assert {r["name"] for r in rows if r["simulate"]} == set(PLANNERS)


# ---- bad input ---------------------------------------------------------------------------------
def _scenario(tmp_path: Path, old: str, new: str) -> Path:
    text = SMALL.read_text()
    assert old in text
    p = tmp_path / "bad.toml"
    p.write_text(text.replace(old, new, 1))
    return p


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ("period_s = 15.0", "period_s = 15.0\nzoom = 2", "sensor.zoom"),  # unknown key
        ("speed_km_s = 0.05", 'speed_km_s = "fast"', "uav.speed_km_s"),  # wrong type
        ("period_s = 15.0", "period_s = -15.0", "sensor.period_s"),  # negative
        ("p_detect = 0.8", "p_detect = nan", "sensor.p_detect"),  # NaN
        ("fov_diameter_km = 1.5", "fov_diameter_km = 7.0", "fov_diameter_km"),  # FOV > FOR
        ('name = "coupled"', 'name = "nope"', "planner.name"),  # unknown planner in the file
        ("[region]", "[region\n", "(toml)"),  # invalid TOML
    ],
)
def test_bad_scenario(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, field: str
) -> None:
    p = _scenario(tmp_path, old, new)
    assert_bad(capsys, ["simulate", p, "--json"], str(p), field)
    assert_bad(capsys, ["instance", p, "--out", tmp_path / "x.json"], str(p), field)
    assert not (tmp_path / "x.json").exists()


def test_bad_command_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], instance: Path
) -> None:
    missing = tmp_path / "missing.toml"
    assert_bad(capsys, ["simulate", missing], str(missing), "(file)")
    assert_bad(capsys, ["simulate", SMALL, "--planner", "nope"], str(SMALL), "--planner")
    assert_bad(capsys, ["simulate", SMALL, "--agents", "0"], str(SMALL), "--agents")
    assert_bad(capsys, ["simulate", SMALL, "--agents", "17"], str(SMALL), "--agents")
    assert_bad(capsys, ["solve", instance, "--solver", "nope"], str(instance), "--solver")
    assert_bad(capsys, ["solve", instance, "--time-limit", "-1"], str(instance), "--time-limit")
    assert_bad(capsys, ["solve", instance, "--time-limit", "nan"], str(instance), "--time-limit")
    code, _, err = run(capsys, "simulate")  # argparse: missing argument
    assert code == 2 and "Traceback" not in err


def test_bad_problem_and_plan_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], instance: Path
) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "searchopt.horizon-problem", ')
    assert_bad(capsys, ["solve", broken], str(broken), "(json)")
    scalar = tmp_path / "list.json"
    scalar.write_text("[1, 2]")
    assert_bad(capsys, ["solve", scalar], str(scalar), "(top level)")
    truncated = tmp_path / "truncated.json"
    d = json.loads(instance.read_text())
    del d["graph"]
    truncated.write_text(json.dumps(d))
    assert_bad(capsys, ["solve", truncated], str(truncated), "graph")

    # a plan for a different (one-agent) problem
    one, plan = tmp_path / "one.json", tmp_path / "plan.json"
    assert main(["instance", str(SMALL), "--out", str(one), "--agents", "1"]) == 0
    assert main(["solve", str(one), "--solver", "decoupled", "--out", str(plan)]) == 0
    capsys.readouterr()
    assert_bad(capsys, ["evaluate", instance, plan], str(plan), "agents")
    assert_bad(capsys, ["solve", plan], str(plan), "format")  # a plan is not a problem
    assert_bad(capsys, ["evaluate", instance, instance], str(instance), "format")
    # a plan whose path is not a candidate of the problem
    p = json.loads(plan.read_text())
    p["agents"] = p["agents"] * 2
    p["agents"][1] = {"path": [10**6], "aims": []}
    wrong = tmp_path / "wrong.json"
    wrong.write_text(json.dumps(p))
    assert_bad(capsys, ["evaluate", instance, wrong], str(wrong), "agents[")


def test_solve_names_any_pyomo_solver(instance: Path, capsys: pytest.CaptureFixture[str]) -> None:
    if not _usable("milp"):
        pytest.skip("pyomo/highspy not installed")
    ok = run_json(
        capsys, "solve", instance, "--solver", "milp", "--pyomo-solver", "appsi_highs", "--json"
    )
    base = run_json(capsys, "solve", instance, "--solver", "milp", "--json")
    assert ok["status"] == "optimal" and ok["objective"] == pytest.approx(base["objective"])
    # an unavailable Pyomo solver is refused before any work, with the reason (issue 7)
    assert_bad(
        capsys,
        ["solve", str(instance), "--solver", "milp", "--pyomo-solver", "no_such_solver_xyz"],
        "--pyomo-solver",
        "not available",
    )
    assert_bad(
        capsys,
        ["solve", str(instance), "--solver", "coupled", "--pyomo-solver", "glpk"],
        "--pyomo-solver",
    )


# ---- the pipeline's command-line surface (issue 6) ------------------------------------------
def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    import searchopt

    code, out, _ = run(capsys, "--version")
    assert code == 0 and out.strip() == f"searchopt {searchopt.__version__}"


def test_instance_equals_the_library_call(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """`instance --epoch K` dumps what planning_instances returns for call K (same draw)."""
    from searchopt.config import load_scenario
    from searchopt.problem import HorizonProblem
    from searchopt.simulation import planning_instances

    path = tmp_path / "k3.json"
    assert run(capsys, "instance", SMALL, "--out", path, "--epoch", "3", "--seed", "2")[0] == 0
    got = HorizonProblem.load(path)
    want = planning_instances(load_scenario(SMALL).with_overrides(mission={"seed": 2}), [3])[0]
    assert got.t0 == want.t0 and got.meta["epoch"] == want.meta["epoch"]
    assert (got.part_pos == want.part_pos).all() and (got.cell_w == want.cell_w).all()


def test_solve_budget_flags(instance: Path, capsys: pytest.CaptureFixture[str]) -> None:
    s = run_json(
        capsys,
        "solve",
        instance,
        "--solver",
        "cpsat",
        "--threads",
        "1",
        "--seed",
        "7",
        "--gap",
        "0.5",
        "--time-limit",
        "20",
        "--json",
    )
    assert s["seed"] == 7 and s["status"] == "optimal"
    assert s["gap"] <= 0.5 and s["rel_gap_tol"] == 0.5
    for flag, bad in (("--threads", "0"), ("--gap", "1.5"), ("--gap", "nan"), ("--seed", "-1")):
        assert_bad(capsys, ["solve", instance, "--solver", "milp", flag, bad], flag)


def test_solve_prints_the_default_time_limit(
    instance: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run(capsys, "solve", instance, "--solver", "milp")
    assert code == 0 and "time limit 300 s (the default" in err


def test_simulate_snapshot_at(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    code, _, err = run(capsys, "simulate", SMALL, "--out", out, "--snapshot-at", "90", "--json")
    assert code == 0, err
    assert (out / "snapshot.png").read_bytes()[:8] == PNG
    assert_bad(capsys, ["simulate", SMALL, "--snapshot-at", "-5"], "--snapshot-at")


def test_a_closed_pipe_is_not_an_error(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """`searchopt ... --json | head -c 1`: when the reader leaves, exit 141 without a line."""

    class Closed:
        def write(self, s: str) -> int:
            raise BrokenPipeError(32, "Broken pipe")

        def flush(self) -> None:
            raise BrokenPipeError(32, "Broken pipe")

    spec = "experiments/specs/smoke-mission.toml"
    monkeypatch.chdir(Path(__file__).parents[1])
    monkeypatch.setattr("sys.stdout", Closed())
    assert main(["experiment", spec, "--dry-run", "--json"]) == 141
    assert "error" not in capsys.readouterr().err
