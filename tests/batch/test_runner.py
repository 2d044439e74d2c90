"""The process pool: a worker that dies is isolated and reported; the others finish."""

import os

from fdc_cli.batch.runner import run_local
from fdc_cli.batch.work import WorkItem, execute, worst_status

from ..conftest import ROOT


def crash_on_purpose(item):
    """Runs in a worker: kills its process for the item named 'crash'."""
    if item.id == "crash":
        os._exit(3)
    return execute(item)


def test_a_crashing_run_is_isolated(tmp_path):
    scenario = str(ROOT / "scenarios" / "ci" / "trim-hold.yaml")
    items = [
        WorkItem(
            id=name,
            scenario=scenario,
            overrides=("time.duration=1",),
            output=str(tmp_path / f"{name}.h5"),
        )
        for name in ("a", "crash", "b", "c")
    ]
    records = {}
    run_local(items, 2, lambda item, recs: records.update({r["id"]: r for r in recs}),
              crash_on_purpose)  # fmt: skip
    assert {k: r["status"] for k, r in records.items()} == {
        "a": "passed",
        "crash": "crashed",
        "b": "passed",
        "c": "passed",
    }
    assert "worker process" in records["crash"]["message"]
    assert worst_status(records.values()) == "crashed"


def test_execute_reports_instead_of_raising(tmp_path):
    item = WorkItem(id="x", scenario=str(tmp_path / "missing.yaml"), output=str(tmp_path / "x.h5"))
    (record,) = execute(item)
    assert record["status"] == "invalid" and "missing.yaml" in record["message"]
    # exit status 2 (invalid input, docs/cli.md), stored as a plain int in the JSON-able record
    assert type(record["exit_code"]) is int and record["exit_code"] == 2
