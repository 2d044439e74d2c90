"""Small results files for the post-processing tests (short runs of the bundled scenarios)."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


def simulate_file(scenario: str, path: Path, *overrides: str):
    from fdc_cli.formats.hdf5_results import write_results
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    sf = read_scenario(SCENARIOS / scenario, list(overrides))
    results = simulate(sf.scenario, sf.resources, scenario_text=sf.text, scenario_file=str(sf.path))
    write_results(results, path)
    return results


@pytest.fixture(scope="session")
def result_files(tmp_path_factory):
    """{'single', 'other', 'ensemble', 'stopped', 'ensemble_stopped'}: paths of small files."""
    folder = tmp_path_factory.mktemp("results")
    files = {
        "single": ("oloop1-elevator-block.yaml", ("time.duration=5",)),
        "other": ("oloop1-elevator-block.yaml",
                  ("time.duration=5", "inputs.deltae[0].amplitude_deg=2")),
        "ensemble": ("ensemble-elevator.yaml", ("time.duration=3", "ensemble.members=4")),
        "stopped": ("oloop1-elevator-block.yaml",
                    ("time.duration=10", "stop.altitude_below=600")),
        "ensemble_stopped": ("ensemble-elevator.yaml",
                             ("time.duration=8", "ensemble.members=5",
                              "stop.altitude_below=595")),
    }  # fmt: skip
    paths = {}
    for key, (scenario, overrides) in files.items():
        paths[key] = folder / f"{key}.h5"
        simulate_file(scenario, paths[key], *overrides)
    return paths


@pytest.fixture(scope="session")
def loaded(result_files):
    """The result files read back as Results objects."""
    from fdc_cli.formats.hdf5_results import read_results

    return {key: read_results(path) for key, path in result_files.items()}


@pytest.fixture(scope="session")
def autopilot_file(tmp_path_factory):
    """The bundled go-around to 200 s (ALH and LOC armed, LOC coupled and GS armed at 36 s,
    GS coupled at 91 s, GA and RAH at 193 s, power reduced then added): an autopilot run with
    many mode changes, close ones among them, and engine inputs."""
    path = tmp_path_factory.mktemp("autopilot") / "go-around.h5"
    simulate_file("apilot-go-around.yaml", path, "time.duration=200")
    return path
