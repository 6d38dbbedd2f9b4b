"""The result store: one SQLite file (stdlib ``sqlite3``, WAL), written by the sweep's parent.

Tables: ``meta`` (key, value: the spec, its hash, every invocation's provenance), ``tasks`` (one
row per task: id, spec hash, factors, status done/failed, error, start/end, host, package
version, git commit) and one result table per kind of row a task returns (``mission``, ``cdp``,
``replans``, ``trajectories``, ``instances``, ``solver_runs``, ``progress``), each row keyed by
``task_id``. A task's rows and its ``tasks`` row are committed in one transaction, after its old
rows are deleted, so ``kill -9`` at any moment loses at most the tasks in flight and never leaves
a partial or a doubled row.
"""

from __future__ import annotations

import json
import sqlite3
import time
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from itertools import chain
from operator import itemgetter
from pathlib import Path
from typing import Any

from ..config import InputError

STORE_FORMAT = "searchopt.experiment-store/1"

_TASKS = """CREATE TABLE IF NOT EXISTS tasks (
    id TEXT PRIMARY KEY, spec_hash TEXT NOT NULL, factors TEXT NOT NULL, status TEXT NOT NULL,
    error TEXT, started REAL, ended REAL, wall_s REAL, host TEXT, version TEXT, git_commit TEXT)"""
_META = "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)"


def _cell(v: Any) -> Any:
    if v is None or isinstance(v, bool | int | float | str):
        return v
    return json.dumps(v)


_PLAIN = {type(None), bool, int, float, str}


def _columns_of(rows: list[dict[str, Any]]) -> tuple[list[str], bool]:
    """The columns of ``rows`` in first-seen order, and whether every row has all of them (the
    common case, tested in C: then the rows bind through one itemgetter)."""
    k0 = rows[0].keys()
    if all(map(k0.__eq__, map(dict.keys, rows))):
        return list(k0), True
    return list(dict.fromkeys(k for r in rows for k in r)), False


def _values(rows: list[dict[str, Any]], cols: list[str], uniform: bool) -> list[tuple[Any, ...]]:
    """The rows as tuples in column order; only non-scalar cells (lists, dicts) go through
    JSON, and the type test runs once over all cells in C (a mission task has ~1,000)."""
    if uniform and len(cols) > 1:
        vals = list(map(itemgetter(*cols), rows))
    else:
        vals = [tuple(r.get(c) for c in cols) for r in rows]
    if set(map(type, chain.from_iterable(vals))) <= _PLAIN:
        return vals
    return [tuple(map(_cell, v)) for v in vals]


class Store:
    """An open store. Use :func:`open_store` (checks and creates) or :func:`read_store`."""

    def __init__(self, path: Path, con: sqlite3.Connection) -> None:
        self.path, self.con = path, con
        self._columns: dict[str, list[str]] = {}
        self._refresh()

    def _refresh(self) -> None:
        """Re-read the schema and the recorded ids (after a rolled-back transaction that may
        have added tables)."""
        self._columns = {
            name: [r[1] for r in self.con.execute(f'PRAGMA table_info("{name}")')]
            for (name,) in self.con.execute("SELECT name FROM sqlite_master WHERE type='table'")
        }
        has_tasks = "tasks" in self._columns
        self._known = (
            {r[0] for r in self.con.execute("SELECT id FROM tasks")} if has_tasks else set()
        )

    # ---- reading ----------------------------------------------------------------------------
    def meta(self) -> dict[str, str]:
        return dict(self.con.execute("SELECT key, value FROM meta"))

    def statuses(self) -> dict[str, str]:
        return dict(self.con.execute("SELECT id, status FROM tasks"))

    def tables(self) -> list[str]:
        return [t for t in self._columns if t != "meta"]

    # ---- writing ----------------------------------------------------------------------------
    def set_meta(self, **items: str) -> None:
        with transaction(self.con):
            self.con.executemany(
                "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", list(items.items())
            )

    def _ensure(self, table: str, cols: list[str]) -> None:
        have = self._columns.get(table)
        if have is None:
            # no declared type (no affinity): a value is stored as it is, so a column whose
            # first value is NULL still keeps the numbers that come later
            body = ", ".join(f'"{c}"' for c in cols)
            self.con.execute(f'CREATE TABLE "{table}" (task_id TEXT NOT NULL, {body})')
            self.con.execute(f'CREATE INDEX "{table}_task" ON "{table}" (task_id)')
            self._columns[table] = ["task_id", *cols]
        else:
            for c in cols:
                if c not in have:
                    self.con.execute(f'ALTER TABLE "{table}" ADD COLUMN "{c}"')
                    have.append(c)

    def record(
        self,
        task_id: str,
        spec_hash: str,
        factors: dict[str, Any],
        status: str,
        rows: dict[str, list[dict[str, Any]]] | None,
        *,
        error: str | None = None,
        started: float | None = None,
        ended: float | None = None,
        provenance: dict[str, str] | None = None,
    ) -> None:
        """Replace everything stored for ``task_id`` by this outcome, in one transaction."""
        prov = provenance or {}
        ended = time.time() if ended is None else ended
        bad = {"meta", "tasks"} & set(rows or {})
        if bad:
            raise ValueError(f"result table names {sorted(bad)} are reserved")
        try:
            self._write(task_id, spec_hash, factors, status, rows, error, started, ended, prov)
        except BaseException:
            self._refresh()
            raise

    def _write(
        self,
        task_id: str,
        spec_hash: str,
        factors: dict[str, Any],
        status: str,
        rows: dict[str, list[dict[str, Any]]] | None,
        error: str | None,
        started: float | None,
        ended: float,
        prov: dict[str, str],
    ) -> None:
        with transaction(self.con):
            if task_id in self._known:  # a task run again: its old rows go first
                for table in self._columns:
                    if table not in ("meta", "tasks"):
                        self.con.execute(f'DELETE FROM "{table}" WHERE task_id = ?', (task_id,))
            for table, trs in (rows or {}).items():
                if not trs:
                    continue
                cols, uniform = _columns_of(trs)
                self._ensure(table, cols)
                names = ", ".join(f'"{c}"' for c in cols)
                marks = ", ".join("?" * len(cols))
                # the id as a quoted literal, so the rows bind as they are (no per-row copy)
                lit = "'" + task_id.replace("'", "''") + "'"
                self.con.executemany(
                    f'INSERT INTO "{table}" (task_id, {names}) VALUES ({lit}, {marks})',
                    _values(trs, cols, uniform),
                )
            self.con.execute(
                "INSERT OR REPLACE INTO tasks (id, spec_hash, factors, status, error, started, "
                "ended, wall_s, host, version, git_commit) VALUES (?,?,?,?,?,?,?,?,?,?,?)",
                (
                    task_id,
                    spec_hash,
                    json.dumps(factors, sort_keys=True),
                    status,
                    error,
                    started,
                    ended,
                    None if started is None else ended - started,
                    prov.get("host"),
                    prov.get("version"),
                    prov.get("git_commit"),
                ),
            )
        self._known.add(task_id)

    def close(self) -> None:
        self.con.close()


