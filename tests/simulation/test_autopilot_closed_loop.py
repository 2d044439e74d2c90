"""The autopilot flying the NONLINEAR Beaver through `simulate` (docs/autopilot.md, 07 §7.7).

PAH, ALH, RAH and HH steps from a level trim at 45 m/s, 609.6 m; a saturated limiter; the
discrete FCC; the recorded `autopilot` group and mode-change log; validation of the section
against the scenario; and runs without an autopilot, which must not change at all.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from pydantic import ValidationError

from fdc_cli import simulate
from fdc_cli.autopilot.kernels import SIGNALS
from fdc_cli.simulation.scenario import Scenario

DEG = math.pi / 180
TRIM_45 = {"trim": {"speed": 45, "altitude": 609.6}}


def scenario(autopilot=None, duration=20.0, step=0.01, **fields) -> Scenario:
    data = {"initial": TRIM_45, "time": {"duration": duration, "step": step}}
    if autopilot is not None:
        data["autopilot"] = autopilot
    data.update(fields)
    return Scenario.model_validate(data)


def fly(autopilot, duration=20.0, step=0.01, **fields):
    r = simulate(scenario(autopilot, duration, step, **fields))
    assert r.metadata["complete"], r.metadata["stop_reason"]
    return r


def test_pah_pitch_step_settles_with_small_overshoot():
    r = fly({"modes": ["PAH"], "references": {"pitch_deg": {"steps": [{"at": 1, "size": 3}]}}},
            duration=30)  # fmt: skip
    dtheta = (r["theta"] - r["theta"][0]) / DEG
    assert np.abs(dtheta[r.time < 1]).max() < 1e-6  # trimmed: nothing happens before the step
    assert dtheta.max() < 3 * 1.15  # about 12 % overshoot
    assert abs(dtheta[-1] - 3.0) < 0.1
    ap = r.groups["autopilot"]
    assert ap["theta_ref"][-1] == pytest.approx(r["theta"][0] + 3 * DEG)
    # the autopilot's deflection is part of the recorded elevator input
    de_trim = r.trim["inputs"]["deltae"]
    np.testing.assert_allclose(r["deltae"] - de_trim, ap["ddeltae_ap"], atol=1e-12)


def test_alh_altitude_step_is_captured():
    r = fly({"modes": ["ALH"], "references": {"altitude": {"steps": [{"at": 1, "size": 20}]}}},
            duration=80, step=0.02)  # fmt: skip
    dH = r["H"] - r["H"][0]
    overshoot = (dH.max() - 20.0) / 20.0
    # observed 12.9 % on the nonlinear model at trim power (spec target < 15 %)
    assert overshoot < 0.15, overshoot
    assert abs(dH[-1] - 20.0) < 1.0


def test_rah_roll_step_holds_with_small_sideslip():
    r = fly({"modes": ["PAH", "RAH"], "references": {"roll_deg": {"steps": [{"size": 10}]}}},
            duration=30, step=0.02)  # fmt: skip
    phi = r["phi"] / DEG
    assert abs(phi[-1] - 10.0) < 0.3 and phi.max() < 12.0
    beta = np.abs(r["beta"]) / DEG
    assert beta[r.time > 8].max() < 1.0  # |β| < 1° after the roll-in (about 0.7°)


def test_hh_heading_step_is_captured_within_the_bank_limit():
    r = fly({"modes": ["PAH", "HH"], "references": {"heading_deg": {"steps": [{"size": 20}]}}},
            duration=60, step=0.02)  # fmt: skip
    dpsi = (r["psi"] - r["psi"][0]) / DEG
    assert abs(dpsi[-1] - 20.0) < 0.5 and dpsi.max() < 23.0
    assert np.abs(r["phi"]).max() <= 30.0 * DEG


def test_limiter_saturates_a_large_command():
    r = fly({"modes": ["PAH"], "references": {"pitch_deg": {"steps": [{"size": 10}]}},
             "limit_volts": 0.5}, duration=3)  # fmt: skip
    ap = r.groups["autopilot"]
    assert np.abs(ap["cmd_e"]).max() > 0.5 * DEG  # the law asks for more
    assert np.abs(ap["act_in_e"]).max() == pytest.approx(0.5 * DEG, rel=1e-9)
    assert np.all(np.abs(ap["act_in_e"]) <= 0.5 * DEG + 1e-15)


def test_discrete_fcc_flies_like_the_continuous_one():
    ap = {"modes": ["PAH"], "references": {"pitch_deg": {"steps": [{"at": 1, "size": 3}]}}}
    c = fly(ap, duration=10)
    d = fly({**ap, "fcc": {"type": "discrete", "sample_rate": 50}}, duration=10)
    np.testing.assert_allclose(d["theta"], c["theta"], atol=0.15 * DEG)
    assert json.loads(d.metadata["autopilot_states"]) == [f"actuator_{c}{j}" for c in "ear"
                                                          for j in range(3)]  # fmt: skip


def test_events_are_logged_and_recorded(tmp_path):
    r = fly(
        {"modes": ["PAH"], "events": [{"at": 2.0, "engage": ["ALH", "HH"]},
                                      {"at": 4.0, "disengage": ["asymmetric"]}]},
        duration=5,
    )  # fmt: skip
    ap = r.groups["autopilot"]
    assert set(ap) == {name for name, _, _ in SIGNALS}
    assert r.units["autopilot"]["theta_ref"] == "rad"
    log = json.loads(r.metadata["autopilot_mode_changes"])
    assert [(e["time"], e["symmetric"], e["asymmetric"]) for e in log] == [
        (0.0, "PAH", "off"), (2.0, "ALH", "HH"), (4.0, "ALH", "off")]  # fmt: skip
    t = r.time
    # the sample at the change already shows the new modes (the logic runs before recording)
    assert np.all(ap["sym_mode"][t < 1.999] == 1) and np.all(ap["sym_mode"][t > 1.999] == 2)
    assert np.all(ap["asym_mode"][(t > 1.999) & (t < 3.999)] == 2)
    assert np.all(ap["asym_mode"][t > 3.999] == 0)
    # the log is also an attribute of the file's /autopilot group
    import h5py

    from fdc_cli.formats.hdf5_results import write_results

    write_results(r, tmp_path / "r.h5")
    with h5py.File(tmp_path / "r.h5") as f:
        assert json.loads(f["autopilot"].attrs["mode_changes"]) == log
    # the plots mark the mode changes
    from fdc_cli.postprocessing.plots import events_of

    # the plots mark the modes engaged, named as the log names them (a mode switched off is
    # the end of its band, not an event)
    marked = {(round(e.time, 1), e.label.split()[0]) for e in events_of(r) if e.kind == "mode"}
    assert marked == {(0.0, "PAH"), (2.0, "ALH"), (2.0, "HH")}


def test_multistep_integrators_restart_after_a_mode_change():
    """A mode engagement resets filter states: AB2 and AB3 must not extrapolate across it.

    With the history restarted the observed order stays 2 and 3; extrapolating the old
    derivatives over the reset would make one step's error O(h) and the order 1. (Steps
    small enough for the Padé delay poles near −100 ± 58j to lie in the AB stability regions.)
    """
    ap = {"modes": ["PAH"], "references": {"pitch_deg": {"steps": [{"at": 0.0, "size": 2}]}},
          "events": [{"at": 1.0, "engage": ["ALH", "RAH"]}]}  # fmt: skip

    def flown(method, h):
        r = fly(ap, integrator={"method": method},
                time={"duration": 2.0, "step": h, "output_interval": 0.1})  # fmt: skip
        return np.stack([r[name] for name in ("q", "theta", "p")])[:, r.time > 0.999]

    reference = flown("rk4", 0.0005)
    for method, expected in (("ab2", 2.0), ("ab3", 3.0)):
        errors = [np.abs(flown(method, h) - reference).max() for h in (0.004, 0.002)]
        order = math.log2(errors[0] / errors[1])
        assert order > expected - 0.4, (method, errors, order)


def test_autopilot_in_an_ensemble_equals_single_runs():
    ap = {"modes": ["PAH"], "references": {"pitch_deg": {"steps": [{"at": 0.5, "size": 2}]}}}
    speeds = [42.0, 48.0]
    ens = fly(ap, duration=4, ensemble={"members": 2,
              "vary": [{"path": "initial.trim.speed", "values": speeds}]})  # fmt: skip
    assert ens["theta"].shape[0] == 2
    logs = json.loads(ens.metadata["autopilot_mode_changes"])
    assert len(logs) == 2
    for i, v in enumerate(speeds):
        single = fly(ap, duration=4, initial={"trim": {"speed": v, "altitude": 609.6}})
        for name in ("theta", "V", "q", "deltae"):
            np.testing.assert_allclose(ens[name][i], single[name], rtol=1e-12, atol=1e-12)


def test_without_modes_a_trimmed_aircraft_stays_trimmed():
    plain = simulate(scenario(duration=10))
    off = fly({"modes": []}, duration=10)
    for name in ("V", "alpha", "theta", "q", "H", "deltae", "deltaa", "deltar"):
        np.testing.assert_allclose(off[name], plain[name], rtol=0, atol=1e-9, err_msg=name)


def test_no_autopilot_leaves_the_results_unchanged():
    # final values of this run computed by the engine before the autopilot was integrated
    before = {"V": 45.336211522646366, "q": 0.0033599719429641033, "theta": 0.13098172286615142,
              "phi": 0.0025720379358610827, "beta": -0.013192818332315082,
              "H": 607.715596817988}  # fmt: skip
    r = simulate(
        scenario(
            duration=5,
            inputs={
                "deltae": [{"type": "doublet", "start": 1, "half_duration": 1, "amplitude_deg": 2}],
                "deltaa": [{"type": "doublet", "start": 0.5, "half_duration": 1,
                            "amplitude_deg": 1}],
            },
        )
    )  # fmt: skip
    assert "autopilot" not in r.groups and "autopilot_mode_changes" not in r.metadata
    for name, value in before.items():
        assert r[name][-1] == pytest.approx(value, rel=1e-13, abs=1e-15), name


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"autopilot": {"modes": ["LOC"]}}, "needs an ILS"),
        ({"autopilot": {"modes": ["PAH"], "fcc": {"type": "discrete", "sample_rate": 30}}},
         "whole multiple of the step"),
        ({"autopilot": {"modes": ["PAH"]}, "integrator": {"method": "rk45"}}, "fixed-step"),
        ({"autopilot": {"modes": ["PAH"], "events": [
            {"when": {"signal": "RWY.Hf", "below": 60}, "engage": ["GA"]}]}}, "no navaid"),
    ],
)  # fmt: skip
def test_section_is_validated_against_the_scenario(fields, message):
    with pytest.raises(ValidationError, match=message):
        scenario(**fields)
