"""Trim against the reference results of spec 08 and the kinematic constraints of 06 §6.1."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.analysis import TrimCondition, sweep, trim, true_airspeed
from fdc_cli.errors import TrimError, UsageError
from fdc_cli.model.airdata import air_data
from fdc_cli.model.atmosphere import atmosphere

RECOMPUTED_82 = {
    "alpha": 0.12602600,
    "beta": -0.01371276,
    "deltae": -0.02899430,
    "deltaa": 0.00929037,
    "deltar": -0.04415557,
    "pz": 22.657375,
}
RECOMPUTED_83 = {
    "alpha": 0.11775738,
    "beta": -0.01332046,
    "deltae": -0.02326464,
    "deltaa": 0.00933795,
    "deltar": -0.04352809,
    "pz": 23.575372,
}


def _values(result):
    return {**result.state, **result.inputs}


@pytest.mark.parametrize("altitude, expected", [(609.6, RECOMPUTED_82), (0.0, RECOMPUTED_83)])
def test_level_trim_matches_recomputed_reference(beaver, altitude, expected):
    result = trim(beaver, TrimCondition(speed=45.0, altitude=altitude))
    values = _values(result)
    for name, value in expected.items():
        assert values[name] == pytest.approx(value, abs=1e-6), name
    assert values["theta"] == pytest.approx(values["alpha"], abs=1e-12)  # level: θ = α
    assert result.residual_norm <= 1e-10
    assert result.converged and result.warnings == []
    assert values["n"] == 1800.0 and values["deltaf"] == 0.0


def test_fdc12_check_case_pz_fixed_gamma_free(beaver):
    result = trim(beaver, TrimCondition(speed=35.0, altitude=0.0, pz=20.0))
    assert math.degrees(result.gamma) == pytest.approx(-1.11, abs=0.005)
    assert result.x[1] == pytest.approx(0.21127, abs=1e-5)
    assert result.x[7] == pytest.approx(0.19187, abs=1e-5)
    assert result.u[0] == pytest.approx(-0.09309, abs=1e-5)
    assert result.u[5] == 20.0
    assert result.residual_norm <= 1e-10


def test_default_is_level_flight_not_fdc_descent(beaver):
    result = trim(beaver)
    assert abs(result.xdot[11]) < 1e-12  # γ = 0 by default, pz solved
    assert result.u[5] != 20.0


def _euler_rates(x):
    p, q, r, theta, phi = x[3], x[4], x[5], x[7], x[8]
    psidot = (q * math.sin(phi) + r * math.cos(phi)) / math.cos(theta)
    thetadot = q * math.cos(phi) - r * math.sin(phi)
    phidot = p + psidot * math.sin(theta)
    return psidot, thetadot, phidot


def _climb_rate(x):
    """Ḣ from the body velocity and the Euler angles (wind zero), independently of the model."""
    V, alpha, beta, theta, phi = x[0], x[1], x[2], x[7], x[8]
    u = V * math.cos(alpha) * math.cos(beta)
    v = V * math.sin(beta)
    w = V * math.sin(alpha) * math.cos(beta)
    return (
        u * math.sin(theta)
        - v * math.sin(phi) * math.cos(theta)
        - w * math.cos(phi) * math.cos(theta)
    )


@pytest.mark.parametrize("altitude", [0.0, 2000.0])
def test_coordinated_turn(beaver, altitude):
    rate = math.radians(6.0)
    result = trim(beaver, TrimCondition(speed=45.0, altitude=altitude, turn_rate=rate))
    psidot, thetadot, phidot = _euler_rates(result.x)
    assert psidot == pytest.approx(rate, abs=1e-12)
    assert result.xdot[6] == pytest.approx(rate, abs=1e-12)
    assert abs(thetadot) < 1e-12 and abs(phidot) < 1e-12
    assert abs(_climb_rate(result.x)) < 1e-9
    outputs = beaver.outputs(result.x, result.u)
    assert abs(outputs["Ay"]) < 1e-9  # zero lateral specific force: g(H) in the formula
    assert result.x[8] > math.radians(20)  # right turn, right bank
    assert result.residual_norm <= 1e-10


def test_turn_by_radius_climbing(beaver):
    V, R, gamma = 45.0, -600.0, math.radians(3.0)
    result = trim(beaver, TrimCondition(speed=V, altitude=500.0, radius=R, gamma=gamma))
    assert result.xdot[6] == pytest.approx(V / R, abs=1e-12)
    assert _climb_rate(result.x) == pytest.approx(V * math.sin(gamma), abs=1e-9)
    assert abs(beaver.outputs(result.x, result.u)["Ay"]) < 1e-9
    assert result.x[8] < 0.0  # left turn


def test_coordinated_turn_at_given_bank(beaver):
    bank = math.radians(30.0)
    result = trim(beaver, TrimCondition(speed=45.0, altitude=1000.0, bank=bank))
    assert result.x[8] == pytest.approx(bank, abs=1e-14)
    assert abs(beaver.outputs(result.x, result.u)["Ay"]) < 1e-9
    g = atmosphere(1000.0)[0]
    assert result.xdot[6] == pytest.approx(g * math.tan(bank) / 45.0, rel=0.02)


def test_uncoordinated_turn_has_sideforce(beaver):
    rate, bank = math.radians(6.0), math.radians(20.0)
    result = trim(beaver, TrimCondition(speed=45.0, turn_rate=rate, bank=bank))
    assert result.condition.kind == "uncoordinated turn"
    assert result.xdot[6] == pytest.approx(rate, abs=1e-12)
    assert result.x[8] == bank
    assert abs(beaver.outputs(result.x, result.u)["Ay"]) > 1e-3
    assert result.residual_norm <= 1e-10


@pytest.mark.parametrize("kind, value", [("gamma", math.radians(4.0)), ("climb_rate", 2.5)])
def test_climb(beaver, kind, value):
    result = trim(beaver, TrimCondition(speed=45.0, altitude=1000.0, **{kind: value}))
    gamma = value if kind == "gamma" else math.asin(value / 45.0)
    assert result.xdot[11] == pytest.approx(45.0 * math.sin(gamma), abs=1e-9)
    assert _climb_rate(result.x) == pytest.approx(45.0 * math.sin(gamma), abs=1e-9)
    assert result.residual_norm <= 1e-10


def test_pull_up(beaver):
    rate = math.radians(5.0)
    result = trim(beaver, TrimCondition(speed=45.0, altitude=1000.0, pitch_rate=rate))
    psidot, thetadot, phidot = _euler_rates(result.x)
    assert thetadot == pytest.approx(rate, abs=1e-14)
    assert result.xdot[7] == pytest.approx(rate, abs=1e-14)
    assert abs(psidot) < 1e-14 and abs(phidot) < 1e-14
    assert abs(result.xdot[11]) < 1e-9  # at γ = 0 (the instant of a level pull-up)
    assert result.residual_norm <= 1e-10
    level = trim(beaver, TrimCondition(speed=45.0, altitude=1000.0))
    assert result.x[1] > level.x[1]  # more lift for the curved path


@pytest.mark.parametrize("axis", ["stability", "body"])
def test_steady_roll(beaver, axis):
    rate = math.radians(10.0)
    result = trim(beaver, TrimCondition(speed=45.0, roll_rate=rate, roll_axis=axis))
    p, r, alpha = result.x[3], result.x[5], result.x[1]
    if axis == "stability":
        assert p == pytest.approx(rate * math.cos(alpha), abs=1e-14)
        assert r == pytest.approx(rate * math.sin(alpha), abs=1e-14)
    else:
        assert (p, r) == (pytest.approx(rate, abs=1e-14), 0.0)
        assert result.xdot[8] == pytest.approx(rate, abs=1e-14)  # φ̇ = p at θ... φ = 0
    assert result.residual_norm <= 1e-10


@pytest.mark.parametrize("kind", ["equivalent", "calibrated", "indicated"])
def test_airspeed_conversion_inverts_air_data(kind):
    H = 2500.0
    V = true_airspeed(45.0, kind, H)
    _, T, ps, rho, mu = atmosphere(H)
    *_, Ve, Vc, _, _, _ = air_data(V, rho, ps, T, mu, 1.5875)
    assert (Ve if kind == "equivalent" else Vc) == pytest.approx(45.0, rel=1e-12)
    assert V > 45.0


def test_trim_at_indicated_airspeed(beaver):
    result = trim(beaver, TrimCondition(speed=45.0, altitude=3000.0, speed_type="indicated"))
    assert beaver.outputs(result.x, result.u)["Vc"] == pytest.approx(45.0, rel=1e-12)


def test_fdc_method_close_to_root(beaver):
    root = trim(beaver, TrimCondition(speed=45.0, altitude=609.6))
    fdc = trim(beaver, TrimCondition(speed=45.0, altitude=609.6), method="fdc")
    assert fdc.method == "fdc"
    assert np.allclose(fdc.u[:3], root.u[:3], atol=1e-4)
    assert fdc.residual_norm < 1e-6


def test_too_slow_fails_in_plain_words(beaver):
    with pytest.raises(TrimError, match="15 m/s") as info:
        trim(beaver, TrimCondition(speed=15.0))
    assert "valid range" in str(info.value)


@pytest.mark.parametrize(
    "condition",
    [
        TrimCondition(speed=80.0),
        TrimCondition(speed=45.0, gamma=math.radians(15.0)),
        TrimCondition(speed=60.0, altitude=3000.0, gamma=math.radians(8.0)),
    ],
)
def test_beyond_engine_limit_fails(beaver, condition):
    with pytest.raises(TrimError, match=r"needs pz = \d+\.\d inch Hg; the engine limit is 36\.5"):
        trim(beaver, condition)


def test_warns_outside_validity_envelope(beaver):
    result = trim(beaver, TrimCondition(speed=30.0))
    assert any("valid range 35–55" in w for w in result.warnings)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"gamma": 0.1, "pz": 20.0},
        {"turn_rate": 0.1, "radius": 300.0},
        {"turn_rate": 0.1, "pitch_rate": 0.1},
        {"speed": -3.0},
        {"roll_axis": "wind"},
    ],
)
def test_bad_conditions_are_usage_errors(kwargs):
    with pytest.raises(UsageError):
        TrimCondition(**kwargs)


def test_given_input_outside_limits_is_usage_error(beaver):
    with pytest.raises(UsageError, match="engine-speed"):
        trim(beaver, TrimCondition(rpm=3000.0))


def test_sweep_warm_start_and_failures(beaver):
    speeds = np.arange(30.0, 61.0, 3.0)
    results = sweep(beaver, TrimCondition(altitude=1828.8, rpm=2000.0), "speed", speeds)
    assert len(results) == 11
    assert all(not isinstance(r, TrimError) and r.residual_norm <= 1e-10 for r in results)
    deltae = [r.u[0] for r in results]
    assert np.all(np.diff(deltae) > 0)  # elevator trim curve: −δe falls with speed (stable)
    mixed = sweep(beaver, TrimCondition(), "speed", [45.0, 80.0])
    assert isinstance(mixed[1], TrimError)
    with pytest.raises(UsageError):
        sweep(beaver, TrimCondition(), "colour", [1.0])


def test_windmilling_engine_is_warned(beaver):
    from fdc_cli.analysis.trim import TrimCondition, trim

    result = trim(beaver, TrimCondition(speed=45, altitude=609.6, pz=12.0))
    assert result.converged
    assert any("windmilling" in w for w in result.warnings)
