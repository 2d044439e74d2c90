"""The aircraft data file (YAML or TOML): schema, validation, loading and writing.

Reference: docs/aircraft-file.md. Everything in SI units and radians except where a field name
says otherwise (`_deg`, `_rpm`, `_inHg`).
"""

from __future__ import annotations

import hashlib
import math
import re
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import ConfigDict, Field, ValidationError, field_validator, model_validator

from ..errors import InputFileError, Problem
from ..fields import FieldProblems, Number, Positive, Strict
from ..model.aerodynamics import BETADOT, MAX_FACTORS, VARIABLE_NAMES
from ..model.aircraft import Aircraft, Envelope, Nominal, Term, model_inputs
from ..model.constants import RHO0, TROPOPAUSE
from ..model.inertia import inertia_tensor
from ..model.propulsion import ENGINE_PARAMETERS, PROPULSION_MODELS
from ..model.signals import Signal
from ..model.thrust_equations import ATMOSPHERES
from ..units import FT
from .aircraft_limits import EnvelopeSpec, Limits
from .aircraft_tables import JetEngine, TableSpec
from .documents import Document, problems_from_pydantic, read_document

STEVENS_LEWIS_CEILING = 50000.0 * FT  # [m] the top of the F-16's thrust tables and air data
BUNDLED_DIR = Path(__file__).resolve().parent.parent / "data" / "aircraft"
FORMAT = "fdc-aircraft/1"

Range = tuple[Number, Number]


class _Strict(Strict):
    """A section of the aircraft file: unknown fields refused, frozen once read."""

    model_config = ConfigDict(frozen=True)


_FACTOR = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\^\s*(\d+))?\s*$")


def parse_product(text: str) -> dict[str, int]:
    """Parse 'alpha^2*deltaf' into {'alpha': 2, 'deltaf': 1}; '' or '1' is the constant."""
    powers: dict[str, int] = {}
    if text.strip() in ("", "1"):
        return powers
    for factor in text.split("*"):
        match = _FACTOR.match(factor)
        if not match:
            raise ValueError(
                f"cannot read factor {factor.strip()!r} of {text!r}: write products as "
                "'alpha^2*deltaf' (variable names, '^' and a whole power, '*' between)"
            )
        name, power = match.group(1), int(match.group(2) or 1)
        if name not in VARIABLE_NAMES:
            raise ValueError(f"unknown variable {name!r} (allowed: {', '.join(VARIABLE_NAMES)})")
        if not 1 <= power <= 9:
            raise ValueError(f"power of {name} must be a whole number from 1 to 9")
        powers[name] = powers.get(name, 0) + power
    if len(powers) > MAX_FACTORS:
        raise ValueError(f"a term may multiply at most {MAX_FACTORS} different variables")
    return powers


def format_product(powers: dict[str, int]) -> str:
    return "*".join(name if p == 1 else f"{name}^{p}" for name, p in powers.items()) or "1"


class TermSpec(_Strict):
    """A term: `value` times the product `times` of model variables (a constant if omitted),
    times the value of a gridded `table` if it has one (then `value` is 1 if not given)."""

    value: Number
    times: str = "1"
    table: TableSpec | None = None

    @model_validator(mode="before")
    @classmethod
    def _from_number(cls, data):
        # a bare number is a constant term
        if isinstance(data, (int, float)) and not isinstance(data, bool):
            return {"value": data}
        if isinstance(data, dict) and "table" in data and "value" not in data:
            return {**data, "value": 1.0}  # a table's value as it is
        return data

    @field_validator("times")
    @classmethod
    def _check_times(cls, text: str) -> str:
        parse_product(text)
        return text

    @property
    def powers(self) -> dict[str, int]:
        return parse_product(self.times)


Terms = dict[str, TermSpec]


class Provenance(_Strict):
    source: str = Field(description="where the numbers come from")
    licence: str = Field("", description="licence or terms of use of the data")
    notes: str = ""


class Geometry(_Strict):
    chord: Positive = Field(description="mean aerodynamic chord cbar [m]")
    span: Positive = Field(description="wing span b [m]")
    wing_area: Positive = Field(description="wing area S [m^2]")
    xcg_ref: Number | None = Field(
        None,
        description="the moment reference point of the coefficients, a fraction of cbar aft of "
        "its leading edge (jet-power-lag aircraft; default: at the centre of gravity)",
    )


