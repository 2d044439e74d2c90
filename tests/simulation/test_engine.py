"""The simulation engine: equilibrium, integrator order, ensembles, linear model, wind, stops."""

import math

import numpy as np
import pytest
from pydantic import ValidationError

from fdc_cli import simulate
from fdc_cli.simulation.engine import SimulationInterrupted
from fdc_cli.simulation.scenario import Scenario

TRIM_45 = {"trim": {"speed": 45, "altitude": 609.6}}


def scenario(**fields) -> Scenario:
    data = {"initial": TRIM_45, "time": {"duration": 10, "step": 0.01}}
    data.update(fields)
    return Scenario.model_validate(data)


def run(**fields):
    return simulate(scenario(**fields))


def test_trimmed_aircraft_stays_in_equilibrium():
    r = run(time={"duration": 120, "step": 0.01, "output_interval": 1.0})
    assert r.metadata["complete"] and r.metadata["stop_reason"] == "completed"
    assert np.max(np.abs(r["V"] - r["V"][0])) < 1e-4
    assert np.max(np.abs(r["theta"] - r["theta"][0])) < 1e-6
    assert np.max(np.abs(r["beta"] - r["beta"][0])) < 1e-6
    # it flies north at constant altitude
    assert r["H"][-1] == pytest.approx(609.6, abs=1e-3)
    # wings level at heading 0 with sideslip beta: the ground velocity is V [cos b, sin b]
    V, beta = r["V"][0], r["beta"][0]
    assert r["xe"][-1] == pytest.approx(120 * V * math.cos(beta), rel=1e-9)
    assert r["ye"][-1] == pytest.approx(120 * V * math.sin(beta), rel=1e-6)


SMOOTH = {
    "deltae": [{"type": "sine", "start": 0, "amplitude_deg": 2, "frequency_hz": 0.3}],
    "deltaa": [{"type": "sine", "start": 0, "amplitude_deg": 1, "frequency_hz": 0.2}],
}


def _states(r):
    return np.array([r[n] for n in ("V", "alpha", "beta", "p", "q", "r", "theta", "phi")])


def test_fixed_step_methods_converge_at_their_order():
    # smooth inputs (the order shows only for smooth right-hand sides), 8 s, compared at 0.08 s
    common = {"inputs": SMOOTH, "record": ["states"]}
    reference = run(
        time={"duration": 8, "step": 0.01, "output_interval": 0.08},
        integrator={"method": "dop853", "rtol": 1e-12, "atol": 1e-12},
        **common,
    )
    expected_order = {"rk4": 4, "euler": 1, "ab2": 2, "ab3": 3}
    for method, order in expected_order.items():
        errors = []
        for h in (0.04, 0.02):
            r = run(
                time={"duration": 8, "step": h, "output_interval": 0.08},
                integrator={"method": method},
                **common,
            )
            errors.append(np.max(np.abs(_states(r) - _states(reference))))
        observed = math.log2(errors[0] / errors[1])
        assert observed == pytest.approx(order, abs=0.35), (method, errors)


def test_adaptive_methods_agree_with_rk4():
    common = {"inputs": SMOOTH, "record": ["states"], "time": {"duration": 5, "step": 0.01}}
    rk4 = run(**common)
    for method in ("rk45", "lsoda"):
        r = run(integrator={"method": method, "rtol": 1e-10, "atol": 1e-10}, **common)
        np.testing.assert_allclose(_states(r), _states(rk4), atol=1e-6)


def test_ensemble_equals_members_run_one_by_one():
    amplitudes = [1.0, -2.0, 3.0]
    speeds = [40.0, 45.0, 50.0]
    inputs = {"deltae": [{"type": "doublet", "start": 1, "half_duration": 1, "amplitude_deg": 0}]}
    ensemble = run(
        inputs=inputs,
        ensemble={
            "members": 3,
            "vary": [
                {"path": "inputs.deltae[0].amplitude_deg", "values": amplitudes},
                {"path": "initial.trim.speed", "values": speeds},
            ],
        },
    )
    assert ensemble.members == 3
    assert ensemble["V"].shape == (3, len(ensemble.time))
    for i, (a, v) in enumerate(zip(amplitudes, speeds)):
        member_inputs = {"deltae": [{**inputs["deltae"][0], "amplitude_deg": a}]}
        single = run(inputs=member_inputs, initial={"trim": {"speed": v, "altitude": 609.6}})
        for name in single.signal_names():
            np.testing.assert_allclose(
                ensemble[name][i], single[name], rtol=1e-12, atol=1e-12, err_msg=name
            )


def test_ensemble_random_variation_is_reproducible_and_seeded():
    def draw(seed):
        r = run(
            seed=seed,
            time={"duration": 1, "step": 0.01},
            record=["inputs"],
            inputs={"deltae": [{"type": "step", "start": 0, "amplitude_deg": 0}]},
            ensemble={
                "members": 20,
                "vary": [{"path": "inputs.deltae[0].amplitude_deg", "normal": [0.0, 2.0]}],
            },
        )
        return r["deltae"][:, -1] - r.trim["inputs"]["deltae"], r.metadata["member_seed"]

    a, seeds_a = draw(1)
    b, seeds_b = draw(1)
    c, _ = draw(2)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(seeds_a, seeds_b)
    assert not np.allclose(a, c)
    assert np.std(np.degrees(a)) == pytest.approx(2.0, rel=0.5)
    assert len(set(seeds_a)) == 20


def _doublet(amplitude_deg):
    return {
        "deltae": [
            {"type": "doublet", "start": 1, "half_duration": 1, "amplitude_deg": amplitude_deg}
        ]
    }


