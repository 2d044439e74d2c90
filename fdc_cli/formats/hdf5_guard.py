"""Reading HDF5 files that may be damaged, with a time limit.

The HDF5 library can loop forever on some corrupted object headers and attribute heaps
(seen: `attrs.get` on a file with a few changed bytes), inside C code where neither Ctrl-C
nor SIGTERM reaches Python. A file of unknown origin is therefore read first in a forked
child process: when the child does not finish in time, or dies, the file is reported as
damaged and the caller never touches it; when it finishes, the same read in the caller
finishes too (HDF5 reads are deterministic).

Used by the commands that read files the user hands them (`fdc results`, `fdc plot`,
summaries, linear models); library reads are unguarded unless asked (forking a process
whose other threads hold h5py's lock would stall the child).
"""

from __future__ import annotations

import faulthandler
import os
import signal
import time
from collections.abc import Callable

#: how long the read of a small file may take in the child [s]
PROBE_SECONDS = 5.0
#: the slowest reading speed allowed for a large file [bytes/s] (a slow network disk)
SLOWEST_READ = 25e6


def probe_seconds(size: int) -> float:
    """The time limit for reading a file of `size` bytes [s]."""
    return PROBE_SECONDS + size / SLOWEST_READ


def probe(read: Callable[[], object], seconds: float = PROBE_SECONDS) -> str | None:
    """Run `read()` in a forked child; None when it returned or raised (the caller's own
    read then reports any error), else why the file cannot be read: it did not finish
    within `seconds`, or the child was killed by a signal (a crash in the HDF5 library)."""
    if not hasattr(os, "fork"):  # pragma: no cover - not POSIX: read unguarded
        return None
    pid = os.fork()
    if pid == 0:  # the child: never returns into the caller's code
        try:
            signal.signal(signal.SIGINT, signal.SIG_DFL)
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            faulthandler.disable()  # a crash here is reported by the parent, not dumped
            read()
        except BaseException:  # errors are the caller's to report
            pass
        os._exit(0)
    try:
        return _wait(pid, seconds)
    finally:
        _end(pid)


def _wait(pid: int, seconds: float) -> str | None:
    deadline = time.monotonic() + seconds
    pause = 0.0005
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            if os.WIFSIGNALED(status):
                name = signal.Signals(os.WTERMSIG(status)).name
                return f"the HDF5 library crashed reading it ({name})"
            return None
        if time.monotonic() > deadline:
            return f"reading it did not finish within {seconds:g} s (a damaged file structure)"
        time.sleep(pause)
        pause = min(2 * pause, 0.02)


def _end(pid: int) -> None:
    """Kill and reap the child if it is still there (a time-out, Ctrl-C, SIGTERM)."""
    try:
        done, _ = os.waitpid(pid, os.WNOHANG)
        if not done:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
    except ChildProcessError:
        pass


def check_readable(path, read: Callable[[], object], what: str = "HDF5 file") -> None:
    """InputFileError when `read()` (the caller's own read of the file at `path`) does not
    finish in a child process within the time limit of the file's size."""
    from pathlib import Path

    from ..errors import InputFileError, Problem

    path = Path(path)
    if not path.is_file():
        return
    why = probe(read, probe_seconds(path.stat().st_size))
    if why is not None:
        raise InputFileError([Problem(str(path), "", f"damaged {what}: {why}")])
