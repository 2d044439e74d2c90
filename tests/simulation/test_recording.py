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
