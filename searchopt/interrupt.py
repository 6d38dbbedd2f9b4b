"""SIGINT and SIGTERM: stop promptly, keep the incumbent, write nothing partial (issue 7).

The CLI installs :func:`handlers` for a whole command. Outside a solve a signal raises
:class:`KeyboardInterrupt` at once (the command ends with exit 130 and writes nothing). Inside
:func:`solving` (the solve loop of the exact models) a signal only *requests* a stop: it sets a
flag and calls the cancel hook of the running backend (HiGHS ``cancelSolve``, CP-SAT
``stop_search``), so the loop returns its incumbent and proven bound with status
``interrupted``. Whoever asked for that result (``solve``, through :func:`collecting`) reports
it; anyone else (a simulated mission) gets :class:`KeyboardInterrupt` when the solve returns, via
:func:`check`. A signal during the model build (before any incumbent exists) ends the command
at once. With ``SEARCHOPT_READY_FILE=PATH`` in the environment, PATH is touched each time a
backend solve starts, so that a wrapper (or a test) knows when a signal yields an incumbent.
"""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

SIGNALS = (signal.SIGINT, signal.SIGTERM)
READY_ENV = "SEARCHOPT_READY_FILE"  # touched when a backend solve starts (tests, wrappers)
POLL_S = 0.05  # how often a waiting main thread lets Python run the signal handler


class _State:
    def __init__(self) -> None:
        self.pending = threading.Event()
        self.cancels: list[Callable[[], None]] = []
        self.soft = 0
        self.collect = 0
        self.signum: int | None = None


_S = _State()


def requested() -> bool:
    """True once a signal has asked the running command to stop."""
    return _S.pending.is_set()


def _on_signal(signum: int, frame: Any) -> None:
    _S.signum = signum
    _S.pending.set()
    if _S.soft == 0:
        raise KeyboardInterrupt
    for cancel in list(_S.cancels):
        try:
            cancel()
        except Exception:  # noqa: BLE001, S110 - a backend that already finished cannot be told
            pass


@contextmanager
def handlers() -> Iterator[None]:
    """SIGINT/SIGTERM handled as described above for the duration (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = {s: signal.getsignal(s) for s in SIGNALS}
    _S.pending.clear()
    _S.signum = None
    for s in SIGNALS:
        signal.signal(s, _on_signal)
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


@contextmanager
def solving(cancel: Callable[[], None] | None = None) -> Iterator[None]:
    """A region where a signal requests a stop (and calls ``cancel``) instead of raising."""
    _S.soft += 1
    if cancel is not None:
        _S.cancels.append(cancel)
    try:
        if cancel is not None and requested():
            cancel()
        yield
    finally:
        _S.soft -= 1
        if cancel is not None:
            _S.cancels.remove(cancel)


@contextmanager
def collecting() -> Iterator[None]:
    """The caller takes an interrupted solve's result (status ``interrupted``) itself."""
    _S.collect += 1
    try:
        yield
    finally:
        _S.collect -= 1


def check() -> None:
    """Raise KeyboardInterrupt if a stop was requested and nobody is collecting the result."""
    if requested() and _S.collect == 0 and _S.soft == 0:
        raise KeyboardInterrupt


def run_waiting(fn: Callable[[], Any], cancel: Callable[[], None]) -> Any:
    """``fn()`` in a worker thread while the main thread waits, so that a signal is handled
    (and ``cancel`` called) while a C++ solver that releases the GIL is running."""
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            box["value"] = fn()
        except BaseException as e:  # noqa: BLE001 - re-raised in the caller's thread
            box["error"] = e

    t = threading.Thread(target=work, name="searchopt-solve", daemon=True)
    ready = os.environ.get(READY_ENV)
    if ready:  # from now on a signal returns the incumbent instead of ending the command
        Path(ready).touch()
    with solving(cancel):
        t.start()
        while t.is_alive():
            t.join(POLL_S)
    if "error" in box:
        raise box["error"]
    return box["value"]
