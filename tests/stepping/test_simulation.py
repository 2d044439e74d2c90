"""fdc_cli.Simulation: stepping records exactly what `fdc sim` records, for single runs and
ensembles, with turbulence and with a discrete control law; its errors and partial results."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import fdc_cli
from fdc_cli.errors import UsageError
from fdc_cli.formats.hdf5_results import write_results
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.stepping.simulation import PARALLEL_MEMBERS

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


def assert_same_records(stepped, reference):
    """Every recorded signal bit for bit, the same time axis and stop reasons."""
    assert stepped.groups.keys() == reference.groups.keys()
    np.testing.assert_array_equal(stepped.time, reference.time)
    for group, signals in reference.groups.items():
        assert stepped.groups[group].keys() == signals.keys(), group
        for name, values in signals.items():
            np.testing.assert_array_equal(stepped.groups[group][name], values, f"{group}/{name}")
    assert stepped.metadata["stop_reason"] == reference.metadata["stop_reason"]
    assert stepped.metadata["complete"] == reference.metadata["complete"]


def fly_in_uneven_pieces(sim):
    """step() one at a time, several at once, run(until=) to whole seconds, then the end."""
    for _ in range(5):
        sim.step()
    sim.step(38)
    sim.run(until=2.5)
    assert sim.t == pytest.approx(2.5)
    assert sim.signals["V"].shape == (sim.members,)  # reading changes nothing
    sim.step(3)
    sim.run(until=sim.scenario.time.duration)


def test_a_turbulent_single_run_steps_as_fdc_sim_records_it():
    path = SCENARIOS / "oloop2-dryden.yaml"
    sim = fdc_cli.Simulation(path)
    fly_in_uneven_pieces(sim)
    assert_same_records(sim.results(), fdc_cli.simulate(path))


def test_an_ensemble_steps_as_fdc_sim_records_it_and_reset_redraws_it_by_seed():
    scenario = read_scenario(SCENARIOS / "ensemble-elevator.yaml", ["time.duration=10"]).scenario
    sim = fdc_cli.Simulation(scenario)
    assert sim.members == 50 and sim.signals["alpha"].shape == (50,)
    fly_in_uneven_pieces(sim)
    reference = fdc_cli.simulate(scenario)
    assert_same_records(sim.results(), reference)
    sim.reset(seed=7)
    assert sim.t == 0.0
    sim.run(until=10)
    redrawn = fdc_cli.simulate(sim.scenario.model_copy(update={"seed": 7}))
    assert_same_records(sim.results(), redrawn)
    assert not np.array_equal(redrawn["q"], reference["q"])  # other draws


def test_a_turbulent_ensemble_and_a_discrete_control_law_step_as_fdc_sim():
    turbulent = fdc_cli.Simulation(SCENARIOS / "oloop2-dryden.yaml", members=3)
    fly_in_uneven_pieces(turbulent)
    assert_same_records(turbulent.results(), fdc_cli.simulate(turbulent.scenario))
    path = SCENARIOS / "control" / "pitch-attitude-hold-20hz.yaml"
    controlled = fdc_cli.Simulation(path)
    fly_in_uneven_pieces(controlled)
    assert "control" in controlled.results().groups
    assert_same_records(controlled.results(), fdc_cli.simulate(path))


def test_set_state_by_name_is_flown_and_recorded_and_partial_results_say_so(tmp_path):
    level = {"initial": {"trim": {"speed": 45, "altitude": 600}},
             "time": {"duration": 60, "step": 0.01, "output_interval": 0.05}}  # fmt: skip
    sim = fdc_cli.Simulation(level, members=2)
    sim.step(10)
    V, theta = sim.state["V"], sim.state["theta"]
    assert np.allclose(sim.signals["Vdot"], 0.0, atol=1e-9)  # trimmed
    sim.set_state(V=V + 1.0)  # every member
    sim.set_state(theta=theta[1] - 0.05, member=1)
    assert np.array_equal(sim.signals["V"], V + 1.0)
    assert sim.state["theta"][1] == theta[1] - 0.05
    assert sim.signals["Vdot"][0] < 0.0  # faster than trim at trim power: drag wins
    assert sim.signals["Hdot"][1] < -2.0  # nose 0.05 rad down: V sin(gamma), about -2.2 m/s
    sim.step(10)
    partial = sim.results()
    assert not partial.metadata["complete"]
    assert partial.metadata["stop_reason"] == "stepped to t = 0.2 s of 60 s"
    assert partial["V"].shape == (2, 5)  # the samples so far, every 0.05 s
    assert partial["V"][0, 2] == V[0] + 1.0  # the sample at 0.1 s shows the state set
    write_results(partial, tmp_path / "partial.h5")
    assert fdc_cli.read_results(tmp_path / "partial.h5") == partial


def test_signals_are_of_their_instant_states_and_model_signals_alike():
    level = {"initial": {"trim": {"speed": 45, "altitude": 600}},
             "time": {"duration": 1, "step": 0.01}}  # fmt: skip
    sim = fdc_cli.Simulation(level, members=2)
    sim.step(7)
    signals = sim.signals
    theta = signals["theta"]  # a state: read from the state vector
    assert np.array_equal(theta, sim.state["theta"])
    assert np.array_equal(signals.table(["theta", "V"])[:, 0], theta)
    deltae = signals["deltae"]  # an input: the signal vector, evaluated at t
    command = np.array([0.01, -0.02])
    sim.set_commands(deltae=command)  # at the same instant: read anew
    assert np.array_equal(signals["deltae"], deltae + command)
    assert np.array_equal(signals.table(["deltae", "theta"])[:, 1], theta)
    sim.step()
    for name in ("theta", "deltae", "Vdot"):
        with pytest.raises(UsageError, match=r"signals of t = 0\.07 s read after the simulation "
                                              r"moved on \(to t = 0\.08 s\)"):  # fmt: skip
            signals[name]
    assert "theta" in signals and "thetta" not in signals  # (asks nothing of the simulation)
    with pytest.raises(KeyError, match="no signal 'thetta'"):
        sim.signals["thetta"]
    assert sim.signals["theta"].shape == (2,)


def test_a_restarted_member_flies_its_discrete_control_law_from_the_start_again():
    """Restarted at T (a whole number of samples), a member's discrete PI integrator, held
    samples and latch are those of t = 0 again: nothing else depends on the clock here, so it
    flies from T as the other member flew from 0. Its held references stay the clock's."""
    control = {
        "sample_rate_hz": 20,
        "references": {
            "theta_ref": {"initial": "trim theta",
                          "pieces": [{"type": "step", "start": 0, "amplitude_deg": 2}]},
            "later": {"initial": 0.0, "units": "rad",  # read by no block
                      "pieces": [{"type": "step", "start": 0.5, "amplitude_deg": 1}]},
        },
        "blocks": {
            "theta_error": {"type": "sum", "inputs": ["theta_ref", "-theta"]},
            "attitude": {"type": "pid", "input": "theta_error", "kp": -1.6, "ki": -0.5},
            "q_held": {"type": "sample_hold", "input": "q", "period": 0.1},
            "damper": {"type": "gain", "input": "q_held", "gain": 0.6},
            "climbing": {"type": "switch", "condition": {"signal": "q", "above": 0.001},
                         "latch": True, "when_true": "damper", "when_false": "attitude"},
            "elevator": {"type": "sum", "inputs": ["attitude", "damper"]},
        },
        "outputs": {"deltae": "elevator"},
    }  # fmt: skip
    scenario = {"initial": {"trim": {"speed": 45, "altitude": 1000}}, "control": control,
                "time": {"duration": 3, "step": 0.01, "output_interval": 0.05}}  # fmt: skip
    sim = fdc_cli.Simulation(scenario, members=2)
    sim.run(until=1.0)
    assert sim.signals["climbing"][0] != sim.signals["attitude"][0]  # latched on the damper
    sim.restart([1])
    np.testing.assert_allclose(sim.signals["later"], np.radians([1.0, 1.0]), rtol=1e-12)  # not 0
    sim.run(until=2.5)
    results = sim.results()
    for name in ("theta", "q", "deltae", "attitude", "q_held", "climbing"):
        again = results[name][1, 20:51]  # t = 1 s ... 2.5 s
        np.testing.assert_allclose(again, results[name][0, :31], rtol=0, atol=1e-12, err_msg=name)


