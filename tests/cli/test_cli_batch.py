"""`fdc sim` with checks (exit 5), `fdc batch`: isolation, summary, JUnit."""

import csv
import json
import xml.etree.ElementTree as ET

import h5py

from ..conftest import ROOT

CI = ROOT / "scenarios" / "ci"

SCENARIO = """\
description: checked elevator block
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 4, step: 0.01, output_interval: 0.1}
inputs:
  deltae:
    - {type: block, start: 0, duration: 1, amplitude_deg: 3}
checks:
  - {name: pitch bounded, type: max_abs, signal: theta_deg, limit: 30}
  - {name: runs to the end, type: stop_reason, expected: completed}
"""
FAILING = SCENARIO + "  - {name: pitch tiny, type: max_abs, signal: theta_deg, limit: 1}\n"


def test_sim_prints_checks_and_records_them(fdc, tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text(SCENARIO)
    result = fdc("sim", path, "-o", tmp_path / "ok.h5")
    assert result.code == 0, result.err
    assert "Checks: 2 passed, 0 failed" in result.out and "PASS  pitch bounded" in result.out
    with h5py.File(tmp_path / "ok.h5") as f:
        outcomes = json.loads(f.attrs["checks"])
        assert f.attrs["checks_passed"]
    assert [o["name"] for o in outcomes] == ["pitch bounded", "runs to the end"]


def test_sim_failing_check_exits_5_with_value_and_limit(fdc, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(FAILING)
    result = fdc("sim", path, "-o", tmp_path / "bad.h5", "-q")
    assert result.code == 5
    assert "FAIL  pitch tiny" in result.out
    assert "1 of 3 checks failed" in result.err and "exceeds the limit 1 deg" in result.err
    with h5py.File(tmp_path / "bad.h5") as f:
        assert not f.attrs["checks_passed"]


def test_invalid_check_is_a_validation_error(fdc, tmp_path):
    path = tmp_path / "inv.yaml"
    path.write_text(SCENARIO + "  - {name: x, type: final, signal: V}\n")
    result = fdc("sim", path, "-o", tmp_path / "x.h5")
    assert result.code == 2 and "inv.yaml:11" in result.err and "give min or max" in result.err


def test_batch_isolates_a_broken_scenario(fdc, tmp_path):
    (tmp_path / "good.yaml").write_text(SCENARIO)
    (tmp_path / "failing.yaml").write_text(FAILING)
    (tmp_path / "broken.yaml").write_text("time: {duration: 2}\ninitial: {trim: {sped: 3}}\n")
    out = tmp_path / "out"
    junit = tmp_path / "report.xml"
    result = fdc("batch", tmp_path / "*.yaml", CI / "trim-hold.yaml", "-j", "2", "-o", out,
                 "--junit", junit, "--set", "time.duration=3", "-q")  # fmt: skip
    assert result.code == 2, result.err  # the most serious outcome: an invalid scenario
    assert "broken (invalid)" in result.err and "failing (failed)" in result.err
    rows = {r["id"]: r for r in csv.DictReader((out / "summary.csv").open())}
    assert {k: r["status"] for k, r in rows.items()} == {
        "broken": "invalid",
        "failing": "failed",
        "good": "passed",
        "trim-hold": "passed",
    }
    assert "initial.trim.sped: unknown field" in rows["broken"]["message"]
    assert rows["failing"]["check.pitch tiny"] == "FAIL" and rows["good"]["V_max"]
    assert (out / "good.h5").exists() and not (out / "broken.h5").exists()
    suite = ET.parse(junit).getroot().find("testsuite")
    cases = {(c.get("classname"), c.get("name")): c for c in suite.iter("testcase")}
    assert suite.get("errors") == "1" and suite.get("failures") == "1"
    error = cases[("fdc_batch.broken", "run")].find("error")
    assert "unknown field" in error.get("message")
    failure = cases[("fdc_batch.failing", "check: pitch tiny")].find("failure")
    assert "exceeds the limit 1 deg" in failure.get("message") and "limit: <= 1" in failure.text
    assert cases[("fdc_batch.trim-hold", "check: airspeed holds")].find("failure") is None


def test_batch_check_failure_exits_5_and_json_summary(fdc, tmp_path):
    (tmp_path / "failing.yaml").write_text(FAILING)
    result = fdc("batch", tmp_path, "-j", "1", "-o", tmp_path / "o",
                 "--summary", tmp_path / "s.json")  # fmt: skip
    assert result.code == 5
    data = json.loads((tmp_path / "s.json").read_text())
    assert data["counts"] == {"failed": 1} and data["runs"][0]["failed_checks"] == "pitch tiny"


def test_batch_usage_errors(fdc, tmp_path):
    assert fdc("batch", tmp_path / "missing.yaml").code == 2
    assert fdc("batch", tmp_path / "*.nothing").code == 2
    (tmp_path / "a.yaml").write_text(SCENARIO)
    result = fdc("batch", tmp_path / "a.yaml", "--summary", tmp_path / "s.txt", "-o", tmp_path)
    assert result.code == 2 and ".csv, .json or .h5" in result.err
