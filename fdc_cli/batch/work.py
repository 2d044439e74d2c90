"""Work items and the worker function that executes one (in a local process or on a Dask
worker; the pools that run them are in runner.py and distributed.py).

A WorkItem is one simulation: one scenario file (with overrides) written to one results file.
It becomes one summary record (batch), or one record per run it holds (campaign: a single run,
or an ensemble of runs). `execute(item)` runs in a worker and never raises: an invalid
scenario, a trim failure, an exception in the model are all reported as records (a worker
process that dies is reported as crashed by the pool that ran it).

Record (a JSON-able dict): id, scenario, file, member, status, exit_code, wall_time,
simulated_time, stop_reason, message, checks (outcome dicts), checks_failed, figures,
parameters, seed, resumed.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import time
import traceback
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ExitStatus, format_location

#: status -> the exit status it stands for
STATUS_CODES = {
    "passed": ExitStatus.OK,
    "failed": ExitStatus.CHECK_FAILED,
    "stopped": ExitStatus.SIM_STOPPED,  # a model-validity guard stopped the run
    "trim-failed": ExitStatus.TRIM_FAILED,
    "invalid": ExitStatus.USAGE,  # the scenario (or an override) is invalid
    "error": ExitStatus.ERROR,  # an exception in fdc during the run (a bug): traceback in message
    "crashed": ExitStatus.ERROR,  # the worker process died
    "interrupted": ExitStatus.INTERRUPTED,
}
#: most serious first: the exit status of a batch is that of its most serious outcome
SEVERITY = ("interrupted", "crashed", "error", "invalid", "trim-failed", "stopped", "failed",
            "passed")  # fmt: skip


@dataclass
class WorkItem:
    """One simulation to run: a scenario file with overrides, written to `output`."""

    id: str
    scenario: str
    overrides: tuple[str, ...] = ()
    output: str = ""
    #: campaign: the runs this item holds ({id, parameters, seed}), one per ensemble member;
    #: None (batch): a single record for the whole file
    runs: list[dict] | None = None
    checks: list[dict] = field(default_factory=list)  # more checks, besides the scenario's
    metrics: list[dict] = field(default_factory=list)  # campaign metrics ({name, signal, ...})
    resume: bool = False  # skip the run when `output` holds results of the same key
    threads: int = 0  # compiled-kernel threads in the worker (0: numba's default)
    allow_large: bool = False  # run even when the run's estimated size exceeds the limits


def run_key(scenario_text: str, item: WorkItem) -> str:
    """What a results file must have been made from to be reused: the scenario text (with
    its overrides), the extra checks, the metrics and the runs it holds."""
    from ..version import __version__

    payload = json.dumps(
        {"scenario": scenario_text, "checks": item.checks, "metrics": item.metrics,
         "runs": item.runs, "fdc": __version__},
        sort_keys=True,
    )  # fmt: skip
    return hashlib.sha256(payload.encode()).hexdigest()


def _base_record(item: WorkItem, run: dict | None, member: int | None) -> dict:
    return {
        "id": run["id"] if run else item.id,
        "scenario": item.scenario,
        "file": item.output,
        "member": member,
        "status": "error",
        "exit_code": int(ExitStatus.ERROR),
        "wall_time": 0.0,
        "simulated_time": None,
        "stop_reason": "",
        "message": "",
        "checks": [],
        "checks_failed": 0,
        "figures": {},
        "parameters": dict(run.get("parameters", {})) if run else {},
        "seed": run.get("seed") if run else None,
        "resumed": False,
    }


def failure_records(item: WorkItem, status: str, message: str, wall: float = 0.0) -> list[dict]:
    """Records of an item that produced no results."""
    runs = item.runs or [None]
    records = []
    for member, run in enumerate(runs):
        record = _base_record(item, run, member if item.runs and len(runs) > 1 else None)
        record.update(status=status, exit_code=int(STATUS_CODES[status]), message=message,
                      wall_time=wall / len(runs), file="")  # fmt: skip
        records.append(record)
    return records


def unfinished_records(items: Iterable[WorkItem], finished: set[str]) -> list[dict]:
    """'interrupted' records of the runs that did not finish (ids not in `finished`) when a
    batch or campaign was interrupted."""
    records = []
    for item in items:
        ids = [run["id"] for run in item.runs] if item.runs else [item.id]
        if not set(ids) <= finished:
            message = "interrupted before the run finished (no results file)"
            records += failure_records(item, "interrupted", message)
    return records


#: where a worker sends the progress of its runs: a queue of (item id, fraction done), set by
#: the pool's initializer (runner.py) when the parent shows progress
PROGRESS: dict = {"queue": None}


def _progress_of(item: WorkItem):
    """The integrator's progress callback of an item (per chunk), or None."""
    queue = PROGRESS["queue"]
    if queue is None:
        return None

    def report(fraction: float) -> None:
        # (a full or closed queue: progress is never worth a failed run)
        with contextlib.suppress(Exception):
            queue.put_nowait((item.id, float(fraction)))

    return report


