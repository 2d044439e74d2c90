"""The ground stop, the initial altitude's validation, and the warnings of a run that leaves
the model's valid airspeed band or an input's limits."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdc_cli import simulate
from fdc_cli.errors import InputFileError, UsageError
from fdc_cli.model.aircraft import Envelope
from fdc_cli.simulation.validity import envelope_warnings

DIVE = {
    "initial": {"state": {"H": 30, "theta": -0.3}},
    "time": {"duration": 20, "step": 0.01, "output_interval": 0.01},
}


def test_a_run_stops_at_the_ground_as_a_model_validity_stop():
    results = simulate(DIVE)
    assert results.metadata["complete"] is False
    assert "below the ground at 0 m" in results.metadata["stop_reason"]
    assert results.metadata["stop_reason"].startswith("model validity")
    H = results["H"]
    assert H[-1] < 0 and H[-2] >= 0  # stopped on the first sample below the ground
    assert results.time[-1] < 10


def test_the_ground_is_configurable_and_can_be_switched_off():
    higher = simulate({**DIVE, "stop": {"ground": 20}})
    assert "below the ground at 20 m" in higher.metadata["stop_reason"]
    assert 19 < higher["H"][-1] < 20
    off = simulate({**DIVE, "stop": {"ground": None}, "time": {"duration": 3, "step": 0.01}})
    assert "ground" not in off.metadata["stop_reason"]
    assert np.min(off["H"]) < 0


def test_an_initial_state_below_the_ground_or_outside_the_atmosphere_is_invalid(tmp_path):
    path = tmp_path / "s.yaml"
    for text, expected in (
        ("initial:\n  state:\n    H: -500\ntime: {duration: 1}\n", "below the ground"),
        ("initial:\n  state:\n    H: 12000\ntime: {duration: 1}\n", "outside the atmosphere"),
        (
            "initial:\n  state:\n    H: 100\nstop: {ground: 200}\ntime: {duration: 1}\n",
            "below the ground (stop.ground 200 m)",
        ),
    ):
        path.write_text(text)
        with pytest.raises(InputFileError) as info:
            simulate(path)
        (problem,) = info.value.problems
        assert (problem.line, problem.field) == (3, "initial.state.H")
        assert expected in problem.message


def test_a_trimmed_initial_condition_below_the_ground_is_refused():
    with pytest.raises(UsageError, match="below the ground"):
        simulate(
            {
                "initial": {"trim": {"speed": 45, "altitude": 300}},
                "stop": {"ground": 500},
                "time": {"duration": 1},
            }
        )


def test_inputs_outside_the_aircraft_s_limits_are_warned_about_once_each():
    results = simulate(
        {
            "initial": {"state": {"H": 1000}, "inputs": {"deltae": np.radians(30)}},
            "time": {"duration": 0.2, "step": 0.01},
        }
    )
    warnings = json.loads(results.metadata["warnings"])
    (elevator,) = [w for w in warnings if "deltae" in w]
    assert "-25° to 20°" in elevator and "t = 0 s" in elevator and "reached 30°" in elevator


def test_envelope_warnings_give_the_first_exceedance_and_the_farthest_value():
    envelope = Envelope(airspeed_valid=(35.0, 55.0), input_limits={"n": (1500.0, 2300.0)})
    time = np.arange(5.0)
    groups = {
        "states": {"V": np.array([45.0, 54.0, 56.0, 58.0, 57.0])},
        "inputs": {"n": np.array([[1800.0] * 5, [1800.0, 1800.0, 1800.0, 1400.0, 1800.0]])},
    }
    units = {"inputs": {"n": "rpm"}}
    airspeed, rpm = envelope_warnings(time, groups, units, envelope)
    assert "35–55 m/s at t = 2 s (reached 58 m/s)" in airspeed
    assert "1500 rpm to 2300 rpm at t = 3 s (reached 1400 rpm)" in rpm
    inside = {"states": {"V": np.full(5, 45.0)}, "inputs": {"n": np.full(5, 1800.0)}}
    assert envelope_warnings(time, inside, units, envelope) == []


def test_fdc_sim_prints_each_warning_on_stderr(fdc, tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("initial: {state: {H: 1000}, inputs: {n: 1000}}\ntime: {duration: 0.2}\n")
    result = fdc("sim", path, "-o", tmp_path / "s.h5", "-q")
    lines = [line for line in result.err.splitlines() if "warning" in line]
    assert lines == [
        "fdc: warning: input n left its limits 1500 rpm to 2300 rpm at t = 0 s (reached 1000 rpm)"
    ]
