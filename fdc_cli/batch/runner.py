"""Running work items in local worker processes, with crash isolation, or on a Dask cluster.

A worker process that dies (a crash) is isolated by `run_local`: the runs that were in flight
are retried one at a time in fresh processes and the one that kills its process again is
reported as crashed; the batch goes on. The work items and the worker function are in work.py.
"""

from __future__ import annotations

import os
import time
from collections import deque
from collections.abc import Callable, Iterable

from .lifetime import stop_workers, worker_started
from .work import WorkItem, execute, failure_records


def default_jobs() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def preload() -> None:
    """Import fdc and load its serial compiled kernels once, before processes are forked (a
    batch's workers, the commands of `fdc server`): the numba runtime takes most of their
    start-up. The parallel thread pool is not started, so forking stays safe."""
    import h5py  # noqa: F401
    import numpy as np
    import scipy.integrate
    import scipy.optimize  # noqa: F401

    import fdc_cli.simulation.engine  # noqa: F401
    from fdc_cli.formats.aircraft_file import load_aircraft

    aircraft = load_aircraft("beaver")
    state = np.zeros(12)
    state[0], state[1], state[7] = aircraft.nominal.airspeed, 0.1, 0.1
    aircraft.derivatives(state, aircraft.nominal.input_vector())
    from fdc_cli.simulation.engine import preload_kernels

    preload_kernels(aircraft)


