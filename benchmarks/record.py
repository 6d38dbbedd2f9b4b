"""The machine record and the JSON output of the exact benchmarks (bench_exact.py,
bench_cpsat_split.py, bench_growth_exact.py), with the keys of their committed results:
``machine`` = platform, python, cpu_count and the load average at start and end."""

from __future__ import annotations

import json
import os
import platform
from pathlib import Path
from typing import Any


def machine() -> dict[str, Any]:
    """The machine and its load average now (the start of a run)."""
    return {
        "platform": platform.platform(),
        "python": platform.python_version(),
        "cpu_count": os.cpu_count(),
        "load_avg_start": os.getloadavg(),
    }


def write(res: dict[str, Any], out: Path) -> None:
    """Record the load average at the end in ``res["machine"]``, then write ``res`` to ``out``."""
    res["machine"]["load_avg_end"] = os.getloadavg()
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=1), encoding="utf-8")
