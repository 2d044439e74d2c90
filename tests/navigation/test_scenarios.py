"""The bundled navigation scenarios show what their comments say (signals evaluated on the
recorded states of a run, as the engine records them under navigation/<aid>)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from fdc_cli.model.signals import STATE_NAMES
from fdc_cli.navigation import NavaidsSection, encode_navaids, navigation_signals

from ..conftest import ROOT


def run(name: str):
    from fdc_cli import simulate
    from fdc_cli.simulation.scenario import Scenario

    data = yaml.safe_load((ROOT / "scenarios" / f"{name}.yaml").read_text())
    section = NavaidsSection.model_validate(data.pop("navaids"))
    scenario = Scenario.model_validate(data)
    results = simulate(scenario)
    X = np.stack([results.groups["states"][n] for n in STATE_NAMES], axis=-1)
    encoded = encode_navaids(section, X[0])
    nav = navigation_signals(encoded, results.time, X, scenario.seed, scenario.time.step)
    return results.time, nav


def test_straight_in_stays_near_zero():
    _, nav = run("ils-straight-in")
    s = nav["RWY27"]
    assert np.abs(s["i_loc"]).max() < 15.0 and np.abs(s["i_gs"]).max() < 25.0
    assert not (s["loc_flag"] | s["gs_flag"] | s["loc_saturated"] | s["gs_saturated"]).any()
    assert nav["RWY27-DME"]["dme_nm"][0] == pytest.approx(3.1, abs=0.05)


def test_offset_approach_saturates_and_flags():
    t, nav = run("ils-offset-approach")
    s = nav["RWY27"]
    assert s["i_loc"][0] == -150.0 and s["i_loc"][-1] == 150.0
    assert s["gs_saturated"].all() and s["i_gs_unsat"].min() > 150.0
    assert not s["gs_flag"][0] and s["gs_flag"][-1]
    crossing = t[np.flatnonzero(np.diff(np.sign(s["yf"])))[0]]
    assert 45.0 < crossing < 65.0


def test_vor_overflight_to_from_and_cone():
    t, nav = run("vor-overflight")
    s = nav["SPY"]
    flips = np.flatnonzero(np.diff(s["to_flag"].astype(int)))
    assert len(flips) == 1 and s["to_flag"][0] and not s["to_flag"][-1]
    assert 125.0 < t[flips[0]] < 140.0
    cone = t[s["cone_flag"]]
    assert cone[0] < t[flips[0]] < cone[-1] and 25.0 < cone[-1] - cone[0] < 40.0
    assert np.abs(np.degrees(s["Gamma_vor"])).max() < 2.0
    assert math.degrees(s["QDR"][0]) == pytest.approx(270.0, abs=1.5)
    assert math.degrees(s["QDR"][-1]) == pytest.approx(90.0, abs=1.5)
    assert s["dme"].min() == pytest.approx(600.0, abs=5.0)
