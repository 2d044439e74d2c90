"""Batches and JUnit reports: names are printable, any text is valid XML (issue 16, item 17),
and a run too large for the machine is refused as invalid (item 3)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
from pydantic import ValidationError

from fdc_cli.batch.junit import write_junit, xml_text
from fdc_cli.batch.metrics import Metric
from fdc_cli.simulation.checks import MaxAbsCheck

HOSTILE = 'a\x1b[31m <&"> \x01\x00 \ufffe z'


def test_xml_text_escapes_what_xml_cannot_hold_and_keeps_the_rest():
    assert xml_text(HOSTILE) == 'a\\x1b[31m <&"> \\x01\\x00 \\ufffe z'
    assert xml_text('θ max ≤ 10° <ok> & "fine"\n\ttab') == 'θ max ≤ 10° <ok> & "fine"\n\ttab'


def test_a_report_of_hostile_ids_messages_and_check_names_parses(tmp_path):
    records = [
        {"id": HOSTILE, "status": "invalid", "message": f"bad {HOSTILE}", "scenario": HOSTILE,
         "checks": [{"name": HOSTILE, "passed": False, "type": "max_abs",
                     "message": HOSTILE, "value": 1.0, "limit": 0.5}]},
    ]  # fmt: skip
    path = tmp_path / "junit.xml"
    write_junit(records, path, name=f"suite {HOSTILE}")
    root = ET.parse(path).getroot()  # valid XML
    names = [case.get("name") for case in root.iter("testcase")]
    assert names == ["run", 'check: a\\x1b[31m <&"> \\x01\\x00 \\ufffe z']
    assert "\x1b" not in path.read_text(encoding="utf-8")


@pytest.mark.parametrize("name", ["\x1b[31mred", "tab\there", "line\nbreak", "", "x" * 201])
def test_check_and_metric_names_must_be_printable(name):
    with pytest.raises(ValidationError):
        MaxAbsCheck(name=name, type="max_abs", signal="V", limit=1)
    with pytest.raises(ValidationError):
        Metric(name=name, signal="V", stat="max")


def test_names_with_xml_specials_and_unicode_are_fine():
    check = MaxAbsCheck(name='θ < 10° & "small"', type="max_abs", signal="theta", limit=1)
    assert check.name == 'θ < 10° & "small"'


def test_a_batch_run_too_large_is_invalid_with_the_estimate(tmp_path):
    from pathlib import Path

    from fdc_cli.batch.work import WorkItem, execute

    corpus = Path(__file__).resolve().parents[1] / "fuzz" / "corpus"
    item = WorkItem(id="big", scenario=str(corpus / "scenario-million-members.yaml"),
                    output=str(tmp_path / "big.h5"))  # fmt: skip
    (record,) = execute(item)
    assert record["status"] == "invalid" and record["exit_code"] == 2
    assert "the run is too large" in record["message"] and "ensemble.members" in record["message"]
    assert not (tmp_path / "big.h5").exists()


def test_batch_and_campaign_runs_take_allow_large(fdc):
    assert "--allow-large" in fdc("batch", "--help").out
    assert "--allow-large" in fdc("campaign", "run", "--help").out