class MassProperties(_Strict):
    mass: Positive = Field(description="mass m [kg] (constant)")
    Ix: Positive = Field(description="roll inertia [kg m^2]")
    Iy: Positive = Field(description="pitch inertia [kg m^2]")
    Iz: Positive = Field(description="yaw inertia [kg m^2]")
    Jxy: Number = Field(0.0, description="product of inertia [kg m^2] (tensor entry -Jxy)")
    Jxz: Number = Field(0.0, description="product of inertia [kg m^2] (tensor entry -Jxz)")
    Jyz: Number = Field(0.0, description="product of inertia [kg m^2] (tensor entry -Jyz)")
    xcg: Number | None = Field(
        None,
        description="centre of gravity, a fraction of cbar aft of its leading edge "
        "(jet-power-lag aircraft; default: geometry.xcg_ref)",
    )

    @model_validator(mode="after")
    def _positive_definite(self):
        I = inertia_tensor(self.Ix, self.Iy, self.Iz, self.Jxy, self.Jxz, self.Jyz)
        eig = np.linalg.eigvalsh(I)
        if eig.min() <= 0:
            raise ValueError(
                "the inertia tensor is not positive definite (principal moments "
                f"{', '.join(f'{e:.6g}' for e in eig)} kg m^2): check Ix, Iy, Iz and the "
                "products of inertia"
            )
        a, b, c = eig
        if a + b < c * (1 - 1e-9):
            raise ValueError(
                "the principal moments of inertia violate the triangle inequality "
                f"({a:.6g} + {b:.6g} < {c:.6g} kg m^2): no rigid body has them"
            )
        return self


class Aerodynamics(_Strict):
    """Aerodynamic coefficients, each a mapping of term names to terms; every coefficient
    needs at least one term (an aircraft without lift, say, is a typing error)."""

    CX: Terms = Field(min_length=1)
    CY: Terms = Field(min_length=1)
    CZ: Terms = Field(min_length=1)
    Cl: Terms = Field(min_length=1)
    Cm: Terms = Field(min_length=1)
    Cn: Terms = Field(min_length=1)


class PropulsiveCoefficients(_Strict):
    CXp: Terms = Field(default_factory=dict)
    CYp: Terms = Field(default_factory=dict)
    CZp: Terms = Field(default_factory=dict)
    Clp: Terms = Field(default_factory=dict)
    Cmp: Terms = Field(default_factory=dict)
    Cnp: Terms = Field(default_factory=dict)


_AERODYNAMIC = tuple(Aerodynamics.model_fields)
_PROPULSIVE = ("propulsion", "coefficients")  # where the propulsive terms are in the file


class Engine(_Strict):
    """Piston engine and propeller of LR-556 (see fdc_cli/model/propulsion.py)."""

    type: Literal["piston-dpt"] = "piston-dpt"
    power_unit_kW: Positive
    c0: Number
    c1: Number
    pz_offset_inHg: Number
    n_offset_rpm: Number
    c2: Number
    c3: Number
    rho_ref: Positive
    d0: Number
    d1: Number


class Propulsion(_Strict):
    engine: Engine | JetEngine = Field(discriminator="type")
    coefficients: PropulsiveCoefficients = Field(default_factory=PropulsiveCoefficients)


class InputSpec(_Strict):
    """One input of the aircraft: its units and what it is."""

    units: str = Field(description="units, those the model takes (rad, rpm, inHg)")
    description: str = Field("", description="what the input is (recorded with the signal)")


class NominalSpec(_Strict):
    """The nominal operating point: the airspeed and inputs a trim or an explicit initial state
    takes where the user gives none."""

    airspeed: Positive = Field(description="nominal true airspeed [m/s]")
    inputs: dict[str, Number] = Field(
        default_factory=dict,
        description="nominal inputs by canonical name in the model's units (rad, rpm, inch "
        "Hg); inputs not given are 0",
    )


