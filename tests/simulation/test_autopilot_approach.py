"""Coupled approaches, go-around, VOR NAV and ALS on the NONLINEAR Beaver (spec 07 §7.7).

The bundled scenarios run through `read_scenario` and `simulate`: APILOT2 (still air, ideal
ILS), the APILOT3-like approach (category II errors at 100 %, ILS noise, sensor delays,
boundary-layer wind and Dryden turbulence), the go-around at 60 m and the VOR radial intercept.
Captures come from the mode-change log (metadata autopilot_mode_changes) and the recorded
`autopilot` and `navigation/<aid>` groups.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation.engine import simulate

DEG = math.pi / 180
SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


def run(name: str, *overrides: str):
    loaded = read_scenario(SCENARIOS / name, list(overrides))
    r = simulate(loaded.scenario, loaded.resources)
    assert r.metadata["complete"], r.metadata["stop_reason"]
    return r


def mode_log(r) -> list[tuple[float, str, str]]:
    return [(e["time"], e["symmetric"], e["asymmetric"])
            for e in json.loads(r.metadata["autopilot_mode_changes"])]  # fmt: skip


def first_time(r, symmetric: str | None = None, asymmetric: str | None = None) -> float:
    for t, sym, asym in mode_log(r):
        if (symmetric is None or sym == symmetric) and (asymmetric is None or asym == asymmetric):
            return t
    raise AssertionError(f"no {symmetric or asymmetric} in {mode_log(r)}")


@pytest.fixture(scope="module")
def apilot2():
    return run("apilot2-ils-approach.yaml")


@pytest.fixture(scope="module")
def apilot3():
    return run("apilot3-ils-approach.yaml")


@pytest.fixture(scope="module", params=[1, 7])
def apilot3_seed(request):
    """Further turbulence and noise seeds of the APILOT3-like approach."""
    return run("apilot3-ils-approach.yaml", f"seed={request.param}")


def check_captures(r):
    t_loc = first_time(r, asymmetric="LOC coupled")
    t_arm = first_time(r, symmetric="GS armed")
    t_gs = first_time(r, symmetric="GS coupled")
    assert mode_log(r)[0] == (0.0, "ALH", "LOC armed")
    assert 15 < t_loc <= t_arm < t_gs  # LOC first (never at the start), then GS armed, coupled
    ap, nav, t = r.groups["autopilot"], r.groups["navigation/RWY27"], r.time
    flown = np.isfinite(r["H"])  # a stopped run's samples after the stop are NaN
    # recorded from the logged change on; latched to the end
    assert np.all(ap["loc_captured"][flown & (t > t_loc + 0.05)] == 1)
    assert np.all(ap["loc_captured"][t < t_loc] == 0)
    assert np.all(ap["gs_captured"][flown & (t > t_gs + 0.05)] == 1)
    assert np.all(ap["sym_phase"][flown & (t > t_gs + 0.05)] == 1)
    # the localizer captured off the beam and not saturated; the glideslope near the path
    i = np.searchsorted(t, t_loc)
    assert 0 < abs(nav["i_loc"][i]) < 150
    i = np.searchsorted(t, t_gs)
    assert abs(nav["i_gs"][i]) < 10
    # GS captured from below: level in ALH (GS armed) under the indicated glide path, which
    # says "fly up" all the way to the capture (the category's offset moves the indicated
    # path above the geometric one, so compare with the indicated deviation)
    armed = (t > t_arm + 5) & (t < t_gs - 5)
    assert nav["d_gs"][armed][0] < -50
    assert np.all(np.sign(nav["i_gs"][armed]) == np.sign(nav["i_gs"][armed][0]))
    return t_gs


def approach_segment(r, t_gs):
    """Samples from GS capture down to 60 m above the threshold."""
    nav = r.groups["navigation/RWY27"]
    return (r.time >= t_gs) & (nav["Hf"] >= 60.0)


def test_apilot2_captures_loc_then_gs_and_tracks_tightly_in_still_air(apilot2):
    t_gs = check_captures(apilot2)
    nav = apilot2.groups["navigation/RWY27"]
    seg = approach_segment(apilot2, t_gs)
    assert seg.sum() > 900  # more than 90 s of approach
    # still air, ideal ILS: a few µA (observed max 1.95 µA localizer, 12.8 µA glideslope
    # during the push-over after the capture)
    assert np.abs(nav["i_loc"][seg]).max() < 3.0
    assert np.abs(nav["i_gs"][seg]).max() < 15.0
    late = seg & (apilot2.time > t_gs + 30)
    assert np.abs(nav["i_gs"][late]).max() < 2.0
    assert np.abs(nav["d_gs"][late]).max() < 1.0  # on the glide path within a metre
    assert np.abs(nav["yf"][late]).max() < 3.0  # on the centreline within 3 m


def check_cat2_deviations(r):
    t_gs = check_captures(r)
    nav = r.groups["navigation/RWY27"]
    seg = approach_segment(r, t_gs)
    assert seg.sum() > 700
    assert np.abs(nav["i_loc"][seg]).max() < 35.0
    assert np.abs(nav["i_gs"][seg]).max() < 75.0


def test_apilot3_captures_and_stays_within_the_deviation_bounds(apilot3):
    check_cat2_deviations(apilot3)


def test_apilot3_other_seeds_stay_within_the_deviation_bounds(apilot3_seed):
    check_cat2_deviations(apilot3_seed)


def test_apilot3_flies_the_category_ii_offset_path(apilot3):
    """The autopilot follows the indicated beams, so the true path is offset by the errors."""
    t_gs = first_time(apilot3, symmetric="GS coupled")
    nav = apilot3.groups["navigation/RWY27"]
    seg = approach_segment(apilot3, t_gs) & (apilot3.time > t_gs + 20)
    # localizer: indicated course 7.5 m left at the threshold, an angle arctan(7.5/x_loc)
    # from the antenna 2200 m beyond it: yf = -7.5/2200·R_loc
    expected_yf = -7.5 / 2200.0 * nav["R_loc"][seg]
    assert nav["yf"][seg].mean() == pytest.approx(expected_yf.mean(), rel=0.2)
    # glideslope: indicated zero at eps = -D/S = 0.075·|gamma_gs| = 0.225° above the path
    expected_dgs = np.tan(0.225 * DEG) * nav["R_gs"][seg]
    assert nav["d_gs"][seg].mean() == pytest.approx(expected_dgs.mean(), rel=0.2)
    assert nav["d_gs"][seg].mean() > 5.0 and nav["yf"][seg].mean() < -5.0
    # while the indicated deviations average near zero
    assert abs(nav["i_loc"][seg].mean()) < 3.0 and abs(nav["i_gs"][seg].mean()) < 10.0


def test_go_around_climbs_away_after_ga_engages():
    r = run("apilot-go-around.yaml")
    nav, t = r.groups["navigation/RWY27"], r.time
    t_ga = first_time(r, symmetric="GA")
    assert first_time(r, symmetric="GS coupled") < t_ga
    i = np.searchsorted(t, t_ga)
    assert nav["Hf"][i] == pytest.approx(60.0, abs=0.5)
    after = t > t_ga
    assert nav["Hf"][after].min() > 50.0  # stops descending within 10 m
    assert nav["Hf"][-1] > nav["Hf"][i] + 80.0  # and climbs away
    climb = np.gradient(r["H"], t)
    assert np.all(climb[t > t_ga + 10] > 0.5)
    assert np.abs(r["phi"][after]).max() < 5 * DEG  # wings level
    # GA flies PAH at the go-around attitude (+4° in this scenario), recorded as theta_ref
    ga = r.groups["autopilot"]["theta_ref"][after]
    np.testing.assert_allclose(ga, r["theta"][0] + 4 * DEG, atol=1e-12)
    assert r["V"][after].min() > 35.0
    # GA holds the pitch attitude 4° (the scenario's go_around_pitch_deg) above the trim's
    steady = t > t_ga + 20
    assert r["theta"][steady].mean() == pytest.approx(r["theta"][0] + 4 * DEG, abs=0.3 * DEG)


def test_vor_nav_captures_and_tracks_the_radial():
    r = run("apilot2-vor-nav.yaml")
    nav, ap, t = r.groups["navigation/VOR1"], r.groups["autopilot"], r.time
    assert mode_log(r)[0] == (0.0, "ALH", "NAV armed")
    t_nav = first_time(r, asymmetric="NAV coupled")
    assert 70 < t_nav < 100  # when the aircraft crosses the radial
    before = t < t_nav
    assert np.abs(r["psi"][before] - 60 * DEG).max() < 0.1 * DEG  # armed: heading hold
    assert np.all(ap["nav_captured"][t > t_nav + 0.05] == 1)
    tracking = t > t_nav + 60
    assert np.abs(nav["Gamma_vor"][tracking]).max() < 0.3 * DEG
    assert np.abs(r["psi"][tracking] - 90 * DEG).max() < 4 * DEG
    assert np.abs(r["H"] - 600.0).max() < 2.0
    assert np.abs(nav["Gamma_vor"][t > t[-1] - 30]).max() < 0.05 * DEG


def test_als_climbs_at_the_selected_rate_and_captures_the_selected_altitude():
    r = run("apilot1-als.yaml")
    t, H, V = r.time, r["H"], r["V"]
    log = mode_log(r)
    assert log[0] == (0.0, "ALS climbing", "RAH")
    assert log[1][1] == "ALS captured"
    t_cap = log[1][0]
    assert 50 < t_cap < 62  # 100 m at 2 m/s after the power comes up
    # the climb settles at the selected rate (the PAH integrator, fed through the washout,
    # integrates the climb-rate error), with the airspeed nearly constant at climb power
    climbing = (t > 20) & (t < 48)
    rate = np.gradient(H, t)[climbing]
    assert np.abs(rate - 2.0).max() < 0.06, rate.min()  # observed 1.97–1.99 m/s
    assert np.abs(V[climbing] - 45.0).max() < 1.5
    # the climb rate tapers near the selected altitude: no more than a few metres overshoot
    overshoot = H.max() - 709.6
    assert 0 < overshoot < 5.0, overshoot  # observed 3.3 m
    assert abs(H[-1] - 709.6) < 0.5
    assert np.abs(r["phi"]).max() < 1 * DEG  # RAH holds the wings level against the power
    assert r.groups["autopilot"]["alt_captured"][-1] == 1


def test_localizer_noise_cannot_capture_with_the_needle_on_its_stop():
    """AGARD R-632 localizer noise (σ = 15 µA, τ = 3.25 s): its rate makes the 10 s
    prediction cross while the current is still at full scale; the capture waits until the
    needle comes off the stop."""
    r = run("apilot3-ils-approach.yaml", "navaids.RWY27.noise.localizer=agard",
            "time.duration=40")  # fmt: skip
    t_loc = first_time(r, asymmetric="LOC coupled")
    nav, t = r.groups["navigation/RWY27"], r.time
    on_stop = np.abs(nav["i_loc"]) >= 150.0
    assert on_stop[t < 15].all()  # the approach starts at full scale
    assert not on_stop[np.searchsorted(t, t_loc)]
    assert t_loc >= t[~on_stop][0] - 0.1  # not before the needle first leaves the stop
