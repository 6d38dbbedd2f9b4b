"""Faults of the experiments layer: kill -9 and resume, failing and overrunning tasks, the local
pool against Dask, and the reports of every kind (all sections, no http(s) reference)."""

from __future__ import annotations

import contextlib
import os
import random
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import pandas as pd
import pytest

from searchopt.cli import main
from searchopt.experiments import load, load_spec, run
from searchopt.experiments.report import write_report
from searchopt.experiments.spec import Task
from searchopt.experiments.tasks import TIMING_COLUMNS, trivial_task

from .helpers import lose_a_sigint

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "experiments" / "scenarios" / "small.toml"

SWEEP = """kind = "mission"
scenarios = ["small.toml"]
[grid]
planner = ["static-lattice", "coupled"]
agents = [1, 2]
seeds = 5
"""


def spec_file(tmp: Path, body: str = SWEEP) -> Path:
    shutil.copy(SMALL, tmp / "small.toml")
    (tmp / "spec.toml").write_text(body, encoding="utf-8")
    return tmp / "spec.toml"


def rows(store: Path) -> dict[str, pd.DataFrame]:
    """Every result table without the columns that time the machine, in a canonical order."""
    out = {}
    for name, df in load(store).items():
        if name == "meta":
            continue
        if name == "tasks":
            df = df[["id", "status"]].rename(columns={"id": "task_id"})
        df = df.drop(columns=[c for c in df.columns if c in TIMING_COLUMNS])
        out[name] = df.sort_values(list(df.columns)).reset_index(drop=True)
    return out


def n_done(store: Path) -> int:
    """Tasks stored as done, read without writing (0 while the store does not exist yet)."""
    try:
        con = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
        try:
            return int(con.execute("SELECT COUNT(*) FROM tasks WHERE status='done'").fetchone()[0])
        finally:
            con.close()
    except sqlite3.Error:
        return 0


def assert_same_rows(a: Path, b: Path) -> None:
    ra, rb = rows(a), rows(b)
    assert set(ra) == set(rb)
    for name in ra:
        pd.testing.assert_frame_equal(ra[name], rb[name], check_dtype=False, obj=name)


def test_kill_9_at_random_moments_then_resume_gives_the_uninterrupted_rows(tmp_path: Path) -> None:
    body = (
        SWEEP.replace("seeds = 5", "seeds = 10")
        + '[grid.overrides]\n"mission.duration_s" = [1200.0]\n'
    )
    spec = spec_file(tmp_path, body)
    ref = tmp_path / "ref.sqlite"
    s = run(load_spec(spec), ref, workers=2, progress=False)
    assert s.done == 40 and not s.failed
    store = tmp_path / "killed.sqlite"
    cmd = [sys.executable, "-m", "searchopt", "experiment", str(spec), "--store", str(store)]
    cmd += ["--workers", "2", "--no-progress", "--resume"]
    rng = random.Random(8)
    done_counts = []
    for _ in range(5):
        p = subprocess.Popen(cmd, cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)  # fmt: skip
        # kill at a random moment after this attempt has stored a random number of tasks:
        # counted in tasks, not seconds, so that it stays mid-run however fast a mission is
        # (a fixed 0-1 s wait outlasted the whole remaining sweep once missions got faster)
        target = n_done(store) + rng.randint(1, 6)
        t_end = time.time() + 120
        while n_done(store) < target and time.time() < t_end and p.poll() is None:
            time.sleep(0.01)
        time.sleep(rng.uniform(0.0, 0.05))
        if p.poll() is None:
            with contextlib.suppress(ProcessLookupError):  # it may end between poll and kill
                os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        d = load(store)
        done = set(d["tasks"].loc[d["tasks"]["status"] == "done", "id"])
        done_counts.append(len(done))
        for name in ("mission", "cdp", "replans", "trajectories"):
            if name in d:  # rows only for finished tasks, each task's rows complete
                assert set(d[name]["task_id"]) <= done
        assert d["mission"]["task_id"].is_unique
        assert set(d["mission"]["task_id"]) == done
        assert (d["cdp"].groupby("task_id").size() == 81).all()  # 1200 s / 15 s + 1, never torn
    mid = [n for n in done_counts if 0 < n < 40]
    assert len(mid) >= 3 and done_counts == sorted(done_counts), done_counts
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert_same_rows(ref, store)


