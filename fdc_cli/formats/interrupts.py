"""SIGINT and SIGTERM: SIGTERM is handled like Ctrl-C, and neither can cut a file in half.

    handle_sigterm()            # in the CLI's main: SIGTERM raises Terminated (exit 143)
    with deferred_signals():    # a file being written: signals wait until the block ends
        ...

`Terminated` is a KeyboardInterrupt, so every place that keeps partial results on Ctrl-C keeps
them on SIGTERM too (CI runners, `timeout` and containers stop a process with SIGTERM).
"""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from ..errors import ExitStatus

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived: handled like Ctrl-C, exit status 143."""


_terminated: list[bool] = []  # SIGTERM arrived in this process


def _raise_terminated(signum, frame) -> None:
    _terminated.append(True)
    raise Terminated()


def handle_sigterm():
    """Make SIGTERM raise Terminated in the main thread, as SIGINT raises KeyboardInterrupt;
    returns the handler it replaced (None outside the main thread)."""
    _terminated.clear()
    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, _raise_terminated)


def terminated(exc: BaseException | None = None) -> bool:
    """Whether an interruption (`exc`, or the last one caught on the way) was SIGTERM."""
    return isinstance(exc, Terminated) or bool(_terminated)


def interrupt_status(exc: BaseException | None = None) -> ExitStatus:
    """The exit status of an interruption: 143 for SIGTERM, 130 for Ctrl-C."""
    return ExitStatus.TERMINATED if terminated(exc) else ExitStatus.INTERRUPTED


def interrupt_name(exc: BaseException | None = None) -> str:
    """'terminated (SIGTERM)' or 'interrupted', for messages."""
    return "terminated (SIGTERM)" if terminated(exc) else "interrupted"


@contextmanager
def deferred_signals() -> Iterator[None]:
    """Hold SIGINT and SIGTERM while the block runs (a file is being written and renamed into
    place: it must be finished, or removed, never left half-written, and an interrupt must
    not be lost inside h5py's callbacks); then act on the first one as it would have been.
    Outside the main thread (where signals cannot be handled) the block just runs."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    held: list[int] = []
    previous = {s: signal.signal(s, lambda signum, frame: held.append(signum)) for s in SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        if held:
            _deliver(held[0], previous[held[0]])


def _deliver(signum: int, handler) -> None:
    """Act on a held signal as its handler would have."""
    if handler == signal.SIG_IGN:
        return
    if callable(handler):
        handler(signum, None)
    else:  # the default action (SIGTERM: end the process)
        os.kill(os.getpid(), signum)
