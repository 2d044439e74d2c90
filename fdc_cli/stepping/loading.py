"""A scenario as fdc_cli.simulate takes it (a file, a mapping or a Scenario), prepared for a
stepped simulation."""

from __future__ import annotations

import os
from copy import deepcopy
from dataclasses import dataclass, replace
from pathlib import Path

from ..errors import UsageError
from ..simulation.resources import Resources
from ..simulation.scenario import ADAPTIVE, EnsembleSection, Scenario


@dataclass(frozen=True)
class Loaded:
    """A validated scenario, the files it names (resources) and its source text and file."""

    scenario: Scenario
    resources: Resources
    text: str = ""
    file: str = ""
    source: object = None  # the formats.scenario_file.ScenarioFile read (a file), else None


def load(
    scenario, base_dir=None, aircraft=None, members: int | None = None, stepped: bool = True
) -> Loaded:
    """Read and validate a scenario file, a mapping of scenario fields or a Scenario;
    base_dir: the folder relative file names are relative to (default: the file's folder,
    else the current folder); members: run this many members (an ensemble of identical
    members unless the scenario varies them); stepped: for a stepped simulation (which
    takes the fixed-step integrators only)."""
    from ..formats.resources import resolve_resources

    if isinstance(scenario, (str, os.PathLike)):
        from ..formats.scenario_file import read_scenario

        loaded = read_scenario(scenario)
        resources = loaded.resources
        if aircraft is not None:
            resources = replace(resources, aircraft=aircraft)
        result = Loaded(loaded.scenario, resources, loaded.text, str(loaded.path), loaded)
    else:
        base = Path(base_dir if base_dir is not None else ".")
        if not isinstance(scenario, Scenario):
            from ..formats.controller_file import include_controller
            from ..formats.scenario_file import validate_mapping

            scenario = deepcopy(dict(scenario))
            include_controller(scenario, base)  # a control.file, read
            scenario = validate_mapping(scenario)
        result = Loaded(scenario, resolve_resources(scenario, base, aircraft=aircraft))
    if members is not None:
        result = replace(result, scenario=with_members(result.scenario, members))
    if stepped and result.scenario.integrator.method in ADAPTIVE:
        raise UsageError(
            f"integrator.method {result.scenario.integrator.method}: a stepped simulation "
            "takes the fixed-step methods (euler, rk4, ab2, ab3)"
        )
    return result


def with_members(scenario: Scenario, members: int) -> Scenario:
    """The scenario with `members` ensemble members (its variations kept)."""
    if isinstance(members, bool) or not isinstance(members, int) or members < 1:
        raise UsageError(f"members: a whole number from 1, not {members!r}")
    section = scenario.ensemble
    data = {"members": members} if section is None else {**section.model_dump(), "members": members}
    return scenario.model_copy(update={"ensemble": EnsembleSection.model_validate(data)})