def test_local_pool_and_dask_give_identical_rows(tmp_path: Path) -> None:
    pytest.importorskip("distributed")
    spec = load_spec(spec_file(tmp_path, SWEEP.replace("seeds = 5", "seeds = 2")))
    a, b = tmp_path / "local.sqlite", tmp_path / "dask.sqlite"
    assert not run(spec, a, workers=2, progress=False).failed
    assert not run(spec, b, executor="dask", workers=2, progress=False).failed
    assert_same_rows(a, b)
    assert len(load(b)["mission"]) == 8


def _trivial_spec(tmp: Path, limit: float, payloads: list[dict]) -> object:
    spec = load_spec(
        spec_file(tmp, SWEEP.replace("[grid]", f"task_time_limit_s = {limit}\n[grid]"))
    )
    tasks = tuple(Task(f"t{i}", {"i": i}, p) for i, p in enumerate(payloads))
    return replace(spec, tasks=tasks)


def test_a_dask_sweep_beside_another_cluster_on_8787_is_silent(
    tmp_path: Path, recwarn: pytest.WarningsRecorder, capsys: pytest.CaptureFixture[str]
) -> None:
    """The scheduler's HTTP routes stay off distributed's default port 8787: with another
    cluster there (a parallel test, a second sweep) it warned, and the warning broke the one-line
    stderr of an interrupted sweep."""
    pytest.importorskip("distributed")
    import socket

    with socket.socket() as held:
        with contextlib.suppress(OSError):  # already taken (by another cluster): just as good
            held.bind(("0.0.0.0", 8787))
            held.listen()
        spec = _trivial_spec(tmp_path, 10.0, [{"value": 1}, {"value": 2}])
        s = run(
            spec, tmp_path / "s.sqlite", executor="dask", workers=1, progress=False, fn=trivial_task
        )  # type: ignore[arg-type]
    assert s.done == 2
    assert not [str(w.message) for w in recwarn if "8787" in str(w.message)]
    assert "8787" not in capsys.readouterr().err


@pytest.mark.parametrize("executor", ["local", "dask"])
def test_failed_and_overrunning_tasks_are_stored_and_the_sweep_goes_on(
    tmp_path: Path, executor: str
) -> None:
    if executor == "dask":
        pytest.importorskip("distributed")
    payloads = [{"value": 1}, {"fail": "boom"}, {"sleep": 3.0}, {"value": 4}]
    spec = _trivial_spec(tmp_path, 1.0, payloads)
    s = run(
        spec, tmp_path / "s.sqlite", executor=executor, workers=2, progress=False, fn=trivial_task
    )  # type: ignore[arg-type]
    assert s.done == 2 and {t for t, _ in s.failed} == {"t1", "t2"}
    d = load(tmp_path / "s.sqlite")
    t = d["tasks"].set_index("id")
    assert t.loc["t0", "status"] == "done" and t.loc["t3", "status"] == "done"
    assert "RuntimeError: boom" in t.loc["t1", "error"]
    assert "time limit exceeded" in t.loc["t2", "error"]
    assert sorted(d["trivial"]["value"]) == [1, 4]


