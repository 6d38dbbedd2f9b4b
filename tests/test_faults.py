"""Faults with real processes: SIGINT/SIGTERM, kill -9, locks, modes, time limits (issue 7).

Every test drives ``python -m searchopt`` in a subprocess (cwd = the repository root). Times
are wall-clock on a shared 2-core machine, so the bounds carry slack over the issue's figures
(stop within 2 s, time limit within 1 s); the measured values are printed by ``-s``.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from searchopt.cli import main
from searchopt.evaluate import evaluate
from searchopt.output import lock_name
from searchopt.plan import Plan
from searchopt.problem import HorizonProblem

from .helpers import lose_a_sigint

ROOT = Path(__file__).resolve().parents[1]
INST = ROOT / "models" / "instances"
HARD = INST / "paper-4a-h3-slew-rate.json"  # open: no backend closes it within a minute
PAPER = ROOT / "experiments" / "scenarios" / "paper.toml"
SMALL = ROOT / "experiments" / "scenarios" / "small.toml"
STOP_S = 4.0  # the 2 s, with slack for a loaded shared machine


@pytest.fixture(scope="module")
def long_mission(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The paper scenario flown for ten hours: a mission that is surely still running."""
    f = tmp_path_factory.mktemp("scenario") / "long.toml"
    text = PAPER.read_text()
    assert "duration_s = 3600.0" in text
    f.write_text(text.replace("duration_s = 3600.0", "duration_s = 36000.0"))
    return f


def _env(**extra: str) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT)
    env.update(extra)
    return env


def _start(argv: list[str], **env: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "searchopt", *argv],
        cwd=ROOT,
        env=_env(**env),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for(path: Path, p: subprocess.Popen[str], timeout: float = 120.0) -> None:
    t0 = time.monotonic()
    while not path.exists():
        assert p.poll() is None, p.communicate()
        assert time.monotonic() - t0 < timeout, "the solve never started"
        time.sleep(0.05)


def _wait_for_lock(out: Path, p: subprocess.Popen[str], timeout: float = 120.0) -> None:
    """Until the run in ``p`` holds the lock on ``out`` (taken once its handlers are in place),
    instead of a fixed sleep that a loaded machine can outlast during the imports."""
    t0 = time.monotonic()
    while f"@{lock_name(out)}" not in Path("/proc/net/unix").read_text():
        assert p.poll() is None, p.communicate()
        assert time.monotonic() - t0 < timeout, "the run never took its lock"
        time.sleep(0.05)


@pytest.mark.parametrize(
    ("solver", "sig"),
    [("milp", signal.SIGINT), ("cpsat", signal.SIGINT), ("milp", signal.SIGTERM)],
)
def test_signal_during_solve_returns_the_incumbent_and_exits_130(
    tmp_path: Path, solver: str, sig: int
) -> None:
    ready, plan = tmp_path / "ready", tmp_path / "plan.json"
    argv = ["solve", str(HARD), "--solver", solver, "--time-limit", "120", "--json"]
    p = _start([*argv, "--out", str(plan)], SEARCHOPT_READY_FILE=str(ready))
    _wait_for(ready, p)
    time.sleep(1.0)  # well inside the solve
    t0 = time.monotonic()
    p.send_signal(sig)
    out, err = p.communicate(timeout=60)
    took = time.monotonic() - t0
    print(f"{solver} {signal.Signals(sig).name}: stopped {took:.2f} s after the signal")
    assert p.returncode == 130, err
    assert took < STOP_S
    assert "Traceback" not in err and err.strip().splitlines()[-1].startswith("searchopt: ")
    res = json.loads(out)
    assert res["status"] == "interrupted"
    pr = HorizonProblem.load(HARD)
    got = Plan.load(plan)  # the incumbent, whole (written atomically)
    assert res["objective"] == pytest.approx(evaluate(pr, got).objective, rel=1e-12)
    assert res["bound"] is not None and res["bound"] >= res["objective"]
    assert not list(tmp_path.glob(".plan.json*"))


