"""Closed-loop checks of 07 §7.7 on the Beaver's linear model (independent of the engine).

An independent numpy/scipy PAH loop (the law written out by hand) gives the sign check; the
compiled kernels, driven by the small RK4 loop of harness.py exactly as the engine will call
them, fly PAH, ALH, ALS with capture, RAH and HH steps, a discrete FCC and a saturated
limiter."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from fdc_cli.autopilot import actuators, delay
from fdc_cli.autopilot.schedules import G_KI_PAH, G_KQ, G_KTHETA, N_GAINS, gains

from .harness import LinearLoop, beaver_linear

DEG = math.pi / 180
CBAR = 1.5875


def pah_reference(Ktheta_sign=1.0, Kq_sign=1.0):
    """Closed-loop state space from Δθ_ref to Δθ: longitudinal Beaver [V α q θ] + PI + Kq
    damper + Padé(2) 0.03 s delay + 45 m/s elevator actuator (all by hand), gains fixed at
    the trim speed."""
    x0, _u0, _, A, B, _ = beaver_linear()
    lon = [0, 1, 4, 7]  # V alpha q theta
    Al, bl = A[np.ix_(lon, lon)], B[lon, 0]
    g = np.zeros(N_GAINS)
    gains(x0[0], g)
    Kth, Kq, Ki = Ktheta_sign * g[G_KTHETA], Kq_sign * g[G_KQ], g[G_KI_PAH]
    Ad, Bd, Cd, Dd = delay.state_space(delay.encode_delay(0.03, 2))
    Aa, Ba, Ca, _ = actuators.state_space(45, "elevator")
    # states: aircraft (4), integrator (1), delay (2), actuator (3); input Δθ_ref
    n, a = 10, 4
    Acl = np.zeros((n, n))
    Bcl = np.zeros((n, 1))
    # command c = Kθ(r − θ) + I − Kq q
    c_x = np.zeros(n)
    c_x[3], c_x[2], c_x[a] = -Kth, -Kq, 1.0
    c_r = Kth
    d, act = slice(a + 1, a + 3), slice(a + 3, a + 6)
    Acl[:a, :a] = Al
    Acl[:a, act] = np.outer(bl, Ca[0])  # δe = C x_act
    Acl[a, 3], Bcl[a, 0] = -Ki * Kth, Ki * Kth  # I' = Ki·Kθ·(r − θ)
    Acl[d, d] = Ad
    Acl[d, :] += np.outer(Bd[:, 0], c_x)
    Bcl[d, 0] += Bd[:, 0] * c_r
    # actuator input: delayed command = Cd x_d + Dd c; second input q c̄/V
    u_act_x = np.zeros(n)
    u_act_x[d] = Cd[0]
    u_act_x += Dd[0, 0] * c_x
    Acl[act, act] = Aa
    Acl[act, :] += np.outer(Ba[:, 0], u_act_x)
    Acl[act, 2] += Ba[:, 1] * CBAR / x0[0]
    Bcl[act, 0] += Ba[:, 0] * Dd[0, 0] * c_r
    Ccl = np.zeros((1, n))
    Ccl[0, 3] = 1.0
    return Acl, Bcl, Ccl


def test_pah_reference_settles_and_a_sign_error_fails():
    A, B, C = pah_reference()
    assert np.linalg.eigvals(A).real.max() < 0
    t = np.arange(0, 30, 0.01)
    _, y, _ = signal.lsim(signal.StateSpace(A, B, C, np.zeros((1, 1))), np.full_like(t, 3 * DEG), t)
    theta = y / DEG
    assert theta.max() < 3 * 1.2  # small overshoot
    assert abs(theta[-1] - 3.0) < 0.05  # settles on the reference
    for signs in ((-1.0, 1.0), (1.0, -1.0)):  # a sign error in either loop
        assert np.linalg.eigvals(pah_reference(*signs)[0]).real.max() > 0


def test_pah_kernels_match_the_reference():
    loop = LinearLoop({"modes": ["PAH"], "references": {"pitch_deg": {"steps": [{"size": 3.0}]}}})
    r = loop.run(20.0)
    theta = (r["theta"] - r["theta"][0]) / DEG
    A, B, C = pah_reference()
    _, y, _ = signal.lsim(
        signal.StateSpace(A, B, C, np.zeros((1, 1))), np.full_like(r["t"], 3 * DEG), r["t"]
    )
    # the kernels schedule the gains in the measured airspeed (V falls by about 2 m/s in the
    # pitch-up) and fly the 12-state model: agreement within 0.06° of 3°
    np.testing.assert_allclose(theta, y / DEG, atol=0.06)
    assert theta.max() < 3.6 and abs(theta[-1] - 3.0) < 0.1
    assert r["theta_ref"][-1] == pytest.approx(r["theta"][0] + 3 * DEG)


def test_alh_step_20m_is_captured():
    # The linear model at trim power: the climb costs 4.5 m/s of airspeed (no autothrottle) and
    # FDC's ALH gains overshoot by 17.5 % here; 07 §7.7 expects "below about 15 %" on the
    # nonlinear model, which the engine's tests will check.
    loop = LinearLoop(
        {"modes": ["ALH"], "references": {"altitude": {"steps": [{"at": 1.0, "size": 20.0}]}}},
        step=0.02,
    )
    r = loop.run(80.0)
    dH = r["H"] - r["H"][0]
    assert dH.max() < 20 * 1.2
    assert abs(dH[-1] - 20.0) < 1.0


def test_als_climbs_at_the_rate_and_captures_the_altitude():
    loop = LinearLoop(
        {
            "modes": ["ALS"],
            "references": {"altitude": {"value": 609.6 + 80.0}, "climb_rate": {"value": 2.0}},
        },
        step=0.02,
        # the pilot sets climb power (the 2 m/s trim needs +6.8 inHg) and takes it off 10 m
        # below the selected altitude
        dpz=lambda t: 6.8 if t < 40.0 else 0.0,
    )
    r = loop.run(100.0)
    dH = r["H"] - 609.6
    climbing = (r["alt_captured"] == 0) & (r["t"] > 15) & (dH < 80.0 - 10.0)
    assert climbing.any()
    # FDC's lag 1/(s + 0.15) is not an integrator, but with the outer loops on the washout
    # makes the PAH integrator integrate it: the climb settles at the selected rate
    assert np.all(np.abs(r["Hdot"][climbing] - 2.0) < 0.1)
    assert r["alt_captured"][-1] == 1 and r["sym_phase"][-1] == 1
    assert dH.max() < 80.0 + 5.0  # observed 2.7 m
    assert abs(dH[-1] - 80.0) < 1.0


def test_rah_10deg_with_small_sideslip():
    loop = LinearLoop(
        {"modes": ["PAH", "RAH"], "references": {"roll_deg": {"steps": [{"size": 10.0}]}}},
        step=0.02,
    )
    r = loop.run(30.0)
    phi = r["phi"] / DEG
    assert abs(phi[-1] - 10.0) < 0.3 and phi.max() < 12.0
    dbeta = np.abs(r["beta"] - r["beta"][0])
    assert dbeta[r["t"] > 8].max() < 1 * DEG  # the hold: |β| < 1° (07 §7.7)
    assert dbeta.max() < 2.5 * DEG  # adverse yaw while rolling in (about 1.9°)


def test_hh_20deg_captured_within_the_bank_limit():
    loop = LinearLoop(
        {"modes": ["PAH", "HH"], "references": {"heading_deg": {"steps": [{"size": 20.0}]}}},
        step=0.02,
    )
    r = loop.run(60.0)
    psi = r["psi"] / DEG
    assert abs(psi[-1] - 20.0) < 0.5 and psi.max() < 23.0
    assert np.abs(r["phi"]).max() <= 30.5 * DEG


def test_discrete_fcc_flies_like_the_continuous_one():
    section = {
        "modes": ["PAH"],
        "references": {"pitch_deg": {"steps": [{"size": 3.0}]}},
        "fcc": {"type": "discrete", "sample_rate": 50.0},
    }
    r = LinearLoop(section).run(15.0)
    c = LinearLoop({**section, "fcc": {"type": "continuous"}}).run(15.0)
    assert len(LinearLoop(section).enc.y0) == 9 + 0  # only the actuators are continuous
    np.testing.assert_allclose(r["theta"], c["theta"], atol=0.1 * DEG)
    # zero-order hold: the actuator input changes only at 50 Hz sample instants (+ 0.03 s)
    changes = r["t"][1:][np.diff(r["act_in_e"]) != 0]
    assert np.allclose(np.round((changes - 0.03) / 0.02), (changes - 0.03) / 0.02, atol=1e-6)


def test_limiter_saturates_the_command():
    loop = LinearLoop(
        {
            "modes": ["PAH"],
            "references": {"pitch_deg": {"steps": [{"size": 10.0}]}},
            "limit_volts": 0.5,
        },
    )
    r = loop.run(5.0)
    assert np.abs(r["cmd_e"]).max() > 0.5 * DEG  # the laws ask for more
    assert np.abs(r["act_in_e"]).max() == pytest.approx(0.5 * DEG, rel=1e-9)
    assert np.all(np.abs(r["act_in_e"]) <= 0.5 * DEG + 1e-15)
