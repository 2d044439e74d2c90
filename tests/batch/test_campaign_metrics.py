"""Campaign metrics: names that would corrupt the summary are refused at load (file:line);
a metric of a signal the run lacks fails the run, as a check of it does."""

from __future__ import annotations

import pytest

from fdc_cli.batch.campaign import plan_campaign, read_campaign, run_campaign
from fdc_cli.errors import InputFileError

from ..conftest import ROOT

BASE = f"""\
scenario: {ROOT / "scenarios" / "oloop1-elevator-block.yaml"}
set: {{time.duration: 0.5, record: [states]}}
grid:
  - {{path: initial.trim.speed, values: [40, 50]}}
metrics:
"""


def _campaign(tmp_path, metrics: str):
    path = tmp_path / "c.yaml"
    path.write_text(BASE + metrics)
    return path


def test_metric_names_that_clash_with_the_summary_are_refused(tmp_path):
    path = _campaign(
        tmp_path,
        "  - {name: status, signal: V, stat: max}\n"
        "  - {name: a/b, signal: V, stat: min}\n"
        "  - {name: check.x, signal: V, stat: min}\n"
        "  - {name: V_max, signal: V, stat: max}\n"
        "  - {name: V_max, signal: V, stat: mean}\n",
    )
    with pytest.raises(InputFileError) as info:
        read_campaign(path)
    found = [(p.line, p.field, p.message) for p in info.value.problems]
    assert [line for line, _, _ in found] == [6, 7, 8, 10]
    assert all(field.endswith(".name") for _, field, _ in found)
    assert "'status' is a built-in column of the summary" in found[0][2]
    assert "must not contain '/'" in found[1][2]
    assert "param. or check." in found[2][2]
    assert "also the name of metric 4" in found[3][2]


def test_a_metric_of_an_unknown_signal_is_refused_before_the_run_with_a_suggestion(tmp_path):
    path = _campaign(
        tmp_path,
        "  - {name: theta_max, signal: theta_deg, stat: max_abs}\n"
        "  - {name: speed, signal: Vv, stat: max}\n",
    )
    records = run_campaign(plan_campaign(path, tmp_path / "out"), 1)
    assert [r["status"] for r in records] == ["invalid", "invalid"]
    assert "campaign.metrics[1].signal: no signal 'Vv'; did you mean" in records[0]["message"]
    assert records[0]["exit_code"] == 2
    assert not (tmp_path / "out" / "runs").exists() or not any((tmp_path / "out").rglob("*.h5"))