def test_linear_model_matches_small_inputs_and_departs_for_large_ones():
    def deviation(model, amplitude):
        r = run(model=model, inputs=_doublet(amplitude), time={"duration": 30, "step": 0.01})
        return np.array([r["V"] - r["V"][0], r["q"], r["theta"] - r["theta"][0]])

    def relative_difference(amplitude):
        lin, non = deviation("linear", amplitude), deviation("nonlinear", amplitude)
        return np.max(np.abs(lin - non), axis=1) / np.max(np.abs(non), axis=1)

    small = relative_difference(0.2)
    assert np.all(small < 0.03), small  # within a few percent
    # the difference is the model's second-order part: doubling the input doubles it
    np.testing.assert_allclose(relative_difference(0.4) / small, 2.0, rtol=0.1)
    large = relative_difference(12.0)
    assert np.max(large) > 0.15, large  # visibly not


def test_linear_model_records_no_outputs():
    r = run(model="linear", time={"duration": 1, "step": 0.01})
    assert "outputs" not in r.groups and "derivatives" in r.groups


def test_constant_wind_keeps_equilibrium_and_drifts_the_track():
    r = run(
        wind={"constant": {"speed": 10, "from_deg": 270}},
        time={"duration": 60, "step": 0.01, "output_interval": 1},
    )
    for name, tolerance in (
        ("V", 1e-4),
        ("alpha", 1e-6),
        ("beta", 1e-6),
        ("theta", 1e-6),
        ("phi", 1e-6),
        ("psi", 1e-6),
    ):
        assert np.max(np.abs(r[name] - r[name][0])) < tolerance, name
    # ground track drifts east at 10 m/s; chi is the track angle
    still = run(time={"duration": 60, "step": 0.01, "output_interval": 1})
    assert r["ye"][-1] - still["ye"][-1] == pytest.approx(600.0, abs=1e-3)
    assert r["xe"][-1] == pytest.approx(still["xe"][-1], abs=1e-3)
    assert np.max(np.abs(r["outputs/Xw"])) < 1e-9
    # heading north, wings level: the east wind lies along the Y body axis
    assert r["vw"][0] == pytest.approx(10.0, rel=1e-12)
    assert abs(r["uw"][0]) < 1e-12 and abs(r["ww"][0]) < 1e-12
    ground = np.hypot(r["derivatives/xedot"][0], r["derivatives/yedot"][0])
    assert r["chi"][0] == pytest.approx(
        math.atan2(r["derivatives/yedot"][0], r["derivatives/xedot"][0])
    )
    assert ground > 45.0


def test_user_stop_condition_ends_a_complete_run():
    r = run(
        inputs={"deltae": [{"type": "step", "start": 0, "amplitude_deg": 2}]},
        stop={"altitude_below": 590.0},
        time={"duration": 60, "step": 0.01},
    )
    assert r.metadata["complete"]
    assert r.metadata["stop_reason"].startswith("stop condition: altitude H below 590 m at t =")
    assert r.time[-1] < 60 and np.all(r["H"][:-1] >= 590.0)


def test_the_state_that_met_the_stop_condition_is_the_last_sample_on_the_output_grid():
    r = run(
        inputs={"deltae": [{"type": "step", "start": 0, "amplitude_deg": 2}]},
        stop={"altitude_below": 590.0},
        time={"duration": 60, "step": 0.01, "output_interval": 0.01},
    )
    t_stop = float(r.metadata["stop_reason"].split("at t =")[1].split()[0])
    assert r.time[-1] == pytest.approx(t_stop)
    assert np.isfinite(r["H"][-1]) and r["H"][-1] < 590.0 <= r["H"][-2]


def test_validity_guard_stops_and_marks_incomplete():
    r = run(
        inputs={
            "deltaf": [
                {"type": "rate_limited_step", "start": 2, "amplitude_deg": 10, "rate_deg_s": 2}
            ]
        },
        time={"duration": 90, "step": 0.01},
    )
    assert not r.metadata["complete"]
    assert r.metadata["stop_reason"].startswith("model validity: ")  # it departs: beta, alpha
    assert np.all(np.isfinite(r["V"]))  # what was computed is kept
    assert r.time[-1] < 90


def test_interrupt_returns_partial_results():
    def progress(fraction):
        raise KeyboardInterrupt

    with pytest.raises(SimulationInterrupted) as info:
        simulate(scenario(time={"duration": 4000, "step": 0.01}), progress=progress)
    partial = info.value.results
    assert not partial.metadata["complete"]
    assert 0 < partial.time[-1] < 4000


def test_explicit_initial_state():
    r = run(
        initial={"state": {"V": 50, "alpha": 0.1, "theta": 0.1, "H": 1000}, "inputs": {"pz": 25}},
        time={"duration": 1, "step": 0.01},
    )
    assert r["V"][0] == 50 and r["pz"][0] == 25 and r["n"][0] == 1800
    assert r.trim["condition"]["kind"] == "explicit state"


def test_signals_have_units_and_descriptions():
    r = run(time={"duration": 1, "step": 0.01})
    assert len(r.signal_names()) == 12 + 6 + 9 + 12 + 66  # wind: body axes and Earth axes
    assert r.units_of("V") == "m/s" and r.units_of("outputs/P") == "kW"
    assert r.units_of("derivatives/qdot") == "rad/s^2"


def test_vary_of_unknown_path_is_a_validation_error():
    with pytest.raises(ValidationError, match=r"ensemble.vary.0.path: inputs.deltae\[3\].start: "
                       r"there is no item \[3\] here"):  # fmt: skip
        run(ensemble={"members": 2, "vary": [{"path": "inputs.deltae[3].start", "values": [1, 2]}]})
