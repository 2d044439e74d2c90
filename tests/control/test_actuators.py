"""Actuators between control outputs and the aircraft's inputs: first order with a rate limit
and position limits, second order; the increment they add reaches the aircraft.

The commands are references (a control output may name one), so the actuator's motion does
not depend on the aircraft's response; the deflections are small (a few degrees, 3 s).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.units import DEG

from .harness import assert_matches, run, step_response_second_order

H = 0.01

ACTUATED = {
    "start": "zero",  # the actuators start at 0: the commands are steps at t = 0
    "references": {
        "e_cmd": {"initial_deg": 2.0},
        "a_cmd": {"initial_deg": -2.0},
        "r_cmd": {"initial_deg": 1.0},
        "f_cmd": {"initial_deg": 1.0},
    },
    "outputs": {"deltae": "e_cmd", "deltaa": "a_cmd", "deltar": "r_cmd", "deltaf": "-f_cmd"},
    "actuators": {
        "deltae": {"type": "first_order", "time_constant": 0.1, "rate_limit_deg_s": 5.0},
        "deltaa": {"type": "first_order", "time_constant": 0.2, "limits_deg": [-1.5, 1.0]},
        "deltar": {"type": "second_order", "natural_frequency_hz": 2.0, "damping": 0.6},
        # deltaf: no actuator, the command is added directly
    },
}


@pytest.fixture(scope="module")
def r():
    return run(ACTUATED, record=["inputs", "control"])


def test_first_order_actuator_with_rate_limit(r):
    # ẋ = clip((2° - x)/0.1, ±5°/s): at 5°/s until 2° - x = 0.5° (t = 0.3 s), then the lag
    t = r.time

    def expected(t):
        return DEG * np.where(t < 0.3, 5.0 * t, 2.0 - 0.5 * np.exp(-(t - 0.3) / 0.1))

    assert np.all(r["deltae_command"] == 2.0 * DEG)
    applied = r["deltae_applied"]
    assert_matches(t, applied, expected, 1e-6 * DEG)
    slope = np.diff(applied) / H
    assert slope[t[:-1] < 0.29] == pytest.approx(5.0 * DEG, abs=1e-12)
    assert np.all(slope <= 5.0 * DEG * (1 + 1e-12))


def test_first_order_actuator_with_position_limits(r):
    # -2 (1 - exp(-t/0.2)) deg, held at the lower limit -1.5 deg from t = 0.2 ln 4
    t = r.time
    assert np.all(r["deltaa_command"] == -2.0 * DEG)
    applied = r["deltaa_applied"]

    def expected(t):
        return DEG * np.maximum(-2.0 * (1.0 - np.exp(-t / 0.2)), -1.5)

    assert_matches(t, applied, expected, 1e-6 * DEG, shift=H)
    assert applied.min() == pytest.approx(-1.5 * DEG, abs=1e-15)
    assert np.all(applied[t > 0.2 * math.log(4.0) + H] == applied.min())


def test_second_order_actuator(r):
    # ω = 4π rad/s: RK4's error is about (h ω)⁴/120 = 2e-6 of the step
    t = r.time
    expected = step_response_second_order(t, 4.0 * math.pi, 0.6, DEG)
    assert_matches(t, r["deltar_applied"], lambda t: expected, 5e-6 * DEG)


def test_direct_output_and_the_increment_reaches_the_aircraft(r):
    assert np.all(r["deltaf_command"] == -1.0 * DEG)
    assert np.all(r["deltaf_applied"] == -1.0 * DEG)
    for name in ("deltae", "deltaa", "deltar"):
        assert r[f"{name}_applied"][0] == 0.0  # start: zero
    # the aircraft's inputs are its trim values plus the applied increments
    trim = {name: r[name][0] - r[f"{name}_applied"][0] for name in ("deltae", "deltaa", "deltar",
                                                                      "deltaf")}  # fmt: skip
    for name, value in trim.items():
        assert r[name] == pytest.approx(value + r[f"{name}_applied"], abs=1e-15)


def test_steady_start_puts_the_actuators_at_their_commands():
    control = {
        "references": {
            "e_cmd": {
                "initial_deg": 1.0,
                "pieces": [{"type": "step", "start": 1.0, "amplitude_deg": 1.0}],
            },
        },
        "outputs": {"deltae": "e_cmd"},
        "actuators": {"deltae": {"type": "first_order", "time_constant": 0.1}},
    }
    r = run(control, duration=2.0)
    t = r.time

    def expected(t):
        return DEG * (1.0 + np.where(t < 1.0, 0.0, 1.0 - np.exp(-(t - 1.0) / 0.1)))

    assert r["deltae_applied"][0] == pytest.approx(1.0 * DEG, abs=1e-15)
    assert_matches(t, r["deltae_applied"], expected, 1e-6 * DEG, shift=H)
