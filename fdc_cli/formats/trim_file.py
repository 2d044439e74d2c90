"""The trim file: a trimmed flight condition in YAML, TOML or JSON (chosen by extension).

    format: fdc-trim/1
    fdc_version: 0.1.0
    aircraft: {name: beaver, file: /path/beaver.yaml, sha256: be42...}
    condition: {kind: wings-level, description: ..., speed: 45.0, speed_type: true,
                altitude: 609.6, heading_deg: 0.0, flaps_deg: 0.0, rpm: 1800.0, ...}
    state: {V: 45.0, alpha: 0.126026, ..., H: 609.6}          # SI units, rad
    inputs: {deltae: -0.0289943, ..., n: 1800.0, pz: 22.657375}  # rad, rpm, inch Hg
    derivatives: {Vdot: 3.3e-17, ..., Hdot: 0.0}               # the residual and the motion
    residual_norm: 3.3e-17
    converged: true
    warnings: []

State and inputs use the canonical signal names in SI units and radians; the condition is
what the user asked for, as a trim request (fdc_cli.analysis.trim_request: the fields of a
scenario's initial.trim) with `_deg` / `_deg_s` names for angles and rates. Unset condition
fields are omitted. FDC `.tri` and `.lin` files are read too (state
and inputs only). Reading validates with pydantic and reports one problem per field.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from pydantic import Field, ValidationError, create_model

from ..analysis.trim_request import TrimRequest, user_from_condition
from ..errors import InputFileError, Problem, UsageError
from ..fields import Number, Strict
from ..model.signals import DERIVATIVE_NAMES, INPUT_NAMES, STATE_NAMES
from .documents import Document, problems_from_pydantic, read_document

FORMAT = "fdc-trim/1"
SUFFIXES = (".yaml", ".yml", ".toml", ".json")
FDC_SUFFIXES = (".tri", ".lin")


class AircraftRef(Strict):
    name: str = ""
    file: str | None = None
    sha256: str | None = None


class ConditionSpec(TrimRequest):
    """The trim request of the file (fields as in a scenario's initial.trim), with what fdc
    said about it."""

    kind: str | None = None
    description: str | None = None
    method: Literal["root", "fdc"] = "root"


def _vector_model(title: str, names: tuple[str, ...], required: bool):
    fields = {n: ((Number, ...) if required else (Number | None, None)) for n in names}
    return create_model(title, __base__=Strict, **fields)


StateSpec = _vector_model("State", STATE_NAMES, True)
InputSpec = _vector_model("Inputs", INPUT_NAMES, True)
DerivativeSpec = _vector_model("Derivatives", DERIVATIVE_NAMES, False)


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
    """A trim read from a file: state x (12,), inputs u (6,), and what is known about it."""

    x: list[float]
    u: list[float]
    path: str
    condition: dict | None = None  # the condition as TrimCondition keyword arguments (SI)
    aircraft_name: str = ""
    aircraft_file: str | None = None
    aircraft_sha256: str | None = None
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


def trim_to_dict(result, aircraft) -> dict:
    """The file content for a TrimResult of `aircraft` (plain data, JSON/YAML/TOML-ready)."""
    from ..version import __version__

    return {
        "format": FORMAT,
        "fdc_version": __version__,
        "aircraft": {
            k: v
            for k, v in (
                ("name", aircraft.name),
                ("file", aircraft.file),
                ("sha256", aircraft.file_sha256),
            )
            if v is not None
        },
        "condition": condition_to_file(result.condition, result.method),
        "state": result.state,
        "inputs": result.inputs,
        "derivatives": {n: float(v) for n, v in zip(DERIVATIVE_NAMES, result.xdot)},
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
    write_text_atomic(path, dumps_trim(trim_to_dict(result, aircraft), path.suffix))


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
    condition = condition_from_file(spec.condition, str(path)) if spec.condition else None
    derivatives = None
    if spec.derivatives is not None:
        values = [getattr(spec.derivatives, n) for n in DERIVATIVE_NAMES]
        derivatives = None if any(v is None for v in values) else values
    return TrimPoint(
        x=[getattr(spec.state, n) for n in STATE_NAMES],
        u=[getattr(spec.inputs, n) for n in INPUT_NAMES],
        path=str(path),
        condition=condition,
        aircraft_name=spec.aircraft.name,
        aircraft_file=spec.aircraft.file,
        aircraft_sha256=spec.aircraft.sha256,
        derivatives=derivatives,
        warnings=list(spec.warnings),
        description=(spec.condition.description or "") if spec.condition else "",
    )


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
    "condition_from_file",
    "condition_to_file",
    "dumps_trim",
    "read_trim",
    "trim_to_dict",
    "write_trim",
]
