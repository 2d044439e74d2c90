"""The autopilot's named layouts: recorded signals by name, the mode table, the stacked arrays.

The recorded signals are checked against what they mean (the trim, the reference steps, the
ideal sensors) by name, so a signal table out of step with the kernel that writes it fails.
"""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.autopilot import AutopilotSection, encode_autopilot, kernels, stack_autopilots
from fdc_cli.autopilot.layout import ASYM_MODES, N_DISCRETE, SYM_MODES
from fdc_cli.autopilot.mode_table import ASYMMETRIC, SYMMETRIC, label
from fdc_cli.navigation.layout import N_PARAMS
from fdc_cli.units import DEG

from .harness import LinearLoop, beaver_linear


@pytest.fixture(scope="module")
def pah_rah_run():
    section = {
        "modes": ["PAH", "RAH"],
        "references": {
            "pitch_deg": {"steps": [{"at": 1.0, "size": 3.0}]},
            "roll_deg": {"steps": [{"at": 2.0, "size": -5.0}]},
        },
    }
    loop = LinearLoop(section, step=0.02)
    return loop, loop.run(6.0)


def test_recorded_references_are_the_trim_plus_the_steps(pah_rah_run):
    loop, r = pah_rah_run
    t, x0 = r["t"], loop.x0
    np.testing.assert_allclose(r["theta_ref"], x0[7] + np.where(t >= 1.0, 3.0 * DEG, 0.0))
    np.testing.assert_allclose(r["phi_ref"], x0[8] + np.where(t >= 2.0, -5.0 * DEG, 0.0))
    np.testing.assert_allclose(r["psi_ref"], x0[6])  # no heading mode: the trim heading
    np.testing.assert_allclose(r["H_ref"], x0[11])


def test_recorded_modes_and_ideal_sensors(pah_rah_run):
    loop, r = pah_rah_run
    assert set(r["sym_mode"]) == {1.0} and set(r["asym_mode"]) == {1.0}  # PAH, RAH (spec 07)
    assert set(r["t_sym_change"]) == {0.0} and set(r["loc_captured"]) == {0.0}
    # ideal sensors: the airspeed itself and the altitude and climb-rate deviations from trim
    np.testing.assert_allclose(r["V_meas"], r["V"], rtol=1e-12)
    np.testing.assert_allclose(r["dH_meas"], r["H"] - loop.x0[11], atol=1e-9)
    np.testing.assert_allclose(r["dHdot_meas"], r["Hdot"] - loop.xdot0[11], atol=1e-9)


def test_recorded_commands_reach_the_actuators(pah_rah_run):
    _, r = pah_rah_run
    later = r["t"] > 1.5
    # the pitch step commands nose-up elevator (negative δe), the roll step left aileron
    assert r["cmd_e"][later].min() < -1e-3 and r["ddeltae_ap"][later].min() < -1e-4
    assert np.all(np.abs(r["act_in_e"]) <= 10.0 * DEG + 1e-15)  # the ±10 V limiter
    before = r["t"] < 0.99
    for name in ("cmd_e", "ddeltae_ap", "dtheta_r", "cmd_a", "ddeltaa_ap"):
        np.testing.assert_allclose(r[name][before], 0.0, atol=1e-12)  # trimmed: no command


def test_signal_blocks_must_stay_together():
    assert kernels.SIG_REFERENCES == kernels.SIGNAL_INDEX["theta_ref"]
    with pytest.raises(ValueError, match="must follow each other"):
        kernels._run(("theta_ref", "phi_ref"))


def test_mode_table_codes_aliases_and_labels():
    assert SYM_MODES == {"PAH": 1, "ALH": 2, "ALS": 3, "GS": 4, "GA": 5}  # spec 07 §7.2
    assert ASYM_MODES == {"RAH": 1, "HH": 2, "HS": 2, "NAV": 3, "LOC": 4}
    assert label(SYMMETRIC, 3, 0.0) == "ALS climbing" and label(SYMMETRIC, 3, 1.0) == "ALS captured"
    assert label(ASYMMETRIC, 2, 0.0) == "HH" and label(ASYMMETRIC, 0, 0.0) == "off"
    description = dict((n, d) for n, _, d in kernels.SIGNALS)["asym_mode"]
    assert description.endswith("0 off, 1 RAH, 2 HH, 3 NAV, 4 LOC")
    section = AutopilotSection.model_validate({"modes": ["HS"]})  # the alias of HH
    assert section.modes == ["HS"]
    assert "HH/HS" in AutopilotSection.model_fields["modes"].description


class _Noise:
    def __init__(self, values, dt):
        self.values, self.dt = np.asarray(values, dtype=float), np.asarray(dt, dtype=float)
        self.count = np.array([self.values.shape[1]] * self.values.shape[0], dtype=np.int64)


class _Aids:
    params = np.zeros((0, N_PARAMS))


def test_stack_pads_parameters_and_copies_the_discrete_state():
    x0, u0, xdot0, _, _, ac = beaver_linear()
    short = encode_autopilot({"modes": ["PAH"]}, x0, u0, aircraft=ac, trim_xdot=xdot0)
    events = [{"at": 5.0, "engage": ["ALH"]}, {"at": 9.0, "engage": ["RAH"]}]
    long = encode_autopilot({"modes": ["PAH"], "events": events}, x0, u0, aircraft=ac,
                            trim_xdot=xdot0)  # fmt: skip
    arrays = stack_autopilots(
        [short, long], [_Aids(), _Aids()], [_Noise(np.ones((1, 3)), [0.1]),
                                            _Noise(np.ones((1, 5)), [0.2])]
    )  # fmt: skip
    assert arrays.prm.shape == (2, len(long.params)) and len(long.params) > len(short.params)
    np.testing.assert_array_equal(arrays.prm[0, : len(short.params)], short.params)
    np.testing.assert_array_equal(arrays.prm[0, len(short.params) :], 0.0)
    assert arrays.disc.shape == (2, N_DISCRETE)
    arrays.disc[0, :] = -7.0
    assert not np.any(short.discrete == -7.0)  # the loop updates copies
    assert arrays.nav_noise.shape == (2, 1, 5) and arrays.nav_noise[0, 0, 3:].tolist() == [0, 0]
    assert arrays.nav_dt.tolist() == [[0.1], [0.2]] and arrays.nav_count.dtype == np.int64
    assert arrays.nav_prm.shape == (2, 0, N_PARAMS)
