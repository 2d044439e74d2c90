"""fdc: flight dynamics and control toolkit built around the nonlinear DHC-2 Beaver model.

from fdc_cli import load_aircraft
ac = load_aircraft("beaver")            # or a path to an aircraft data file
xdot = ac.derivatives(x, u, wind=None)  # x (12,) or (N, 12); u (6,) or (N, 6)
out = ac.outputs(x, u)                  # name -> value or (N,) array
"""

from __future__ import annotations

from .version import __version__

__all__ = ["__version__", "load_aircraft", "simulate"]


def load_aircraft(name_or_path="beaver"):
    """Load an aircraft data file (YAML or TOML) or a bundled aircraft by name."""
    from .formats.aircraft_file import load_aircraft as _load

    return _load(name_or_path)


def simulate(scenario, *, base_dir=".", aircraft=None, progress=None, allow_large=False):
    """Simulate a scenario and return its Results (fdc_cli.simulation.results.Results).

    scenario: a Scenario, a mapping of scenario fields, or a scenario file (YAML/TOML);
    base_dir: the folder relative file names are relative to (for a file: its folder);
    aircraft: a model to fly instead of the scenario's aircraft file; allow_large: run even
    when the run's estimated memory or length exceeds the limits (see docs/cli.md).
    """
    from dataclasses import replace
    from pathlib import Path

    from .formats.resources import resolve_resources
    from .simulation.engine import simulate as run
    from .simulation.scenario import Scenario

    if isinstance(scenario, (str, Path)):
        from .formats.scenario_file import read_scenario

        loaded = read_scenario(scenario)  # also reads the files the scenario names
        resources = loaded.resources
        if aircraft is not None:
            resources = replace(resources, aircraft=aircraft)
        return run(loaded.scenario, resources, scenario_text=loaded.text,
                   scenario_file=str(loaded.path), progress=progress,
                   allow_large=allow_large)  # fmt: skip
    if not isinstance(scenario, Scenario):
        from copy import deepcopy

        from .formats.controller_file import include_controller

        scenario = deepcopy(dict(scenario))
        include_controller(scenario, Path(base_dir))  # a control.file, read
        scenario = Scenario.model_validate(scenario)
    resources = resolve_resources(scenario, base_dir, aircraft=aircraft)
    return run(scenario, resources, progress=progress, allow_large=allow_large)
