"""Physics checks of the state equations that do not depend on FDC's numbers."""

import numpy as np
import pytest

from fdc_cli.model import Aircraft
from fdc_cli.model.constants import G0
from fdc_cli.model.signals import OUTPUT_NAMES

from ..conftest import trim_point


def earth_to_body(psi, theta, phi):
    """T_EB for 3-2-1 Euler angles, written independently of the model."""

    def rx(a):
        return np.array([[1, 0, 0], [0, np.cos(a), np.sin(a)], [0, -np.sin(a), np.cos(a)]])

    def ry(a):
        return np.array([[np.cos(a), 0, -np.sin(a)], [0, 1, 0], [np.sin(a), 0, np.cos(a)]])

    def rz(a):
        return np.array([[np.cos(a), np.sin(a), 0], [-np.sin(a), np.cos(a), 0], [0, 0, 1]])

    return rx(phi) @ ry(theta) @ rz(psi)


def general_state():
    """A state with everything non-zero, inside the envelope."""
    x = np.array([42.0, 0.09, 0.05, 0.12, -0.07, 0.09, 0.6, 0.15, -0.3, 120.0, -40.0, 800.0])
    u = np.array([-0.05, 0.03, -0.02, 0.1, 1900.0, 24.0])
    return x, u


def test_zero_rates_and_sideslip_give_zero_lateral_kinematics(testplane, beaver):
    x, u = trim_point("test.lin")
    x[[2, 3, 5, 8]] = 0.0  # beta = p = r = phi = 0
    for model in (beaver, testplane):
        xdot = model.derivatives(x, u)
        assert xdot[6] == 0.0 and xdot[8] == 0.0  # psidot, phidot
        assert xdot[10] == 0.0  # yedot at psi = 0
    # the symmetric aircraft with centred lateral controls has no lateral motion at all
    u_sym = u.copy()
    u_sym[1:3] = 0.0
    xdot = testplane.derivatives(x, u_sym)
    np.testing.assert_array_equal(xdot[[2, 3, 5]], 0.0)


def test_euler_rates_reproduce_body_rates(beaver):
    x, u = general_state()
    xdot = beaver.derivatives(x, u)
    p, q, r = x[3:6]
    theta, phi = x[7], x[8]
    psidot, thetadot, phidot = xdot[6:9]
    assert p == pytest.approx(phidot - psidot * np.sin(theta), abs=1e-14)
    assert q == pytest.approx(thetadot * np.cos(phi) + psidot * np.sin(phi) * np.cos(theta))
    assert r == pytest.approx(-thetadot * np.sin(phi) + psidot * np.cos(phi) * np.cos(theta))


def test_ground_velocity_is_air_velocity_plus_wind_rotated(beaver):
    x, u = general_state()
    wind = np.array([3.0, -2.0, 1.0, 0.0, 0.0, 0.0])
    xdot = beaver.derivatives(x, u, wind)
    V, alpha, beta = x[:3]
    body = (
        V * np.array([np.cos(alpha) * np.cos(beta), np.sin(beta), np.sin(alpha) * np.cos(beta)])
        + wind[:3]
    )
    earth = earth_to_body(*x[6:9]).T @ body  # north, east, down
    np.testing.assert_allclose(xdot[9:12], [earth[0], earth[1], -earth[2]], rtol=1e-13)


def test_constant_earth_wind_gives_zero_wind_forces(beaver):
    # spec 02 §2.3: w_b = T_EB W_E, its derivative -omega x w_b for a constant, uniform W_E
    x, u = general_state()
    W_E = np.array([-8.0, 5.0, 1.5])  # north, east, down [m/s]
    w_b = earth_to_body(*x[6:9]) @ W_E
    w_b_dot = -np.cross(x[3:6], w_b)
    wind = np.concatenate([w_b, w_b_dot])
    still = beaver.derivatives(x, u)
    windy = beaver.derivatives(x, u, wind)
    out = beaver.outputs(x, u, wind)
    assert max(abs(out["Xw"]), abs(out["Yw"]), abs(out["Zw"])) < 1e-10
    # the air-relative motion is unchanged ...
    np.testing.assert_allclose(windy[:9], still[:9], rtol=1e-12, atol=1e-14)
    # ... and the ground track drifts with the wind
    np.testing.assert_allclose(windy[9:11] - still[9:11], W_E[:2], atol=1e-12)
    assert windy[11] - still[11] == pytest.approx(-W_E[2], abs=1e-12)


