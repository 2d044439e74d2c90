"""The exponential frequency sweep (sine_sweep) against Tischler & Remple's formula.

Tischler & Remple, Aircraft and Rotorcraft System Identification, 2nd ed. 2012, ch. 5:
ω(t) = ω_min + K (ω_max - ω_min), K = C2 (exp(C1 t/T) - 1), C1 = 4.0, C2 = 0.0187. The
expected values below come from that formula (integrated numerically where a phase is
needed) or from hand calculation, never from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError
from scipy.integrate import quad

from fdc_cli import simulate
from fdc_cli.errors import InputFileError
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation.pilot_inputs import (
    InputsSection,
    encode_inputs,
    evaluate_inputs,
    inputs_at,
)
from fdc_cli.simulation.pilot_inputs.kernel import sweep_phase
from fdc_cli.simulation.pilot_inputs.twin import sweep_phases
from fdc_cli.simulation.scenario import Scenario

from ...conftest import ROOT

C1, C2 = 4.0, 0.0187
DEG = math.pi / 180


def frequency_hz(t, T, f_min, f_max):
    """The published instantaneous frequency [Hz] at t [s] after the start."""
    return f_min + C2 * (math.exp(C1 * t / T) - 1.0) * (f_max - f_min)


def phase_by_quadrature(t, T, f_min, f_max):
    """θ(t) = ∫0^t ω dt [rad], integrated numerically (independent of the closed form)."""
    value, _ = quad(frequency_hz, 0.0, t, args=(T, f_min, f_max), epsabs=1e-13, epsrel=1e-13)
    return 2.0 * math.pi * value


def sweep(**fields) -> dict:
    piece = {"type": "sine_sweep", "duration": 60, "f_min_hz": 0.1, "f_max_hz": 2.0}
    piece["amplitude_deg"] = 1.0
    return {**piece, **fields}


def encode(**channels):
    return encode_inputs(InputsSection.model_validate(channels))


def errors_of(piece) -> list[str]:
    with pytest.raises(ValidationError) as info:
        InputsSection.model_validate({"deltae": [piece]})
    return [e["msg"] for e in info.value.errors()]


# --- the phase and its frequency ----------------------------------------------------------------


@pytest.mark.parametrize("T, f_min, f_max", [(60.0, 0.1, 2.0), (20.0, 0.5, 8.0), (90, 0.05, 1)])
def test_frequency_from_the_phase_equals_the_formula(T, f_min, f_max):
    h = 1e-5
    for t in np.linspace(0.0, T, 41):
        for phase in (sweep_phase, sweep_phases):
            rate = (phase(t + h, T, f_min, f_max) - phase(t - h, T, f_min, f_max)) / (2 * h)
            assert rate / (2 * math.pi) == pytest.approx(frequency_hz(t, T, f_min, f_max), rel=2e-8)


@pytest.mark.parametrize("t", [0.0, 0.7, 13.0, 42.5, 60.0])
def test_closed_form_phase_equals_the_integral_of_the_frequency(t):
    assert sweep_phase(t, 60.0, 0.1, 2.0) == pytest.approx(
        phase_by_quadrature(t, 60.0, 0.1, 2.0), rel=1e-12, abs=1e-13
    )


def test_frequency_at_the_start_and_the_end_by_hand():
    T, h = 60.0, 1e-5

    def frequency(t):
        return (
            (sweep_phase(t + h, T, 0.1, 2.0) - sweep_phase(t - h, T, 0.1, 2.0))
            / (2 * h)
            / 2
            / math.pi
        )

    assert frequency(0.0) == pytest.approx(0.1, rel=1e-8)  # ω(0) = ω_min
    # ω(T) = ω_min + C2 (e^4 - 1)(ω_max - ω_min); e^4 = 54.598150033144; 0.0187 × 53.598150033
    # = 1.0022854056, × 1.9 Hz = 1.9043422707 Hz, + 0.1 Hz
    assert frequency(T) == pytest.approx(2.0043422707, rel=1e-8)
    assert frequency(T) == pytest.approx(2.0, rel=2.5e-3)  # ≈ ω_max, 0.23 % of the range above


def test_zero_crossings_count_the_half_cycles():
    # θ(T)/2π = f_min T + C2 Δf (T/C1 (e^4 - 1) - T) = 6 + 0.03553 × 743.97225 = 32.4333 cycles:
    # 64 sign changes inside the sweep (the start, θ = 0, is not a crossing)
    e = encode(deltae=[sweep(start=2.0)])
    times = np.linspace(0.0, 70.0, 1_400_001)
    values = evaluate_inputs(e, times)[:, 0]
    inside = values[(times > 2.0) & (times < 62.0)]
    assert np.count_nonzero(np.signbit(inside[:-1]) != np.signbit(inside[1:])) == 64
    assert np.max(np.abs(values)) == pytest.approx(DEG, rel=1e-6)


# --- the signal ---------------------------------------------------------------------------------


def test_zero_outside_the_window():
    e = encode(deltae=[sweep(start=5.0, duration=10.0)])
    outside = [0.0, 2.5, 4.999999, 15.0, 15.5, 100.0]
    np.testing.assert_array_equal(evaluate_inputs(e, outside), np.zeros((6, 6)))
    np.testing.assert_array_equal([inputs_at(e, t) for t in outside], np.zeros((6, 6)))


def test_value_and_fades_against_the_formula():
    T, fade_in, fade_out, start = 20.0, 4.0, 5.0, 3.0
    e = encode(deltae=[sweep(start=start, duration=T, fade_in=fade_in, fade_out=fade_out)])
    for tau, taper in [(1.0, 0.25), (3.0, 0.75), (4.0, 1.0), (10.0, 1.0), (17.5, 0.5), (19.0, 0.2)]:
        expected = DEG * taper * math.sin(phase_by_quadrature(tau, T, 0.1, 2.0))
        assert inputs_at(e, start + tau)[0] == pytest.approx(expected, rel=1e-10, abs=1e-15)


def test_compiled_kernel_equals_the_numpy_twin():
    e = encode(
        deltae=[sweep(start=1.5, duration=30, fade_in=3, fade_out=2)],
        deltaa=[sweep(duration=12, f_min_hz=0.3, f_max_hz=4.0)],
        n=[{"type": "sine_sweep", "amplitude": 50, "duration": 8, "f_min_hz": 1, "f_max_hz": 3}],
    )
    times = np.linspace(-1.0, 35.0, 7201)
    kernel = np.array([inputs_at(e, t) for t in times])
    np.testing.assert_allclose(evaluate_inputs(e, times), kernel, rtol=0, atol=1e-12)
    assert np.all(np.abs(kernel[:, [0, 1, 4]]).max(axis=0) > 0.5 * np.array([DEG, DEG, 50]))


def test_sweep_fields_can_be_varied():
    e = encode(deltae=[sweep(fade_in=2)])
    row, column, factor = e.locate("deltae", 0, "f_max_hz")
    assert factor == 1.0 and e.pieces[row, column] == 2.0
    assert e.locate("deltae", 0, "amplitude_deg")[2] == DEG
    assert e.pieces[row, e.locate("deltae", 0, "fade_in")[1]] == 2.0


def test_a_simulated_elevator_sweep_records_the_formula():
    T, start = 8.0, 1.0
    piece = sweep(start=start, duration=T, f_min_hz=0.2, f_max_hz=1.5, fade_in=1.0, fade_out=1.0)
    scenario = Scenario.model_validate(
        {
            "initial": {"trim": {"speed": 45, "altitude": 609.6}},
            "time": {"duration": 10, "step": 0.01, "output_interval": 0.05},
            "inputs": {"deltae": [piece]},
            "record": ["states", "inputs"],
        }
    )
    r = simulate(scenario)
    trim = r["deltae"][0]
    expected = []
    for t in r.time:
        tau = t - start
        if 0.0 <= tau < T:
            taper = min(1.0, tau / 1.0, (T - tau) / 1.0)
            expected.append(DEG * taper * math.sin(phase_by_quadrature(tau, T, 0.2, 1.5)))
        else:
            expected.append(0.0)
    np.testing.assert_allclose(r["deltae"] - trim, expected, rtol=0, atol=1e-12)
    assert np.ptp(r["q"]) > 0.01  # the aircraft pitches in answer


def test_bundled_scenario_is_a_01_to_2_hz_elevator_sweep():
    scenario = read_scenario(ROOT / "scenarios" / "elevator-frequency-sweep.yaml").scenario
    [piece] = scenario.inputs.deltae
    assert (piece.type, piece.f_min_hz, piece.f_max_hz) == ("sine_sweep", 0.1, 2.0)
    assert piece.duration == 60 and scenario.time.duration >= piece.start + piece.duration


# --- bad input ----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "fields, text",
    [
        ({"f_max_hz": 0.1}, "f_max_hz (0.1) must be greater than f_min_hz (0.1)"),
        ({"f_max_hz": 0.05}, "f_max_hz (0.05) must be greater than f_min_hz (0.1)"),
        (
            {"duration": 10, "fade_in": 6, "fade_out": 5},
            "fade_in + fade_out (6 s + 5 s) must fit within the duration (10 s)",
        ),
        ({"fade_in": -1}, "greater than or equal to 0"),
        ({"duration": 0}, "greater than 0"),
        ({"f_min_hz": 0}, "greater than 0"),
        ({"f_min_hz": "0.1"}, "valid number"),
        ({"amplitude": 0.01}, "give amplitude or amplitude_deg, not both"),
        ({"chirp": "linear"}, "Extra inputs"),
    ],
)
def test_bad_fields_give_clear_messages(fields, text):
    messages = errors_of(sweep(**fields))
    assert any(text in m for m in messages), messages


def test_missing_field_and_degrees_on_engine_channels():
    piece = sweep()
    del piece["f_max_hz"]
    assert "Field required" in errors_of(piece)
    with pytest.raises(ValidationError, match="give amplitude in rpm"):
        InputsSection.model_validate({"n": [sweep()]})


def test_bad_sweep_in_a_file_names_file_line_and_field(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(
        "aircraft: beaver\n"
        "initial:\n  trim: {speed: 45, altitude: 609.6}\n"
        "time: {duration: 40}\n"
        "inputs:\n"
        "  deltae:\n"
        "    - {type: sine_sweep, duration: 30, f_min_hz: 2, f_max_hz: 0.1, amplitude_deg: 1}\n"
    )
    with pytest.raises(InputFileError) as info:
        read_scenario(path)
    [problem] = info.value.problems
    assert (problem.file, problem.line) == (str(path), 7)
    assert problem.field == "inputs.deltae[0]"
    assert "f_max_hz (0.1) must be greater than f_min_hz (2)" in problem.message
