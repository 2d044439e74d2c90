"""Linearisation of the nonlinear model about an operating point (spec 06 §6.2).

    ẋ = A·Δx + B·Δu,   y = C·Δx + D·Δu

with x the aircraft's states (the Beaver's 12; the F-16's 13, its engine's power level `pow`
last), u its controls (the Beaver's 6; the F-16's deltae, deltaa, deltar, deltaf, throttle)
followed by the 6 body-axis wind inputs [uw, vw, ww, uwdot, vwdot, wwdot], and y any named
signals (states, state derivatives such as "Vdot", or model outputs such as "Hdot", "pb2V",
"Ay"; default FDC's 16 outputs). Any aircraft gives the outputs its model defines
(`Aircraft.output_names`: the F-16's lack the piston engine's dpt and P); the default outputs
of one without FDC's piston-engine outputs (`Aircraft.has_outputs`: the F-16) are its states
and Hdot.

Scheme: central differences with Richardson extrapolation. For each variable v_j the step is
h_j = step·max(1, |v_j|) (step = 1e-4: 1e-4 rad for angles, 4.5 mm/s at 45 m/s, 0.18 rpm at
1800 rpm, 0.0023 inch Hg at 22.7 inch Hg) and

    D(h) = (f(v + h) − f(v − h)) / 2h,   ∂f/∂v_j ≈ (4·D(h/2) − D(h)) / 3,

whose truncation error is O(h⁴) (about 1e-14 here) and whose round-off is about
1e-16·|f|/h ≈ 1e-11: the Jacobian is accurate to roughly 1e-10 absolute, far better than
FDC's linmod (about 2e-4, spec 08 §8.2). All 4·24 perturbed points are evaluated in a single
ensemble call of the model.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..errors import UsageError
from ..model.signals import (
    BY_NAME,
    INPUT_NAMES,
    JET_ENGINE_INPUTS,
    JET_ENGINE_STATES,
    OUTPUT_NAMES,
    STATE_NAMES,
    WIND_NAMES,
)

DEFAULT_OUTPUTS = (*STATE_NAMES, "Hdot", "pb2V", "qc_V", "rb2V")
ALL_INPUTS = (*INPUT_NAMES, *WIND_NAMES)
#: the propulsion models' own states: longitudinal, kept in the longitudinal model
ENGINE_STATES = tuple(s.name for s in JET_ENGINE_STATES)
_ENGINE_SIGNALS = {s.name: s for s in (*JET_ENGINE_INPUTS, *JET_ENGINE_STATES)}
LONGITUDINAL = {
    "states": ("V", "alpha", "q", "theta"),
    "inputs": ("deltae", "deltaf", "n", "pz", "throttle", "uw", "ww", "uwdot", "wwdot"),
    "extra_state": "H",
    "extra_outputs": ("Hdot", "qc_V"),
}
LATERAL = {
    "states": ("beta", "p", "r", "phi"),
    "inputs": ("deltaa", "deltar", "vw", "vwdot"),
    "extra_state": "psi",
    "extra_outputs": ("pb2V", "rb2V"),
}
SUBSETS = ("full", "longitudinal", "lateral")


def units(name: str) -> str:
    """Unit of a state, input or output signal (an engine's too: throttle, pow, powdot)."""
    if name in BY_NAME:
        return BY_NAME[name].units
    if name in _ENGINE_SIGNALS:
        return _ENGINE_SIGNALS[name].units
    if name.endswith("dot") and name[:-3] in _ENGINE_SIGNALS:
        return f"{_ENGINE_SIGNALS[name[:-3]].units}/s"
    return "?"


def default_outputs(aircraft) -> tuple[str, ...]:
    """The default outputs of an aircraft's linear model: FDC's 16 (DEFAULT_OUTPUTS) for one
    with FDC's piston-engine outputs, else its states and Hdot."""
    if aircraft.has_outputs:
        return DEFAULT_OUTPUTS
    return (*aircraft.state_names, "Hdot")


def signal_index(aircraft) -> dict[str, int]:
    """Every signal a linear model of `aircraft` can output, by its column in
    [states, derivatives, outputs] (Hdot is both a derivative and an output; the
    derivative, identical without wind, is taken)."""
    names = aircraft.state_names
    outputs = aircraft.output_names
    index: dict[str, int] = {}
    for k, name in enumerate((*names, *(f"{n}dot" for n in names), *outputs)):
        index.setdefault(name, k)
    return index


@dataclass
class LinearModel:
    """A linear state-space model with named states, inputs and outputs (SI, rad).

    A (n×n), B (n×m), C (p×n), D (p×m); deviations from the operating point `point`
    (every state, input and wind value by name) where the outputs take the values `y0`.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    point: dict[str, float] = field(default_factory=dict)
    y0: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    def subset(
        self,
        states: Sequence[str] | None = None,
        inputs: Sequence[str] | None = None,
        outputs: Sequence[str] | None = None,
    ) -> LinearModel:
        """Delete rows and columns: keep the named states, inputs and outputs (in that order)."""
        states = tuple(states or self.states)
        inputs = tuple(inputs or self.inputs)
        outputs = tuple(outputs if outputs is not None else self.outputs)
        si = _indices(states, self.states, "state")
        ii = _indices(inputs, self.inputs, "input")
        oi = _indices(outputs, self.outputs, "output")
        y0 = None if self.y0 is None else self.y0[oi]
        return LinearModel(
            self.A[np.ix_(si, si)],
            self.B[np.ix_(si, ii)],
            self.C[np.ix_(oi, si)],
            self.D[np.ix_(oi, ii)],
            states,
            inputs,
            outputs,
            dict(self.point),
            y0,
            dict(self.info),
        )

    def decoupled(self, which: str, extra: bool = False) -> LinearModel:
        """The classic longitudinal [V, α, q, θ] (+ H) or lateral [β, p, r, φ] (+ ψ) model.

        Outputs: the kept states, plus Hdot and qc_V (longitudinal) or pb2V and rb2V (lateral)
        when the full model has them.
        """
        if which == "full":
            return self
        spec = {"longitudinal": LONGITUDINAL, "lateral": LATERAL}.get(which)
        if spec is None:
            raise UsageError(f"subset {which!r}: expected one of {', '.join(SUBSETS)}")
        states = spec["states"] + ((spec["extra_state"],) if extra else ())
        if which == "longitudinal":  # an engine's own states act along the x axis
            states = states[:4] + tuple(n for n in ENGINE_STATES if n in self.states) + states[4:]
        inputs = tuple(n for n in spec["inputs"] if n in self.inputs)
        outputs = tuple(n for n in (*states, *spec["extra_outputs"]) if n in self.outputs)
        return self.subset(states, inputs, outputs)

    def longitudinal(self, with_altitude: bool = False) -> LinearModel:
        return self.decoupled("longitudinal", with_altitude)

    def lateral(self, with_heading: bool = False) -> LinearModel:
        return self.decoupled("lateral", with_heading)

    @property
    def controls(self) -> tuple[str, ...]:
        return tuple(n for n in self.inputs if n in INPUT_NAMES or n in _ENGINE_SIGNALS)

    def to_statespace(self, name: str | None = None):
        """The model as a python-control `control.StateSpace` (continuous time) whose states,
        inputs and outputs carry this model's names. python-control has no systems without
        inputs or outputs: ValueError for those (e.g. a closed-loop state matrix alone)."""
        import control

        if not self.inputs or not self.outputs:
            raise ValueError(
                "a python-control StateSpace needs at least one input and one output "
                f"(this model has {len(self.inputs)} inputs and {len(self.outputs)} outputs)"
            )
        return control.ss(
            np.asarray(self.A, float),
            np.asarray(self.B, float),
            np.asarray(self.C, float),
            np.asarray(self.D, float),
            states=list(self.states),
            inputs=list(self.inputs),
            outputs=list(self.outputs),
            name=name,
        )

    @classmethod
    def from_statespace(
        cls, sys, *, point: dict[str, float] | None = None, info: dict | None = None
    ) -> LinearModel:
        """A LinearModel of a continuous-time python-control system (a StateSpace, or anything
        `control.ss` converts, such as a TransferFunction), with its signal names."""
        import control

        if not isinstance(sys, control.StateSpace):
            sys = control.ss(sys)
        if not sys.isctime():
            raise ValueError(f"a continuous-time system is needed (this one has dt = {sys.dt})")
        return cls(
            np.array(sys.A, dtype=float),
            np.array(sys.B, dtype=float),
            np.array(sys.C, dtype=float),
            np.array(sys.D, dtype=float),
            tuple(sys.state_labels),
            tuple(sys.input_labels),
            tuple(sys.output_labels),
            dict(point or {}),
            None,
            dict(info or {}),
        )

    def to_control(self, name: str | None = None):
        """The model as a named python-control `control.StateSpace` (same as to_statespace)."""
        return self.to_statespace(name)

    @classmethod
    def from_control(
        cls, sys, *, point: dict[str, float] | None = None, info: dict | None = None
    ) -> LinearModel:
        """A LinearModel of a continuous-time python-control system (same as from_statespace)."""
        return cls.from_statespace(sys, point=point, info=info)

    def _repr_html_(self) -> str:
        """A compact table for notebooks: states, inputs, outputs and the eigenvalues of A."""
        from .display import linear_html

        return linear_html(self)

    def to_dict(self) -> dict:
        """JSON-ready dict (matrices as nested lists, names and units)."""
        return {
            "states": list(self.states),
            "inputs": list(self.inputs),
            "outputs": list(self.outputs),
            "units": {n: units(n) for n in (*self.states, *self.inputs, *self.outputs)},
            "A": self.A.tolist(),
            "B": self.B.tolist(),
            "C": self.C.tolist(),
            "D": self.D.tolist(),
            "operating_point": dict(self.point),
            "y0": None if self.y0 is None else self.y0.tolist(),
            "info": dict(self.info),
        }


def _indices(names, available, what) -> list[int]:
    missing = [n for n in names if n not in available]
    if missing:
        raise UsageError(
            f"unknown {what}(s) {', '.join(missing)}; available: {', '.join(available)}"
        )
    return [available.index(n) for n in names]


def linearize(
    aircraft,
    x0,
    u0,
    *,
    wind=None,
    outputs: Sequence[str] | None = None,
    step: float = 1e-4,
    scheme: str = "richardson",
) -> LinearModel:
    """Linearise `aircraft` about state x0 (n_x,), controls u0 (n_u,) and wind (6,, default 0).

    outputs: signal names (default `default_outputs(aircraft)`); scheme "richardson"
    (default, O(h⁴)) or "central" (plain central differences, O(h²)).
    Returns the full model: the aircraft's states, its controls then the wind, the outputs.
    """
    outputs = default_outputs(aircraft) if outputs is None else tuple(outputs)
    index = signal_index(aircraft)
    unknown = [n for n in outputs if n not in index]
    if unknown:
        lacking = [n for n in unknown if n in OUTPUT_NAMES]
        extra = f"; {aircraft.name}'s model does not define {', '.join(lacking)}" if lacking else ""
        raise UsageError(
            f"unknown output signal(s): {', '.join(unknown)} (see `fdc signals`){extra}"
        )
    if scheme not in ("richardson", "central"):
        raise UsageError(f"scheme {scheme!r}: expected 'richardson' or 'central'")
    states, controls = aircraft.state_names, aircraft.input_names
    n_x, n_u = len(states), len(controls)
    x0 = np.asarray(x0, dtype=float).reshape(n_x)
    u0 = np.asarray(u0, dtype=float).reshape(n_u)
    w0 = np.zeros(6) if wind is None else np.asarray(wind, dtype=float).reshape(6)
    v0 = np.concatenate([x0, u0, w0])
    k = v0.size
    h = step * np.maximum(1.0, np.abs(v0))
    factors = (1.0, 0.5) if scheme == "richardson" else (1.0,)
    rows = [v0[None, :]]
    for f in factors:
        rows.append(v0 + np.diag(f * h))
        rows.append(v0 - np.diag(f * h))
    V = np.vstack(rows)
    X, U, W = V[:, :n_x], V[:, n_x : n_x + n_u], V[:, n_x + n_u :]
    xdot, Y = aircraft.evaluate(X, U, W)
    Y = Y[:, [OUTPUT_NAMES.index(n) for n in aircraft.output_names]]  # the model's own
    S = np.hstack([X, xdot, Y])  # states, derivatives, outputs
    pick = [index[n] for n in outputs]
    F = np.hstack([xdot, S[:, pick]])  # the derivative then the outputs
    estimates = []
    for j, f in enumerate(factors):
        plus = F[1 + 2 * j * k : 1 + (2 * j + 1) * k]
        minus = F[1 + (2 * j + 1) * k : 1 + (2 * j + 2) * k]
        estimates.append(((plus - minus) / (2.0 * f * h[:, None])).T)
    J = estimates[0] if len(estimates) == 1 else (4.0 * estimates[1] - estimates[0]) / 3.0
    names = (*states, *controls, *WIND_NAMES)
    if not np.all(np.isfinite(J)):
        bad = [n for n, ok in zip(names, np.isfinite(J).all(axis=0)) if not ok]
        raise UsageError(
            "the model has no finite derivatives at this operating point (with respect to "
            f"{', '.join(bad)}): a state or input is outside the range the model covers"
        )
    A, B = J[:n_x, :n_x], J[:n_x, n_x:]
    C, D = J[n_x:, :n_x], J[n_x:, n_x:]
    # outputs that are states are exact identities: remove differencing round-off
    for row, name in enumerate(outputs):
        if name in states:
            C[row] = 0.0
            C[row, states.index(name)] = 1.0
            D[row] = 0.0
    point = {n: float(v) for n, v in zip(names, v0)}
    residual = float(np.linalg.norm(xdot[0, [*range(6), *range(12, n_x)]]))
    return LinearModel(
        A.copy(),
        B.copy(),
        C.copy(),
        D.copy(),
        states,
        (*controls, *WIND_NAMES),
        outputs,
        point,
        F[0, n_x:].copy(),
        {"scheme": scheme, "step": step, "residual_norm": residual},
    )


__all__ = [
    "DEFAULT_OUTPUTS",
    "SUBSETS",
    "LinearModel",
    "default_outputs",
    "linearize",
    "signal_index",
    "units",
]
