"""Executors: a local process pool (the default) and dask.distributed; the parent writes the store.

Both call the same top-level function on the same plain payloads and hand every outcome to the
same :meth:`Store.record`, so a spec gives the same rows on either. A task that raises is stored
as failed with its error and the sweep goes on. The local pool enforces the per-task time limit
by killing the worker (and starting a new one); Dask cannot stop a running task, so there a task
that ran over its limit is stored as failed when it returns.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import socket
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any

from .. import interrupt
from ..config import InputError
from .spec import Task
from .store import Store

TaskFn = Callable[[dict[str, Any]], dict[str, list[dict[str, Any]]]]
# (status, rows or error text, started, ended, host)
Outcome = tuple[str, Any, float, float, str]


@dataclass
class Summary:
    total: int
    skipped: int
    done: int = 0
    failed: list[tuple[str, str]] = field(default_factory=list)
    wall_s: float = 0.0


def call(fn: TaskFn, payload: dict[str, Any]) -> Outcome:
    """Run one task, catching everything it raises: the outcome as plain data."""
    t0 = time.time()
    try:
        rows = fn(payload)
        return "done", rows, t0, time.time(), socket.gethostname()
    except Exception as e:
        tb = traceback.extract_tb(e.__traceback__)
        where = f" at {tb[-1].filename.rsplit('/', 1)[-1]}:{tb[-1].lineno}" if tb else ""
        msg = " ".join(f"{type(e).__name__}: {e}".split())
        return "failed", msg + where, t0, time.time(), socket.gethostname()


class Recorder:
    """Stores each outcome (one transaction) and keeps the summary and the progress bar."""

    def __init__(
        self,
        store: Store,
        spec_hash: str,
        prov: dict[str, str],
        summary: Summary,
        time_limit: float,
        bar: Any,
    ) -> None:
        self.store, self.spec_hash, self.prov = store, spec_hash, prov
        self.summary, self.time_limit, self.bar = summary, time_limit, bar

    def __call__(self, task: Task, out: Outcome) -> None:
        status, value, t0, t1, host = out
        if status == "done" and t1 - t0 > self.time_limit:
            status, value = "failed", f"time limit exceeded ({t1 - t0:.1f} s > {self.time_limit} s)"
        rows = value if status == "done" else None
        err = None if status == "done" else str(value)
        prov = {**self.prov, "host": host}
        self.store.record(
            task.id, self.spec_hash, task.factors, status, rows,
            error=err, started=t0, ended=t1, provenance=prov,
        )  # fmt: skip
        if status == "done":
            self.summary.done += 1
        else:
            self.summary.failed.append((task.id, err or ""))
        if self.bar is not None:
            self.bar.update(1)
            if self.summary.failed:
                self.bar.set_postfix(failed=len(self.summary.failed), refresh=False)


# ---- local process pool ------------------------------------------------------------------------
def _die_with_parent() -> None:
    """Linux: the worker gets SIGKILL when the sweep's process dies (no orphans after kill -9)."""
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _worker(conn: Connection, fn: TaskFn) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C
    _die_with_parent()
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        try:
            conn.send(call(fn, msg))
        except (BrokenPipeError, OSError):
            return


class _Slot:
    def __init__(self, ctx: Any, fn: TaskFn) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, fn), daemon=True)
        self.proc.start()
        child.close()
        self.task: Task | None = None
        self.t0 = 0.0

    def stop(self, kill: bool = False) -> None:
        if kill:
            self.proc.kill()
        else:
            try:
                self.conn.send(None)
            except OSError:
                self.proc.kill()
        self.proc.join(5)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()


def run_local(
    tasks: Sequence[Task], fn: TaskFn, record: Recorder, workers: int, time_limit: float
) -> None:
    methods = mp.get_all_start_methods()
    ctx = mp.get_context("fork" if "fork" in methods else "spawn")
    slots = [_Slot(ctx, fn) for _ in range(max(1, min(workers, len(tasks))))]
    queue = list(reversed(tasks))
    try:
        while True:
            for s in slots:
                if s.task is None and queue:
                    s.task, s.t0 = queue.pop(), time.time()
                    s.conn.send(s.task.payload)
            busy = [s for s in slots if s.task is not None]
            if not busy:
                return
            deadline = min(s.t0 for s in busy) + time_limit
            ready = wait([s.conn for s in busy], timeout=max(0.0, deadline - time.time()))
            for i, s in enumerate(slots):
                if s.task is None:
                    continue
                task = s.task
                if s.conn in ready:
                    try:
                        out: Outcome = s.conn.recv()
                    except (EOFError, OSError):
                        code = s.proc.exitcode if not s.proc.is_alive() else None
                        err = f"worker process died (exit code {code})"
                        out = ("failed", err, s.t0, time.time(), socket.gethostname())
                        s.stop(kill=True)
                        slots[i] = _Slot(ctx, fn)
                    else:
                        s.task = None
                    record(task, out)
                elif time.time() - s.t0 >= time_limit:
                    s.stop(kill=True)
                    slots[i] = _Slot(ctx, fn)
                    err = f"time limit exceeded (killed after {time_limit:g} s)"
                    record(task, ("failed", err, s.t0, time.time(), socket.gethostname()))
            # a KeyboardInterrupt that Python swallowed (raised inside a weakref callback or a
            # __del__) leaves the handler's flag set: stop here rather than run the sweep on
            interrupt.check()
    finally:
        for s in slots:
            s.stop(kill=s.task is not None)


# ---- dask.distributed --------------------------------------------------------------------------
def dask_client(scheduler: str | None, workers: int) -> Any:
    """A Client on a new LocalCluster, or on the cluster at ``scheduler`` (InputError if silent)."""
    import logging

    from distributed import Client, LocalCluster

    logging.getLogger("distributed").setLevel(logging.ERROR)
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            # without a dashboard the scheduler still serves its HTTP routes, on 8787 by
            # default; another cluster there (a parallel test, a second sweep) made it warn on
            # stderr. A free port of the loopback interface instead: no clash, nothing exposed
            scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
            silence_logs=logging.ERROR,
        )
        return Client(cluster)
    try:
        return Client(scheduler, timeout="5s")
    except (OSError, TimeoutError, ValueError) as e:
        reason = " ".join(str(e).split()) or type(e).__name__
        raise InputError(
            scheduler, "--scheduler", f"no Dask scheduler answers ({reason})"
        ) from None


def run_dask(
    tasks: Sequence[Task], fn: TaskFn, record: Recorder, client: Any, time_limit: float
) -> None:
    from distributed import as_completed

    by_key = {}
    futures = []
    for t in tasks:
        f = client.submit(call, fn, t.payload, pure=False, key=f"searchopt-task-{t.id}")
        by_key[f.key] = t
        futures.append(f)
    for f in as_completed(futures):
        try:
            out: Outcome = f.result()
        except Exception as e:  # the worker died or the result could not travel back
            msg = " ".join(f"{type(e).__name__}: {e}".split())
            out = ("failed", msg, time.time(), time.time(), "?")
        record(by_key[f.key], out)
        f.release()
        interrupt.check()  # a swallowed KeyboardInterrupt still stops the sweep (run_local)


def default_workers() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