def _connect(path: Path, readonly: bool) -> sqlite3.Connection:
    uri = f"file:{path}?mode=ro" if readonly else f"file:{path}"
    # autocommit mode: transactions are opened and closed explicitly by :func:`transaction`
    return sqlite3.connect(uri, uri=True, timeout=30.0, isolation_level=None)


@contextmanager
def transaction(con: sqlite3.Connection) -> Iterator[None]:
    """BEGIN IMMEDIATE ... COMMIT, or ROLLBACK on any exception (DDL included)."""
    con.execute("BEGIN IMMEDIATE")
    try:
        yield
    except BaseException:
        con.execute("ROLLBACK")
        raise
    con.execute("COMMIT")


def check_store(path: str | Path, spec_hash: str | None = None) -> dict[str, str] | None:
    """The meta of the store at ``path`` read-only (None if no file); InputError if foreign."""
    p = Path(path)
    if not p.exists():
        return None
    if p.is_dir():
        raise InputError(p, "(file)", "is a directory")
    try:
        con = _connect(p, readonly=True)
        try:
            names = {r[0] for r in con.execute("SELECT name FROM sqlite_master")}
            if not names:
                if p.stat().st_size == 0:
                    return None
                raise InputError(p, "(store)", "an empty SQLite database, not a searchopt store")
            if "meta" not in names or "tasks" not in names:
                raise InputError(p, "(store)", "not a searchopt experiment store")
            meta = dict(con.execute("SELECT key, value FROM meta"))
        finally:
            con.close()
    except sqlite3.DatabaseError as e:
        raise InputError(p, "(store)", f"not a readable SQLite database ({e})") from None
    if meta.get("format") != STORE_FORMAT:
        raise InputError(p, "format", f"unsupported store format {meta.get('format')!r}")
    if spec_hash is not None and meta.get("spec_hash") != spec_hash:
        raise InputError(
            p,
            "spec_hash",
            f"written by another spec ({meta.get('spec_name')!r}, hash {meta.get('spec_hash')}; "
            f"this spec's hash is {spec_hash}): use another --store",
        )
    return meta


def open_store(path: str | Path, meta: dict[str, str]) -> Store:
    """Open (creating if needed) a store for writing; ``meta`` is set when it is created."""
    p = Path(path)
    if p.parent and not p.parent.exists():
        p.parent.mkdir(parents=True, exist_ok=True)
    con = _connect(p, readonly=False)
    con.execute("PRAGMA journal_mode=WAL")
    con.execute("PRAGMA synchronous=NORMAL")  # WAL + NORMAL: durable at checkpoint, never torn
    with transaction(con):
        con.execute(_META)
        con.execute(_TASKS)
        if con.execute("SELECT COUNT(*) FROM meta").fetchone()[0] == 0:
            con.executemany(
                "INSERT INTO meta (key, value) VALUES (?, ?)",
                [("format", STORE_FORMAT), *meta.items()],
            )
    return Store(p, con)


def read_store(path: str | Path) -> Store:
    """Open an existing store read-only (InputError if it is missing or not a store)."""
    p = Path(path)
    if check_store(p) is None:
        raise InputError(p, "(file)", "no such store")
    return Store(p, _connect(p, readonly=True))


def done_ids(statuses: dict[str, str], ids: Iterable[str]) -> set[str]:
    return {i for i in ids if statuses.get(i) == "done"}