def execute(item: WorkItem) -> list[dict]:
    """Run one work item (in a worker); always returns its records, never raises."""
    started = time.perf_counter()
    try:
        return _execute(item, started)
    except KeyboardInterrupt:
        return failure_records(item, "interrupted", "interrupted", time.perf_counter() - started)
    except Exception:
        return failure_records(
            item, "error", "internal error (a bug in fdc):\n" + traceback.format_exc(),
            time.perf_counter() - started,
        )  # fmt: skip


def _set_threads(threads: int) -> None:
    if threads <= 0:
        return
    try:
        import numba

        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    except Exception:  # pragma: no cover - JIT disabled or numba without threads
        pass


def _execute(item: WorkItem, started: float) -> list[dict]:
    from ..errors import FdcError, TrimError
    from ..formats.scenario_file import read_scenario

    _set_threads(item.threads)
    try:
        loaded = read_scenario(item.scenario, item.overrides)
        checks = list(loaded.scenario.checks) + _extra_checks(item)
        metrics = _metrics(item)
    except FdcError as exc:  # an invalid scenario, override or campaign check
        return failure_records(item, "invalid", "\n".join(exc.messages()))
    key = run_key(loaded.text, item)
    if item.resume:
        stored = stored_records(item.output, key)
        if stored is not None:
            return stored
    from ..simulation.engine import SimulationInterrupted, UnknownSignals, simulate

    try:
        results = simulate(
            loaded.scenario, loaded.resources, scenario_text=loaded.text,
            scenario_file=str(loaded.path), allow_large=item.allow_large,
            signals=_named_signals(checks[len(loaded.scenario.checks):], metrics),
            progress=_progress_of(item),
        )  # fmt: skip
    except UnknownSignals as exc:  # a check or metric of a signal the run does not record
        own = [(at, why) for at, why in exc.problems if at[0] == "checks"]
        lines = [str(p) for p in loaded.problems(own).problems]
        lines += [f"{format_location(at)}: {why}" for at, why in exc.problems if at[0] != "checks"]
        return failure_records(item, "invalid", "\n".join(lines), time.perf_counter() - started)
    except SimulationInterrupted:
        return failure_records(item, "interrupted", "interrupted", time.perf_counter() - started)
    except TrimError as exc:
        return failure_records(item, "trim-failed", "\n".join(exc.messages()),
                               time.perf_counter() - started)  # fmt: skip
    except MemoryError:  # confirmed with allow_large, and did not fit after all
        return failure_records(item, "invalid", "out of memory: the run does not fit in this "
                               "machine's memory", time.perf_counter() - started)  # fmt: skip
    except FdcError as exc:
        return failure_records(item, "invalid", "\n".join(exc.messages()),
                               time.perf_counter() - started)  # fmt: skip
    from ..formats.files import OutputError

    try:
        return _finish(item, results, checks, metrics, key, started)
    except OutputError as exc:  # a full disk, say: one clear message, no file
        return failure_records(item, "error", str(exc), time.perf_counter() - started)


def _extra_checks(item: WorkItem) -> list:
    if not item.checks:
        return []
    from pydantic import TypeAdapter, ValidationError

    from ..errors import UsageError
    from ..simulation.checks import Check

    try:
        return list(TypeAdapter(list[Check]).validate_python(item.checks))
    except ValidationError as exc:
        raise UsageError(f"campaign checks: {exc}") from None


