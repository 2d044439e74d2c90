"""`fdc margins` (loop margins of a scenario's control laws) and the control-law states in
`fdc linearize --scenario`."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fdc_cli.analysis.margins import loop_margins
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation.loops import broken_loop

from ..conftest import ROOT
from ..simulation.loop_scenarios import ANALYTIC, ANALYTIC_GAIN, DAMPER, write

PITCH_HOLD = ROOT / "scenarios" / "control" / "pitch-attitude-hold.yaml"


@pytest.fixture(scope="module")
def damper_file(tmp_path_factory):
    return write(DAMPER, tmp_path_factory.mktemp("margins") / "damper.yaml")


def test_table(fdc, damper_file):
    result = fdc("margins", damper_file, "--loop", "deltae", "--loop", "q_sensor")
    assert result.code == 0, result.err
    loaded = read_scenario(damper_file)
    m = loop_margins(broken_loop(loaded.scenario, loaded.resources, "deltae"))
    lines = result.out.splitlines()
    rows = [line.split() for line in lines if line.startswith(("deltae", "q_sensor"))]
    assert [r[0] for r in rows] == ["deltae", "q_sensor"]
    for row in rows:
        values = [float(v) for v in row[1:]]
        expected = [m.gain_margin_db, m.phase_crossover, m.phase_margin_deg, m.gain_crossover,
                    m.delay_margin]  # fmt: skip
        assert values == pytest.approx(expected, rel=1e-3)
    assert "at t = 0 s" in result.out and "GM [dB]" in result.out


def test_json_at_a_time_and_default_loops(fdc):
    result = fdc("margins", PITCH_HOLD, "--at", "3", "--json")
    assert result.code == 0, result.err
    data = json.loads(result.out)
    assert data["time"] == pytest.approx(3.0)
    (row,) = data["loops"]  # default: every input the section drives
    assert row["loop"] == "deltae" and row["signal"] == "elevator"
    assert row["break_input"] == "break_in"
    assert row["gain_margin"] == "inf" and row["phase_crossover_rad_s"] is None
    assert 45.0 < row["phase_margin_deg"] < 120.0 and row["delay_margin_s"] > 0.0
    assert row["delay_margin_s"] == pytest.approx(
        math.radians(row["phase_margin_deg"]) / row["gain_crossover_rad_s"], rel=1e-9
    )


def test_analytic_loop_json(fdc, tmp_path):
    path = write(ANALYTIC, tmp_path / "lags.yaml")
    result = fdc("margins", path, "--loop", "y3", "--json")
    assert result.code == 0, result.err
    (row,) = json.loads(result.out)["loops"]
    assert row["gain_margin"] == pytest.approx(8.0 / ANALYTIC_GAIN, rel=1e-7)
    assert row["phase_crossover_rad_s"] == pytest.approx(math.sqrt(3.0), rel=1e-7)


def test_plots(fdc, damper_file, tmp_path):
    png, pdf = tmp_path / "bode.png", tmp_path / "bode.pdf"
    assert fdc("margins", damper_file, "--loop", "deltae", "--plot", png).code == 0
    assert png.stat().st_size > 10_000
    args = ("--loop", "deltae", "--loop", "damper", "--plot", pdf)
    assert fdc("margins", damper_file, *args).code == 0
    data = pdf.read_bytes()
    assert data.count(b"/Type /Page") - data.count(b"/Type /Pages") == 2  # a page per loop


def test_errors(fdc, damper_file):
    result = fdc("margins", damper_file, "--loop", "elevator")
    assert result.code == 2
    assert "unknown loop 'elevator'" in result.err and "deltae, q_sensor, damper" in result.err
    result = fdc("margins", ROOT / "scenarios" / "oloop1-elevator-block.yaml")
    assert result.code == 2 and "no control section" in result.err
    assert fdc("margins", damper_file, "--plot", "bode.gif").code == 2
    assert fdc("margins", damper_file, "--at", "500").code == 2
    assert fdc("margins", "missing.yaml").code == 2


def test_linearize_includes_the_control_states(fdc, tmp_path):
    # three unit lags closed by k: the closed-loop poles are the roots of (s + 1)^3 + k,
    # modes of the controller alone, named after its states
    path = write(ANALYTIC, tmp_path / "lags.yaml")
    result = fdc("linearize", "--scenario", path, "--at", "1", "--json")
    assert result.code == 0, result.err
    data = json.loads(result.out)
    assert {"control_y1.x0", "control_y2.x0", "control_y3.x0"} <= set(data["states"])
    control = [m for m in data["modes"] if m["name"].startswith("control: ")]
    roots = np.roots([1.0, 3.0, 3.0, 1.0 + ANALYTIC_GAIN])
    expected = sorted((r for r in roots if r.imag >= 0), key=lambda r: r.real)
    found = sorted((complex(*m["eigenvalue"]) for m in control), key=lambda r: r.real)
    assert len(found) == 2
    assert np.allclose(found, expected, atol=1e-6)
    table = fdc("linearize", "--scenario", path, "--at", "1")
    assert "control: y" in table.out
