"""Run a spec into a store: check everything first, then execute exactly what is missing.

Every check that can refuse (the spec, its scenarios and names, a foreign store or a store of
another spec, a Dask address that does not answer) runs before the store is opened for writing,
so bad input never modifies it.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path
from typing import Any

from ..config import InputError
from . import executors
from .executors import Recorder, Summary, TaskFn
from .spec import Spec
from .store import check_store, open_store

PACKAGES = (
    "searchopt", "numpy", "scipy", "pandas", "pydantic", "networkx", "pyomo", "highspy",
    "ortools", "matplotlib", "tqdm", "dask", "distributed", "pyarrow", "jinja2",
)  # fmt: skip
ROOT = Path(__file__).resolve().parents[2]


def git_commit() -> str:
    """HEAD of the checkout the package runs from, ``+dirty`` if tracked files differ."""
    try:
        head = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
        ).stdout.strip()
        if not head:
            return "unknown"
        dirty = subprocess.run(
            ["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
        ).stdout.strip()
        return head + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for p in PACKAGES:
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            out[p] = "-"
    return out


def machine() -> str:
    return (
        f"{platform.node()} {platform.machine()} {platform.system()} {platform.release()}, "
        f"{os.cpu_count()} cpus"
    )


def task_fn() -> TaskFn:
    from .tasks import run_task

    return run_task


# seconds per task when the store has none of this spec's timings yet: rough, 2-core laptop
def _guess_s(spec: Spec) -> float:
    m = spec.model
    if spec.kind == "solvers":
        return m.budget.time_limit / 2
    total = 0.0
    for t in spec.tasks:
        sc = t.payload["scenario"]
        epochs = sc["mission"]["duration_s"] / sc["sensor"]["period_s"]
        total += 0.004 * epochs * t.payload["agents"]
        if spec.kind == "gap":
            exact = sum(1 for s in m.grid.solvers if s in ("milp", "cpsat", "sequential-exact"))
            total += len(m.grid.calls) * exact * min(m.budget.time_limit, 5.0)
    return total / max(1, len(spec.tasks))


def plan(spec: Spec, store: str | Path, workers: int) -> dict[str, Any]:
    """What `experiment --dry-run` reports: tasks, missing, an estimate of the wall time."""
    meta = check_store(store, spec.hash)
    missing = list(spec.tasks)
    per_task, basis = _guess_s(spec), "rough per-kind guess"
    if meta is not None:
        from .store import read_store

        st = read_store(store)
        try:
            stat = st.statuses()
            missing = [t for t in spec.tasks if stat.get(t.id) != "done"]
            row = st.con.execute(
                "SELECT AVG(wall_s), COUNT(*) FROM tasks WHERE status='done'"
            ).fetchone()
            if row[1]:
                per_task, basis = float(row[0]), f"mean of {row[1]} tasks in the store"
        finally:
            st.close()
    return {
        "spec": spec.name,
        "kind": spec.kind,
        "spec_hash": spec.hash,
        "tasks": len(spec.tasks),
        "missing": len(missing),
        "workers": workers,
        "estimate_s": per_task * len(missing) / max(1, workers),
        "estimate_basis": basis,
    }


def run(
    spec: Spec,
    store_path: str | Path,
    *,
    executor: str = "local",
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool = True,
    fn: TaskFn | None = None,
) -> Summary:
    """Execute the spec's missing tasks into the store; returns the summary."""
    store_path = Path(store_path)
    meta = check_store(store_path, spec.hash)
    if meta is not None and not resume:
        raise InputError(
            store_path, "(store)", "already holds this spec's results: pass --resume to continue"
        )
    n = workers or executors.default_workers()
    client = executors.dask_client(scheduler, n) if executor == "dask" else None
    try:
        return _run(spec, store_path, executor, n, client, progress, fn or task_fn())
    finally:
        if client is not None:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None and scheduler is None:
                cluster.close()


def _run(
    spec: Spec, path: Path, executor: str, n: int, client: Any, progress: bool, fn: TaskFn
) -> Summary:
    t_start = time.time()
    st = open_store(
        path,
        {
            "spec_hash": spec.hash,
            "spec_name": spec.name,
            "kind": spec.kind,
            "spec_path": str(spec.path),
            "spec_text": spec.text,
            "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        },
    )
    try:
        stat = st.statuses()
        todo = [t for t in spec.tasks if stat.get(t.id) != "done"]
        summary = Summary(total=len(spec.tasks), skipped=len(spec.tasks) - len(todo))
        prov = {"version": versions()["searchopt"], "git_commit": git_commit()}
        bar = None
        if progress and todo:
            from tqdm import tqdm

            bar = tqdm(total=len(todo), desc=spec.name, unit="task", file=sys.stderr)
        rec = Recorder(st, spec.hash, prov, summary, spec.model.task_time_limit_s, bar)
        try:
            if todo and client is not None:
                executors.run_dask(todo, fn, rec, client, spec.model.task_time_limit_s)
            elif todo:
                executors.run_local(todo, fn, rec, n, spec.model.task_time_limit_s)
        finally:
            if bar is not None:
                bar.close()
            summary.wall_s = time.time() - t_start
            runs = json.loads(st.meta().get("runs", "[]"))
            runs.append(
                {
                    "started": t_start,
                    "wall_s": summary.wall_s,
                    "executor": executor,
                    "workers": n,
                    "tasks_run": summary.done + len(summary.failed),
                    "failed": len(summary.failed),
                    "machine": machine(),
                    "git_commit": prov["git_commit"],
                    "versions": versions(),
                    "argv": sys.argv,
                }
            )
            st.set_meta(runs=json.dumps(runs))
    finally:
        st.close()
    return summary