def test_bad_requests_are_clear_errors():
    sim = fdc_cli.Simulation(
        {"initial": {"trim": {"speed": 45, "altitude": 600}}, "time": {"duration": 1, "step": 0.01}}
    )
    with pytest.raises(UsageError, match="state 'speed': not a state; known: V, alpha"):
        sim.set_state(speed=40)
    with pytest.raises(UsageError, match=r"until = 0\.005 s: not a whole number of steps of 0\.01"):
        sim.run(until=0.005)
    with pytest.raises(UsageError, match="until = 2 s: between t = 0 s and the end of the"):
        sim.run(until=2)
    sim.run(until=1)
    with pytest.raises(UsageError, match=r"step\(1\) at t = 1 s: past the end of the scenario's"):
        sim.step()
    with pytest.raises(UsageError, match=r"integrator\.method rk45: a stepped simulation takes"):
        fdc_cli.Simulation({"initial": {"state": {}}, "time": {"duration": 1, "step": 0.01},
                            "integrator": {"method": "rk45"}})  # fmt: skip
    with pytest.raises(UsageError, match="members: a whole number from 1"):
        fdc_cli.Simulation({"initial": {"state": {}}, "time": {"duration": 1}}, members=0)


def test_a_large_ensemble_runs_on_all_cores_and_records_the_same():
    scenario = read_scenario(SCENARIOS / "ensemble-elevator.yaml", ["time.duration=2"]).scenario
    sim = fdc_cli.Simulation(scenario, members=PARALLEL_MEMBERS)
    sim.run(until=0.5)  # run_chunk on all cores
    sim.step(3)  # the serial entry
    sim.set_commands(deltae=0.0)
    sim.run(until=2)
    assert_same_records(sim.results(), fdc_cli.simulate(sim.scenario))
