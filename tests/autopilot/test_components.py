"""Autopilot components against the spec's equations and data (spec 07 §7.3–§7.6)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from scipy import signal

from fdc_cli.autopilot import actuators, delay, encode_autopilot
from fdc_cli.autopilot.asymmetric import asymmetric_law, vor_deviation
from fdc_cli.autopilot.layout import (
    D_YMOD_A,
    D_YMOD_S,
    DEG,
    F_GS_DIFF,
    F_I_PHI,
    F_I_THETA,
    F_LOC_DIFF,
    F_NAV_LAG,
    F_NAV_WO,
    F_WASHOUT,
    N_FILTERS,
    N_W,
    N_Z,
    P_HRW,
    P_SIN_GS,
    P_XGS,
    P_XLOC,
    W_DPHI_R,
    W_DTHETA_R,
    W_U_GS,
    W_U_LOC,
    W_U_NAV,
    Z_DH,
    Z_DPHI,
    Z_DPSI,
    Z_DTHETA,
    Z_EPS_DEG,
    Z_GLOC,
    Z_H,
    Z_PHI,
    Z_Q,
    Z_QDR,
    Z_R,
    Z_V,
)
from fdc_cli.autopilot.limiters import clamped_rate, rate_limit, saturate, saturate2
from fdc_cli.autopilot.schedules import (
    G_DRR,
    G_KEPS_GS,
    G_KGAMMA_LOC,
    G_KGAMMA_VOR,
    G_KH,
    G_KPHI,
    G_KPSI,
    G_KQ,
    G_KT_ALH,
    G_KT_PAH,
    G_KTHETA,
    TABLE,
    TABLE_SPEEDS,
    gain_table,
    gains,
)
from fdc_cli.autopilot.sensors import quantise
from fdc_cli.autopilot.symmetric import symmetric_law, turn_compensation

DATA = Path(__file__).resolve().parents[1] / "data" / "fdc"
X0 = np.array([45.0, 0.126, -0.0137, 0, 0, 0, 0, 0.126, 0, 0, 0, 609.6])
G0 = 9.80665


# --- gain schedules (07 §7.3) -----------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(TABLE))
def test_schedules_match_the_design_table(name):
    g = gain_table(np.array(TABLE_SPEEDS))
    V = np.array(TABLE_SPEEDS)
    if name == "KH_deg":
        value = g["KH"] / DEG
    elif name == "KHdot_deg":
        value = g["KHdot"] / DEG
    elif name == "Krg_V":
        value = g["Kr"] * G0 / V
    else:
        value = g[name]
    table = np.array(TABLE[name])
    # the table is printed to 3-4 significant digits
    np.testing.assert_allclose(value, table, rtol=2e-3, atol=6e-5)


def test_schedules_interpolate_between_the_design_points():
    V = np.linspace(35, 55, 41)
    g = gain_table(V)
    for name, tab in (("Ktheta", TABLE["Ktheta"]), ("Kpsi", TABLE["Kpsi"])):
        # a quadratic (or line) through the 35/45/55 design values
        coef = np.polyfit(TABLE_SPEEDS[::2], np.array(tab)[::2], 2)
        np.testing.assert_allclose(g[name], np.polyval(coef, V), atol=5e-4)
    assert np.all(np.diff(g["Ktheta"]) > 0)  # |Kθ| decreases with speed
    assert np.all(g["Ki_PAH"] == 0.5) and np.all(g["Ki_RAH"] == 0.25)


# --- limiters ------------------------------------------------------------------------------
def test_limiters_saturate_and_clamp():
    L = 10 * DEG
    assert saturate(0.5, L) == L and saturate(-0.5, L) == -L and saturate(0.1, L) == 0.1
    assert saturate2(-0.5, -8 * DEG, 18 * DEG) == -8 * DEG
    assert saturate2(0.5, -8 * DEG, 18 * DEG) == 18 * DEG
    assert clamped_rate(L, 1.0, L) == 0.0  # at the limit, pushing out: stop
    assert clamped_rate(L, -1.0, L) == -1.0  # at the limit, pulling back: integrate
    assert clamped_rate(L + 0.01, 1.0, L) < 0.0  # an overshoot is driven back
    assert clamped_rate(0.0, 2.0, L) == 2.0
    assert rate_limit(0.0, 1.0, 2.0, 0.1) == pytest.approx(0.2)
    assert rate_limit(0.0, -1.0, 2.0, 0.1) == pytest.approx(-0.2)
    assert rate_limit(0.0, 0.1, 2.0, 0.1) == 0.1


# --- delays (07 §7.1) ------------------------------------------------------------------------
@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_pade_delay_phase_and_gain(order):
    T = 0.03
    A, B, C, D = delay.state_space(delay.encode_delay(T, order))
    w = np.array([0.1, 1.0, 5.0])
    _, H = signal.freqresp(signal.StateSpace(A, B, C, D), w)
    np.testing.assert_allclose(np.abs(H), 1.0, atol=1e-9)  # all-pass
    np.testing.assert_allclose(np.unwrap(np.angle(H)), -w * T, rtol=3e-3)  # ≈ −ωT (ωT ≤ 0.15)


def test_pade_delay_step_response():
    T = 0.4
    A, B, C, D = delay.state_space(delay.encode_delay(T, 2))
    t = np.linspace(0, 5, 5001)
    _, y, _ = signal.lsim(signal.StateSpace(A, B, C, D), np.ones_like(t), t)
    assert y[-1] == pytest.approx(1.0, abs=1e-6)
    # the step arrives T later on average: ∫(1 − y) dt = T (matched first moment)
    assert np.trapezoid(1.0 - y, t) == pytest.approx(T, rel=1e-3)
    assert y.min() < 0.0  # the Padé undershoot (order 2 starts at +1, dips, recovers)
    assert delay.encode_delay(0.03, 0)[delay.PD_D] == 1.0  # order 0: no delay


def test_sample_queue():
    disc = np.zeros(40)
    held = np.zeros(3)
    for k in range(3):
        delay.queue_push(disc, 4, 8, 4, 0, 0.1 * k + 0.03, np.array([k, 10 + k, 20 + k], float))
    assert disc[0] == 3
    assert delay.queue_pop_due(disc, 4, 4, 0, 0.02, held) == 0
    assert delay.queue_pop_due(disc, 4, 4, 0, 0.14, held) == 2
    np.testing.assert_array_equal(held, [1, 11, 21])
    assert disc[0] == 1


# --- actuators (07 §7.6, 09 row 15) ------------------------------------------------------------
@pytest.mark.parametrize("speed", actuators.SETS)
def test_actuator_data_equal_the_fdc_files(speed):
    raw = scipy.io.loadmat(DATA / f"actmod{speed}.dat")
    for channel, key in (("elevator", "elv"), ("aileron", "ail"), ("rudder", "rud")):
        m = actuators.matrices(speed, channel)
        for mat in "ABCD":
            np.testing.assert_array_equal(m[mat], raw[mat + key])


def test_actuator_dc_gains_and_the_45_set_quirk():
    # spec 07 §7.6 derived properties of the 45 m/s set (aileron including the factor 2)
    for channel, dc in (("elevator", 1.90), ("aileron", 1.43), ("rudder", 0.66)):
        assert actuators.dc_gain(45, channel)[0, 0] == pytest.approx(dc, abs=0.006)
    assert actuators.matrices(45, "elevator")["C"][0, 1] == pytest.approx(67.1621, abs=1e-4)
    assert actuators.matrices(45, "aileron")["C"][0, 1] == pytest.approx(83.8753, abs=1e-4)
    for s in (35, 55):
        for ch in actuators.CHANNELS:
            assert actuators.matrices(s, ch)["C"][0, 1] == pytest.approx(180 / math.pi)
    poles = np.sort_complex(np.linalg.eigvals(actuators.matrices(45, "elevator")["A"]))
    assert poles.real.max() < 0 and min(abs(poles + 14.6)) < 0.1


def test_actuator_kernel_matches_the_state_space():
    block = actuators.encode_channel(35, "aileron")
    A, B, C, _ = actuators.state_space(35, "aileron")
    y = np.array([0.1, -0.2, 0.3])
    ydot = np.zeros(3)
    actuators.actuator_derivative(y, 0, block, 0.05, 0.01, ydot)
    np.testing.assert_allclose(ydot, A @ y + B @ [0.05, 0.01])
    assert actuators.actuator_output(y, 0, block) == pytest.approx((C @ y)[0])


def test_nearest_actuator_set():
    assert [actuators.nearest_set(v) for v in (30, 39.9, 40, 44, 50.1, 60)] == [
        35, 35, 35, 45, 55, 55,
    ]  # fmt: skip


def test_altitude_quantiser_truncates_toward_zero():
    q = 1.2192
    assert quantise(2.5, q) == pytest.approx(2 * q)
    assert quantise(-2.5, q) == pytest.approx(-2 * q)
    assert quantise(1.0, q) == 0.0


# --- control laws by hand (07 §7.4, §7.5) ------------------------------------------------------
def _law_setup(modes, flags_s=None, flags_a=None, navaids=None):
    enc = encode_autopilot({"modes": modes}, X0, np.zeros(6), navaids)
    disc = enc.discrete.copy()
    if flags_s is not None:
        disc[D_YMOD_S : D_YMOD_S + 5] = flags_s
    if flags_a is not None:
        disc[D_YMOD_A : D_YMOD_A + 5] = flags_a
    z = np.zeros(N_Z)
    z[Z_V] = 45.0
    z[Z_H] = 609.6
    g = np.zeros(20)
    gains(45.0, g)
    return enc.params, disc, z, g, np.zeros(N_FILTERS), np.zeros(N_FILTERS), np.zeros(N_W)


def test_pah_law_by_hand():
    prm, disc, z, g, f, fdot, w = _law_setup(["PAH"])
    z[Z_DTHETA], z[Z_Q], z[Z_R], z[Z_PHI] = 0.01, 0.02, 0.05, 0.2
    f[F_I_THETA] = 0.03
    cmd = symmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    Kth, Kq, Kt = g[G_KTHETA], g[G_KQ], g[G_KT_PAH]
    u1 = float(np.clip(Kth * (0.0 - 0.01), -2 * DEG, 2 * DEG))
    qtc = 0.05 * math.tan(0.2) + Kt * (1 / math.cos(0.2) - 1)
    assert cmd == pytest.approx(u1 + 0.03 - Kq * (0.02 - qtc), rel=1e-9)
    assert fdot[F_I_THETA] == pytest.approx(0.5 * u1)
    assert fdot[F_WASHOUT] == pytest.approx(0.175 * 0.01)
    # a large error saturates u1 at 2 V
    z[Z_DTHETA] = -0.5
    cmd = symmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    assert fdot[F_I_THETA] == pytest.approx(0.5 * -2 * DEG)


def test_alh_law_and_turn_compensation_selector():
    prm, disc, z, g, f, fdot, w = _law_setup(["ALH"])
    z[Z_DH], z[Z_DTHETA], z[Z_R], z[Z_PHI] = -10.0, 0.02, 0.05, 0.2
    z[Z_H] = 609.6 - 10
    f[F_WASHOUT] = 0.015
    cmd = symmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    dtheta_r = g[G_KH] * (0 - (-10.0)) / g[G_KTHETA]
    assert g[G_KH] == pytest.approx(-0.125 * DEG, rel=1e-3)
    assert w[W_DTHETA_R] == pytest.approx(dtheta_r)  # below the 18° limit
    theta_fb = 0.02 - 0.015
    u1 = float(np.clip(g[G_KTHETA] * (dtheta_r - theta_fb), -2 * DEG, 2 * DEG))
    Kt = g[G_KT_ALH]
    qtc = 0.05 * math.tan(0.2) + Kt * (1 / math.cos(0.2 + 0.03491) - 1)  # ALH formula (09 row 9)
    assert turn_compensation(0.05, 0.2, Kt, 0.03491) == pytest.approx(qtc)
    assert cmd == pytest.approx(u1 - g[G_KQ] * (0 - qtc), rel=1e-9)


def test_gs_law_uses_degrees():
    from fdc_cli.navigation.navaids import NavaidsSection
    from fdc_cli.navigation.signals import encode_navaids

    nav = encode_navaids(
        NavaidsSection.model_validate({"RWY": {"type": "ils", "threshold": {"ahead": 8000}}}), X0
    )
    prm, disc, z, g, f, fdot, w = _law_setup(["GS"], [1, 1, 0, 0, 1], navaids=nav)
    z[Z_EPS_DEG] = 0.2
    f[F_GS_DIFF] = 0.15  # ε̇ = 0.2 − 0.15 = 0.05 deg/s
    symmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    R = (609.6 - prm[P_HRW]) / prm[P_SIN_GS] + prm[P_XGS]
    u_gs = DEG * g[G_KEPS_GS] * R * (0.2 + 0.05)
    assert g[G_KEPS_GS] == pytest.approx(0.0013, rel=2e-3)
    assert w[W_U_GS] == pytest.approx(u_gs, rel=1e-12)
    assert w[W_DTHETA_R] == pytest.approx(np.clip(u_gs / g[G_KTHETA], -8 * DEG, 18 * DEG))
    assert w[W_DTHETA_R] < 0  # above the glide path: nose down


def test_rah_law_and_turn_coordinator_by_hand():
    prm, disc, z, g, f, fdot, w = _law_setup(["RAH"])
    z[Z_DPHI], z[Z_PHI], z[Z_R] = -0.05, -0.05, 0.02
    f[F_I_PHI] = 0.004
    a, r = asymmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    u1 = float(np.clip(g[G_KPHI] * (0 + 0.05), -3.75 * DEG, 3.75 * DEG))
    assert a == pytest.approx(u1 + 0.004 + 0.165 * 0.02, rel=1e-9)
    drr = g[G_DRR]
    assert drr == pytest.approx(-0.1850, abs=1e-4)
    assert r == pytest.approx(-4 * G0 / 45 * math.sin(-0.05) + (drr + 4) * 0.02, rel=1e-9)
    assert fdot[F_I_PHI] == pytest.approx(0.25 * u1)
    assert a < 0.01  # wing down left, hold 0: roll right means negative aileron


def test_hh_and_loc_laws_by_hand():
    prm, disc, z, g, f, fdot, w = _law_setup(["HH"])
    z[Z_DPSI] = -10 * DEG
    asymmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    assert w[W_DPHI_R] == pytest.approx(g[G_KPSI] * 10 * DEG)  # Kψ (Δψ_ref − Δψ)
    prm, disc, z, g, f, fdot, w = _law_setup(["HH"], flags_a=[1, 1, 0, 0, 1])
    z[Z_GLOC] = 0.01
    f[F_LOC_DIFF] = 0.012  # Γ̇ = −0.002
    asymmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    R = (609.6 - prm[P_HRW]) / prm[P_SIN_GS] + prm[P_XLOC]
    assert w[W_U_LOC] == pytest.approx(g[G_KGAMMA_LOC] * R * (0.01 + 10 * -0.002), rel=1e-9)
    z[Z_GLOC], f[F_LOC_DIFF] = 0.01, 0.01
    asymmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    assert w[W_DPHI_R] < 0  # right of the centreline: bank left


def test_nav_law_flies_toward_the_course():
    prm, disc, z, g, f, fdot, w = _law_setup(["HH"], flags_a=[1, 1, 0, 1, 0])
    # course 0 (north), aircraft west of the radial: QDR slightly below 360°, Γ > 0: fly right
    assert vor_deviation(0.0, 2 * math.pi - 0.01, 1.0, 10 * DEG, 0.0) == pytest.approx(0.01)
    f[F_NAV_LAG] = 0.01
    f[F_NAV_WO] = 0.0
    z[Z_QDR] = 2 * math.pi - 0.01
    asymmetric_law(0.0, prm, disc, z, g, f, fdot, w)
    assert w[W_U_NAV] == pytest.approx(-g[G_KGAMMA_VOR] * 0.01)  # −KΓ,VOR·x_lag, no ψ error
    assert w[W_DPHI_R] > 0  # bank right toward the course
    # course mode flying TO: course 90, aircraft west of the station and north of the line
    assert vor_deviation(math.pi / 2, math.radians(271.1), 1.0, 0.2, 1.0) == pytest.approx(
        math.radians(1.1), abs=1e-9
    )
