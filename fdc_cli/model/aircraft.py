"""An aircraft model ready to evaluate: parameters packed for the kernels, plus its envelope.

Built from plain values (no file I/O here; see fdc_cli.formats.aircraft_file for data files).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from . import equations_of_motion as eom
from . import thrust_equations as jet
from ._jit import kernel_array
from .aerodynamics import encode_terms
from .atmosphere import atmosphere as fdc_atmosphere
from .atmosphere import stevens_lewis_atmosphere
from .inertia import inertia_coefficients, inertia_tensor
from .jet_engine import JET_PARAMETERS, THRUST_TABLES, steady_power
from .propulsion import ENGINE_PARAMETERS, PROPULSION_MODELS
from .signals import CONTROL_SURFACES, INPUT_NAMES, OUTPUT_NAMES, STATES, Signal
from .tables import Table, pack_tables

_ZERO_WIND = np.zeros(6)


@dataclass(frozen=True)
class Term:
    """One term of a coefficient: value times the product of variables to their powers,
    times the value of a gridded table if it has one."""

    coefficient: str  # CX ... Cn, CXp ... Cnp
    name: str
    value: float
    powers: Mapping[str, int] = field(default_factory=dict)
    table: Table | None = None


class ModelArrays(NamedTuple):
    """The aircraft as the compiled kernels take it (equations_of_motion.evaluate)."""

    parameters: np.ndarray  # geometry, mass, inertia, engine, term values, packed tables
    terms: np.ndarray  # the term table of the coefficients (aerodynamics.encode_terms)
    code: int = 0  # the address of the term table's compiled sums (term_code.py); 0: none,
    # the kernels sum the term table

    @property
    def coded(self) -> int:
        """1 when the term table's sums are compiled code (term_code.py)."""
        return int(self.code != 0)


@dataclass(frozen=True)
class Envelope:
    """Validity envelope and assumed control limits (SI, rad, rpm, inHg)."""

    airspeed_valid: tuple[float, float] = (35.0, 55.0)
    airspeed_guard: tuple[float, float] = (15.0, 90.0)
    alpha_guard: tuple[float, float] = (np.radians(-15.0), np.radians(30.0))
    beta_guard: tuple[float, float] = (np.radians(-30.0), np.radians(30.0))
    altitude_max: float = 11000.0
    input_limits: Mapping[str, tuple[float, float]] = field(default_factory=dict)


@dataclass(frozen=True)
class Nominal:
    """The aircraft's nominal operating point: what a trim or an explicit initial state takes
    where the user gives no airspeed, engine speed or inputs.

    airspeed: true airspeed [m/s]; inputs: input name -> value in the model's units (rad, rpm,
    inch Hg); inputs not named are 0.
    """

    airspeed: float
    inputs: Mapping[str, float] = field(default_factory=dict)
    names: tuple[str, ...] = INPUT_NAMES  # the aircraft's inputs (default: the Beaver's)

    def __post_init__(self):
        unknown = sorted(set(self.inputs) - set(self.names))
        if unknown:
            raise ValueError(f"unknown input names {unknown} (allowed: {', '.join(self.names)})")
        if not self.airspeed > 0.0:
            raise ValueError(f"the nominal airspeed must be positive (got {self.airspeed})")
        object.__setattr__(self, "inputs", {k: float(v) for k, v in self.inputs.items()})

    def input(self, name: str) -> float:
        """The nominal value of one input (rad, rpm or inch Hg)."""
        if name not in self.names:
            raise KeyError(f"unknown input {name!r} (allowed: {', '.join(self.names)})")
        return self.inputs.get(name, 0.0)

    def input_vector(self) -> np.ndarray:
        """Every input in the order of `names`, (len(names),)."""
        return np.array([self.input(name) for name in self.names])


def default_nominal(envelope: Envelope, names: tuple[str, ...] = INPUT_NAMES) -> Nominal:
    """The nominal point of an aircraft whose data give none: the centre of the model's valid
    airspeed band; each input at 0, or at the centre of its limits where those exclude 0
    (engine speed and manifold pressure)."""
    low, high = envelope.airspeed_valid
    inputs = {
        name: 0.5 * (lo + hi)
        for name, (lo, hi) in envelope.input_limits.items()
        if not lo <= 0.0 <= hi
    }
    return Nominal(0.5 * (low + high), {k: v for k, v in inputs.items() if k in names}, names)


