"""Reading what a scenario names: the aircraft data file, trim files and input tables.

`resolve_resources(scenario, base_dir)` returns the Resources the engine runs on; relative
names are relative to `base_dir` (the scenario file's folder). Every file of the scenario and
of its ensemble members is read here, once, before any work is done.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..simulation.resources import InitialPoint, Resources
from ..simulation.scenario import Scenario
from .aircraft_file import load_aircraft, resolve_relative
from .input_tables import read_input_tables
from .trim_file import read_trim


def resolve_resources(
    scenario: Scenario, base_dir: str | Path = ".", source: str = "", aircraft=None
) -> Resources:
    """The aircraft (unless given), trim points and input tables a scenario refers to.

    source: the scenario file, named in messages about missing files.
    """
    base_dir = Path(base_dir)
    if aircraft is None:
        aircraft = load_aircraft(resolve_relative(scenario.aircraft, base_dir))
    trim_points = {}
    trim_file = scenario.initial.trim_file
    if trim_file is not None:
        trim_points[trim_file] = read_initial_point(base_dir / trim_file)
    tables = read_input_tables(scenario.inputs, base_dir, source)
    return Resources(aircraft, trim_points, tables)


def read_initial_point(path: str | Path) -> InitialPoint:
    """A trim file (fdc's or FDC's) as the engine's initial point."""
    point = read_trim(path)
    info = {
        "state": dict(zip(point.state_names, point.x)),
        "inputs": dict(zip(point.input_names, point.u)),
        "condition": point.condition or {},
        "file": point.path,
    }
    x, u = np.asarray(point.x, float), np.asarray(point.u, float)
    return InitialPoint(x, u, info, tuple(point.warnings))
