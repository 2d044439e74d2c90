"""VOR radial, course deviation, TO/FROM, cone of silence, range; DME slant range (05 §5.4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.navigation import dme, vor, vor_signals
from fdc_cli.navigation.layout import VOR_SIGNALS
from fdc_cli.navigation.vor import vor_range, wrap_2pi, wrap_pi

from .conftest import DEG, NM, encode, vor_row


@pytest.mark.parametrize(
    "xe, ye, radial_deg",
    [
        (1000.0, 0.0, 0.0), (1000.0, 1000.0, 45.0), (0.0, 1000.0, 90.0), (-1000.0, 1000.0, 135.0),
        (-1000.0, 0.0, 180.0), (-1000.0, -1000.0, 225.0), (0.0, -1000.0, 270.0),
        (1000.0, -1000.0, 315.0), (-1000.0, 577.35, 150.0), (-1000.0, -577.35, 210.0),
    ],
)  # fmt: skip
def test_radials_in_all_four_quadrants(xe, ye, radial_deg):
    s = vor(xe, ye, 600.0, 0.0, vor_row())
    assert math.degrees(s["QDR"]) == pytest.approx(radial_deg, abs=1e-3)
    assert 0.0 <= s["QDR"] < 2 * math.pi
    assert s["R_vor"] == pytest.approx(math.hypot(xe, ye))


def test_radial_of_a_station_away_from_the_origin():
    row = vor_row(position={"at": [5000.0, -2000.0]}, elevation=100.0)
    s = vor(4000.0, -3000.0, 600.0, 0.0, row)  # south-west of the station
    assert math.degrees(s["QDR"]) == pytest.approx(225.0)
    assert s["elev_vor"] == pytest.approx(math.atan2(500.0, math.hypot(1000.0, 1000.0)))


def test_course_deviation_cdi_limit_and_scale_error():
    row = vor_row(course_deg=90.0)
    on = vor(0.0, 5000.0, 600.0, math.radians(90.0), row)  # on radial 090
    assert on["Gamma_vor"] == pytest.approx(0.0, abs=1e-12) and not on["cdi_saturated"]
    r80 = 5000.0 * np.array([math.cos(80 * DEG), math.sin(80 * DEG)])
    s = vor(r80[0], r80[1], 600.0, 0.0, row)  # radial 080: CD - QDR = +10°
    assert math.degrees(s["Gamma_vor_unlim"]) == pytest.approx(10.0)
    assert s["cdi_saturated"]
    r70 = 5000.0 * np.array([math.cos(70 * DEG), math.sin(70 * DEG)])
    s = vor(r70[0], r70[1], 600.0, 0.0, row)
    assert math.degrees(s["Gamma_vor_unlim"]) == pytest.approx(20.0)
    assert math.degrees(s["Gamma_vor"]) == pytest.approx(10.0)
    r95 = 5000.0 * np.array([math.cos(95 * DEG), math.sin(95 * DEG)])
    s = vor(r95[0], r95[1], 600.0, 0.0, vor_row(course_deg=90.0, scale_error_percent=5.0))
    assert math.degrees(s["Gamma_vor"]) == pytest.approx(-5.0 * 1.05)
    s = vor(r95[0], r95[1], 600.0, 0.0, vor_row(course_deg=90.0, cdi_limit_deg=2.5))
    assert math.degrees(s["Gamma_vor"]) == pytest.approx(-2.5)


def test_wrap_across_north():
    row = vor_row(course_deg=355.0)
    p = 5000.0 * np.array([math.cos(5 * DEG), math.sin(5 * DEG)])
    s = vor(p[0], p[1], 600.0, 0.0, row)  # radial 005, course 355: 10° left of the radial
    assert math.degrees(s["Gamma_vor_unlim"]) == pytest.approx(-10.0)
    assert wrap_pi(math.pi) == pytest.approx(-math.pi) and wrap_2pi(-1e-20) < 2 * math.pi


def test_bias_and_noise_shift_the_indicated_radial():
    s = vor(0.0, 5000.0, 600.0, 0.0, vor_row(bias_deg=2.0), noise=math.radians(0.5))
    assert math.degrees(s["QDR"]) == pytest.approx(92.5)
    assert math.degrees(s["QDR_true"]) == pytest.approx(90.0)


def test_to_from_flips_when_the_station_passes_abeam():
    """Flying east along ye past a station at the origin, 300 m to its north."""
    ye = np.linspace(-5000.0, 5000.0, 101)
    for mode in ("radial", "course"):
        s = vor(300.0, ye, 600.0, math.radians(90.0), vor_row(course_deg=90.0, mode=mode))
        assert (s["to_flag"] == (ye < 0)).all(), mode
    # radial mode: TO/FROM follows the heading; turning back reverses it
    s = vor(0.0, 2000.0, 600.0, math.radians(270.0), vor_row(course_deg=90.0))
    assert s["to_flag"]


def test_course_mode_reads_the_same_sense_to_and_from_the_station():
    row = vor_row(course_deg=90.0, mode="course")
    north = 200.0  # north of the course line = left of an eastbound aircraft: fly right (+)
    to_side = vor(north, -5000.0, 600.0, math.radians(90.0), row)
    from_side = vor(north, 5000.0, 600.0, math.radians(90.0), row)
    assert to_side["to_flag"] and not from_side["to_flag"]
    expected = math.atan(north / 5000.0)
    assert to_side["Gamma_vor"] == pytest.approx(expected)
    assert from_side["Gamma_vor"] == pytest.approx(expected)
    south = vor(-north, -5000.0, 600.0, math.radians(90.0), row)
    assert south["Gamma_vor"] == pytest.approx(-expected)
    # radial mode (FDC): the inbound side reads full scale
    radial = vor(north, -5000.0, 600.0, math.radians(90.0), vor_row(course_deg=90.0))
    assert radial["cdi_saturated"]


def test_cone_of_silence_above_the_station():
    dH = 600.0
    edge = dH / math.tan(40.0 * DEG)  # 715 m
    for R, inside in ((0.0, True), (edge - 1.0, True), (edge + 1.0, False), (5000.0, False)):
        s = vor(R, 0.0, dH, 0.0, vor_row())
        assert bool(s["cone_flag"]) is inside, R
    s = vor(0.0, 0.0, 600.0, 0.0, vor_row(cone_deg=60.0))
    assert s["cone_flag"]


def test_range_limit():
    assert vor_range(1000.0) == pytest.approx(135.6e3, rel=1e-3)  # spec: about 135.6 km
    assert vor_range(0.0) == pytest.approx(80861.2)
    R_max = vor_range(1000.0)
    for R, out in ((R_max - 10.0, False), (R_max + 10.0, True)):
        s = vor(R, 0.0, 1000.0, 0.0, vor_row())
        assert bool(s["vor_range_flag"]) is out
        assert s["R_vor_max"] == pytest.approx(R_max)


def test_vor_wrapper_equals_the_kernel():
    rng = np.random.default_rng(3)
    xe, ye = rng.uniform(-9000, 9000, 20), rng.uniform(-9000, 9000, 20)
    psi = rng.uniform(0, 2 * math.pi, 20)
    row = vor_row(course_deg=123.0, mode="course", scale_error_percent=5.0)
    s = vor(xe, ye, 700.0, psi, row)
    out = np.empty(len(VOR_SIGNALS))
    for k in range(20):
        vor_signals(xe[k], ye[k], 700.0, psi[k], row, 0.0, out)
        for j, sig in enumerate(VOR_SIGNALS):
            assert s[sig.name][k] == out[j]


def test_dme_slant_range_bias_and_range_flag():
    e = encode({"D": {"type": "dme", "position": {"at": [0.0, 0.0]}, "elevation": 100.0}})
    s = dme(3000.0, 4000.0, 100.0, e.row("D"))
    assert s["dme"] == pytest.approx(5000.0) and s["dme_ground"] == pytest.approx(5000.0)
    assert s["dme_nm"] == pytest.approx(5000.0 / 1852.0)
    s = dme(0.0, 0.0, 1952.0, e.row("D"))  # overhead: the slant range is the height
    assert s["dme_nm"] == pytest.approx(1.0) and s["dme_ground"] == 0.0
    e = encode(
        {"D": {"type": "dme", "position": {"at": [0.0, 0.0]}, "bias_nm": 0.1, "max_range_nm": 2.0}}
    )
    s = dme(np.array([3700.0, 3710.0]), 0.0, 0.0, e.row("D"))
    assert s["dme_nm"] == pytest.approx(np.array([3700.0, 3710.0]) / NM + 0.1)
    assert s["dme_range_flag"].tolist() == [False, True]
    assert dme(0.0, 0.0, 0.0, e.row("D"), noise=-1000.0)["dme"] == 0.0  # never negative