def _initialize_worker(parent_pid: int, jobs: int, progress_queue=None) -> None:
    """A worker ends with its parent (lifetime.py); with as many workers as cores, each
    worker's ensembles run on one thread (no oversubscription of the cores by the compiled
    kernels' thread pools); its runs report their progress to `progress_queue`."""
    from .work import PROGRESS

    worker_started(parent_pid)
    PROGRESS["queue"] = progress_queue
    if jobs > 1:
        try:
            import numba

            numba.set_num_threads(max(1, numba.config.NUMBA_NUM_THREADS // jobs))
        except (ImportError, ValueError):  # pragma: no cover - JIT disabled
            pass


def _context():
    """fork (workers start with fdc already imported) where it is safe: POSIX, and this
    process runs no other threads and has not started the compiled kernels' thread pool;
    else spawn."""
    import multiprocessing
    import sys
    import threading

    if sys.platform.startswith("linux") and threading.active_count() == 1:
        try:
            import numba.np.ufunc.parallel as numba_parallel

            started = bool(getattr(numba_parallel, "_is_initialized", False))
        except Exception:  # pragma: no cover - JIT disabled
            started = False
        if not started:
            preload()
            return multiprocessing.get_context("fork")
    return multiprocessing.get_context("spawn")


def run_local(
    items: Iterable[WorkItem],
    jobs: int,
    on_done: Callable[[WorkItem, list[dict]], None],
    function: Callable[[WorkItem], list[dict]] = execute,
    on_progress: Callable[[WorkItem, float], None] | None = None,
) -> None:
    """Run items in `jobs` worker processes; `on_done(item, records)` as each one finishes,
    `on_progress(item, fraction)` as its simulation advances (per chunk of the integrator).

    A worker that dies takes the pool with it: the items in flight are then run again one at a
    time, each in a fresh process, and the one that dies again is reported as crashed.
    """
    from concurrent.futures import FIRST_COMPLETED, wait
    from concurrent.futures.process import BrokenProcessPool

    context = _context()
    queue = context.Queue() if on_progress is not None else None
    pending = deque(items)
    suspects: deque[WorkItem] = deque()
    while pending or suspects:
        while suspects:
            item = suspects.popleft()
            alone = _pool(1, context, 1, queue)
            try:
                records = alone.submit(function, item).result()
            except BrokenProcessPool:
                records = failure_records(
                    item, "crashed", "the worker process running this scenario died "
                    "(a crash in compiled code, out of memory, or killed)",
                )  # fmt: skip
            except KeyboardInterrupt:  # Ctrl-C or SIGTERM: stop the worker, then pass it on
                _stop(alone)
                raise
            alone.shutdown(wait=True)
            on_done(item, records)
        if not pending:
            break
        pool = _pool(max(1, jobs), context, jobs, queue)
        running = {}
        try:
            while pending or running:
                while pending and len(running) < max(1, jobs):
                    item = pending.popleft()
                    running[pool.submit(function, item)] = item
                done, _ = wait(running, None if queue is None else 0.2, FIRST_COMPLETED)
                _drain(queue, {item.id: item for item in running.values()}, on_progress)
                broken = False
                for future in done:
                    item = running.pop(future)
                    try:
                        records = future.result()
                    except BrokenProcessPool:
                        suspects.append(item)
                        broken = True
                        continue
                    on_done(item, records)
                if broken:
                    suspects.extend(running.values())
                    running.clear()
                    break
        except KeyboardInterrupt:  # Ctrl-C or SIGTERM: stop the workers, then pass it on
            _stop(pool)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def _pool(workers: int, context, jobs: int, queue=None):
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(
        workers, mp_context=context, initializer=_initialize_worker,
        initargs=(os.getpid(), jobs, queue),
    )  # fmt: skip


def _drain(queue, running: dict[str, WorkItem], on_progress) -> None:
    """Pass the progress the workers reported for the items still running."""
    import queue as queues

    while queue is not None:
        try:
            item_id, fraction = queue.get_nowait()
        except (queues.Empty, OSError, ValueError):
            return
        if item_id in running:
            on_progress(running[item_id], fraction)


def _stop(pool) -> None:
    """End a pool's workers now (what they were running is lost: reported as interrupted)."""
    stop_workers(getattr(pool, "_processes", {}).values())
    pool.shutdown(wait=False, cancel_futures=True)


def run_items(
    items: list[WorkItem],
    jobs: int,
    on_done: Callable[[WorkItem, list[dict]], None],
    scheduler: str | None = None,
    on_progress: Callable[[WorkItem, float], None] | None = None,
) -> None:
    """Run items locally (process pool, with the progress of each item's simulation) or,
    with `scheduler`, on a Dask cluster (progress per item)."""
    if scheduler:
        from .distributed import run_dask

        run_dask(items, scheduler, on_done)
        return
    if not items:
        return
    jobs = max(1, min(jobs, len(items)))
    threads = max(1, default_jobs() // jobs)
    for item in items:
        if not item.threads:
            item.threads = threads
    run_local(items, jobs, on_done, on_progress=on_progress)


class BatchProgress:
    """One progress line for a batch on stderr (a terminal only): the runs finished, the
    failures, and a bar and percentage that also count the share done of the runs in
    progress (an ensemble's members as its runs), so that one long ensemble moves too."""

    def __init__(self, total: int, enabled: bool = True):
        import sys

        self.stream = sys.stderr
        self.enabled = enabled and self.stream.isatty()
        self.total, self.done, self.bad = total, 0, 0
        self.running: dict[str, float] = {}  # item id -> runs' worth done so far
        self.started = time.perf_counter()

    def update(self, records: list[dict], item: WorkItem | None = None) -> None:
        """Runs finished (those of `item`, whose partial progress they replace)."""
        self.done += len(records)
        self.bad += sum(r["status"] != "passed" for r in records)
        if item is not None:
            self.running.pop(item.id, None)
        self._show()

    def partial(self, item: WorkItem, fraction: float) -> None:
        """The simulation of `item` is `fraction` done."""
        self.running[item.id] = min(max(fraction, 0.0), 1.0) * max(1, len(item.runs or []))
        self._show()

    def _show(self) -> None:
        if not self.enabled:
            return
        width = 30
        share = min(1.0, (self.done + sum(self.running.values())) / max(self.total, 1))
        filled = int(width * share)
        elapsed = time.perf_counter() - self.started
        self.stream.write(
            f"\r[{'#' * filled}{'-' * (width - filled)}] {self.done}/{self.total} runs "
            f"({int(100 * share)} %), {self.bad} not passed, {elapsed:.1f} s"
        )
        self.stream.flush()

    def close(self) -> None:
        if self.enabled and (self.done or self.running):
            self.stream.write("\n")
            self.stream.flush()
