"""Pilot input pieces: schema, encoding, the kernel and its numpy twin, against hand values."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from fdc_cli.errors import UsageError
from fdc_cli.simulation.pilot_inputs import (
    CHANNELS,
    COL_AMPLITUDE,
    COL_START,
    N_COLUMNS,
    PIECE_TYPES,
    EncodedInputs,
    InputsSection,
    encode_inputs,
    evaluate_inputs,
    inputs_at,
    pilot_inputs,
    validate_channel_inputs,
)

DEG = math.pi / 180


def encode(**channels) -> EncodedInputs:
    return encode_inputs(InputsSection.model_validate(channels))


def values_at(encoded: EncodedInputs, times, channel="deltae") -> np.ndarray:
    """Kernel values of one channel at the given times, checked against the numpy version."""
    times = np.asarray(times, dtype=float)
    kernel = np.array([inputs_at(encoded, t) for t in times])
    np.testing.assert_allclose(evaluate_inputs(encoded, times), kernel, rtol=0, atol=1e-12)
    return kernel[:, CHANNELS.index(channel)]


def errors_of(data) -> list[tuple[tuple, str]]:
    with pytest.raises(ValidationError) as info:
        InputsSection.model_validate(data)
    return [(e["loc"], e["msg"]) for e in info.value.errors()]


# --- each piece type against a hand calculation ----------------------------------------------


def test_step():
    e = encode(deltae=[{"type": "step", "start": 1.0, "amplitude": 0.1}])
    np.testing.assert_allclose(values_at(e, [0.0, 0.999, 1.0, 5.0, 1e4]), [0, 0, 0.1, 0.1, 0.1])


def test_block_and_pulse_alias():
    for kind in ("block", "pulse"):
        e = encode(deltae=[{"type": kind, "start": 0, "duration": 2, "amplitude_deg": 3}])
        np.testing.assert_allclose(
            values_at(e, [0.0, 1.0, 1.999, 2.0, 3.0]), [3 * DEG, 3 * DEG, 3 * DEG, 0, 0]
        )


def test_doublet():
    e = encode(deltaa=[{"type": "doublet", "start": 1, "half_duration": 0.5, "amplitude": 0.2}])
    np.testing.assert_allclose(
        values_at(e, [0.9, 1.0, 1.4, 1.5, 1.9, 2.0, 3.0], "deltaa"), [0, 0.2, 0.2, -0.2, -0.2, 0, 0]
    )


def test_3211():
    e = encode(deltar=[{"type": "3211", "start": 2, "unit_duration": 1, "amplitude": 1.0}])
    times = [1.9, 2.0, 4.9, 5.0, 6.9, 7.0, 7.9, 8.0, 8.9, 9.0, 20.0]
    np.testing.assert_allclose(values_at(e, times, "deltar"), [0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 0])
    # the YAML spelling `type: 3211` (a number) and the alias are accepted
    for kind in (3211, "3-2-1-1"):
        e2 = encode(deltar=[{"type": kind, "start": 2, "unit_duration": 1, "amplitude": 1.0}])
        np.testing.assert_array_equal(e2.pieces, e.pieces)


def test_ramp():
    e = encode(deltaf=[{"type": "ramp", "start": 1, "duration": 4, "amplitude_deg": 20}])
    np.testing.assert_allclose(
        values_at(e, [0.5, 1.0, 2.0, 5.0, 9.0], "deltaf"), [0, 0, 5 * DEG, 20 * DEG, 20 * DEG]
    )


def test_sine_with_and_without_duration():
    e = encode(
        deltae=[
            {
                "type": "sine",
                "start": 1,
                "amplitude": 2.0,
                "frequency_hz": 0.25,
                "phase_deg": 90,
                "duration": 4,
            }
        ]
    )
    np.testing.assert_allclose(
        values_at(e, [0.5, 1.0, 2.0, 3.0, 4.5, 5.0]),
        [0, 2, 0, -2, 2 * math.cos(math.pi * 1.75), 0],
        atol=1e-12,
    )
    e = encode(deltae=[{"type": "sine", "amplitude": 1.0, "frequency_hz": 1.0}])
    np.testing.assert_allclose(values_at(e, [0.25, 1000.25]), [1, 1], atol=1e-9)


def test_chirp_linear_and_logarithmic():
    piece = {
        "type": "chirp",
        "start": 1,
        "duration": 10,
        "amplitude": 1.0,
        "f0_hz": 0.1,
        "f1_hz": 1.1,
    }
    e = encode(deltae=[piece])
    # linear: phase = 2π (f0 τ + (f1 - f0) τ² / 2T); τ = 5: 2π (0.5 + 1.25) = 2π 1.75
    np.testing.assert_allclose(
        values_at(e, [0.99, 1.0, 6.0, 11.0]), [0, 0, math.sin(2 * math.pi * 1.75), 0], atol=1e-12
    )
    e = encode(deltae=[{**piece, "f1_hz": 1.0, "sweep": "logarithmic"}])
    # logarithmic: phase = 2π f0 T (k^(τ/T) - 1) / ln k with k = 10
    phase = 2 * math.pi * 0.1 * 10 * (10**0.5 - 1) / math.log(10)
    np.testing.assert_allclose(values_at(e, [6.0]), [math.sin(phase)], atol=1e-12)


def test_rate_limited_step_rpm_and_degrees():
    e = encode(n=[{"type": "rate_limited_step", "start": 1, "amplitude": -300, "rate": 100}])
    np.testing.assert_allclose(
        values_at(e, [0.0, 1.0, 2.0, 3.5, 4.0, 10.0], "n"), [0, 0, -100, -250, -300, -300]
    )
    e = encode(deltaf=[{"type": "rate_limited_step", "amplitude_deg": 10, "rate_deg_s": 4}])
    np.testing.assert_allclose(
        values_at(e, [1.0, 2.5, 3.0], "deltaf"), [4 * DEG, 10 * DEG, 10 * DEG]
    )


def test_table_linear_and_hold_with_extrapolation():
    table = {"type": "table", "time": [1, 2, 4], "value": [1.0, 3.0, -1.0]}
    times = [0.0, 1.0, 1.5, 2.0, 3.0, 4.0, 9.0]
    e = encode(pz=[table])
    np.testing.assert_allclose(values_at(e, times, "pz"), [1, 1, 2, 3, 1, -1, -1])
    e = encode(pz=[{**table, "interpolation": "hold"}])
    np.testing.assert_allclose(values_at(e, times, "pz"), [1, 1, 1, 3, 3, -1, -1])
    e = encode(deltae=[{"type": "table", "time": [0], "value_deg": [2]}])
    np.testing.assert_allclose(values_at(e, [-1, 0, 1]), [2 * DEG] * 3)


def test_pieces_add_up_per_channel():
    e = encode(
        deltae=[{"type": "step", "amplitude": 1.0}, {"type": "step", "start": 1, "amplitude": 2.0}],
        pz=[{"type": "step", "amplitude": 5.0}],
    )
    du = np.zeros(6)
    pilot_inputs(2.0, e.pieces, e.table_time, e.table_value, du)
    np.testing.assert_allclose(du, [3, 0, 0, 0, 0, 5])
    assert encode().pieces.shape == (0, N_COLUMNS)
    np.testing.assert_array_equal(evaluate_inputs(encode(), [0.0, 1.0]), np.zeros((2, 6)))


def test_kernel_equals_numpy_for_every_type():
    pieces = {
        "deltae": [
            {"type": "step", "start": 0.3, "amplitude": 0.1},
            {"type": "block", "start": 1, "duration": 2, "amplitude_deg": 3},
            {"type": "doublet", "start": 2, "half_duration": 0.7, "amplitude": -0.05},
        ],
        "deltaa": [
            {"type": "3211", "start": 1.1, "unit_duration": 0.4, "amplitude": 0.03},
            {"type": "sine", "amplitude": 0.01, "frequency_hz": 0.7, "phase_deg": 30},
        ],
        "deltar": [
            {
                "type": "chirp",
                "duration": 8,
                "amplitude": 0.02,
                "f0_hz": 0.2,
                "f1_hz": 2,
                "sweep": "logarithmic",
            },
            {
                "type": "chirp",
                "start": 1,
                "duration": 5,
                "amplitude": 0.02,
                "f0_hz": 3,
                "f1_hz": 0.5,
            },
        ],
        "deltaf": [{"type": "ramp", "start": 0.5, "duration": 3, "amplitude_deg": -10}],
        "n": [{"type": "rate_limited_step", "start": 2, "amplitude": 250, "rate": 80}],
        "pz": [
            {
                "type": "table",
                "time": [0, 1, 3, 3.5],
                "value": [0, 2, 2, -1],
                "interpolation": "hold",
            },
            {"type": "table", "time": [0.5, 2, 7], "value": [1, -2, 0]},
        ],
    }
    e = encode(**pieces)
    times = np.linspace(-1.0, 12.0, 1301)
    kernel = np.array([inputs_at(e, t) for t in times])
    np.testing.assert_allclose(evaluate_inputs(e, times), kernel, rtol=0, atol=1e-12)
    assert np.all(np.abs(kernel).sum(axis=0) > 0)


# --- degrees and channel rules ----------------------------------------------------------------


def test_degrees_are_converted():
    a = encode(deltae=[{"type": "step", "amplitude_deg": 5.0}]).pieces
    b = encode(deltae=[{"type": "step", "amplitude": math.radians(5.0)}]).pieces
    np.testing.assert_allclose(a, b, rtol=1e-15)


@pytest.mark.parametrize(
    "piece, field, hint",
    [
        ({"type": "step", "amplitude_deg": 1}, "amplitude_deg", "give amplitude in rpm"),
        (
            {"type": "rate_limited_step", "amplitude": 1, "rate_deg_s": 1},
            "rate_deg_s",
            "give rate in rpm/s",
        ),
        ({"type": "table", "time": [0], "value_deg": [1]}, "value_deg", "give value in rpm"),
        ({"type": "table", "file": "x.csv", "file_value_deg": True}, "file_value_deg", "rpm"),
    ],
)
def test_degrees_rejected_on_engine_channels(piece, field, hint):
    [(loc, message)] = errors_of({"n": [piece]})
    assert loc == ("n", 0)
    assert message.startswith(f"Value error, {field}: degrees apply only to control-surface")
    assert hint in message


def test_validate_channel_inputs_function():
    section = InputsSection.model_validate({"deltae": [{"type": "step", "amplitude_deg": 1}]})
    assert validate_channel_inputs("deltae", section.deltae) == []
    [(index, field, message)] = validate_channel_inputs("pz", section.deltae)
    assert (index, field) == (0, "amplitude_deg")
    assert "give amplitude in inHg" in message
    [(_, _, message)] = validate_channel_inputs("throttle", section.deltae)
    assert "give amplitude in fractions of full throttle" in message
    with pytest.raises(ValueError, match="unknown channel"):
        validate_channel_inputs("thrust", [])


def test_amplitude_and_amplitude_deg_exclusive():
    [(loc, message)] = errors_of({"deltae": [{"type": "step", "amplitude": 1, "amplitude_deg": 1}]})
    assert loc == ("deltae", 0, "step")  # pydantic puts the union tag in the location
    assert "give amplitude or amplitude_deg, not both" in message
    [(_, message)] = errors_of({"deltae": [{"type": "step"}]})
    assert "give amplitude" in message and "amplitude_deg" in message


def test_unknown_type_lists_the_allowed_types():
    [(loc, message)] = errors_of({"deltae": [{"type": "square", "amplitude": 1}]})
    assert loc == ("deltae", 0)
    assert "unknown input type 'square'" in message
    for kind in PIECE_TYPES:
        assert kind in message
    [(loc, message)] = errors_of({"deltae": [{"amplitude": 1}]})
    assert "no type" in message


@pytest.mark.parametrize(
    "data, text",
    [
        ({"deltae": [{"type": "block", "duration": 0, "amplitude": 1}]}, "greater than 0"),
        ({"deltae": [{"type": "step", "start": -1, "amplitude": 1}]}, "greater than or equal to 0"),
        ({"deltae": [{"type": "sine", "frequency_hz": -1, "amplitude": 1}]}, "greater than 0"),
        ({"deltae": [{"type": "step", "amplitude": "1"}]}, "valid number"),
        ({"deltae": [{"type": "step", "amplitude": float("nan")}]}, "finite number"),
        ({"deltae": [{"type": "step", "amplitude": 1, "lenght": 2}]}, "Extra inputs"),
        ({"thrust": []}, "Extra inputs"),
        ({"deltae": [{"type": "table", "time": [0, 1], "value": [1]}]}, "time has 2 entries"),
        ({"deltae": [{"type": "table", "time": [], "value": []}]}, "at least one point"),
        (
            {"deltae": [{"type": "table", "time": [0], "value": [1], "value_deg": [1]}]},
            "value or value_deg, not both",
        ),
        ({"deltae": [{"type": "table", "time": [0], "value": [1], "file": "a.csv"}]}, "not both"),
        ({"deltae": [{"type": "table"}]}, "give time with value"),
        ({"deltae": [{"type": "table", "time": [0, 1]}]}, "go together"),
    ],
)
def test_invalid_pieces(data, text):
    messages = [message for _, message in errors_of(data)]
    assert any(text in m for m in messages), messages


def test_non_monotonic_table_rejected():
    [(_, message)] = errors_of(
        {"deltae": [{"type": "table", "time": [0, 2, 1], "value": [0, 1, 2]}]}
    )
    assert "time must be strictly increasing: entry 2 (1) is not after entry 1 (2)" in message


# --- tables read from files --------------------------------------------------------------------


def test_table_file_arrays_by_file_name_and_degrees():
    section = InputsSection.model_validate(
        {
            "deltae": [{"type": "table", "file": "de.csv", "file_value_deg": True}],
            "pz": [{"type": "table", "file": "de.csv", "interpolation": "hold"}],
        }
    )
    e = encode_inputs(section, {"de.csv": (np.array([0.0, 1.0, 3.0]), np.array([0.0, 2.0, 2.0]))})
    np.testing.assert_allclose(e.table_time, [0, 1, 3, 0, 1, 3])
    np.testing.assert_allclose(values_at(e, [0.5, 2.0, 5.0]), [DEG, 2 * DEG, 2 * DEG])
    np.testing.assert_allclose(values_at(e, [0.5, 2.0, 5.0], "pz"), [0.0, 2.0, 2.0])


def test_table_file_not_read_is_a_usage_error():
    section = InputsSection.model_validate({"pz": [{"type": "table", "file": "nope.csv"}]})
    with pytest.raises(UsageError, match=r"inputs\.pz\[0\]\.file: the table file 'nope.csv'"):
        encode_inputs(section)
    with pytest.raises(UsageError, match=r"tables read: 'other\.csv'"):
        encode_inputs(section, {"other.csv": (np.zeros(1), np.zeros(1))})


# --- ensembles ----------------------------------------------------------------------------------


def test_locate_and_member_variation():
    e = encode(
        deltae=[{"type": "block", "start": 1, "duration": 2, "amplitude_deg": 3}],
        n=[{"type": "step", "amplitude": 100}],
    )
    row, column, factor = e.locate("deltae", 0, "amplitude_deg")
    assert (row, column, factor) == (0, COL_AMPLITUDE, DEG)
    assert e.locate("n", 0, "start") == (1, COL_START, 1.0)
    with pytest.raises(KeyError, match="allowed: start, amplitude"):
        e.locate("n", 0, "amplitude_deg")
    with pytest.raises(KeyError, match=r"inputs.deltaa\[0\]"):
        e.row_of("deltaa", 0)
    members = e.for_members(3)
    assert members.shape == (3, 2, N_COLUMNS)
    members[:, row, column] = np.array([1.0, 2.0, 4.0]) * factor
    du = np.zeros(6)
    pilot_inputs(1.5, members[2], e.table_time, e.table_value, du)
    np.testing.assert_allclose(du, [4 * DEG, 0, 0, 0, 100, 0])
    shifted = e.with_value(row, COL_START, 5.0)
    assert inputs_at(shifted, 1.5)[0] == 0.0 and e.pieces[row, COL_START] == 1.0


# --- properties ---------------------------------------------------------------------------------


def _integral(encoded, t_end, channel="deltae", samples=200_001):
    times = np.linspace(0.0, t_end, samples)
    values = evaluate_inputs(encoded, times)[:, CHANNELS.index(channel)]
    return np.trapz(values, times) if hasattr(np, "trapz") else np.trapezoid(values, times)


@settings(max_examples=30, deadline=None)
@given(start=st.floats(0, 5), half=st.floats(0.05, 3), amplitude=st.floats(-1, 1))
def test_doublet_has_zero_mean(start, half, amplitude):
    e = encode(
        deltae=[{"type": "doublet", "start": start, "half_duration": half, "amplitude": amplitude}]
    )
    t_end = start + 2 * half + 1
    step = t_end / 200_000
    assert abs(_integral(e, t_end)) <= 4 * abs(amplitude) * step + 1e-12


@settings(max_examples=30, deadline=None)
@given(start=st.floats(0, 5), dt=st.floats(0.05, 2), amplitude=st.floats(-1, 1))
def test_3211_integral_is_one_unit(start, dt, amplitude):
    """+3 -2 +1 -1: the 3-2-1-1 does NOT have zero mean; its integral is A Δt."""
    e = encode(
        deltae=[{"type": "3211", "start": start, "unit_duration": dt, "amplitude": amplitude}]
    )
    t_end = start + 7 * dt + 1
    step = t_end / 200_000
    assert abs(_integral(e, t_end) - amplitude * dt) <= 8 * abs(amplitude) * step + 1e-12


def _zero_crossings(times, values):
    sign_change = np.nonzero(np.signbit(values[:-1]) != np.signbit(values[1:]))[0]
    t0, t1 = times[sign_change], times[sign_change + 1]
    v0, v1 = values[sign_change], values[sign_change + 1]
    return t0 - v0 * (t1 - t0) / (v1 - v0)


@settings(max_examples=30, deadline=None)
@given(
    f0=st.floats(0.1, 1.0),
    ratio=st.floats(1.5, 5.0),
    cycles=st.floats(2.0, 20.0),
    sweep=st.sampled_from(["linear", "logarithmic"]),
)
def test_chirp_zero_crossings_accelerate(f0, ratio, cycles, sweep):
    f1, duration = f0 * ratio, cycles / f0
    e = encode(
        deltae=[
            {
                "type": "chirp",
                "duration": duration,
                "amplitude": 1.0,
                "f0_hz": f0,
                "f1_hz": f1,
                "sweep": sweep,
            }
        ]
    )
    dt = 1.0 / (400.0 * f1)
    times = np.arange(dt / 2, duration, dt)
    crossings = _zero_crossings(times, evaluate_inputs(e, times)[:, 0])
    gaps = np.diff(crossings)
    assert len(gaps) >= 3
    assert np.all(np.diff(gaps) < 0.0)  # each half period shorter than the one before
    # the half periods span (nearly) 1/2f0 ... 1/2f1
    assert gaps[0] <= 0.5 / f0 and gaps[-1] >= 0.5 / f1 * 0.999
