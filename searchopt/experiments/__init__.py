"""The experiments layer: spec files -> tasks -> a resumable SQLite store -> exports, reports.

``searchopt experiment SPEC.toml`` runs a spec (a local process pool or Dask), ``searchopt
export`` writes the store as Parquet/CSV, ``searchopt report`` writes report.md and a
self-contained report.html. From Python: :func:`load_spec`, :func:`run`, :func:`load`.
"""

from .export import export, load
from .runner import run
from .spec import Spec, Task, apply_overrides, load_spec

__all__ = ["Spec", "Task", "apply_overrides", "export", "load", "load_spec", "run"]