class AircraftFile(_Strict):
    """Schema of an fdc aircraft data file."""

    format: Literal["fdc-aircraft/1"] = FORMAT
    name: str
    description: str = ""
    provenance: Provenance
    geometry: Geometry
    mass_properties: MassProperties
    aerodynamics: Aerodynamics
    propulsion: Propulsion
    atmosphere: Literal["fdc-troposphere", "stevens-lewis"] = Field(
        ATMOSPHERES[0],
        description="the atmosphere model: fdc-troposphere (FDC's, the default) or "
        "stevens-lewis (the air-data fit of Stevens & Lewis's F-16, jet-power-lag aircraft)",
    )
    envelope: EnvelopeSpec
    limits: Limits
    inputs: dict[str, InputSpec] | None = Field(
        None,
        description="the aircraft's inputs in the order of its input vector: the control "
        "surfaces deltae, deltaa, deltar, deltaf, then the propulsion model's (piston-dpt: n "
        "[rpm], pz [inHg]); default: these, with fdc's descriptions",
    )
    nominal: NominalSpec | None = Field(
        None,
        description="nominal operating point (default: the centre of envelope.airspeed_valid; "
        "each input at 0, or at the centre of its limits where those exclude 0)",
    )

    @model_validator(mode="after")
    def _betadot_only_in_cy(self):
        constant, named = 0.0, []
        for coefficient, name, term in self.iter_terms():
            power = term.powers.get(VARIABLE_NAMES[BETADOT], 0)
            if power and (coefficient != "CY" or power != 1):
                group = ("aerodynamics",) if coefficient in _AERODYNAMIC else _PROPULSIVE
                message = (
                    "betadot_b2V may appear only in CY and only to the first power (the model "
                    "solves it implicitly)"
                )
                raise FieldProblems([((*group, coefficient, name, "times"), message)])
            if power and len(term.powers) == 1:
                constant += term.value
                named.append(name)
        # the implicit sideslip equation divides by 1 - rho b S CY_betadot / 4m (spec 02 §2.4)
        g, m = self.geometry, self.mass_properties
        divisor = 1.0 - RHO0 * g.span * g.wing_area * constant / (4.0 * m.mass)
        if divisor < 0.5:
            message = (
                f"CY_betadot = {constant:g} is not physical: the sideslip-rate equation's "
                f"divisor 1 - rho b S CY_betadot / 4m would be {divisor:.3g} at sea level "
                "(expect a small negative CY_betadot)"
            )
            raise FieldProblems([(("aerodynamics", "CY", named[0], "value"), message)])
        return self

    @model_validator(mode="after")
    def _components_of_the_model(self):
        """Limits for the propulsion model's inputs; a cg shift and another atmosphere only
        with a jet-power-lag model (the Beaver's equations have neither)."""
        kind = self.propulsion.engine.type
        jet = kind == "jet-power-lag"
        needed = ("throttle",) if jet else ("deltaf_deg", "n_rpm", "pz_inHg")
        unused = ("n_rpm", "pz_inHg") if jet else ("throttle",)
        missing = f"required field is missing: the limits of an input of the {kind} model"
        problems = [
            (("limits", name), missing)
            for name in needed if getattr(self.limits, name) is None
        ] + [
            (("limits", name), f"not an input of the {kind} model")
            for name in unused if getattr(self.limits, name) is not None
        ]  # fmt: skip
        ceiling = STEVENS_LEWIS_CEILING if self.atmosphere == "stevens-lewis" else TROPOPAUSE
        if self.envelope.altitude_max > ceiling:
            problems.append(
                (("envelope", "altitude_max"), f"at most {ceiling:g} m in the {self.atmosphere} "
                 "atmosphere")
            )  # fmt: skip
        if not jet:
            for where, value, default in (
                (("atmosphere",), self.atmosphere, ATMOSPHERES[0]),
                (("geometry", "xcg_ref"), self.geometry.xcg_ref, None),
                (("mass_properties", "xcg"), self.mass_properties.xcg, None),
            ):
                if value != default:
                    problems.append((where, "not yet for piston-dpt aircraft (jet-power-lag only)"))
        if problems:
            raise FieldProblems(problems)
        return self

    @model_validator(mode="after")
    def _inputs_of_the_model(self):
        if self.inputs is not None:
            try:
                model_inputs(self.propulsion.engine.type, self.input_signals())
            except ValueError as exc:
                raise FieldProblems([(("inputs",), str(exc))]) from None
        return self

    def input_signals(self) -> tuple[Signal, ...] | None:
        """The declared inputs as Signals (None: the model's own)."""
        if self.inputs is None:
            return None
        return tuple(Signal(name, s.units, s.description) for name, s in self.inputs.items())

    def nominal_problems(self) -> list[tuple[tuple[str, ...], str]]:
        """(field location, message) for each nominal value outside the envelope or limits."""
        if self.nominal is None:
            return []
        problems = []
        low, high = self.envelope.airspeed_valid
        if not low <= self.nominal.airspeed <= high:
            problems.append(
                (
                    ("nominal", "airspeed"),
                    f"{self.nominal.airspeed:g} m/s lies outside envelope.airspeed_valid "
                    f"[{low:g}, {high:g}] m/s",
                )
            )
        limits = self.limits.si()
        names = [s.name for s in model_inputs(self.propulsion.engine.type)]
        for name in sorted(set(self.nominal.inputs) - set(names)):
            problems.append(
                (("nominal", "inputs", name), f"unknown input (allowed: {', '.join(names)})")
            )
        for name in names:
            value = self.nominal.inputs.get(name, 0.0)
            lo, hi = limits[name]
            if not lo <= value <= hi:
                given = "" if name in self.nominal.inputs else " (not given: 0)"
                problems.append(
                    (
                        ("nominal", "inputs", name),
                        f"{value:g}{given} lies outside its limits [{lo:g}, {hi:g}] "
                        "(in the model's units: rad, rpm, inch Hg, throttle 0..1)",
                    )
                )
        return problems

    def iter_terms(self):
        groups = (self.aerodynamics, self.propulsion.coefficients)
        for group in groups:
            for coefficient in type(group).model_fields:
                for name, term in getattr(group, coefficient).items():
                    yield coefficient, name, term

    def _engine_parameters(self) -> dict[str, float]:
        engine = self.propulsion.engine
        if isinstance(engine, JetEngine):
            return engine.parameters()
        return {k: getattr(engine, k) for k in ENGINE_PARAMETERS}

    def to_model(self, **extra) -> Aircraft:
        m = self.mass_properties
        env = self.envelope
        jet = isinstance(self.propulsion.engine, JetEngine)
        xcg_ref = self.geometry.xcg_ref or 0.0
        names = tuple(s.name for s in model_inputs(self.propulsion.engine.type))
        return Aircraft(
            name=self.name,
            cbar=self.geometry.chord,
            span=self.geometry.span,
            area=self.geometry.wing_area,
            mass=m.mass,
            inertia={k: getattr(m, k) for k in ("Ix", "Iy", "Iz", "Jxy", "Jxz", "Jyz")},
            terms=[
                Term(c, name, t.value, t.powers, None if t.table is None else t.table.to_model())
                for c, name, t in self.iter_terms()
            ],
            engine=self._engine_parameters(),
            thrust_tables=self.propulsion.engine.thrust.to_model() if jet else None,
            atmosphere=self.atmosphere,
            xcg=xcg_ref if m.xcg is None else m.xcg,
            xcg_ref=xcg_ref,
            envelope=Envelope(
                airspeed_valid=env.airspeed_valid,
                airspeed_guard=env.airspeed_guard,
                alpha_guard=tuple(math.radians(a) for a in env.alpha_guard_deg),
                beta_guard=tuple(math.radians(b) for b in env.beta_guard_deg),
                altitude_max=env.altitude_max,
                input_limits=self.limits.si(),
            ),
            propulsion=self.propulsion.engine.type,
            inputs=self.input_signals(),
            nominal=None
            if self.nominal is None
            else Nominal(self.nominal.airspeed, self.nominal.inputs, names),
            source=self.provenance.source,
            **extra,
        )


