"""Checks (`checks:` in scenario files): schema and evaluation on synthetic results."""

import math

import numpy as np
import pytest
from pydantic import TypeAdapter, ValidationError

from fdc_cli.simulation.checks import (
    Check,
    evaluate_checks,
    format_outcomes,
    outcomes_from_json,
    outcomes_json,
)
from fdc_cli.simulation.results import Results

CHECKS = TypeAdapter(list[Check])


def results(members=None, stop_reason="completed"):
    t = np.linspace(0.0, 10.0, 101)
    step = 1.0 - np.exp(-t) * np.cos(2 * t)  # overshoots 1 by about 20 %
    theta = np.radians(5.0) * np.sin(t)
    flag = (t > 8).astype(float)
    shape = (len(t),) if members is None else (members, len(t))
    groups = {
        "states": {"theta": np.broadcast_to(theta, shape).copy(), "V": np.full(shape, 45.0)},
        "outputs": {
            "y": np.broadcast_to(step, shape).copy(),
            "flag": np.broadcast_to(flag, shape).copy(),
        },
    }
    units = {"states": {"theta": "rad", "V": "m/s"}, "outputs": {"y": "1", "flag": "1"}}
    return Results(
        t, groups, members, units=units, metadata={"stop_reason": stop_reason, "complete": True}
    )


def check(**spec):
    return CHECKS.validate_python([spec])[0]


def test_max_abs_in_degrees_and_window():
    r = results()
    ok = evaluate_checks([check(name="a", type="max_abs", signal="theta_deg", limit=5.01)], r)[0]
    assert ok.passed and ok.value == pytest.approx(5.0, abs=1e-3)
    bad = evaluate_checks(
        [check(name="b", type="max_abs", signal="theta_deg", limit=4, window=[0, 2])], r
    )[0]
    assert not bad.passed and "exceeds the limit 4 deg" in bad.message and "4.99" in bad.message


def test_bounds_final_settles_overshoot():
    r = results()
    specs = [
        dict(name="band", type="bounds", signal="V", min=44, max=46),
        dict(name="low", type="bounds", signal="y", min=0.5),
        dict(name="final", type="final", signal="y", min=0.99, max=1.01),
        dict(name="settles", type="settles", signal="y", value=1.0, tolerance=0.01, by=5),
        dict(name="not settled", type="settles", signal="y", value=1.0, tolerance=0.01, by=1),
        dict(
            name="overshoot ok", type="overshoot", signal="y", max_percent=25, target=1, initial=0
        ),
        dict(
            name="overshoot bad", type="overshoot", signal="y", max_percent=10, target=1, initial=0
        ),
    ]
    out = {o.name: o for o in evaluate_checks(CHECKS.validate_python(specs), r)}
    assert out["band"].passed and out["final"].passed and out["settles"].passed
    assert not out["low"].passed and out["low"].value == pytest.approx(0.0)
    assert not out["not settled"].passed
    assert out["overshoot ok"].passed and 15 < out["overshoot ok"].value < 25
    assert not out["overshoot bad"].passed and "exceeds 10 %" in out["overshoot bad"].message


def test_flags_and_stop_reason():
    r = results(stop_reason="stop condition: altitude H below 10 m at t = 3 s")
    specs = [
        dict(name="never", type="never", signal="flag"),
        dict(name="never early", type="never", signal="flag", window=[0, 7]),
        dict(name="always late", type="always", signal="flag", window=[8.5, 10]),
        dict(name="completes", type="stop_reason", expected="completed"),
        dict(name="no guard", type="stop_reason", forbidden=["model validity"]),
    ]
    out = {o.name: o for o in evaluate_checks(CHECKS.validate_python(specs), r)}
    assert not out["never"].passed and "raised at t = 8.1 s" in out["never"].message
    assert out["never early"].passed and out["always late"].passed
    assert not out["completes"].passed and out["no guard"].passed


def test_unknown_signal_is_a_failed_check_with_suggestions():
    out = evaluate_checks(
        [check(name="typo", type="max_abs", signal="thetaa", limit=1)], results()
    )[0]
    assert not out.passed and out.error and "did you mean" in out.message
    out = evaluate_checks([check(name="deg", type="max_abs", signal="V_deg", limit=1)], results())[
        0
    ]
    assert out.error and "not an angle" in out.message


def test_ensemble_reports_the_worst_member():
    r = results(members=3)
    r.groups["states"]["theta"][2] *= 2  # member 2: 10 deg
    out = evaluate_checks([check(name="a", type="max_abs", signal="theta_deg", limit=7)], r)[0]
    assert not out.passed and out.member == 2 and out.failed_members == 1
    assert "1 of 3 members failed" in out.message


def test_nan_samples_are_left_out():
    r = results()
    r.groups["states"]["theta"][50:] = math.nan
    out = evaluate_checks([check(name="a", type="final", signal="theta", min=-1, max=1)], r)[0]
    assert out.passed and "t = 4.9 s" in out.message


def test_outcomes_round_trip_and_format():
    out = evaluate_checks([check(name="a", type="bounds", signal="V", max=40)], results())
    assert outcomes_from_json(outcomes_json(out)) == out
    assert format_outcomes(out).startswith("Checks: 0 passed, 1 failed")


@pytest.mark.parametrize("spec, message", [
    (dict(name="x", type="max_abs", signal="V"), "limit"),
    (dict(name="x", type="bounds", signal="V"), "give min or max"),
    (dict(name="x", type="final", signal="V", min=2, max=1), "min must not exceed max"),
    (dict(name="x", type="stop_reason"), "give expected or forbidden"),
    (dict(name="x", type="nope", signal="V"), "does not match"),
    (dict(name="x", type="max_abs", signal="V", limit=1, window=[5, 1]), "window"),
    (dict(name="x", type="max_abs", signal="V", limit=1, extra=1), "extra"),
])  # fmt: skip
def test_invalid_checks(spec, message):
    with pytest.raises(ValidationError, match=message):
        CHECKS.validate_python([spec])