def test_signal_during_simulate_writes_nothing_and_exits_130(
    tmp_path: Path, long_mission: Path
) -> None:
    out, sc = tmp_path / "run", long_mission
    p = _start(["simulate", str(sc), "--out", str(out), "--no-progress"])
    _wait_for_lock(out, p)  # past the imports: the command's signal handlers are in place
    time.sleep(1.0)  # the first replans: the mission is under way
    assert p.poll() is None
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert time.monotonic() - t0 < STOP_S
    assert err.strip() == "searchopt: interrupted"
    assert not out.exists() and sorted(os.listdir(tmp_path)) == []


def test_a_lost_keyboard_interrupt_still_stops_simulate(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A signal whose KeyboardInterrupt Python swallows (it was raised inside a weakref callback
    or a __del__, seen once in CI) still ends the mission: exit 130, nothing written."""
    from searchopt.simulation import Simulator

    step, calls = Simulator.step, []

    def step_losing_a_signal(self: Simulator, *a: object, **k: object) -> bool:
        calls.append(1)
        if len(calls) == 3:
            lose_a_sigint()
        return step(self, *a, **k)  # type: ignore[arg-type]

    monkeypatch.setattr(Simulator, "step", step_losing_a_signal)
    out = tmp_path / "run"
    code = main(["simulate", str(SMALL), "--out", str(out), "--no-progress"])
    assert code == 130
    assert len(calls) == 3  # stopped right after the step that lost the signal
    assert capsys.readouterr().err.strip() == "searchopt: interrupted"
    assert not out.exists() and sorted(os.listdir(tmp_path)) == []


def test_a_keyboard_interrupt_lost_while_writing_writes_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """The same lost signal while the output files are rendered: OutputSet.commit checks the
    flag before its rename, so the command exits 130 and no file or staging directory is left."""
    from searchopt import plots

    save = plots.save

    def save_losing_a_signal(fig: object, path: str) -> None:
        lose_a_sigint()
        save(fig, path)  # type: ignore[arg-type]

    monkeypatch.setattr(plots, "save", save_losing_a_signal)
    out = tmp_path / "run"
    code = main(["simulate", str(SMALL), "--out", str(out), "--no-progress"])
    assert code == 130
    assert capsys.readouterr().err.strip() == "searchopt: interrupted"
    assert not out.exists() and sorted(os.listdir(tmp_path)) == []


@pytest.mark.parametrize("delay", [3.0, 6.0])
def test_kill_9_during_simulate_leaves_the_old_set_whole(
    tmp_path: Path, long_mission: Path, delay: float
) -> None:
    out = tmp_path / "run"
    assert main(["simulate", str(SMALL), "--out", str(out), "--no-progress", "--json"]) == 0
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    assert set(before) == {"metrics.json", "snapshot.png", "cdp.png"}
    sc = long_mission
    p = _start(["simulate", str(sc), "--out", str(out), "--no-progress", "--json"])
    time.sleep(delay)
    p.kill()
    p.communicate(timeout=30)
    # killed during the (ten-hour) mission: the earlier set is untouched, nothing left beside it
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
    assert sorted(os.listdir(tmp_path)) == ["run"]


def test_second_run_into_a_directory_in_use_is_refused(
    tmp_path: Path, long_mission: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    sc = long_mission
    p = _start(["simulate", str(sc), "--out", str(out), "--no-progress", "--json"])
    try:
        _wait_for_lock(out, p)
        code = main(["simulate", str(SMALL), "--out", str(out), "--no-progress"])
        err = capsys.readouterr().err
        assert code == 2 and f"{out}: --out: in use by another searchopt run" in err
    finally:
        p.kill()
        p.communicate(timeout=30)
    assert not out.exists()
    # the kernel released the lock with the process: the next run goes ahead
    assert main(["simulate", str(SMALL), "--out", str(out), "--no-progress", "--json"]) == 0
    assert sorted(os.listdir(out)) == ["cdp.png", "metrics.json", "snapshot.png"]


def test_unwritable_destination_is_refused_before_the_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    t0 = time.monotonic()
    # /proc takes no new file, even for root
    assert main(["simulate", str(PAPER), "--out", "/proc/searchopt-out"]) == 2
    assert time.monotonic() - t0 < 3.0  # the paper mission itself would take far longer
    assert "/proc/searchopt-out: --out: cannot write in /proc" in capsys.readouterr().err
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "mine.txt").write_text("keep")
    assert main(["simulate", str(SMALL), "--out", str(tmp_path / "run")]) == 2
    assert "holds files that are not a searchopt output set (mine.txt)" in capsys.readouterr().err
    assert (tmp_path / "run" / "mine.txt").read_text() == "keep"
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["simulate", str(SMALL), "--out", str(f)]) == 2
    assert "exists and is not a directory" in capsys.readouterr().err


@pytest.mark.parametrize("umask", [0o027])
def test_outputs_get_the_umask_mode(tmp_path: Path, umask: int) -> None:
    out, inst = tmp_path / "run", tmp_path / "i.json"
    code = (
        "import os, sys; os.umask(int(sys.argv[1])); from searchopt.cli import main; "
        "sys.exit(main(sys.argv[2:]))"
    )
    for argv in (
        ["simulate", str(SMALL), "--out", str(out), "--no-progress", "--json"],
        ["instance", str(SMALL), "--out", str(inst)],
    ):
        r = subprocess.run(
            [sys.executable, "-c", code, str(umask), *argv],
            cwd=ROOT,
            env=_env(),
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert r.returncode == 0, r.stderr
    assert (out.stat().st_mode & 0o777) == 0o777 & ~umask
    for f in [*out.iterdir(), inst]:
        assert (f.stat().st_mode & 0o777) == 0o666 & ~umask, f


def test_time_limit_holds_for_the_whole_solve(tmp_path: Path) -> None:
    """--time-limit 2 on an instance no backend closes: the solve, build included, ends by the
    limit plus the reading of the file (process wall time after imports)."""
    for solver in ("milp", "cpsat"):
        t0 = time.perf_counter()
        r = subprocess.run(
            [
                sys.executable,
                "-c",
                "import time, sys; import searchopt.cli, searchopt.models.milp, "
                "searchopt.models.cpsat; t = time.perf_counter(); "
                "code = searchopt.cli.main(sys.argv[1:]); "
                "print(time.perf_counter() - t, file=sys.stderr); sys.exit(code)",
                "solve",
                str(INST / "paper-4a-h3-rate.json"),
                "--solver",
                solver,
                "--time-limit",
                "2",
                "--json",
            ],
            cwd=ROOT,
            env=_env(),
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert r.returncode == 0, r.stderr
        after_imports = float(r.stderr.strip().splitlines()[-1])
        res = json.loads(r.stdout)
        print(f"{solver}: {after_imports:.2f} s after imports, {time.perf_counter() - t0:.2f} s")
        assert res["status"] in ("time_limit", "optimal")
        assert after_imports < 2.0 + 1.5  # the 1 s, with slack for the shared machine


def test_internal_error_is_one_line_and_debug_shows_the_traceback(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import searchopt.cli as cli

    real = cli.build_parser

    def with_command(fn: object) -> None:
        def build() -> argparse.ArgumentParser:
            p = real()
            sub = next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))
            sub.choices["solvers"].set_defaults(func=fn)
            return p

        monkeypatch.setattr(cli, "build_parser", build)

    def boom(args: object) -> int:
        raise ZeroDivisionError("x")

    def oom(args: object) -> int:
        raise MemoryError("Unable to allocate 1.16 TiB")

    with_command(boom)
    assert cli.main(["solvers"]) == 1
    assert capsys.readouterr().err.strip() == (
        "searchopt: error: internal error: ZeroDivisionError: x (--debug for the traceback)"
    )
    assert cli.main(["solvers", "--debug"]) == 1
    err = capsys.readouterr().err
    assert "Traceback" in err and err.strip().endswith("(--debug for the traceback)")
    with_command(oom)
    assert cli.main(["solvers"]) == 2
    assert "(memory): out of memory (Unable to allocate 1.16 TiB)" in capsys.readouterr().err


def test_missing_pyomo_solver_exits_non_zero_with_the_reason(
    capsys: pytest.CaptureFixture[str],
) -> None:
    t = INST / "tiny-1a-h1-reward.json"
    assert main(["solve", str(t), "--solver", "milp", "--pyomo-solver", "cbc", "--json"]) == 2
    err = capsys.readouterr().err
    assert f"{t}: --pyomo-solver: solver 'cbc' is not available" in err
