"""What a run records: the scenario's `record`, every group it has by default, and for a
large ensemble what was asked of it (and the size of its results file)."""

from __future__ import annotations

from fdc_cli.simulation.budget import estimate
from fdc_cli.simulation.recording import LARGE_ENSEMBLE, recorded_groups
from fdc_cli.simulation.scenario import Scenario

BASE = {"initial": {"trim": {"speed": 45, "altitude": 1000}}, "time": {"duration": 10}}
ALL_CALM = ["states", "inputs", "wind", "derivatives", "outputs"]  # no turbulence, autopilot


def scenario(**fields) -> Scenario:
    return Scenario.model_validate({**BASE, **fields})


def test_a_single_run_records_every_group_it_has():
    assert recorded_groups(scenario()) == ALL_CALM
    assert recorded_groups(scenario(model="linear")) == [g for g in ALL_CALM if g != "outputs"]
    turbulent = scenario(turbulence={"model": "dryden", "sigma": 1.0, "scale_length": 150.0})
    assert recorded_groups(turbulent) == [*ALL_CALM[:3], "turbulence", *ALL_CALM[3:]]


def test_a_small_ensemble_records_as_a_single_run():
    assert recorded_groups(scenario(ensemble={"members": LARGE_ENSEMBLE - 1})) == ALL_CALM


def test_a_large_ensemble_records_what_was_asked():
    large = {"members": LARGE_ENSEMBLE}
    assert recorded_groups(scenario(ensemble=large)) == ["states", "inputs"]
    checks = [
        {"name": "load", "type": "max_abs", "signal": "n", "limit": 3},  # not the input n
        {"name": "pitch", "type": "max_abs", "signal": "derivatives/qdot", "limit": 1},
        {"name": "gust", "type": "max_abs", "signal": "ug", "limit": 9},  # no turbulence
    ]
    asked = recorded_groups(scenario(ensemble=large, checks=checks), ["alpha_deg", "WN"])
    assert asked == ["states", "inputs", "wind", "derivatives"]  # n: the engine speed input
    assert recorded_groups(scenario(ensemble=large), ["outputs/Mach"]) == [
        "states",
        "inputs",
        "outputs",
    ]
    # `record`, when given, is what is asked
    assert recorded_groups(scenario(ensemble=large, record=["outputs"])) == ["outputs"]
    assert recorded_groups(scenario(ensemble=large, record=list(ALL_CALM))) == ALL_CALM


def test_the_results_file_size_counts_what_is_recorded():
    # 20 members × (10 s / 0.1 s + 1) samples × (12 states + 6 inputs) × 8 bytes
    size = estimate(scenario(ensemble={"members": 20}))
    assert (size.columns, size.samples) == (18, 101)
    assert size.file_bytes == 20 * 101 * 18 * 8


def test_states_recorded_alone_are_those_of_a_full_recording():
    """A run that records only the aircraft's states copies them from the state vector, not
    from the signal vector: to the bit the same samples, also at a stop between samples and
    for each member of a turbulent ensemble."""
    from pathlib import Path

    import numpy as np

    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    scenario = Path(__file__).resolve().parents[2] / "scenarios" / "oloop2-dryden.yaml"
    common = ["time.duration=30", "ensemble.members=3", "stop.altitude_above=616"]
    runs = {}
    for record in ("[states]", "[states, inputs, outputs]"):
        loaded = read_scenario(scenario, [*common, f"record={record}"])
        runs[record] = simulate(loaded.scenario, loaded.resources)
    alone, full = runs["[states]"], runs["[states, inputs, outputs]"]
    assert "outputs" not in alone.groups
    assert "2 of 3 members stopped early" in alone.metadata["stop_reason"]  # above 616 m
    for name, values in full.groups["states"].items():
        assert np.array_equal(alone.groups["states"][name], values, equal_nan=True), name
