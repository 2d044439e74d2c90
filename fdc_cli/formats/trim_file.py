"""The trim file: a trimmed flight condition in YAML, TOML or JSON (chosen by extension).

    format: fdc-trim/1
    fdc_version: 0.1.0
    aircraft: {name: DHC-2 Beaver, bundled: beaver, sha256: be42...}   # a bundled aircraft
    aircraft: {name: My Beaver, file: ../aircraft/mine.yaml, sha256: ...}  # or a file
    condition: {kind: wings-level, description: ..., speed: 45.0, speed_type: true,
                altitude: 609.6, heading_deg: 0.0, flaps_deg: 0.0, rpm: 1800.0, ...}
    state: {V: 45.0, alpha: 0.126026, ..., H: 609.6}          # SI units, rad
    inputs: {deltae: -0.0289943, ..., n: 1800.0, pz: 22.657375}  # rad, rpm, inch Hg
    derivatives: {Vdot: 3.3e-17, ..., Hdot: 0.0}               # the residual and the motion
    residual_norm: 3.3e-17
    converged: true
    warnings: []

State and inputs use the aircraft's signal names in SI units and radians (the Beaver's twelve
states and six inputs; an aircraft with a jet engine, the F-16, has the state `pow` [%] after
the twelve and the input `throttle` in place of n and pz); the condition is
what the user asked for, as a trim request (fdc_cli.analysis.trim_request: the fields of a
scenario's initial.trim) with `_deg` / `_deg_s` names for angles and rates. Unset condition
fields are omitted. FDC `.tri` and `.lin` files are read too (state
and inputs only). Reading validates with pydantic and reports one problem per field.

The aircraft reference is portable: a bundled aircraft by its name (`bundled`) with the
checksum of its data file, any other aircraft file by its path relative to the trim file's
folder. Files written before this (an absolute `file`) are still read: the path when it
exists, else the bundled aircraft whose data file has that checksum or that file name
(`trim_aircraft`).
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from pydantic import Field, ValidationError, create_model

from ..analysis.trim_request import TrimRequest, user_from_condition
from ..errors import InputFileError, Problem, UsageError
from ..fields import Number, Strict
from ..model.constants import TROPOPAUSE
from ..model.signals import (
    CONTROL_SURFACES,
    INPUT_NAMES,
    JET_ENGINE_INPUTS,
    JET_ENGINE_STATES,
    PISTON_ENGINE_INPUTS,
    STATE_NAMES,
)
from ..units import FT
from .documents import Document, problems_from_pydantic, read_document

FORMAT = "fdc-trim/1"
SUFFIXES = (".yaml", ".yml", ".toml", ".json")
FDC_SUFFIXES = (".tri", ".lin")


class AircraftRef(Strict):
    name: str = ""
    bundled: str | None = None  # a bundled aircraft's name (fdc_cli/data/aircraft/<name>.yaml)
    file: str | None = None  # relative to the trim file's folder (absolute in older files)
    sha256: str | None = None


class ConditionSpec(TrimRequest):
    """The trim request of the file (fields as in a scenario's initial.trim), with what fdc
    said about it."""

    kind: str | None = None
    description: str | None = None
    method: Literal["root", "fdc"] = "root"


#: the engines' signals: (its inputs, its own states, the top of its aircraft's atmosphere [m])
ENGINES = {
    "piston-dpt": (tuple(s.name for s in PISTON_ENGINE_INPUTS), (), TROPOPAUSE),
    "jet-power-lag": (
        tuple(s.name for s in JET_ENGINE_INPUTS),
        tuple(s.name for s in JET_ENGINE_STATES),
        50000.0 * FT,
    ),
}
_SURFACES = tuple(s.name for s in CONTROL_SURFACES)
_ENGINE_INPUTS = tuple(n for inputs, _, _ in ENGINES.values() for n in inputs)
_ENGINE_STATES = tuple(n for _, states, _ in ENGINES.values() for n in states)


def _vector_model(title: str, required: tuple[str, ...], optional: tuple[str, ...] = ()):
    fields = {n: (Number, ...) for n in required}
    fields.update({n: (Number | None, None) for n in optional})
    return create_model(title, __base__=Strict, **fields)


StateSpec = _vector_model("State", STATE_NAMES, _ENGINE_STATES)
InputSpec = _vector_model("Inputs", _SURFACES, _ENGINE_INPUTS)
DerivativeSpec = _vector_model(
    "Derivatives", (), tuple(f"{n}dot" for n in (*STATE_NAMES, *_ENGINE_STATES))
)


class TrimFile(Strict):
    """Schema of a trim file."""

    format: Literal["fdc-trim/1"] = FORMAT
    fdc_version: str | None = None
    aircraft: AircraftRef = AircraftRef()
    condition: ConditionSpec | None = None
    state: StateSpec  # type: ignore[valid-type]
    inputs: InputSpec  # type: ignore[valid-type]
    derivatives: DerivativeSpec | None = None  # type: ignore[valid-type]
    residual_norm: float | None = None
    converged: bool | None = None
    warnings: list[str] = Field(default_factory=list)


@dataclass
class TrimPoint:
    """A trim read from a file: state x, inputs u (in the order of state_names, input_names:
    the Beaver's 12 and 6 by default), and what is known about it."""

    x: list[float]
    u: list[float]
    path: str
    state_names: tuple[str, ...] = STATE_NAMES
    input_names: tuple[str, ...] = INPUT_NAMES
    condition: dict | None = None  # the condition as TrimCondition keyword arguments (SI)
    aircraft_name: str = ""
    aircraft_file: str | None = None
    aircraft_sha256: str | None = None
    aircraft_bundled: str | None = None
    derivatives: list[float] | None = None
    warnings: list[str] = field(default_factory=list)
    description: str = ""


def condition_to_file(condition, method: str = "root") -> dict:
    """A TrimCondition as the file's `condition` table (degrees; unset fields omitted)."""
    out = {"kind": condition.kind, "description": condition.describe(), "method": method}
    return out | user_from_condition(condition)


def condition_from_file(spec: ConditionSpec, path: str = "") -> dict:
    """The file's condition as TrimCondition keyword arguments (SI, rad)."""
    try:
        return spec.condition().to_dict()
    except UsageError as exc:
        raise InputFileError([Problem(path, "condition", str(exc))]) from None


def _bundled_dir() -> Path:
    from .aircraft_file import BUNDLED_DIR

    return BUNDLED_DIR


def aircraft_reference(aircraft, trim_path: str | Path | None = None) -> dict:
    """The trim file's `aircraft` table: a bundled aircraft by name, another file by its path
    relative to the folder of `trim_path` (absolute when that is impossible)."""
    ref = {"name": aircraft.name}
    file = getattr(aircraft, "file", None)
    if file:
        path = Path(file).resolve()
        if path.parent == _bundled_dir().resolve():
            ref["bundled"] = path.stem
        elif trim_path is not None:
            try:
                ref["file"] = Path(os.path.relpath(path, Path(trim_path).resolve().parent))
            except ValueError:  # another drive (Windows)
                ref["file"] = path
            ref["file"] = ref["file"].as_posix()
        else:
            ref["file"] = str(path)
    if getattr(aircraft, "file_sha256", None):
        ref["sha256"] = aircraft.file_sha256
    return ref


def _bundled_match(file: str, sha256: str | None) -> str | None:
    """The bundled aircraft an old trim file's missing absolute path stands for: the one whose
    data file has the checksum, else the one with that file name in a data/aircraft folder."""
    candidates = sorted(_bundled_dir().glob("*.yaml"))
    if sha256:
        for candidate in candidates:
            text = candidate.read_text(encoding="utf-8")
            if hashlib.sha256(text.encode()).hexdigest() == sha256:
                return candidate.stem
    path = Path(file.replace("\\", "/"))
    if path.parent.parts[-2:] == ("data", "aircraft"):
        for candidate in candidates:
            if candidate.name == path.name:
                return candidate.stem
    return None


def trim_aircraft(point: TrimPoint) -> str:
    """What to load for the aircraft a trim point names (a path or a bundled name); the Beaver
    when it names none. InputFileError when its file is gone and no bundled aircraft matches."""
    if point.aircraft_bundled:
        return point.aircraft_bundled
    if not point.aircraft_file:
        return "beaver"
    if Path(point.aircraft_file).exists():
        return point.aircraft_file
    bundled = _bundled_match(point.aircraft_file, point.aircraft_sha256)
    if bundled is None:
        problem = f"{point.aircraft_file}: aircraft file not found (give --aircraft FILE)"
        raise InputFileError([Problem(point.path, "aircraft.file", problem)])
    return bundled


def trim_to_dict(result, aircraft, path: str | Path | None = None) -> dict:
    """The file content for a TrimResult of `aircraft` (plain data, JSON/YAML/TOML-ready), to
    be written to `path` (the aircraft file is named relative to its folder)."""
    from ..version import __version__

    return {
        "format": FORMAT,
        "fdc_version": __version__,
        "aircraft": aircraft_reference(aircraft, path),
        "condition": condition_to_file(result.condition, result.method),
        "state": result.state,
        "inputs": result.inputs,
        "derivatives": {n: float(v) for n, v in zip(result.derivative_names, result.xdot)},
        "residual_norm": result.residual_norm,
        "converged": bool(result.converged),
        "warnings": list(result.warnings),
    }


def dumps_trim(data: dict, suffix: str) -> str:
    """Serialise trim-file data for a file suffix (.yaml/.yml, .toml or .json)."""
    suffix = suffix.lower()
    if suffix == ".json":
        return json.dumps(data, indent=2) + "\n"
    if suffix == ".toml":
        from .toml_writer import dumps

        return dumps(data)
    if suffix in (".yaml", ".yml"):
        import yaml

        header = "# fdc trim file (format fdc-trim/1): state and inputs in SI units and rad\n"
        return header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    raise ValueError(f"unknown trim file type {suffix!r}")


def write_trim(path: str | Path, result, aircraft) -> None:
    """Write a TrimResult to a trim file; the format follows the extension."""
    from .files import write_text_atomic

    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise UsageError(
            f"{path}: unknown trim file type {path.suffix!r} (allowed: {', '.join(SUFFIXES)})"
        )
    write_text_atomic(path, dumps_trim(trim_to_dict(result, aircraft, path), path.suffix))


def _read_json(path: Path) -> Document:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputFileError([Problem(str(path), "", "file not found")]) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError([Problem(str(path), "", f"cannot be read ({exc})")]) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputFileError(
            [Problem(str(path), "", f"invalid JSON: {exc.msg}", exc.lineno)]
        ) from None
    except RecursionError:  # nesting thousands of levels deep
        raise InputFileError([Problem(str(path), "", "invalid JSON: nested too deeply")]) from None
    return Document(path, data, {}, text)


def read_trim(path: str | Path) -> TrimPoint:
    """Read a trim file (.yaml/.yml/.toml/.json) or an FDC .tri/.lin file."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in FDC_SUFFIXES:
        return _read_fdc(path)
    if suffix not in SUFFIXES:
        raise InputFileError(
            [
                Problem(
                    str(path),
                    "",
                    f"unknown trim file type '{suffix}' "
                    f"(allowed: {', '.join(SUFFIXES + FDC_SUFFIXES)})",
                )
            ]
        )
    document = _read_json(path) if suffix == ".json" else read_document(path)
    if not isinstance(document.data, dict):
        raise InputFileError([Problem(str(path), "", "expected a mapping at the top level")])
    try:
        spec = TrimFile.model_validate(document.data)
    except ValidationError as exc:
        raise InputFileError(problems_from_pydantic(document, exc)) from None
    engine = _check_point(spec, document)
    engine_inputs, engine_states, _ = ENGINES[engine]
    state_names, input_names = (*STATE_NAMES, *engine_states), (*_SURFACES, *engine_inputs)
    condition = condition_from_file(spec.condition, str(path)) if spec.condition else None
    aircraft_file = spec.aircraft.file
    if aircraft_file and not Path(aircraft_file).is_absolute():
        aircraft_file = str(path.parent / aircraft_file)
    derivatives = None
    if spec.derivatives is not None:
        values = [getattr(spec.derivatives, f"{n}dot") for n in state_names]
        derivatives = None if any(v is None for v in values) else values
    return TrimPoint(
        x=[getattr(spec.state, n) for n in state_names],
        u=[getattr(spec.inputs, n) for n in input_names],
        path=str(path),
        state_names=state_names,
        input_names=input_names,
        condition=condition,
        aircraft_name=spec.aircraft.name,
        aircraft_file=aircraft_file,
        aircraft_sha256=spec.aircraft.sha256,
        aircraft_bundled=spec.aircraft.bundled,
        derivatives=derivatives,
        warnings=list(spec.warnings),
        description=(spec.condition.description or "") if spec.condition else "",
    )


def _check_point(spec: TrimFile, document) -> str:
    """The engine whose inputs and states the point has (ENGINES), and a flight condition
    the model covers: a positive airspeed, an altitude in the atmosphere model (one problem
    each, at its line)."""
    given = {n for n in _ENGINE_INPUTS if getattr(spec.inputs, n) is not None}
    given |= {n for n in _ENGINE_STATES if getattr(spec.state, n) is not None}
    engine = next((e for e, (i, s, _) in ENGINES.items() if given == {*i, *s}), None)
    if engine is None:
        layouts = "; ".join(
            f"{', '.join(i)} (and the state {', '.join(s)})" if s else ", ".join(i)
            for i, s, _ in ENGINES.values()
        )
        message = f"the engine's inputs and states must be those of one engine: {layouts}"
        raise InputFileError([document.problem(("inputs",), message)])
    top = ENGINES[engine][2]
    problems = []
    if not spec.state.V > 0.0:
        problems.append(document.problem(("state", "V"), f"{spec.state.V:g} m/s: the "
                                         "airspeed must be positive"))  # fmt: skip
    if not 0.0 <= spec.state.H <= top:
        problems.append(document.problem(("state", "H"), f"{spec.state.H:g} m is outside the "
                                         f"atmosphere model (0 to {top:g} m)"))  # fmt: skip
    if problems:
        raise InputFileError(problems)
    return engine


def _read_fdc(path: Path) -> TrimPoint:
    from .fdc_files import read_fdc_linear_model, read_fdc_trim

    if not path.exists():
        raise InputFileError([Problem(str(path), "", "file not found")])
    if path.suffix.lower() == ".lin":
        data = read_fdc_linear_model(path)
        if "x" not in data:
            raise InputFileError([Problem(str(path), "xinco", "the file holds no trim point")])
        return TrimPoint(
            x=list(map(float, data["x"])),
            u=list(map(float, data["u"])),
            path=str(path),
            aircraft_name="beaver",
            description="FDC .lin file",
        )
    trim = read_fdc_trim(path)
    return TrimPoint(
        x=list(map(float, trim.x)),
        u=list(map(float, trim.u)),
        path=str(path),
        aircraft_name="beaver",
        derivatives=None if trim.xdot is None else list(map(float, trim.xdot)),
        description=trim.description or "FDC .tri file",
    )


__all__ = [
    "FORMAT",
    "TrimFile",
    "TrimPoint",
    "aircraft_reference",
    "condition_from_file",
    "condition_to_file",
    "dumps_trim",
    "read_trim",
    "trim_aircraft",
    "trim_to_dict",
    "write_trim",
]
