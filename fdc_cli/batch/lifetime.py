"""Worker processes end with their parent, and stop cleanly when asked to.

    worker_started(parent_pid)    # in each worker's initializer
    stop_workers(processes)       # in the parent, on Ctrl-C or SIGTERM

A worker of a killed `fdc batch` or `fdc campaign run` (SIGTERM, SIGKILL, a crash) must not
live on (each holds the model, its compiled kernels and a run: over 100 MB). On Linux the
kernel signals the worker when its parent dies (prctl PR_SET_PDEATHSIG); elsewhere a watchdog
thread notices that the parent is gone (os.getppid() changes). A worker told to stop (SIGTERM)
ends at once, unless it is writing a results file: that is finished first
(formats/interrupts.deferred_signals), so no temporary file is left behind.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time

PR_SET_PDEATHSIG = 1  # linux/prctl.h
WATCH_INTERVAL = 0.5  # [s] how often the watchdog looks at the parent
STOP_GRACE = 5.0  # [s] a stopped worker's time to finish a file before it is killed


def _exit_now(signum, frame) -> None:
    os._exit(128 + signum)


def parent_death_signal(signum: int) -> bool:
    """Ask Linux to send `signum` to this process when its parent dies; False elsewhere."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(PR_SET_PDEATHSIG, signum, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def watch_parent(parent_pid: int, interval: float = WATCH_INTERVAL) -> threading.Thread:
    """A daemon thread that sends this process SIGTERM once `parent_pid` is no longer its
    parent (the portable fallback of the parent-death signal)."""

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(interval)
        os.kill(os.getpid(), signal.SIGTERM)

    thread = threading.Thread(target=watch, name="fdc-parent-watch", daemon=True)
    thread.start()
    return thread


def worker_started(parent_pid: int) -> None:
    """Set up a worker process: it ends when its parent dies or sends it SIGTERM; Ctrl-C at
    the terminal goes to the parent, which stops its workers."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _exit_now)
    if not parent_death_signal(signal.SIGTERM):
        watch_parent(parent_pid)
    if os.getppid() != parent_pid:  # the parent died before the above was in place
        os._exit(128 + signal.SIGTERM)


def stop_workers(processes, grace: float = STOP_GRACE) -> None:
    """SIGTERM to each worker, then SIGKILL to those still alive after `grace` seconds."""
    processes = list(processes)
    for process in processes:
        with contextlib.suppress(OSError, AttributeError):
            process.terminate()
    deadline = time.monotonic() + grace
    for process in processes:
        with contextlib.suppress(OSError, AttributeError, AssertionError):
            process.join(max(0.0, deadline - time.monotonic()))
            if process.is_alive():
                process.kill()
