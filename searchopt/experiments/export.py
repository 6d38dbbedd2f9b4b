"""Read a store into pandas (:func:`load`) and write it as Parquet or CSV (:func:`export`)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pandas as pd

from ..config import InputError
from .store import read_store


def load(store: str | Path) -> dict[str, pd.DataFrame]:
    """Every table of the store as a DataFrame, keyed by table name.

    ``tasks`` has one row per task (``id``, ``status`` done/failed, ``error``, times,
    provenance) with its factors spread into columns; ``meta`` is the key/value provenance;
    every result table has a ``task_id`` column that joins ``tasks.id``.
    """
    st = read_store(store)
    try:
        out = {t: pd.read_sql_query(f'SELECT * FROM "{t}"', st.con) for t in st.tables()}
        out["meta"] = pd.read_sql_query("SELECT key, value FROM meta", st.con)
    finally:
        st.close()
    tasks = out["tasks"]
    if len(tasks):
        factors = pd.DataFrame([json.loads(f) for f in tasks["factors"]], index=tasks.index)
        factors = factors[[c for c in factors.columns if c not in tasks.columns]]
        out["tasks"] = pd.concat([tasks.drop(columns="factors"), factors], axis=1)
    else:
        out["tasks"] = tasks.drop(columns="factors")
    return out


def export(store: str | Path, fmt: str, out_dir: str | Path) -> list[Path]:
    """Write one file per table into ``out_dir``; each file is written whole or not at all."""
    if fmt not in ("parquet", "csv"):
        raise InputError(store, "--format", f"must be parquet or csv, not {fmt!r}")
    tables = load(store)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(out, "--out", "exists and is not a directory")
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, df in tables.items():
        dest = out / f"{name}.{fmt}"
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=f".{fmt}", dir=out)
        os.close(fd)
        try:
            if fmt == "parquet":
                df.to_parquet(tmp, index=False)
            else:
                df.to_csv(tmp, index=False)
            os.chmod(tmp, 0o644)
            os.replace(tmp, dest)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        written.append(dest)
    return written
