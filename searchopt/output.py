"""An output directory written as a set: whole or untouched (issue 7, part 4).

``simulate --out DIR`` uses :class:`OutputSet`:

* :meth:`OutputSet.prepare`, before the run: DIR must be absent, empty or an earlier output set
  (files of other kinds are never replaced); the nearest existing ancestor must take a new file
  (tested by creating an anonymous one); DIR is locked against a second run (an abstract Unix
  socket named after DIR's real path, released by the kernel when the process dies, so no lock
  file exists to go stale); staging directories left by a killed run are removed.
* :meth:`OutputSet.commit`, after the run: every file is rendered into an anonymous file
  (``O_TMPFILE``: it has no name, so a kill leaves nothing behind) in DIR's parent, then linked
  into a fresh staging directory beside DIR, which replaces DIR by one ``rename`` (or an atomic
  ``RENAME_EXCHANGE`` with an earlier set, which is then removed). Files and directory get the
  modes the umask gives (0666 / 0777 masked). A stop requested by a signal
  (:func:`searchopt.interrupt.check`) before that rename leaves DIR untouched, even when the
  signal's KeyboardInterrupt was lost in a callback while the files were rendered.

Where ``O_TMPFILE`` or ``renameat2`` is missing the same steps run with a named staging
directory, which a kill can leave behind until the next run into DIR removes it.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import hashlib
import os
import secrets
import shutil
import socket
import tempfile
from collections.abc import Callable
from pathlib import Path

from . import interrupt
from .config import InputError

STAGE = ".searchopt-"  # staging directories: .NAME.searchopt-XXXX beside DIR
_RENAME_EXCHANGE = 2


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths (Linux renameat2); False where unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd = -100
    rc = fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), _RENAME_EXCHANGE)
    if rc != 0:
        e = ctypes.get_errno()
        if e in (errno.ENOSYS, errno.EINVAL):
            return False
        raise OSError(e, os.strerror(e))
    return True


def lock_name(dest: str | Path) -> str:
    """The abstract socket name that locks ``dest`` (listed as @NAME in /proc/net/unix)."""
    key = hashlib.sha256(os.fsencode(os.path.realpath(dest))).hexdigest()[:32]
    return f"searchopt-out-{key}"


class OutputSet:
    """The files ``names`` written into ``dest`` as one set."""

    def __init__(self, dest: str | Path, names: tuple[str, ...], flag: str = "--out") -> None:
        self.dest = Path(dest)
        self.names = names
        self.flag = flag
        self._lock: socket.socket | None = None

    def _err(self, reason: str) -> InputError:
        return InputError(self.dest, self.flag, reason)

    def _ancestor(self) -> Path:
        p = self.dest.absolute().parent
        while not p.exists():
            p = p.parent
        return p

    def prepare(self) -> None:
        """All checks before the run (see the module docstring); raise InputError."""
        d = self.dest
        if d.exists() and not d.is_dir():
            raise self._err("exists and is not a directory")
        if d.is_dir():
            other = sorted(p.name for p in d.iterdir() if p.name not in self.names)
            if other:
                raise self._err(
                    f"holds files that are not a searchopt output set ({', '.join(other[:3])}); "
                    "name a new or empty directory"
                )
        anc = self._ancestor()
        if not anc.is_dir():
            raise self._err(f"{anc} is not a directory")
        try:
            with tempfile.TemporaryFile(dir=anc):
                pass
        except OSError as e:
            raise self._err(f"cannot write in {anc}: {e.strerror or e}") from None
        self._take_lock()
        self._sweep()

    def _take_lock(self) -> None:
        if not hasattr(socket, "AF_UNIX"):
            return
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            s.bind(b"\0" + lock_name(self.dest).encode())
        except OSError as e:
            s.close()
            if e.errno == errno.EADDRINUSE:
                raise self._err("in use by another searchopt run (wait for it to finish)") from None
            return  # no abstract sockets here: no lock
        self._lock = s

    def _sweep(self) -> None:
        """Remove staging directories of killed runs (we hold the lock: they are stale)."""
        parent = self.dest.absolute().parent
        if not parent.is_dir():
            return
        for p in parent.glob(f".{self.dest.name}{STAGE}*"):
            shutil.rmtree(p, ignore_errors=True)

    def release(self) -> None:
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def commit(self, writers: dict[str, Callable[[str], None]]) -> None:
        """Render every file, then put the set in place at once (module docstring)."""
        parent = self.dest.absolute().parent
        try:
            parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise self._err(f"cannot create {parent}: {e.strerror or e}") from None
        mode = 0o666 & ~_umask()
        fds: dict[str, int] = {}
        stage: Path | None = None
        try:
            for name, write in writers.items():
                fd = _anonymous(parent, mode)
                if fd is None:
                    break
                fds[name] = fd
                write(f"/proc/self/fd/{fd}")
            stage = Path(tempfile.mkdtemp(prefix=f".{self.dest.name}{STAGE}", dir=parent))
            os.chmod(stage, 0o777 & ~_umask())
            for name, write in writers.items():
                target = stage / name
                if name in fds:
                    _link(fds[name], target)
                else:
                    write(str(target))
                os.chmod(target, mode)
            interrupt.check()  # the last moment to write nothing (a lost KeyboardInterrupt)
            if self.dest.is_dir() and _exchange(stage, self.dest):
                shutil.rmtree(stage, ignore_errors=True)  # the earlier set, now at stage
            else:
                if self.dest.is_dir():
                    shutil.rmtree(self.dest)  # only an earlier output set (prepare checked)
                os.rename(stage, self.dest)
            stage = None
        except OSError as e:
            raise self._err(f"cannot write: {e.strerror or e}") from None
        finally:
            for fd in fds.values():
                os.close(fd)
            if stage is not None:
                shutil.rmtree(stage, ignore_errors=True)
            self.release()


def _link(fd: int, target: Path) -> None:
    """Give the anonymous file ``fd`` the name ``target`` (linkat with AT_SYMLINK_FOLLOW).

    A directory fd is passed only so that os.link calls linkat (which follows the /proc magic
    link) rather than link(); the source path is absolute, so the fd itself is not used.
    """
    dfd = os.open(target.parent, os.O_RDONLY)
    try:
        os.link(f"/proc/self/fd/{fd}", target, src_dir_fd=dfd, follow_symlinks=True)
    finally:
        os.close(dfd)


def _anonymous(parent: Path, mode: int) -> int | None:
    """A writable file with no name in ``parent`` (O_TMPFILE), or None where unsupported."""
    flag = getattr(os, "O_TMPFILE", 0)
    if not flag or not os.path.isdir("/proc/self/fd"):
        return None
    with contextlib.suppress(OSError):
        return os.open(parent, flag | os.O_RDWR, mode)
    return None


def write_file(path: str | Path, write: Callable[[str], None]) -> None:
    """``write(p)`` for one file, put in place at once with the umask's mode.

    The content goes to an anonymous file (a kill leaves nothing), which is then linked under a
    hidden name beside ``path`` and renamed over it; without O_TMPFILE a named temporary file
    is used instead. Raises OSError.
    """
    p = Path(path)
    parent = p.absolute().parent
    mode = 0o666 & ~_umask()
    fd = _anonymous(parent, mode)
    tmp = parent / f".{p.name}{STAGE}{secrets.token_hex(6)}"
    try:
        if fd is not None:
            write(f"/proc/self/fd/{fd}")
            _link(fd, tmp)
        else:
            write(str(tmp))
        os.chmod(tmp, mode)
        os.replace(tmp, p)
    finally:
        if fd is not None:
            os.close(fd)
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
