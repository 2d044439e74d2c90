"""`fdc report`: the pages of a run, a batch and a campaign are valid HTML with every figure
embedded, and every piece of text from the files is escaped."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from fdc_cli.formats.hdf5_results import write_results
from fdc_cli.postprocessing import report

from .html_check import all_text, check_page
from .synthetic import autopilot_results

ROOT_SCENARIOS = __import__("pathlib").Path(__file__).resolve().parents[2] / "scenarios"


@pytest.fixture
def run_file(tmp_path):
    path = tmp_path / "ap.h5"
    write_results(autopilot_results(stop_reason="altitude below 250 m"), path)
    return path


def test_run_page_holds_metadata_trim_checks_modes_warnings_figures(fdc, run_file, tmp_path):
    out = tmp_path / "page.html"
    r = fdc("report", run_file, "-o", out)
    assert r.code == 0 and r.out.strip() == f"wrote {out}"
    text = out.read_text(encoding="utf-8")
    root = check_page(text)
    words = all_text(root)
    # names with <, & and " come back as the text they are (escaped in the markup)
    assert 'H > 50 m & <"safe">' in words and "pitch <b>bold</b>" in words
    assert "<b>bold" not in text and '<"safe">' not in text
    assert 'description: <approach> & "go-around"' in words  # the scenario text
    assert "1 of 2 checks passed." in words and "FAIL" in words and "PASS" in words
    assert "airspeed near the model's <limit>" in words
    assert "altitude below 250 m" in words and "seed" in words
    log = [[c.text for c in tr] for tr in root.iter("tr") if tr.find("td") is not None]
    assert ["40.00", "GA", "LOC coupled"] in log  # the mode-change log
    captions = [f.text for f in root.iter("figcaption")]
    assert any(c.startswith("fdc:") for c in captions)
    assert "autopilot: autopilot modes, references and response" in captions
    assert len(list(root.iter("img"))) == len(captions) >= 3
    trim_rows = {tr[0].text: tr[1].text for tr in root.iter("tr") if len(tr) >= 2}
    assert trim_rows["theta"] == "5.72958"  # 0.1 rad in degrees, the default
    assert fdc("report", run_file, "-o", tmp_path / "x.txt").code == 2
    assert fdc("report", tmp_path / "missing.h5").code == 2


def _records(files):
    runs = []
    for k, (status, file) in enumerate(files):
        runs.append({
            "id": f"run<{k}>", "scenario": "a&b.yaml", "status": status, "exit_code": 0,
            "wall_time": 0.1 * k, "seed": k, "file": str(file),
            "parameters": {"initial.trim.speed": 40.0 + k, "control.file": f"law{k % 2}.yaml"},
            "figures": {"V_min": 38.0 + k, "theta_max_abs_deg": 2.0 + 0.5 * k},
            "checks": [{"name": 'speed > 35 & "ok"', "passed": status == "passed"}],
            "message": "" if status == "passed" else "check <failed>",
        })  # fmt: skip
    return runs


def test_batch_page_shows_each_runs_figures(run_file, tmp_path):
    records = _records([("passed", run_file), ("failed", run_file), ("invalid", "")])
    page = report.summary_page(report.columns_of(records), {"complete": True},
                               str(tmp_path / "summary.csv"), title="batch")  # fmt: skip
    root = check_page(page)
    words = all_text(root)
    assert "run<1>" in words and "check <failed>" in words and 'speed > 35 & "ok"' in words
    captions = [f.text for f in root.iter("figcaption")]
    assert captions == ["run run<0>: FDC's figures", "run run<1>: FDC's figures"]


def test_campaign_page_from_its_summary(fdc, run_file, tmp_path):
    from fdc_cli.batch.summary import write_summary_h5

    summary = tmp_path / "summary.h5"
    info = {"campaign_file": "/x/my <campaign>.yaml", "campaign_seed": 3, "complete": True,
            "campaign_text": "description: speeds & laws\nmetrics:\n"
                             "  - {name: V_min, signal: V, stat: min}\n"}  # fmt: skip
    write_summary_h5(_records([("passed", run_file)] * 4 + [("failed", run_file)]), summary, info)
    out = tmp_path / "campaign.html"
    assert fdc("report", summary, "-o", out).code == 0
    root = check_page(out.read_text(encoding="utf-8"))
    assert "fdc report: campaign my <campaign>.yaml" in all_text(root)
    captions = [f.text for f in root.iter("figcaption")]
    assert "V_min: histogram over the runs" in captions
    assert "V_min against param.initial.trim.speed" in captions
    counts = {tr[0].text: [c.text for c in tr[2:]] for tr in root.iter("tr")
              if len(tr) == 5 and tr[0].text and tr[0].text.startswith("speed")}  # fmt: skip
    assert counts == {'speed > 35 & "ok"': ["4", "1", "0"]}


def test_batch_report_option_writes_one_page(fdc, tmp_path):
    out = tmp_path / "batch.html"
    r = fdc("batch", ROOT_SCENARIOS / "ci" / "trim-hold.yaml", "-j", "1", "-o", tmp_path / "o",
            "--report", out, "--set", "time.duration=1", "-q")  # fmt: skip
    assert r.code == 0, r.err
    root = check_page(out.read_text(encoding="utf-8"))
    assert [f.text for f in root.iter("figcaption")] == ["run trim-hold: FDC's figures"]


@pytest.mark.skipif(shutil.which("chromium") is None, reason="no Chromium on this machine")
def test_chromium_renders_the_page(fdc, run_file, tmp_path):
    out = tmp_path / "page.html"
    assert fdc("report", run_file, "-o", out).code == 0
    shot = tmp_path / "shot.png"
    subprocess.run(["chromium", "--headless", "--disable-gpu", "--no-sandbox",
                    f"--screenshot={shot}", out.as_uri()], check=True, timeout=120)  # fmt: skip
    assert shot.stat().st_size > 10_000