def _named_signals(extra_checks: list, metrics: list) -> dict[tuple, str]:
    """Every signal the campaign's checks and metrics will look up, by where it was given
    (the scenario's own checks are the engine's)."""
    named = {("campaign", "checks", k, "signal"): c.signal
             for k, c in enumerate(extra_checks) if getattr(c, "signal", None)}  # fmt: skip
    named.update({("campaign", "metrics", k, "signal"): m.signal for k, m in enumerate(metrics)})
    return named


def _metrics(item: WorkItem) -> list:
    from .metrics import Metric

    return [Metric.model_validate(m) for m in item.metrics]


def _finish(item: WorkItem, results, checks, metrics, key: str, started: float) -> list[dict]:
    from ..formats.hdf5_results import write_results
    from ..simulation.checks import evaluate_checks, outcomes_json
    from .metrics import key_figures, metric_values

    members = results.members
    outcomes = evaluate_checks(checks, results) if checks else []
    records = []
    if item.runs is None:
        record = _base_record(item, None, None)
        values, errors = metric_values(results, metrics)
        _fill(record, results, outcomes, bool(results.metadata["complete"]), errors)
        record["figures"] = {**key_figures(results), **values}
        records.append(record)
    else:
        views = [results] if members is None else [results.member(i) for i in range(members)]
        if len(views) != len(item.runs):
            raise RuntimeError(f"{item.id}: {len(views)} members for {len(item.runs)} runs")
        for i, (view, run) in enumerate(zip(views, item.runs)):
            record = _base_record(item, run, None if members is None else i)
            own = evaluate_checks(checks, view) if checks else []
            reason = str(view.metadata.get("stop_reason", ""))
            complete = bool(view.metadata["complete"]) and not reason.startswith("model validity")
            record["figures"], errors = metric_values(view, metrics)
            _fill(record, view, own, complete, errors)
            records.append(record)
    wall = time.perf_counter() - started
    for record in records:
        record["wall_time"] = wall / len(records)
    results.metadata["checks"] = outcomes_json(outcomes)
    results.metadata["checks_passed"] = all(o.passed for o in outcomes)
    results.metadata["fdc_run_key"] = key
    results.metadata["fdc_records"] = json.dumps(records)
    Path(item.output).parent.mkdir(parents=True, exist_ok=True)
    write_results(results, item.output)
    return records


def _fill(record: dict, results, outcomes, complete: bool, metric_errors=()) -> None:
    """Status and message of a run: stopped by a guard, failed (a check, or a metric whose
    signal the run lacks), or passed."""
    failed = [o for o in outcomes if not o.passed]
    metadata = results.metadata
    reason = str(metadata.get("stop_reason", ""))
    if not complete:
        status, message = "stopped", reason
    elif failed or metric_errors:
        status = "failed"
        message = "; ".join([*metric_errors, *(f"{o.name}: {o.message}" for o in failed)])
    else:
        status, message = "passed", ""
    record.update(
        status=status, exit_code=int(STATUS_CODES[status]), message=message, stop_reason=reason,
        simulated_time=float(metadata.get("stop_time", metadata.get("simulated_time", 0.0))),
        checks=[o.model_dump() for o in outcomes], checks_failed=len(failed),
    )  # fmt: skip


def stored_records(path: str, key: str) -> list[dict] | None:
    """The records stored in a results file made from the same key, else None."""
    if not path or not os.path.exists(path):
        return None
    try:
        import h5py

        with h5py.File(path, "r") as f:
            if f.attrs.get("fdc_run_key") != key or "fdc_records" not in f.attrs:
                return None
            records = json.loads(f.attrs["fdc_records"])
    except Exception:
        return None
    for record in records:
        record["resumed"] = True
    return records


def worst_status(records: Iterable[dict]) -> str:
    """The most serious status among the records ('passed' when there are none)."""
    found = {r["status"] for r in records}
    for status in SEVERITY:
        if status in found:
            return status
    return "passed"
