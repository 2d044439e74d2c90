"""Mode logic: captures, events, ALS → ALH (spec 07 §7.2, §7.7)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fdc_cli.autopilot import encode_autopilot, mode_changes
from fdc_cli.autopilot.kernels import autopilot_update, new_work
from fdc_cli.autopilot.layout import (
    ALH,
    D_ASYM,
    D_ASYM_PHASE,
    D_GS_CAPT,
    D_LOC_CAPT,
    D_LOG,
    D_LOG_COUNT,
    D_SYM,
    D_SYM_PHASE,
    D_T_GS,
    D_YMOD_A,
    D_YMOD_S,
    F_LOC_DIFF,
    GA,
    GS,
    HH,
    LOC,
    LOG_WIDTH,
    N_MEAS,
    N_Z,
    PAH,
    RAH,
    S_OFF_FILT,
    Z_H,
)
from fdc_cli.autopilot.modes import als_capture, gs_switch, loc_switch, nav_switch
from fdc_cli.autopilot.symmetric import climb_rate_reference
from fdc_cli.navigation.layout import N_OUT, O_GS_DEV, O_LOC_DEV, O_LOC_SAT
from fdc_cli.navigation.navaids import NavaidsSection
from fdc_cli.navigation.signals import encode_navaids

X0 = np.array([45.0, 0.126, 0.0, 0, 0, 0, 0, 0.126, 0, 0, 0, 609.6])
DEG = math.pi / 180


def test_switch_functions():
    assert not gs_switch(-0.1, math.nan, 0.005)
    assert gs_switch(-0.004, -0.1, 0.005)
    assert gs_switch(0.02, -0.02, 0.005)  # crossed within one step
    # locswtch: the 10 s prediction on the other side of the beam
    assert not loc_switch(0.02, -0.0015, 10.0, 1e-4)
    assert loc_switch(0.02, -0.0021, 10.0, 1e-4)
    assert loc_switch(-0.02, 0.0021, 10.0, 1e-4)
    assert not loc_switch(-0.02, -0.001, 10.0, 1e-4)  # moving away
    assert nav_switch(5e-5, 0.01, 1e-4) and nav_switch(-0.001, 0.001, 1e-4)
    assert not nav_switch(0.001, 0.002, 1e-4)
    assert als_capture(1.9, 2.0) and als_capture(-1.9, 2.0) and not als_capture(2.1, 2.0)


class Bench:
    """The update kernel driven with synthetic ILS signals."""

    def __init__(self, section):
        nav = encode_navaids(
            NavaidsSection.model_validate({"RWY": {"type": "ils", "threshold": {"ahead": 9000}}}),
            X0,
        )
        self.enc = encode_autopilot(section, X0, np.zeros(6), nav)
        self.y = np.concatenate([X0, self.enc.y0])
        self.disc = self.enc.discrete.copy()
        self.nav = np.zeros((1, N_OUT))
        self.meas = np.concatenate([X0, [0.0]])
        self.work = new_work()
        assert len(self.meas) == N_MEAS

    def update(self, t, eps_rad=-0.01, gamma=0.05, gamma_rate=0.0):
        self.nav[0, O_GS_DEV] = eps_rad
        self.nav[0, O_LOC_DEV] = gamma
        k = 12 + int(self.enc.params[S_OFF_FILT]) + F_LOC_DIFF
        self.y[k] = gamma - gamma_rate  # the filter state giving Γ̇ = Γ − x
        return autopilot_update(t, self.y, 12, self.enc.params, self.disc, self.meas, self.nav,
                                self.work)  # fmt: skip


@pytest.mark.parametrize("target, sign", [(709.6, 1.0), (509.6, -1.0)])
def test_als_climb_rate_tapers_near_the_selected_altitude(target, sign):
    """|Ḣ_cmd| = min(|Ḣ_ref|, |H_sel − H|/τ) toward H_sel; τ = 5 s, Ḣ_ref = 2 m/s."""
    b = Bench({"modes": ["ALS"], "references": {"altitude": {"value": target},
                                                 "climb_rate": {"value": 2.0}}})  # fmt: skip
    z = np.zeros(N_Z)
    for to_go, expected in [(100.0, 2.0), (10.0, 2.0), (5.0, 1.0), (1.0, 0.2), (0.0, 0.0)]:
        z[Z_H] = target - sign * to_go
        rate = climb_rate_reference(0.0, b.enc.params, b.disc, z)  # Ḣ0 = 0 in level trim
        assert rate == pytest.approx(sign * expected, abs=1e-12), to_go
    z[Z_H] = target + sign * 3.0  # overshot: back toward H_sel
    assert climb_rate_reference(0.0, b.enc.params, b.disc, z) == pytest.approx(-sign * 0.6)


def test_gs_armed_then_coupled_from_below():
    b = Bench({"modes": ["GS", "HH"]})
    assert b.disc[D_SYM] == GS and b.disc[D_SYM_PHASE] == 0
    np.testing.assert_array_equal(b.disc[D_YMOD_S : D_YMOD_S + 5], [1, 1, 1, 0, 0])  # = ALH
    t = 0.0
    for eps_deg in np.arange(-0.3, -0.0049, 0.001):  # climbing toward the beam from below
        b.update(t, eps_rad=eps_deg * DEG)
        if eps_deg < -0.0051:
            assert b.disc[D_SYM_PHASE] == 0, eps_deg
        t += 0.01
    assert b.disc[D_SYM_PHASE] == 1 and b.disc[D_GS_CAPT] == 1
    assert 0 < b.disc[D_T_GS] <= t
    np.testing.assert_array_equal(b.disc[D_YMOD_S : D_YMOD_S + 5], [1, 1, 0, 0, 1])
    b.update(t + 0.01, eps_rad=-0.2 * DEG)  # latched
    assert b.disc[D_SYM_PHASE] == 1


def test_gs_threshold_is_in_degrees():
    b = Bench({"modes": ["GS"]})
    b.update(0.0, eps_rad=-0.004)  # −0.23°: far from the beam in degrees, < 0.005 in rad
    assert b.disc[D_SYM_PHASE] == 0


def test_loc_armed_then_coupled_at_the_predicted_intercept():
    b = Bench({"modes": ["PAH", "LOC"]})
    assert b.disc[D_ASYM] == LOC and b.disc[D_ASYM_PHASE] == 0
    np.testing.assert_array_equal(b.disc[D_YMOD_A : D_YMOD_A + 5], [1, 1, 1, 0, 0])  # = HH
    # right of the beam, closing at 0.0015 rad/s: prediction Γ + 10Γ̇ still right of it
    gamma, rate, t = 0.03, -0.0015, 0.0
    while b.disc[D_ASYM_PHASE] == 0 and t < 30:
        b.update(t, gamma=gamma, gamma_rate=rate)
        predicted = gamma + 10 * rate
        assert (b.disc[D_ASYM_PHASE] == 1) == (predicted < -1e-4)
        gamma += rate * 0.01
        t += 0.01
    assert b.disc[D_ASYM_PHASE] == 1 and b.disc[D_LOC_CAPT] == 1
    assert gamma > 0.01  # captured about 10 s before the beam, not at it
    np.testing.assert_array_equal(b.disc[D_YMOD_A : D_YMOD_A + 5], [1, 1, 0, 0, 1])


def test_loc_does_not_capture_with_the_needle_on_its_stop():
    """Full-scale current (|i| ≥ 150 µA): the deviation carries no rate, no capture."""
    b = Bench({"modes": ["PAH", "LOC"]})
    b.nav[0, O_LOC_SAT] = 1.0
    b.update(0.0, gamma=0.05, gamma_rate=-0.02)  # the prediction is across the beam
    assert b.disc[D_ASYM_PHASE] == 0
    b.nav[0, O_LOC_SAT] = 0.0
    b.update(0.01, gamma=0.05, gamma_rate=-0.02)
    assert b.disc[D_ASYM_PHASE] == 1


def test_events_time_condition_capture_and_log():
    b = Bench(
        {
            "modes": ["ALH", "LOC"],
            "events": [
                {"when": {"captured": "LOC"}, "engage": ["GS"]},
                {"when": {"signal": "H", "below": 300.0}, "engage": ["GA"]},
                {"at": 50.0, "engage": ["PAH"]},
            ],
        }
    )
    b.update(0.0, gamma=0.03, gamma_rate=0.0)
    assert b.disc[D_SYM] == ALH
    b.update(1.0, gamma=0.03, gamma_rate=-0.01)  # LOC captures; GS armed in the same step
    assert b.disc[D_ASYM_PHASE] == 1
    b.update(1.01, gamma=0.03, gamma_rate=-0.01)
    assert b.disc[D_SYM] == GS
    b.meas[11] = 299.0
    b.update(2.0)
    assert b.disc[D_SYM] == GA and b.disc[D_ASYM] == RAH  # wings level
    b.meas[11] = 609.6
    b.update(50.0)
    assert b.disc[D_SYM] == PAH
    n = int(b.disc[D_LOG_COUNT])
    log = b.disc[D_LOG : D_LOG + n * LOG_WIDTH].reshape(n, LOG_WIDTH)
    assert log[0, 0] == 0.0 and log[0, 1] == ALH and log[0, 3] == LOC
    assert list(log[:, 1]) == [ALH, ALH, GS, GA, PAH]
    assert log[1, 4] == 1.0  # LOC coupled at t = 1
    assert log[-1, 0] == 50.0
    _ = HH
    assert mode_changes(b.disc) == [
        {"time": 0.0, "symmetric": "ALH", "asymmetric": "LOC armed"},
        {"time": 1.0, "symmetric": "ALH", "asymmetric": "LOC coupled"},
        {"time": 1.01, "symmetric": "GS armed", "asymmetric": "LOC coupled"},
        {"time": 2.0, "symmetric": "GA", "asymmetric": "RAH"},
        {"time": 50.0, "symmetric": "PAH", "asymmetric": "RAH"},
    ]


def test_heading_reference_syncs_at_a_later_engagement():
    from fdc_cli.autopilot.layout import D_BASE, R_PSI

    b = Bench({"modes": ["PAH", "RAH"], "events": [{"at": 5.0, "engage": ["HH"]}]})
    b.meas[6] = 0.3  # the heading has changed by then
    b.update(5.0)
    assert b.disc[D_ASYM] == HH and b.disc[D_BASE + R_PSI] == pytest.approx(0.3)
