"""Running work items on a Dask distributed cluster (`--scheduler tcp://host:8786` or a
scheduler file written by `dask scheduler --scheduler-file FILE`).

Optional extra: `pip install fdc[distributed]` (dask[distributed]) on the client and on every
worker, with the same version of fdc. The workers open the scenario files and write the results
files at the paths the client gives, so those paths must be the same on every machine (a shared
file system); see docs/batch-and-campaigns.md.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from ..errors import UsageError
from .work import WorkItem, execute, failure_records


def connect(scheduler: str):
    """A dask.distributed Client for an address or a scheduler file."""
    try:
        from distributed import Client
    except ImportError:
        raise UsageError(
            "--scheduler needs Dask distributed: pip install 'fdc[distributed]'"
        ) from None
    try:
        if "://" in scheduler or (":" in scheduler and not Path(scheduler).exists()):
            return Client(scheduler, timeout="20s")
        if not Path(scheduler).is_file():
            raise UsageError(f"--scheduler {scheduler}: no such scheduler file or address")
        return Client(scheduler_file=scheduler, timeout="20s")
    except UsageError:
        raise
    except Exception as exc:  # connection refused, time-out, bad address
        raise UsageError(f"cannot connect to the Dask scheduler {scheduler}: {exc}") from None


def run_dask(
    items: list[WorkItem], scheduler, on_done: Callable[[WorkItem, list[dict]], None]
) -> None:
    """Submit every item to the cluster; `on_done(item, records)` as each one finishes.

    `scheduler` is an address, a scheduler file, or a connected Client. A task whose worker
    dies is retried by Dask on another worker; one that kills workers repeatedly (KilledWorker)
    is reported as crashed.
    """
    from distributed import as_completed

    client = scheduler if not isinstance(scheduler, str) else connect(scheduler)
    own = isinstance(scheduler, str)
    try:
        futures = {}
        for item in items:
            future = client.submit(execute, item, pure=False, key=f"fdc-{item.id}-{id(item)}")
            futures[future] = item
        for future in as_completed(futures):
            item = futures[future]
            try:
                records = future.result()
            except Exception as exc:  # KilledWorker, lost connection, ...
                records = failure_records(
                    item, "crashed", f"the Dask task failed: {type(exc).__name__}: {exc}"
                )
            on_done(item, records)
    finally:
        if own:
            client.close()
