"""Interrupt latency and time-limit overshoot of `searchopt solve` (issue 7, part 3).

    python benchmarks/bench_faults.py [--repeats 3] [--out benchmarks/results/faults.json]

1. Stop latency: `solve --solver S --json` on paper-4a-h3-slew-rate (open: no backend closes it
   within a minute) gets SIGINT 1 s after the backend solve started (SEARCHOPT_READY_FILE); the
   time from the signal to the process's exit, median over repeats. Target: 2 s.
2. Time limit: `solve --time-limit 2` on paper-4a-h3-rate, wall time of `main()` after the
   imports (measured inside the process), median over repeats. Target: 2 s + 1 s.
The machine and its load average are recorded: on a shared machine both figures are inflated.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
INST = ROOT / "models" / "instances"
SOLVERS = ("milp", "cpsat")
TIMED = (
    "import time, sys; import searchopt.cli, searchopt.models.milp, searchopt.models.cpsat; "
    "t = time.perf_counter(); code = searchopt.cli.main(sys.argv[1:]); "
    "print(time.perf_counter() - t, file=sys.stderr); sys.exit(code)"
)


def _env(**extra: str) -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT), **extra}


def stop_latency(solver: str, sig: int = signal.SIGINT) -> float:
    with tempfile.TemporaryDirectory() as d:
        ready = Path(d) / "ready"
        p = subprocess.Popen(
            [sys.executable, "-m", "searchopt", "solve", str(INST / "paper-4a-h3-slew-rate.json"),
             "--solver", solver, "--time-limit", "120", "--json"],
            cwd=ROOT, env=_env(SEARCHOPT_READY_FILE=str(ready)),
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )  # fmt: skip
        while not ready.exists():
            if p.poll() is not None:
                raise RuntimeError(p.communicate())
            time.sleep(0.02)
        time.sleep(1.0)
        t0 = time.monotonic()
        p.send_signal(sig)
        out, _ = p.communicate(timeout=120)
        took = time.monotonic() - t0
        if p.returncode != 130 or json.loads(out)["status"] != "interrupted":
            raise RuntimeError(f"{solver}: exit {p.returncode}")
        return took


def time_limit_wall(solver: str, limit: float = 2.0) -> float:
    r = subprocess.run(
        [sys.executable, "-c", TIMED, "solve", str(INST / "paper-4a-h3-rate.json"), "--solver",
         solver, "--time-limit", str(limit), "--json"],
        cwd=ROOT, env=_env(), capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    if r.returncode != 0:
        raise RuntimeError(r.stderr)
    return float(r.stderr.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "faults.json"))
    a = ap.parse_args()
    res: dict = {
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "cpus": os.cpu_count(),
            "load_average_before": os.getloadavg(),
        },
        "stop_latency_s": {},
        "time_limit_2s_wall_after_imports_s": {},
    }
    for s in SOLVERS:
        lat = [stop_latency(s) for _ in range(a.repeats)]
        wall = [time_limit_wall(s) for _ in range(a.repeats)]
        res["stop_latency_s"][s] = {"median": statistics.median(lat), "runs": lat}
        res["time_limit_2s_wall_after_imports_s"][s] = {
            "median": statistics.median(wall),
            "runs": wall,
        }
        print(s, f"stop {statistics.median(lat):.2f} s", f"limit-2 {statistics.median(wall):.2f} s")
    res["machine"]["load_average_after"] = os.getloadavg()
    Path(a.out).write_text(json.dumps(res, indent=1) + "\n")
    print("wrote", a.out)


if __name__ == "__main__":
    main()
