"""Overhead of the experiments layer (issue 8, "Speed and scale").

    python benchmarks/bench_experiments.py [--quick]   # -> benchmarks/results/experiments.json

1. store: ms per task for Store.record of a mission-sized task (1 mission row, 241 CDP rows,
   20 replan rows), one transaction each; targets <= 1 ms per task for store + scheduling.
2. local executor: 1,000 trivial tasks through the process pool (2 workers), wall s and ms per
   task (target <= 10 s for the 1,000).
3. Dask against the local pool on 2 workers for 1-second tasks (target: Dask within 1.5x).
4. report: a synthetic mission store of 100,000 CDP rows, `searchopt report` in a fresh process:
   wall s and peak RSS (targets <= 30 s and 1 GiB).
Medians over repeats; the machine is recorded. On a shared machine the numbers are inflated.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from searchopt.experiments import load_spec, run  # noqa: E402
from searchopt.experiments.spec import Task  # noqa: E402
from searchopt.experiments.store import open_store  # noqa: E402
from searchopt.experiments.tasks import trivial_task  # noqa: E402

SPEC = ROOT / "experiments" / "specs" / "smoke-mission.toml"


def mission_rows(rng: np.random.Generator, n_cdp: int = 241) -> dict[str, list[dict]]:
    t = np.arange(n_cdp) * 15.0
    c = np.sort(rng.random(n_cdp))
    c[0] = 0.0
    return {
        "mission": [
            {
                "scenario": "paper",
                "planner": "coupled",
                "agents": 4,
                "seed": 0,
                "detected": True,
                "t_detect_s": 900.0,
                "reward": float(c[-1]),
                "cdp_no_detection": float(c[-1]),
                "mission_s": float(t[-1]),
                "replans": 20,
                "replan_ms_median": 30.0,
                "graph_vertices": 100,
            }
        ],
        "cdp": [
            {"k": k, "t_s": float(t[k]), "cdp": float(c[k]), "cdp_no_detection": float(c[k])}
            for k in range(n_cdp)
        ],
        "replans": [{"i": i, "ms": 30.0} for i in range(20)],
    }


def bench_store(n: int, tmp: Path, repeats: int = 5) -> dict:
    """ms per Store.record: a trivial task (1 row) and a mission-sized one (262 rows); wall and
    CPU time (SQLite runs in this process, so CPU time is what a loaded machine does not
    inflate), medians over ``repeats`` blocks of ``n`` tasks."""
    out = {}
    trivial = {"trivial": [{"value": 1}]}
    for name, rows in (("trivial", trivial), ("mission", mission_rows(np.random.default_rng(0)))):
        st = open_store(tmp / f"store-{name}.sqlite", {"spec_hash": "bench"})
        walls, cpus = [], []
        for k in range(repeats):
            t0, c0 = time.perf_counter(), time.process_time()
            for i in range(k * n, (k + 1) * n):
                st.record(f"t{i}", "bench", {"seed": i}, "done", rows, started=0.0, ended=1.0)
            walls.append(1e3 * (time.perf_counter() - t0) / n)
            cpus.append(1e3 * (time.process_time() - c0) / n)
        st.close()
        out[name] = {
            "tasks": n * repeats,
            "ms_per_task": float(np.median(walls)),
            "cpu_ms_per_task": float(np.median(cpus)),
            "rows": sum(map(len, rows.values())),
        }
    return out


def _spec_with(tasks: list[dict], limit: float = 600.0):  # type: ignore[no-untyped-def]
    spec = load_spec(SPEC)
    model = spec.model.model_copy(update={"task_time_limit_s": limit})
    return replace(
        spec, model=model, tasks=tuple(Task(f"t{i}", {"i": i}, p) for i, p in enumerate(tasks))
    )


def bench_local(n: int, tmp: Path, repeats: int) -> dict:
    walls = []
    for r in range(repeats):
        spec = _spec_with([{"value": i} for i in range(n)])
        t0 = time.perf_counter()
        s = run(spec, tmp / f"local{r}.sqlite", workers=2, progress=False, fn=trivial_task)
        walls.append(time.perf_counter() - t0)
        assert s.done == n
    w = statistics.median(walls)
    return {"tasks": n, "workers": 2, "wall_s": w, "walls": walls, "ms_per_task": 1e3 * w / n}


def bench_dask(n: int, tmp: Path) -> dict:
    spec = _spec_with([{"sleep": 1.0, "value": i} for i in range(n)])
    out = {}
    for ex in ("local", "dask"):
        t0 = time.perf_counter()
        s = run(spec, tmp / f"{ex}.sqlite", executor=ex, workers=2, progress=False, fn=trivial_task)
        out[f"{ex}_wall_s"] = time.perf_counter() - t0
        assert s.done == n
    out["tasks"], out["task_s"] = n, 1.0
    out["ideal_s"] = n / 2
    out["dask_over_local"] = out["dask_wall_s"] / out["local_wall_s"]
    return out


def synthetic_store(path: Path, n_rows: int) -> None:
    """A mission store with n_rows CDP rows: 3 planners x 4 M x seeds, 241 periods each."""
    rng = np.random.default_rng(1)
    st = open_store(
        path,
        {
            "spec_hash": "bench",
            "spec_name": "bench",
            "kind": "mission",
            "spec_text": "kind = 'mission'",
        },
    )
    n_tasks = n_rows // 241 + 1
    for i in range(n_tasks):
        rows = mission_rows(rng)
        planner = ("static-lattice", "decoupled", "coupled")[i % 3]
        m = 1 + (i // 3) % 4
        det = rng.random() < 0.7
        rows["mission"][0].update(
            planner=planner,
            agents=m,
            seed=i,
            detected=bool(det),
            t_detect_s=float(rng.integers(1, 240) * 15.0) if det else None,
        )
        f = {
            "scenario": "paper",
            "scenario_file": "paper.toml",
            "planner": planner,
            "agents": m,
            "seed": i,
        }
        st.record(f"t{i}", "bench", f, "done", rows, started=0.0, ended=1.0)
    st.close()


def bench_report(n_rows: int, tmp: Path) -> dict:
    store = tmp / "big.sqlite"
    synthetic_store(store, n_rows)
    code = (
        "import resource, sys, time; t = time.perf_counter(); from searchopt.cli import main; "
        f"c = main(['report', {str(store)!r}, '--out', {str(tmp / 'rep')!r}]); "
        "print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss); "
        "sys.exit(c)"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    wall, rss_kb = out.stdout.strip().splitlines()[-1].split()
    return {"cdp_rows": n_rows, "wall_s": float(wall), "peak_rss_mib": int(rss_kb) / 1024}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes (a smoke run)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "experiments.json"))
    a = ap.parse_args()
    q = a.quick
    res: dict = {
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "load_avg_at_start": os.getloadavg(),
            "note": "shared 2-core machine, other jobs running (see load_avg): wall times inflated",
        }
    }
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        res["store"] = bench_store(200 if q else 1000, tmp)
        print("store", res["store"], flush=True)
        res["local_executor"] = bench_local(100 if q else 1000, tmp, 1 if q else 3)
        print("local", res["local_executor"], flush=True)
        res["dask_vs_local"] = bench_dask(4 if q else 10, tmp)
        print("dask", res["dask_vs_local"], flush=True)
        res["report"] = bench_report(10_000 if q else 100_000, tmp)
        print("report", res["report"], flush=True)
    res["machine"]["load_avg_at_end"] = os.getloadavg()
    res["self_peak_rss_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    Path(a.out).write_text(json.dumps(res, indent=1) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