def mirror(x, u):
    """Left-right mirror image: lateral quantities change sign."""
    xm, um = x.copy(), u.copy()
    xm[[2, 3, 5, 6, 8, 10]] *= -1  # beta, p, r, psi, phi, ye
    um[[1, 2]] *= -1  # deltaa, deltar
    return xm, um


def test_symmetric_aircraft_has_a_mirrored_response(testplane):
    x, u = general_state()
    xm, um = mirror(x, u)
    xdot = testplane.derivatives(x, u)
    xdot_m = testplane.derivatives(xm, um)
    expected, _ = mirror(xdot, u)
    np.testing.assert_allclose(xdot_m, expected, rtol=1e-13, atol=1e-15)


def test_beaver_is_not_symmetric(beaver):
    # the Beaver's CY0, Cl0, Cn0 and propeller terms break the symmetry (why it trims with beta)
    x, u = trim_point("test.lin")
    x[2] = 0.0
    u[1:3] = 0.0
    xdot = beaver.derivatives(x, u)
    assert abs(xdot[5]) > 1e-3  # rdot


def _body_kinematics(model, x, u, cy_betadot):
    """Newton's law in body axes, relative to the air: returns expected (udot, vdot, wdot).

    udot = Fx/m - q w + r v, etc. The side force includes the implicit CY_betadot term
    q S CY_betadot betadot b / 2V, which the reported Fy (ayk) leaves out.
    """
    xdot, Y = model.evaluate(x, u)
    out = dict(zip(OUTPUT_NAMES, Y[0]))
    p, q, r = x[3:6]
    uu, vv, ww = out["u"], out["v"], out["w"]
    betadot_force = out["qdyn"] * model.area * cy_betadot * xdot[0, 2] * model.span / (2 * x[0])
    expected = (
        out["axk"] * G0 - q * ww + r * vv,
        out["ayk"] * G0 + betadot_force / model.mass - r * uu + p * ww,
        out["azk"] * G0 - p * vv + q * uu,
    )
    return np.array(expected), np.array([out["udot"], out["vdot"], out["wdot"]])


def test_body_accelerations_obey_newton_with_implicit_sideslip_rate(testplane, beaver):
    # FDC's treatment (spec 02 §2.4) leaves the CY_betadot force out of Vdot, where it enters
    # with sin(beta): at beta = 0 the treatment is exact, and Newton's law must hold exactly.
    x, u = general_state()
    x[2] = 0.0
    # testplane: CY_betadot = -0.1 - 0.4 alpha (data file); Beaver: -0.16
    for model, cy_bd in ((testplane, -0.1 - 0.4 * x[1]), (beaver, -0.16)):
        expected, got = _body_kinematics(model, x, u, cy_bd)
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def _without_betadot(model):
    terms = [t for t in model.terms if "betadot_b2V" not in t.powers]
    return Aircraft(
        name="no betadot",
        cbar=model.cbar,
        span=model.span,
        area=model.area,
        mass=model.mass,
        inertia=model.inertia,
        terms=terms,
        engine=model.engine,
    )


def test_cy_betadot_divides_the_sideslip_rate(beaver):
    # spec 02 §2.4: betadot = betadot0 / (1 - rho b S CY_betadot cos(beta) / 4m), ≈ 1.0073 at H = 0
    x, u = general_state()
    x[11] = 0.0
    ratio = _without_betadot(beaver).derivatives(x, u)[2] / beaver.derivatives(x, u)[2]
    rho = 1.224999
    expected = 1 + rho * beaver.span * beaver.area * 0.16 * np.cos(x[2]) / (4 * beaver.mass)
    assert ratio == pytest.approx(expected, rel=1e-6)
    assert ratio == pytest.approx(1.0073, abs=5e-5)