def test_experiment_exits_1_with_a_summary_when_tasks_fail(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from searchopt.experiments import runner

    def failing(payload: dict) -> dict:
        if payload["seed"] == 1:
            raise ValueError("seed one is cursed")
        return trivial_task({"value": payload["seed"]})

    monkeypatch.setattr(runner, "task_fn", lambda: failing)
    spec = spec_file(tmp_path, SWEEP.replace("seeds = 5", "seeds = 2"))
    code = main(["experiment", str(spec), "--store", str(tmp_path / "s.sqlite"), "--no-progress"])
    err = capsys.readouterr().err
    assert code == 1
    assert "4 done, 4 failed" in err and "seed one is cursed" in err
    # --resume retries exactly the failed ones
    monkeypatch.setattr(runner, "task_fn", lambda: trivial_task)
    code = main(
        [
            "experiment",
            str(spec),
            "--store",
            str(tmp_path / "s.sqlite"),
            "--resume",
            "--no-progress",
        ]
    )
    assert code == 0 and "4 done, 0 failed, 4 already" in capsys.readouterr().out


def test_sigint_during_experiment_exits_130_and_keeps_every_stored_task(tmp_path: Path) -> None:
    """Ctrl-C (SIGINT to the whole foreground group; the pool's workers ignore it) mid-sweep:
    exit 130 with the one-line message, the finished tasks stay stored whole, and --resume runs
    exactly the rest."""
    body = SWEEP + '[grid.overrides]\n"mission.duration_s" = [1200.0]\n'
    spec, store = spec_file(tmp_path, body), tmp_path / "s.sqlite"
    cmd = [sys.executable, "-m", "searchopt", "experiment", str(spec), "--store", str(store)]
    cmd += ["--workers", "2", "--no-progress"]
    p = subprocess.Popen(cmd, cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)  # fmt: skip
    t_end = time.time() + 120
    while n_done(store) < 2 and time.time() < t_end and p.poll() is None:
        time.sleep(0.01)
    assert p.poll() is None, "the sweep ended before it could be interrupted"
    os.killpg(p.pid, signal.SIGINT)
    t0 = time.monotonic()
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert time.monotonic() - t0 < 10.0
    assert err.strip() == "searchopt: interrupted"
    d = load(store)
    done = set(d["tasks"].loc[d["tasks"]["status"] == "done", "id"])
    assert 2 <= len(done) < 20
    assert set(d["mission"]["task_id"]) == done and d["mission"]["task_id"].is_unique
    assert (d["cdp"].groupby("task_id").size() == 81).all()  # each stored task whole
    out = subprocess.run(cmd + ["--resume"], cwd=ROOT, capture_output=True, text=True,
                         timeout=300)  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert f"{20 - len(done)} done, 0 failed, {len(done)} already" in out.stdout
    assert len(load(store)["mission"]) == 20


@pytest.mark.parametrize("executor", ["local", "dask"])
def test_a_lost_keyboard_interrupt_still_stops_the_sweep(
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    executor: str,
) -> None:
    """A SIGINT whose KeyboardInterrupt Python swallowed in the parent (raised inside a weakref
    callback or a __del__) still ends the sweep after the task being recorded: exit 130, the
    tasks recorded so far stored, the rest left for --resume."""
    if executor == "dask":
        pytest.importorskip("distributed")
    from searchopt.experiments import executors, runner

    record, calls = executors.Recorder.__call__, []

    def record_losing_a_signal(self: executors.Recorder, *a: object) -> None:
        record(self, *a)  # type: ignore[arg-type]
        calls.append(1)
        if len(calls) == 2:
            lose_a_sigint()

    monkeypatch.setattr(executors.Recorder, "__call__", record_losing_a_signal)
    monkeypatch.setattr(runner, "task_fn", lambda: _slow_trivial)
    spec, store = spec_file(tmp_path), tmp_path / "s.sqlite"
    args = ["experiment", str(spec), "--store", str(store), "--no-progress", "--workers", "1"]
    code = main([*args, "--executor", executor])
    assert code == 130
    assert capsys.readouterr().err.strip() == "searchopt: interrupted"
    assert len(calls) == 2  # nothing recorded after the task that lost the signal
    assert n_done(store) == 2
    monkeypatch.setattr(executors.Recorder, "__call__", record)
    assert main([*args, "--resume"]) == 0
    assert "18 done, 0 failed, 2 already" in capsys.readouterr().out


def _slow_trivial(payload: dict) -> dict:
    return trivial_task({"value": payload["seed"], "sleep": 0.05})


# ---- reports -----------------------------------------------------------------------------------
REPORT_SPECS = {
    "mission": (
        SWEEP.replace("seeds = 5", "seeds = 3"),
        [
            "Paper Table 1",
            "Paper Table 2",
            "CDP(t) curves",
            "Belief calibration",
            "Paired by seed: final CDP against coupled",
        ],
    ),
    "gap": (
        'kind = "gap"\nscenarios = ["small.toml"]\n[budget]\ntime_limit = 20\nthreads = 1\n'
        "[grid]\nagents = [2]\nseeds = 1\ncalls = [0, 2]\n"
        'solvers = ["decoupled", "coupled", "sequential-exact", "milp", "cpsat"]\n',
        ["Optimality gaps per heuristic", "Parts of the gap", "Exact solvers on these instances"],
    ),
    "solvers": (
        f'kind = "solvers"\ninstances = ["{ROOT}/models/instances/tiny-*.json"]\n'
        '[budget]\ntime_limit = 20\n[grid]\nsolvers = ["milp", "cpsat"]\nthreads = [1]\n',
        ["Solver comparison", "Incumbent and bound over time"],
    ),
}


@pytest.mark.parametrize("kind", list(REPORT_SPECS))
def test_report_has_every_section_and_no_network_reference(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str
) -> None:
    body, sections = REPORT_SPECS[kind]
    spec = spec_file(tmp_path, body)
    store = tmp_path / "s.sqlite"
    assert main(["experiment", str(spec), "--store", str(store), "--no-progress"]) == 0
    assert main(["report", str(store), "--out", str(tmp_path / "rep")]) == 0
    html = (tmp_path / "rep" / "report.html").read_text()
    md = (tmp_path / "rep" / "report.md").read_text()
    for title in ["Overview", *sections, "Provenance"]:
        assert f"<h2>{title}" in html and f"## {title}" in md
    assert not re.search(r"https?://", html, re.I)
    n_img = html.count('src="data:image/png;base64,')
    assert (
        n_img >= (2 if kind != "solvers" else 1) and "<img" in html and html.count("<img") == n_img
    )
    for png in (tmp_path / "rep" / "plots").glob("*.png"):
        assert f"plots/{png.name}" in md
    # export: one file per table, tasks with id and status
    assert main(["export", str(store), "--format", "parquet", "--out", str(tmp_path / "pq")]) == 0
    assert main(["export", str(store), "--format", "csv", "--out", str(tmp_path / "csv")]) == 0
    tables = load(store)
    for name, df in tables.items():
        back = pd.read_parquet(tmp_path / "pq" / f"{name}.parquet")
        assert len(back) == len(df) and list(back.columns) == list(df.columns)
        assert len(pd.read_csv(tmp_path / "csv" / f"{name}.csv")) == len(df)
    assert set(pd.read_parquet(tmp_path / "pq" / "tasks.parquet")["status"]) == {"done"}
    if kind == "gap":
        inst = tables["instances"]
        for _, g in inst.groupby(["task_id", "call"]):
            o = g.set_index("solver")["objective"]
            assert o["milp"] == pytest.approx(o["cpsat"], rel=1e-6)  # two backends agree
            for h in ("decoupled", "coupled", "sequential-exact", "milp@coupled-routes"):
                assert o[h] <= o["milp"] * (1 + 1e-7)  # exact >= heuristic
            assert o["milp@coupled-routes"] >= o["coupled"] * (1 - 1e-9)
    capsys.readouterr()


def test_report_refuses_a_missing_store(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["report", str(tmp_path / "none.sqlite"), "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert code == 2 and "no such store" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r").exists()
    with pytest.raises(Exception, match="no such store"):
        write_report(tmp_path / "none.sqlite", tmp_path / "r")
