"""Scenario files (YAML or TOML): reading, command-line overrides, validation with lines.

Reference: docs/scenario-file.md; the JSON Schema is `fdc schema`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pydantic import ValidationError

from ..analysis.trim import condition_problems
from ..analysis.trim_request import FIELDS as TRIM_FIELDS
from ..errors import InputFileError, Problem, UsageError
from ..simulation.checks import CHECK_TYPES
from ..simulation.overrides import set_path
from ..simulation.pilot_inputs import PIECE_TYPES
from ..simulation.resources import Resources
from ..simulation.scenario import Scenario
from .aircraft_file import BUNDLED_DIR, _is_bundled_name
from .controller_file import WithController, include_controller
from .documents import (
    Document,
    parse_yaml_text,
    problems_from_pydantic,
    read_document,
)
from .resources import resolve_resources


@dataclass
class ScenarioFile:
    """A validated scenario with where it came from and the files it names, read."""

    scenario: Scenario
    path: Path
    text: str  # the file's text, plus the --set overrides as comment lines
    resources: Resources  # the aircraft model, trim points and input tables
    document: Document  # for the lines of problems found later (problems)

    @property
    def base_dir(self) -> Path:
        return self.path.parent

    def problems(self, located: list[tuple[tuple, str]]) -> InputFileError:
        """Problems found after reading ([(location, message)], e.g. engine.UnknownSignals'
        problems) as those of this file, with their lines."""
        return InputFileError([self.document.problem(at, why) for at, why in located])


def parse_override(item: str) -> tuple[str, object]:
    """'time.duration=60' -> ('time.duration', 60); the value is read as YAML."""
    path, sep, text = item.partition("=")
    if not sep or not path.strip():
        raise ValueError(f"--set {item!r}: expected PATH=VALUE, e.g. time.duration=60")
    try:  # with the limits of file reading (no alias bombs from the command line either)
        value = parse_yaml_text(text, f"--set {path.strip()}") if text.strip() else None
    except InputFileError:
        value = text
    return path.strip(), value


def read_scenario(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> ScenarioFile:
    """Read, override and validate a scenario file, and read the files it names;
    InputFileError lists every problem."""
    document = read_document(path)
    if document.data is None or not isinstance(document.data, dict):
        raise InputFileError([document.problem((), "a scenario must be a mapping of fields")])
    data = document.data
    problems = []
    overridden = []
    parsed = []
    for item in overrides:
        try:
            parsed.append(parse_override(item))
        except ValueError as exc:
            problems.append(Problem(str(document.path), "", f"--set: {exc}"))
    for field, value in parsed:  # another controller file first: the others may refine it
        if field == "control.file":
            control = data.get("control")
            data["control"] = {**(control if isinstance(control, dict) else {}), "file": value}
    controller = include_controller(data, document.path.parent, str(document.path))
    if controller is not None:
        document = WithController(document, controller)
    for field, value in parsed:
        if field == "control.file":
            continue
        try:
            set_path(data, field, value)
            overridden.append(field)
        except ValueError as exc:
            problems.append(Problem(str(document.path), "", f"--set: {exc}"))
    if problems:
        raise InputFileError(problems)
    try:
        scenario = Scenario.model_validate(data)
    except ValidationError as exc:
        found = problems_from_pydantic(document, exc, frozenset(PIECE_TYPES + CHECK_TYPES))
        raise InputFileError([_mark_override(p, overridden) for p in found]) from None
    _check_files(scenario, document)
    text = document.text
    if controller is not None:  # the design flown, kept with the scenario
        text += f"\n# control.file {controller.path.name}:\n"
        text += "".join(f"#   {line}\n" for line in controller.text.splitlines())
    if overrides:
        text += "".join(f"\n# --set {item}" for item in overrides) + "\n"
    resources = resolve_resources(scenario, document.path.parent, str(document.path))
    _check_trim(scenario, resources, document)
    return ScenarioFile(scenario, document.path, text, resources, document)


def validate_mapping(data: dict, name: str = "<scenario mapping>") -> Scenario:
    """A Scenario from a mapping of scenario fields (fdc_cli.simulate, Simulation); an
    InputFileError with one message per problem (named `name`, with the field path), as a
    file's, instead of pydantic's ValidationError."""
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        document = Document(Path(name), data, {}, "")
        raise InputFileError(
            problems_from_pydantic(document, exc, frozenset(PIECE_TYPES + CHECK_TYPES))
        ) from None


def _check_trim(scenario: Scenario, resources: Resources, document: Document) -> None:
    """The inline trim's condition must be one the aircraft can be asked for (its altitude
    in the atmosphere model, its flaps, rpm and pz within limits): a problem at its field."""
    request = scenario.initial.trim
    if request is None:
        return
    where = ("initial", "trim")
    try:
        condition = request.condition().resolved(resources.aircraft.nominal)
    except UsageError as exc:
        raise InputFileError([document.problem(where, str(exc))]) from None
    found = condition_problems(resources.aircraft, condition)
    if found:
        field_of = {si: user for user, (si, _) in TRIM_FIELDS.items()}
        raise InputFileError(
            [document.problem((*where, field_of[name]), message) for name, message in found]
        )


def _mark_override(problem: Problem, overridden: list[str]) -> Problem:
    for field in overridden:
        if (
            problem.field == field
            or problem.field.startswith(field + ".")
            or (field.startswith(problem.field + ".") and problem.field)
        ):
            return Problem(problem.file, problem.field, problem.message + " (from --set)", None)
    return problem


def _check_files(scenario: Scenario, document: Document) -> None:
    """Files the scenario names must exist (clear messages before any work is done)."""
    base = document.path.parent
    problems = []
    if _is_bundled_name(scenario.aircraft):
        if not (BUNDLED_DIR / f"{scenario.aircraft}.yaml").exists():
            names = ", ".join(sorted(p.stem for p in BUNDLED_DIR.glob("*.yaml")))
            problems.append(
                document.problem(
                    ("aircraft",), f"no bundled aircraft {scenario.aircraft!r} (bundled: {names})"
                )
            )
    elif not (base / scenario.aircraft).is_file():
        problems.append(
            document.problem(("aircraft",), f"aircraft file not found: {base / scenario.aircraft}")
        )
    trim_file = scenario.initial.trim_file
    if trim_file is not None and not (base / trim_file).is_file():
        problems.append(
            document.problem(("initial", "trim_file"), f"trim file not found: {base / trim_file}")
        )
    if problems:
        raise InputFileError(problems)


def scenario_json_schema() -> dict:
    """JSON Schema of scenario files (for editors)."""
    schema = Scenario.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "fdc scenario"
    return schema