def test_velocity_derivatives_match_finite_differences(beaver):
    # u, v, w are functions of (V, alpha, beta): differentiate them along xdot numerically
    x, u = general_state()
    xdot = beaver.derivatives(x, u)
    h = 1e-4
    plus, minus = beaver.outputs(x + h * xdot, u), beaver.outputs(x - h * xdot, u)
    out = beaver.outputs(x, u)
    for name in ("u", "v", "w"):
        numeric = (plus[name] - minus[name]) / (2 * h)
        assert out[name + "dot"] == pytest.approx(numeric, rel=1e-7, abs=1e-9)
    assert out["Hdot"] == pytest.approx(xdot[11])
    assert np.sin(out["gamma"]) * x[0] == pytest.approx(xdot[11], rel=1e-12)
    assert out["chi"] == pytest.approx(np.arctan2(xdot[10], xdot[9]), rel=1e-12)


def test_coefficients_equal_the_published_formulas(beaver):
    # spec 01 §1.2/§1.3 written out by hand at a general point
    x, u = general_state()
    out = beaver.outputs(x, u)
    V, a, b, p, q, r = x[:6]
    de, da, dr, df = u[:4]
    ph, qh, rh = p * 14.63 / (2 * V), q * 1.5875 / V, r * 14.63 / (2 * V)
    CZ = (
        -0.05504
        - 5.578 * a
        + 3.442 * a**3
        - 2.988 * qh
        - 0.3980 * de
        - 15.93 * b**2 * de
        - 1.377 * df
        - 1.261 * a * df
    )
    Cn = (
        -0.003117
        + 0.006719 * b
        - 0.1585 * ph
        - 0.1112 * rh
        - 0.003872 * da
        - 0.08265 * dr
        + 0.1595 * qh
        + 0.1373 * b**3
    )
    CY = (
        -0.002226
        - 0.7678 * b
        - 0.1240 * ph
        + 0.3666 * rh
        - 0.02956 * da
        + 0.1158 * dr
        + 0.5238 * a * dr
    )
    dpt = out["dpt"]
    assert out["CZ"] == pytest.approx(CZ, rel=1e-12)
    assert out["Cn"] == pytest.approx(Cn, rel=1e-12)
    assert out["CY"] == pytest.approx(CY, rel=1e-12)  # without the betadot term
    assert out["CXp"] == pytest.approx(0.1161 * dpt + 0.1453 * a * dpt**2, rel=1e-12)
    assert out["Clp"] == pytest.approx(-0.01406 * a**2 * dpt, rel=1e-12)
    assert out["Za"] == pytest.approx(out["qdyn"] * 23.23 * CZ, rel=1e-12)
    assert out["Na"] == pytest.approx(out["qdyn"] * 23.23 * 14.63 * Cn, rel=1e-12)


def test_specific_forces_exclude_gravity_and_wind(beaver):
    x, u = general_state()
    wind = np.array([1.0, 2.0, -1.0, 0.3, -0.2, 0.1])
    out = beaver.outputs(x, u, wind)
    mg0 = beaver.mass * G0
    assert out["Ax"] == pytest.approx((out["Xa"] + out["Xp"]) / mg0)
    total = out["Xa"] + out["Xp"] + out["Xgr"] + out["Xw"]
    assert out["axk"] == pytest.approx(total / mg0)
    assert abs(out["Xw"]) > 100  # the wind force is really there
    g = out["g"]
    assert np.hypot(np.hypot(out["Xgr"], out["Ygr"]), out["Zgr"]) == pytest.approx(beaver.mass * g)


def test_bank_angle_output(beaver):
    x, u = general_state()
    out = beaver.outputs(x, u)
    assert out["Phi"] == pytest.approx(np.arcsin(np.sin(x[8]) * np.cos(x[7])))
