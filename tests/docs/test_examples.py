"""The examples the documentation points to run, and agree with fdc's own analysis."""

from __future__ import annotations

import re
import runpy
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_the_worked_pitch_hold_design_agrees_with_fdc_margins(capsys):
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.loops import broken_loop, loop_margins

    runpy.run_path(str(ROOT / "docs" / "examples" / "design_pitch_hold.py"), run_name="__main__")
    printed = capsys.readouterr().out
    found = re.search(r"gain margin ([\d.]+) dB at ([\d.]+) rad/s, phase margin ([\d.]+) deg "
                      r"at ([\d.]+) rad/s", printed)  # fmt: skip
    assert found, printed
    gm_db, w180, pm, wc = (float(v) for v in found.groups())
    # the same loop broken in the full nonlinear model (every state, the actuator's limits)
    loaded = read_scenario(ROOT / "scenarios" / "control" / "pitch-attitude-hold.yaml")
    margins = loop_margins(broken_loop(loaded.scenario, loaded.resources, "attitude"))
    assert margins.gain_margin_db == pytest.approx(gm_db, rel=0.05)
    assert margins.phase_crossover == pytest.approx(w180, rel=0.05)
    assert margins.phase_margin_deg == pytest.approx(pm, rel=0.05)
    assert margins.gain_crossover == pytest.approx(wc, rel=0.05)
