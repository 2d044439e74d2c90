"""Atmosphere, air data and engine against the spot values of spec 03 and 01 §1.3."""

import numpy as np
import pytest

from fdc_cli.model.airdata import air_data
from fdc_cli.model.atmosphere import atmosphere
from fdc_cli.model.propulsion import BEAVER_ENGINE, ENGINE_PARAMETERS, engine

# spec 03 §3.1: H, rho, ps, T, mu, g
ATMOSPHERE_TABLE = [
    (0.0, 1.224999, 101325.00, 288.150, 1.789380e-5, 9.806650),
    (609.6, 1.154913, 94214.20, 284.188, 1.770198e-5, 9.804774),
    (1000.0, 1.111684, 89877.92, 281.650, 1.757845e-5, 9.803572),
    (3048.0, 0.904960, 69706.54, 268.338, 1.692162e-5, 9.797273),
]


@pytest.mark.parametrize(("H", "rho", "ps", "T", "mu", "g"), ATMOSPHERE_TABLE)
def test_atmosphere_table(H, rho, ps, T, mu, g):
    g_, T_, ps_, rho_, mu_ = atmosphere(H)
    assert rho_ == pytest.approx(rho, abs=1e-6)
    assert ps_ == pytest.approx(ps, abs=0.01)
    assert pytest.approx(T, abs=1e-3) == T_
    assert mu_ == pytest.approx(mu, rel=1e-6)
    assert g_ == pytest.approx(g, abs=1e-6)


def test_atmosphere_is_hydrostatic_at_sea_level():
    # dps/dH = -rho g, the hydrostatic law (to the rounding of FDC's 1.86584 = 0.0065 * 287.053)
    h = 0.5
    dps = (atmosphere(h)[2] - atmosphere(-h)[2]) / (2 * h)
    g, _, _, rho, _ = atmosphere(0.0)
    assert dps == pytest.approx(-rho * g, rel=1e-5)


@pytest.mark.parametrize("H", [500.0, 2000.0, 8000.0])
def test_pressure_gradient_finite_difference(H):
    # With the local g(H) in the exponent, d ln ps / dH = -(g / c) L / T + ln(T / T0) g'(H) / c,
    # c = 1.86584, L = 0.0065, g' = -2 g / (R + H): FDC's model departs slightly from hydrostatics.
    h = 0.5
    dps = (atmosphere(H + h)[2] - atmosphere(H - h)[2]) / (2 * h)
    g, T, ps, _, _ = atmosphere(H)
    c, L = 1.86584, 0.0065
    dg = -2.0 * g / (6371020.0 + H)
    expected = ps * (-(g / c) * L / T + np.log(T / 288.15) * dg / c)
    assert dps == pytest.approx(expected, rel=1e-7)


def test_atmosphere_accepts_arrays():
    H = np.array([0.0, 609.6, 3048.0])
    rho = atmosphere(H)[3]
    assert rho.shape == (3,)
    assert rho[2] == pytest.approx(0.904960, abs=1e-6)


def test_air_data_example():
    # spec 03 §3.2: V = 45 m/s at H = 609.6 m
    _, T, ps, rho, mu = atmosphere(609.6)
    a, M, qdyn, qc, Ve, Vc, Tt, Re, Rc = air_data(45.0, rho, ps, T, mu, 1.5875)
    assert a == pytest.approx(337.9463, abs=1e-4)
    assert pytest.approx(0.133157, abs=1e-6) == M
    assert qdyn == pytest.approx(1169.349, abs=1e-3)
    assert qc == pytest.approx(1174.541, abs=1e-3)
    assert Ve == pytest.approx(43.6937, abs=1e-4)
    assert Vc == pytest.approx(43.7005, abs=1e-4)
    assert Tt == pytest.approx(285.1954, abs=1e-4)
    assert Re == pytest.approx(2.935891e6, rel=1e-6)
    assert Rc == pytest.approx(4.660727e6, rel=1e-6)


def test_airspeeds_equal_at_sea_level_low_speed():
    # limiting case: at sea level Ve = V exactly, and Vc -> V as M -> 0
    _, T, ps, rho, mu = atmosphere(0.0)
    _, _, _, _, Ve, Vc, _, _, _ = air_data(5.0, rho, ps, T, mu, 1.0)
    assert Ve == pytest.approx(5.0, rel=1e-5)
    assert Vc == pytest.approx(5.0, rel=1e-5)


def _beaver_engine():
    return np.array([BEAVER_ENGINE[k] for k in ENGINE_PARAMETERS])


def test_engine_spot_value():
    # spec 01 §1.3: n = 1800, pz = 20, sea level: P = 76.20 kW, dpt = 0.6417 at 35 m/s
    P, dpt = engine(1800.0, 20.0, 1.225, 35.0, _beaver_engine())
    assert pytest.approx(76.20, abs=0.005) == P
    assert dpt == pytest.approx(0.6417, abs=5e-5)


def test_engine_power_hand_calculation():
    # at the reference density the altitude term vanishes: P = 0.7355 (-326.5 + 0.00412 ...)
    P, _ = engine(2000.0, 25.0, 1.225, 45.0, _beaver_engine())
    assert pytest.approx(0.7355 * (-326.5 + 0.00412 * 32.4 * 4010.0), rel=1e-12) == P