class Aircraft:
    """A nonlinear six-degree-of-freedom aircraft model.

    Parameters: mean aerodynamic chord cbar [m], span b [m], wing area S [m^2], mass [kg],
    inertias [kg m^2] (products of inertia Jxy, Jxz, Jyz with the sign convention of
    `inertia_tensor`), the coefficient terms, the propulsion model (its type, propulsion.py)
    and its parameters, the inputs (default: the control surfaces, then the propulsion
    model's; given, the same inputs with the same units, their descriptions free), and the
    nominal operating point (default: `default_nominal` of the envelope).

    `inputs` and `states` (Signal tuples) are the aircraft's input and state vectors: the
    control surfaces and the propulsion model's inputs; the rigid body's twelve states and the
    propulsion model's own.
    """

    def __init__(
        self,
        *,
        name: str,
        cbar: float,
        span: float,
        area: float,
        mass: float,
        inertia: Mapping[str, float],
        terms: list[Term],
        engine: Mapping[str, float],
        envelope: Envelope | None = None,
        nominal: Nominal | None = None,
        propulsion: str = "piston-dpt",
        thrust_tables: Mapping[str, Table] | None = None,
        atmosphere: str = "fdc-troposphere",
        xcg: float = 0.0,
        xcg_ref: float = 0.0,
        inputs: tuple[Signal, ...] | None = None,
        source: str = "",
        file: str | None = None,
        file_sha256: str | None = None,
    ):
        self.name = name
        self.source = source
        self.file = file  # the data file it was loaded from, and its content hash
        self.file_sha256 = file_sha256
        self.cbar, self.span, self.area, self.mass = cbar, span, area, mass
        self.inertia = dict(inertia)
        self.terms = list(terms)
        self.engine = dict(engine)
        self.propulsion = PROPULSION_MODELS[propulsion]
        self.inputs = model_inputs(self.propulsion.type, inputs)
        self.states = STATES + self.propulsion.states
        self.envelope = envelope or Envelope()
        self.nominal = nominal or default_nominal(self.envelope, self.input_names)
        self.atmosphere, self.xcg, self.xcg_ref = atmosphere, xcg, xcg_ref
        self.inertia_matrix = inertia_tensor(**{k: inertia[k] for k in _INERTIA_KEYS})
        self.gm2 = inertia_coefficients(self.inertia_matrix)
        tables = [t.table for t in self.terms if t.table is not None]
        numbers = iter(range(len(tables)))
        values, table = encode_terms(
            [(t.coefficient, t.value, t.powers, None if t.table is None else next(numbers))
             for t in self.terms]
        )  # fmt: skip
        head = np.concatenate([[cbar, span, area, mass], self.gm2.ravel()])
        if self.propulsion.type == "piston-dpt":
            if atmosphere != "fdc-troposphere" or xcg != xcg_ref:
                raise ValueError("the piston-dpt model has FDC's atmosphere and no cg shift")
            engine_vector = np.array([engine[k] for k in ENGINE_PARAMETERS], dtype=float)
        else:
            tables += [thrust_tables[name] for name in THRUST_TABLES]
            engine_vector = np.array(
                [engine[k] for k in JET_PARAMETERS]
                + [jet.ATMOSPHERES.index(atmosphere), xcg, xcg_ref]
            )
        #: the gridded tables: the tabulated terms', then the engine's
        self.tables = tuple(tables)
        parameters = np.concatenate([head, engine_vector, values, pack_tables(tables)])
        #: what the compiled kernels evaluate (simulation, trim, linearisation)
        self.arrays = ModelArrays(parameters, table)
        #: where the term values start in the parameters
        self.term_values_at = eom.P_TERMS if self.propulsion.type == "piston-dpt" else jet.P_TERMS

    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.inputs)

    @property
    def state_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.states)

    @property
    def derivative_names(self) -> tuple[str, ...]:
        """The names of the state derivatives, in state order (Vdot … Hdot, then e.g. powdot)."""
        return tuple(f"{name}dot" for name in self.state_names)

    @property
    def has_outputs(self) -> bool:
        """Whether the model computes FDC's additional outputs, the piston engine's too (the
        trim's power check, the linear models' default outputs); every model computes
        `output_names`."""
        return self.propulsion.type == "piston-dpt"

    def gravity(self, H: float) -> float:
        """The gravitational acceleration [m/s^2] of the aircraft's atmosphere at altitude H [m]."""
        if self.atmosphere == "stevens-lewis":
            return float(stevens_lewis_atmosphere(float(H))[0])
        return float(fdc_atmosphere(H)[0])

    def steady_engine_states(self, U) -> np.ndarray:
        """The propulsion model's own states (after the twelve) in equilibrium with the inputs
        U (N, n_u), (N, n_engine_states): none for piston-dpt; jet-power-lag's power level
        `pow` [percent] at the commanded power of the throttle (dpow/dt = 0)."""
        U = np.asarray(U, dtype=float)
        if not self.propulsion.states:
            return np.zeros((U.shape[0], 0))
        throttle = U[:, self.input_names.index("throttle")]
        return steady_power(throttle, self.engine)[:, None]

    # --- evaluation -------------------------------------------------------------------------

    def derivatives(self, x, u, wind=None) -> np.ndarray:
        """State derivative dx/dt.

        x: (n_x,) or (N, n_x) states (`states`: the Beaver's 12); u: (n_u,) or (N, n_u)
        inputs (`inputs`); wind: None, (6,) or (N, 6) body-axis wind [uw, vw, ww, uwdot, vwdot,
        wwdot]. Returns (n_x,) or (N, n_x).
        """
        x, u = kernel_array(x), kernel_array(u)
        w = _ZERO_WIND if wind is None else kernel_array(wind)
        sizes = len(self.states), len(self.inputs)
        if self.propulsion.type != "piston-dpt":
            if x.shape == (jet.N_STATES,) and u.shape == (jet.N_INPUTS,) and w.shape == (6,):
                return jet.derivatives_one(x, u, w, *self.arrays)
            X, U, W = _ensemble(x, u, w, sizes)
            Xdot = jet.derivatives_many(X, U, W, *self.arrays)
            return Xdot[0] if max(x.ndim, u.ndim, w.ndim) == 1 else Xdot
        if x.ndim == 1 and u.ndim == 1 and w.ndim == 1:
            if x.shape != (12,) or u.shape != (6,) or w.shape != (6,):
                _shape_error(x, u, w, sizes)
            return eom.derivatives_one(x, u, w, *self.arrays)
        X, U, W = _ensemble(x, u, w, sizes)
        return eom.derivatives_many(X, U, W, *self.arrays)

    def evaluate(self, x, u, wind=None) -> tuple[np.ndarray, np.ndarray]:
        """State derivative and the additional outputs as arrays (N, n_x), (N, N_OUTPUTS)
        (signals.OUTPUTS; those an aircraft's model does not define, `output_names`, NaN)."""
        x = np.asarray(x, dtype=np.float64)
        u = np.asarray(u, dtype=np.float64)
        w = _ZERO_WIND if wind is None else np.asarray(wind, dtype=np.float64)
        X, U, W = _ensemble(x, u, w, (len(self.states), len(self.inputs)))
        if self.propulsion.type != "piston-dpt":
            return jet.outputs_many(X, U, W, *self.arrays)
        return eom.outputs_many(X, U, W, *self.arrays)

    @property
    def output_names(self) -> tuple[str, ...]:
        """The additional outputs this aircraft's model defines (signals.OUTPUTS order)."""
        return OUTPUT_NAMES if self.propulsion.type == "piston-dpt" else jet.JET_OUTPUT_NAMES

    def outputs(self, x, u, wind=None) -> dict[str, np.ndarray | float]:
        """Every additional output of spec 03 §3.3 the model defines (`output_names`) by name
        (value, or (N,) for an ensemble).

        SI units, rad; see fdc_cli.model.signals.OUTPUTS for each signal's unit.
        """
        single = np.ndim(x) == 1 and np.ndim(u) == 1 and (wind is None or np.ndim(wind) == 1)
        _, Y = self.evaluate(x, u, wind)
        column = {name: k for k, name in enumerate(OUTPUT_NAMES)}
        if single:
            return {name: float(Y[0, column[name]]) for name in self.output_names}
        return {name: Y[:, column[name]] for name in self.output_names}

    # --- description ------------------------------------------------------------------------

    def coefficient_terms(self, coefficient: str) -> list[Term]:
        return [t for t in self.terms if t.coefficient == coefficient]

    def __repr__(self) -> str:
        return f"Aircraft({self.name!r}, {len(self.terms)} terms)"


