"""ILS geometry, currents, DDM, saturation, coverage and category errors (spec 05 §5.1–5.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.navigation import category_errors, ils, ils_signals
from fdc_cli.navigation.layout import ILS_SIGNALS

from .conftest import DEG, NM, ils_row

X_LOC, X_GS, Y_GS = 2200.0, 300.0, -100.0
GAMMA = -3.0 * DEG


def height_on_path(xf: float, yf: float = 0.0, epsilon: float = 0.0) -> float:
    """Hf at which eps_gs = epsilon (runway frame position xf, yf)."""
    R_gs = math.hypot(X_GS - xf, yf - Y_GS)
    return R_gs * math.tan(epsilon - GAMMA)


def test_on_centreline_and_glide_path_all_deviations_zero(runway):
    for xf in (-9000.0, -3000.0, -500.0):
        s = ils(xf, 0.0, height_on_path(xf), runway)
        for name in ("Gamma_loc", "eps_gs", "d_gs", "i_loc", "i_gs", "ddm_loc", "ddm_gs"):
            assert s[name] == pytest.approx(0.0, abs=1e-9), (xf, name)
        assert not s["loc_flag"] and not s["gs_flag"]
        assert not s["loc_saturated"] and not s["gs_saturated"]


def test_runway_frame_of_a_rotated_runway():
    psi = 30.0 * DEG
    row = ils_row(threshold={"at": [1000.0, 2000.0]}, runway_heading_deg=30.0, elevation=50.0)
    u, v = np.array([math.cos(psi), math.sin(psi)]), np.array([-math.sin(psi), math.cos(psi)])
    p = np.array([1000.0, 2000.0]) - 4000.0 * u + 35.0 * v
    s = ils(p[0], p[1], 250.0, row)
    assert s["xf"] == pytest.approx(-4000.0)
    assert s["yf"] == pytest.approx(35.0)
    assert s["Hf"] == pytest.approx(200.0)
    assert s["R_loc"] == pytest.approx(math.hypot(35.0, X_LOC + 4000.0))
    assert s["R_gs"] == pytest.approx(math.hypot(X_GS + 4000.0, 35.0 - Y_GS))
    assert s["Gamma_loc"] == pytest.approx(math.asin(35.0 / s["R_loc"]))
    assert s["Gamma_gs"] == pytest.approx(math.asin(135.0 / s["R_gs"]))
    assert s["eps_gs"] == pytest.approx(GAMMA + math.atan(200.0 / s["R_gs"]))
    assert s["d_gs"] == pytest.approx((s["R_gs"] * math.tan(GAMMA) + 200.0) * math.cos(GAMMA))


def test_localizer_full_scale_107_m_right_at_the_threshold(runway):
    s = ils(0.0, 107.0, 10.0, runway)
    assert s["Gamma_loc"] == pytest.approx(math.atan(107.0 / X_LOC))
    assert s["i_loc_unsat"] == pytest.approx(150.0, rel=3e-3)  # 149.7 µA
    assert s["ddm_loc"] == pytest.approx(0.155, rel=3e-3)
    left = ils(0.0, -107.0, 10.0, runway)
    assert left["i_loc"] == pytest.approx(-s["i_loc"])
    # the exact full-scale offset: about 150/1.4 = 107.1 m, whatever the localizer distance
    for x_loc in (2200.0, 3500.0):
        row = ils_row(localizer_distance=x_loc)
        y = x_loc * math.tan(150.0 / (1.4 * x_loc))
        assert ils(0.0, y, 10.0, row)["i_loc_unsat"] == pytest.approx(150.0)
        assert y == pytest.approx(107.2, abs=0.1)


def test_glideslope_full_scale_072_deg_above_a_3_deg_path(runway):
    xf = -3000.0
    s = ils(xf, 0.0, height_on_path(xf, epsilon=0.72 * DEG), runway)
    assert s["eps_gs"] == pytest.approx(0.72 * DEG)
    assert s["i_gs_unsat"] == pytest.approx(150.0)
    assert s["ddm_gs"] == pytest.approx(0.175)
    assert s["gs_dev"] == pytest.approx(0.72 * DEG)
    below = ils(xf, 0.0, height_on_path(xf, epsilon=-0.72 * DEG), runway)
    assert below["i_gs_unsat"] == pytest.approx(-150.0)
    assert below["ddm_gs"] == pytest.approx(-0.175)


def test_ddm_at_full_scale_and_saturation(runway):
    s = ils(-3000.0, 0.0, height_on_path(-3000.0, epsilon=1.5 * DEG), runway)
    assert s["i_gs"] == 150.0 and s["i_gs_unsat"] > 300.0 and s["gs_saturated"]
    assert s["ddm_gs"] == pytest.approx(s["i_gs_unsat"] / 150.0 * 0.175)
    s = ils(-2000.0, -500.0, 300.0, runway)
    assert s["i_loc"] == -150.0 and s["i_loc_unsat"] < -150.0 and s["loc_saturated"]
    assert s["ddm_loc"] == pytest.approx(s["i_loc_unsat"] / 150.0 * 0.155)
    # a current just inside full scale is not saturated
    s = ils(0.0, 100.0, 10.0, runway)
    assert abs(s["i_loc"]) < 150.0 and not s["loc_saturated"]


def _loc_point(gamma_deg: float, R_nm: float):
    """Runway-frame position at localizer angle gamma and distance R from the antenna."""
    R, g = R_nm * NM, gamma_deg * DEG
    return X_LOC - R * math.cos(g), R * math.sin(g)


@pytest.mark.parametrize(
    "gamma_deg, R_nm, flagged",
    [
        (36.0, 9.99, False), (36.0, 10.01, True), (-36.0, 10.01, True), (34.0, 10.01, False),
        (11.0, 16.99, False), (11.0, 17.01, True), (-11.0, 17.01, True), (9.0, 17.01, False),
        (9.0, 24.99, False), (9.0, 25.01, True), (0.0, 25.01, True), (-9.0, 24.99, False),
        (80.0, 9.99, False), (-80.0, 10.01, True),
    ],
)  # fmt: skip
def test_localizer_coverage_switches_at_the_icao_limits(runway, gamma_deg, R_nm, flagged):
    xf, yf = _loc_point(gamma_deg, R_nm)
    s = ils(xf, yf, 300.0, runway)
    assert s["R_loc"] == pytest.approx(R_nm * NM)
    assert abs(s["Gamma_loc"]) == pytest.approx(abs(gamma_deg) * DEG)
    assert bool(s["loc_flag"]) is flagged


@pytest.mark.parametrize(
    "gamma_deg, R_nm, flagged",
    [
        (7.9, 5.0, False), (8.1, 5.0, True), (-7.9, 5.0, False), (-8.1, 5.0, True),
        (0.0, 9.99, False), (0.0, 10.01, True), (3.0, 10.01, True),
    ],
)  # fmt: skip
def test_glideslope_coverage_switches_at_the_icao_limits(runway, gamma_deg, R_nm, flagged):
    R, g = R_nm * NM, gamma_deg * DEG
    xf, yf = X_GS - R * math.cos(g), Y_GS + R * math.sin(g)
    s = ils(xf, yf, 300.0, runway)
    assert abs(s["Gamma_gs"]) == pytest.approx(abs(gamma_deg) * DEG)
    assert bool(s["gs_flag"]) is flagged


def test_coverage_uses_nautical_miles_not_fdc_factor(runway):
    # FDC multiplied metres by 1.852e-3: 10 km would have read 18.5 "NM" and been flagged
    s = ils(X_GS - 10_000.0, Y_GS, 300.0, runway)
    assert not s["gs_flag"]


# 05 §5.2 with 100 % settings: GS misalignment (µA, 3° path), GS and LOC sensitivity factors,
# LOC misalignment as the displacement at the threshold [m]
TABLE = {
    "I": (-46.875, 1.25, 1.17, 10.5),
    "II": (-46.875, 1.20, 1.17, 7.5),
    "III": (-25.0, 1.15, 1.10, 3.0),
}


@pytest.mark.parametrize("category", ["I", "II", "III"])
def test_category_errors_at_100_percent_equal_the_table(category):
    D_gs, K_gs, K_loc, loc_m = TABLE[category]
    e = category_errors(category, X_LOC, GAMMA)
    assert e["D_gs"] == pytest.approx(D_gs)
    assert e["K_gs"] == pytest.approx(K_gs)
    assert e["K_loc"] == pytest.approx(K_loc)
    S_loc = 1.4 * X_LOC
    assert e["D_loc"] == pytest.approx(S_loc * math.atan(loc_m / X_LOC))

    row = ils_row(errors={"category": category})
    # on the centreline and the glide path the indicated currents are the offsets K_S·D
    s = ils(-3000.0, 0.0, height_on_path(-3000.0), row)
    assert s["i_gs"] == pytest.approx(K_gs * D_gs)
    assert s["i_loc"] == pytest.approx(K_loc * e["D_loc"])
    # the indicated course at the threshold is displaced by the table's metres (to the left)
    y_zero = -X_LOC * math.tan(e["D_loc"] / S_loc)
    assert y_zero == pytest.approx(-loc_m)
    assert ils(0.0, y_zero, 10.0, row)["i_loc"] == pytest.approx(0.0, abs=1e-9)
    # off the path: K_S·(i_nominal + D)
    ideal = ils(-3000.0, 40.0, 180.0, ils_row())
    s = ils(-3000.0, 40.0, 180.0, row)
    assert s["i_gs_unsat"] == pytest.approx(K_gs * (ideal["i_gs_unsat"] + D_gs))
    assert s["i_loc_unsat"] == pytest.approx(K_loc * (ideal["i_loc_unsat"] + e["D_loc"]))


def test_percentages_scale_and_reverse_the_errors():
    half = category_errors("II", X_LOC, GAMMA, 50.0, 50.0)
    assert half["K_gs"] == pytest.approx(1.10) and half["D_gs"] == pytest.approx(-46.875 / 2)
    reverse = category_errors("II", X_LOC, GAMMA, -100.0, -100.0)
    assert reverse["K_gs"] == pytest.approx(0.80) and reverse["D_gs"] == pytest.approx(46.875)
    assert reverse["D_loc"] < 0 and reverse["K_loc"] == pytest.approx(0.83)
    none = category_errors("III", X_LOC, GAMMA, 0.0, 0.0)
    assert none == {"K_loc": 1.0, "D_loc": 0.0, "K_gs": 1.0, "D_gs": 0.0}
    with pytest.raises(ValueError, match="unknown ILS category"):
        category_errors("IV", X_LOC, GAMMA)


def test_noise_adds_to_the_current_before_saturation(runway):
    s = ils(-3000.0, 0.0, height_on_path(-3000.0), runway, noise_loc=12.0, noise_gs=-200.0)
    assert s["i_loc"] == pytest.approx(12.0)
    assert s["loc_dev"] == pytest.approx(12.0 / (1.4 * X_LOC))
    assert s["i_gs"] == -150.0 and s["i_gs_unsat"] == pytest.approx(-200.0)


def test_wrapper_equals_the_kernel_and_broadcasts(runway):
    rng = np.random.default_rng(1)
    xe, ye, H = rng.uniform(-20000, 3000, 50), rng.uniform(-3000, 3000, 50), rng.uniform(0, 900, 50)
    s = ils(xe.reshape(5, 10), ye.reshape(5, 10), H.reshape(5, 10), runway)
    out = np.empty(len(ILS_SIGNALS))
    for k in (0, 17, 49):
        ils_signals(xe[k], ye[k], H[k], runway, 0.0, 0.0, out)
        for j, sig in enumerate(ILS_SIGNALS):
            assert s[sig.name].reshape(-1)[k] == out[j], sig.name
    assert ils(0.0, [0.0, 50.0, 100.0], 10.0, runway)["i_loc"].shape == (3,)


def test_position_above_the_antennas_is_finite(runway):
    s = ils(X_GS, Y_GS, 50.0, runway)
    assert np.isfinite([s[n] for n in ("Gamma_gs", "eps_gs", "i_gs")]).all()
    s = ils(X_LOC, 0.0, 50.0, runway)
    assert s["Gamma_loc"] == 0.0 and s["R_loc"] == 0.0