def validate_document(document: Document) -> AircraftFile:
    """Validate parsed data against the schema; InputFileError lists every problem."""
    if not isinstance(document.data, dict):
        raise InputFileError([document.problem((), "an aircraft file must be a mapping of fields")])
    try:
        spec = AircraftFile.model_validate(document.data)
    except ValidationError as exc:
        engines = frozenset(PROPULSION_MODELS)  # the engine's type tags the union member
        problems = problems_from_pydantic(document, exc, engines, frozenset({"engine"}))
        raise InputFileError(problems) from None
    problems = spec.nominal_problems()
    if problems:
        raise InputFileError([document.problem(where, message) for where, message in problems])
    return spec


def resolve_aircraft_path(name_or_path: str | Path) -> Path:
    """A bundled aircraft name ('beaver') or a path to a data file."""
    text = str(name_or_path)
    candidate = Path(text)
    if _is_bundled_name(text):
        bundled = BUNDLED_DIR / f"{text}.yaml"
        if bundled.exists():
            return bundled
        if not candidate.exists():
            names = ", ".join(sorted(p.stem for p in BUNDLED_DIR.glob("*.yaml")))
            raise InputFileError(
                [Problem(text, "", f"no such aircraft file or bundled aircraft (bundled: {names})")]
            )
    return candidate


def resolve_relative(name_or_path: str, base_dir: str | Path) -> str | Path:
    """A bundled aircraft name as it is; a path relative to base_dir (e.g. a scenario's folder)."""
    if _is_bundled_name(name_or_path):
        return name_or_path
    path = Path(name_or_path)
    return path if path.is_absolute() else Path(base_dir) / path


def _is_bundled_name(text: str) -> bool:
    return not Path(text).suffix and "/" not in text and "\\" not in text


def read_aircraft_file(name_or_path: str | Path) -> tuple[AircraftFile, Document]:
    document = read_document(resolve_aircraft_path(name_or_path))
    return validate_document(document), document


def load_aircraft(name_or_path: str | Path = "beaver") -> Aircraft:
    """Load an aircraft data file (or a bundled aircraft by name) into a model."""
    spec, document = read_aircraft_file(name_or_path)
    return spec.to_model(
        file=str(document.path), file_sha256=hashlib.sha256(document.text.encode()).hexdigest()
    )