_INERTIA_KEYS = ("Ix", "Iy", "Iz", "Jxy", "Jxz", "Jyz")


def model_inputs(propulsion: str, inputs: tuple[Signal, ...] | None = None) -> tuple[Signal, ...]:
    """The input vector of an aircraft with this propulsion model: the control surfaces (the
    variables of the coefficient terms), then the propulsion model's inputs, in this order
    (the equations of motion read them so). Given `inputs` may describe them otherwise but
    must name the same inputs, in this order, with the same units; ValueError if not."""
    expected = CONTROL_SURFACES + PROPULSION_MODELS[propulsion].inputs
    if inputs is None:
        return expected
    inputs = tuple(inputs)
    names = [s.name for s in inputs]
    if names != [s.name for s in expected]:
        raise ValueError(
            f"the inputs must be {', '.join(s.name for s in expected)}, in this order: the "
            f"control surfaces, then those of the {propulsion} propulsion model (got "
            f"{', '.join(names) or 'none'})"
        )
    for given, wanted in zip(inputs, expected):
        if given.units != wanted.units:
            raise ValueError(
                f"input {given.name}: units {wanted.units!r}, as the model takes it "
                f"(got {given.units!r})"
            )
    return inputs


def _shape_error(x, u, w, sizes):
    raise ValueError(
        f"expected states (..., {sizes[0]}), inputs (..., {sizes[1]}) and "
        f"wind (..., 6); got {x.shape}, {u.shape} and {w.shape}"
    )


def _ensemble(x, u, w, sizes):
    """Broadcast states, inputs and wind to contiguous (N, n_x), (N, n_u), (N, 6) arrays;
    sizes = (n_x, n_u)."""
    n_x, n_u = sizes
    if x.shape[-1:] != (n_x,) or u.shape[-1:] != (n_u,) or w.shape[-1:] != (6,):
        _shape_error(x, u, w, sizes)
    if max(x.ndim, u.ndim, w.ndim) > 2:
        _shape_error(x, u, w, sizes)
    try:
        n = np.broadcast_shapes(x.shape[:-1], u.shape[:-1], w.shape[:-1])
    except ValueError:
        _shape_error(x, u, w, sizes)
    n = n[0] if n else 1
    return tuple(kernel_array(np.broadcast_to(a, (n, a.shape[-1]))) for a in (x, u, w))
