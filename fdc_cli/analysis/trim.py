"""Steady-state trim of the nonlinear aircraft model (spec 06 §6.1, after Stevens & Lewis).

A flight condition (`TrimCondition`) fixes the airspeed, altitude, heading, flaps, engine speed
and either the flight-path angle (then the manifold pressure pz is solved) or pz (then the
flight-path angle γ is solved), plus an optional steady turn, pull-up or roll. The unknowns

    z = [α, β, δe, δa, δr, pz or γ]          (rad, inch Hg)

(for an aircraft with a jet engine, the throttle in place of pz, and the engine's power level
at its equilibrium with the throttle; trim_equations.py)

are solved so that the six dynamic equations V̇ = α̇ = β̇ = ṗ = q̇ = ṙ = 0 hold, with the
attitude and body rates that the condition implies filled in by the constraints of 06 §6.1
(coordinated-turn bank angle, rate-of-climb pitch attitude, kinematic rates). The root solve
(scipy.optimize.root with a finite-difference Jacobian, Newton polish) reaches residuals at the
1e-13 level; FDC's Nelder–Mead minimisation of its weighted cost is available as method "fdc".

Units: SI and radians throughout (rates in rad/s); pz in inch Hg and n in rpm as in the model.
Frames: body axes for p, q, r; Euler angles ψ, θ, φ (3-2-1) of the body relative to the Earth.
Wind is zero during trim. The condition is in trim_condition, the equations in trim_equations,
the solvers in trim_solvers; this module runs them and judges the result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

from ..errors import TrimError, UsageError
from ..model.signals import INPUT_NAMES, STATE_NAMES
from .trim_condition import ROLL_AXES, SPEED_TYPES, TrimCondition, true_airspeed
from .trim_equations import TrimEquations, climb_pitch, coordinated_bank
from .trim_solvers import continuation, solve_fdc, solve_root

METHODS = ("root", "fdc")
TOLERANCE = 1e-10  # on the 2-norm of [V̇, α̇, β̇, ṗ, q̇, ṙ] (mixed units m/s^2, rad/s, rad/s^2)
BETA_MAX = math.radians(30.0)  # sideslip beyond this is outside any sane trim
NEAR_LIMIT = 0.05  # warn when a solved input is within this fraction of its range of a limit

_LABELS = {
    "deltae": ("δe", "elevator", "rad"),
    "deltaa": ("δa", "aileron", "rad"),
    "deltar": ("δr", "rudder", "rad"),
    "deltaf": ("δf", "flap", "rad"),
    "n": ("n", "engine-speed", "rpm"),
    "pz": ("pz", "engine", "inHg"),
    "throttle": ("throttle", "throttle", "1"),
}
RIGID_BODY = 12  # the rigid body's states; a propulsion model's own follow


def dynamic_states(n_states: int) -> list[int]:
    """The states a trim holds steady: V, α, β, p, q, r and any of the propulsion model's."""
    return [*range(6), *range(RIGID_BODY, n_states)]


@dataclass
class TrimResult:
    """A trimmed flight condition: state x (n_x), inputs u (n_u), derivative xdot (n_x), in
    the order of the aircraft's `state_names` and `input_names` (the Beaver's 12 and 6).

    residual: [V̇, α̇, β̇, ṗ, q̇, ṙ] at the solution (m/s^2, rad/s, rad/s^2), then the
    derivatives of the propulsion model's own states (the jet engine's pow: %/s); the
    remaining derivatives (ψ̇, θ̇, φ̇, ẋe, ẏe, Ḣ) are the intended steady motion.
    """

    condition: TrimCondition
    x: np.ndarray
    u: np.ndarray
    xdot: np.ndarray
    converged: bool
    warnings: list[str] = field(default_factory=list)
    method: str = "root"
    evaluations: int = 0
    unknowns: np.ndarray | None = None  # the solved z, for warm starts
    state_names: tuple[str, ...] = STATE_NAMES
    input_names: tuple[str, ...] = INPUT_NAMES
    aircraft: object = field(default=None, repr=False)  # the model trimmed (linearize's default)

    @property
    def residual(self) -> np.ndarray:
        return self.xdot[dynamic_states(len(self.xdot))]

    @property
    def residual_names(self) -> tuple[str, ...]:
        """The derivatives of `residual` by name (Vdot … rdot, then e.g. powdot)."""
        return tuple(self.derivative_names[k] for k in dynamic_states(len(self.xdot)))

    @property
    def derivative_names(self) -> tuple[str, ...]:
        return tuple(f"{n}dot" for n in self.state_names)

    @property
    def residual_norm(self) -> float:
        return float(np.linalg.norm(self.residual))

    @property
    def state(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(self.state_names, self.x)}

    @property
    def inputs(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(self.input_names, self.u)}

    @property
    def gamma(self) -> float:
        """Flight-path angle [rad] (Ḣ = V sin γ)."""
        return math.asin(max(-1.0, min(1.0, self.xdot[11] / self.x[0])))

    def _repr_html_(self) -> str:
        """A compact table for notebooks: status, state and inputs with units."""
        from .display import trim_html

        return trim_html(self)

    def to_dict(self) -> dict:
        """JSON-ready: state, inputs, residual (by derivative name), converged, warnings, ..."""
        return {
            "state": self.state,
            "inputs": self.inputs,
            "residual": {n: float(v) for n, v in zip(self.residual_names, self.residual)},
            "residual_norm": self.residual_norm,
            "converged": bool(self.converged),
            "warnings": list(self.warnings),
            "condition": self.condition.to_dict(),
            "derivatives": {n: float(v) for n, v in zip(self.derivative_names, self.xdot)},
            "gamma": self.gamma,
            "method": self.method,
        }


def trim(
    aircraft,
    condition: TrimCondition | None = None,
    *,
    method: str = "root",
    guess: np.ndarray | None = None,
    tolerance: float = TOLERANCE,
) -> TrimResult:
    """Trim `aircraft` at `condition` (default: level, wings-level flight at H = 0).

    An unset speed or rpm (None) is the aircraft's nominal value (`aircraft.nominal`).
    Raises TrimError with a plain-words reason when no steady condition exists within the
    model's validity and the aircraft's limits, and UsageError for an impossible request.
    """
    condition = (condition or TrimCondition()).resolved(aircraft.nominal)
    # conditions without a solution (γ near 90°, say) make the equations NaN on the way:
    # the solvers handle that and the result says why, numpy's warnings would only confuse
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        return _trim(aircraft, condition, method, guess, tolerance)


def _trim(aircraft, condition: TrimCondition, method: str, guess, tolerance: float) -> TrimResult:
    if method not in METHODS:
        raise UsageError(f"trim method {method!r}: expected one of {', '.join(METHODS)}")
    _check_given(aircraft, condition)
    speed = condition.true_airspeed()
    problem = TrimEquations(aircraft, condition, speed)
    solve = solve_fdc if method == "fdc" else solve_root
    z0 = problem.guess() if guess is None or len(guess) != problem.size else np.asarray(guess)
    z = solve(problem, z0)
    evaluations = problem.evaluations
    if method == "root" and not _good(problem, z, tolerance, aircraft):
        try:
            z_cont = continuation(
                lambda c: TrimEquations(aircraft, c, c.true_airspeed()),
                condition,
                solve,
                aircraft.nominal.airspeed,
            )
            if np.linalg.norm(problem.fun(z_cont)) < np.linalg.norm(problem.fun(z)) or not (
                np.all(np.isfinite(problem.fun(z)))
            ):
                z = z_cont
        except (FloatingPointError, ValueError, np.linalg.LinAlgError):
            pass
    return _finish(aircraft, problem, z, method, tolerance, evaluations)


def _good(problem, z, tolerance, aircraft) -> bool:
    f = problem.fun(z)
    lo, hi = aircraft.envelope.alpha_guard
    return bool(np.all(np.isfinite(f)) and np.linalg.norm(f) <= tolerance and lo <= z[0] <= hi)


def _check_given(aircraft, c: TrimCondition) -> None:
    problems = condition_problems(aircraft, c)
    if problems:
        raise UsageError("; ".join(message for _, message in problems))


def condition_problems(aircraft, c: TrimCondition) -> list[tuple[str, str]]:
    """(TrimCondition field, message) of every given value outside the aircraft's atmosphere
    model or limits (an impossible request, not a trim failure)."""
    env = aircraft.envelope
    problems = _engine_problems(aircraft, c)
    if not 0.0 <= c.altitude <= env.altitude_max:
        problems.append(("altitude", f"altitude {c.altitude:g} m is outside the atmosphere "
                         f"model (allowed: 0 to {env.altitude_max:g} m)"))  # fmt: skip
    limits = env.input_limits
    for field_name, name, value in (("flaps", "deltaf", c.flaps), ("rpm", "n", c.rpm),
                                    ("pz", "pz", c.pz)):  # fmt: skip
        if value is None or name not in limits or (name == "deltaf" and not _has_flaps(aircraft)):
            continue
        lo, hi = limits[name]
        if not lo <= value <= hi:
            limits_text = f"{_fmt(name, lo)} to {_fmt(name, hi)}"
            message = f"the requested {_describe_value(name, value)} is outside its limits"
            problems.append((field_name, f"{message} {limits_text}"))
    return problems


def _engine_problems(aircraft, c: TrimCondition) -> list[tuple[str, str]]:
    """Given values the aircraft has no input for (engine speed, manifold pressure, flaps),
    and airspeed types its atmosphere model does not convert."""
    names = aircraft.input_names
    engine = f"its {aircraft.propulsion.type} engine takes {', '.join(names[4:])}"
    problems = [
        (field, f"{aircraft.name} has no {what} input ({engine})")
        for field, name, what in (("rpm", "n", "engine-speed"), ("pz", "pz", "manifold-pressure"))
        if getattr(c, field) is not None and name not in names
    ]
    if c.flaps and not _has_flaps(aircraft):
        problems.append(("flaps", f"{aircraft.name} has no flaps (deltaf is held at 0)"))
    if c.speed_type != "true" and aircraft.atmosphere != "fdc-troposphere":
        problems.append(("speed_type", f"{c.speed_type} airspeeds are converted with FDC's "
                         f"atmosphere; {aircraft.name} flies in its {aircraft.atmosphere} "
                         "atmosphere: give a true airspeed"))  # fmt: skip
    return problems


def _has_flaps(aircraft) -> bool:
    """Whether the aircraft's flaps move (limits other than none or 0 to 0)."""
    return tuple(aircraft.envelope.input_limits.get("deltaf", (0.0, 0.0))) != (0.0, 0.0)


def _fmt(name: str, value: float) -> str:
    unit = _LABELS[name][2]
    if unit == "rad":
        return f"{math.degrees(value):.1f}°"
    if unit == "1":
        return f"{value:.4f}"
    return f"{value:.1f} inch Hg" if unit == "inHg" else f"{value:.0f} rpm"


def _describe_value(name: str, value: float) -> str:
    symbol, what, _ = _LABELS[name]
    named = what if symbol == what else f"{what} {symbol}"
    return f"{named} = {_fmt(name, value)}"


def _finish(aircraft, problem: TrimEquations, z, method, tolerance, evaluations) -> TrimResult:
    c = problem.c
    what = c.describe()
    X, U = problem.assemble(np.asarray(z, dtype=float)[None, :])
    x, u = X[0], U[0]
    xdot = aircraft.derivatives(x, u)
    norm = float(np.linalg.norm(xdot[dynamic_states(len(xdot))]))
    env = aircraft.envelope
    V = problem.V
    low, high = env.airspeed_valid
    hint = ""
    if low > V:
        hint = f"; {V:.4g} m/s is below the model's valid range {low:g}–{high:g} m/s"
    elif high < V:
        hint = f"; {V:.4g} m/s is above the model's valid range {low:g}–{high:g} m/s"
    finite = bool(np.all(np.isfinite(xdot)))
    lo_a, hi_a = env.alpha_guard
    if finite and norm < 1e-3:
        for k, symbol, lo, hi in ((1, "α", lo_a, hi_a), (2, "β", -BETA_MAX, BETA_MAX)):
            if not lo <= x[k] <= hi:
                raise TrimError(
                    f"{what} needs {symbol} = {math.degrees(x[k]):.1f}°, outside the model's "
                    f"range {math.degrees(lo):.0f}° to {math.degrees(hi):.0f}° (the aircraft "
                    f"cannot hold this condition){hint}"
                )
    converged = finite and norm <= tolerance and lo_a <= x[1] <= hi_a
    warnings: list[str] = []
    if method == "fdc":
        if norm > tolerance:
            warnings.append(
                f"Nelder–Mead (FDC's method) stopped short of equilibrium: residual {norm:.2g}"
            )
        converged = finite and norm <= 1e-3 and lo_a <= x[1] <= hi_a
    if not converged:
        stopped = f"with residual {norm:.2g}" if finite else "where the equations are undefined"
        raise TrimError(
            f"no steady {what} found: the solver stopped {stopped} "
            f"(the aircraft cannot hold this condition){hint}"
        )
    if problem.solve_gamma and abs(xdot[11] / V) > 0.95:
        raise TrimError(f"{what} has no sensible flight-path angle")
    for k, name in enumerate(aircraft.input_names):
        if name not in env.input_limits:
            continue
        lo, hi = env.input_limits[name]
        value = u[k]
        limit = lo if value < lo else hi if value > hi else None
        if limit is not None:
            symbol, part, _ = _LABELS[name]
            raise TrimError(
                f"{what} needs {symbol} = {_fmt(name, value)}; the {part} limit is "
                f"{_fmt(name, limit).replace(' inch Hg', '')}{hint}"
            )
        margin = NEAR_LIMIT * (hi - lo)
        if name not in ("deltaf", "n") and (value - lo < margin or hi - value < margin):
            near = lo if value - lo < margin else hi
            warnings.append(
                f"{_describe_value(name, value)} is close to its limit {_fmt(name, near)}"
            )
    if not low <= V <= high:
        warnings.append(
            f"airspeed {V:.4g} m/s is outside the model's valid range "
            f"{low:g}–{high:g} m/s (true airspeed); results are extrapolated"
        )
    power = aircraft.outputs(x, u)["P"] if aircraft.has_outputs else 0.0
    if power < 0:
        warnings.append(
            f"the engine delivers negative power (P = {power:.3g} kW: the propeller is "
            "windmilling at this manifold pressure)"
        )
    return TrimResult(
        condition=c,
        x=x,
        u=u,
        xdot=xdot,
        converged=bool(converged),
        warnings=warnings,
        method=method,
        evaluations=evaluations,
        unknowns=np.asarray(z, dtype=float),
        state_names=aircraft.state_names,
        input_names=aircraft.input_names,
        aircraft=aircraft,
    )


#: a point whose |[Vdot alphadot betadot pdot qdot rdot]| exceeds this is not an equilibrium
EQUILIBRIUM_TOLERANCE = 1e-6


def equilibrium_residual(aircraft, x, u) -> float:
    """|[Vdot alphadot betadot pdot qdot rdot]| (and the derivatives of the propulsion
    model's own states) at (x, u), in still air (SI units)."""
    xdot = aircraft.derivatives(np.asarray(x), np.asarray(u))
    return float(np.linalg.norm(xdot[dynamic_states(len(xdot))]))


def not_equilibrium(residual: float, what: str) -> str | None:
    """The warning for a point that is not an equilibrium (None when it is one)."""
    if residual <= EQUILIBRIUM_TOLERANCE:
        return None
    return f"the point is not an equilibrium (|[Vdot .. rdot]| = {residual:.2g}); {what}"


def sweep(
    aircraft, base: TrimCondition, parameter: str, values, *, method: str = "root"
) -> list[TrimResult | TrimError]:
    """Trim at each value of one condition field (SI), warm-starting from the neighbour.

    Returns one TrimResult or TrimError per value, in order.
    """
    names = {f.name for f in fields(TrimCondition)}
    if parameter not in names:
        raise UsageError(f"cannot sweep {parameter!r}: expected one of {', '.join(sorted(names))}")
    results: list[TrimResult | TrimError] = []
    z = None
    for value in values:
        condition = replace(base, **{parameter: float(value)})
        try:
            result = trim(aircraft, condition, method=method, guess=z)
        except TrimError as exc:
            results.append(exc)
            continue
        z = result.unknowns
        results.append(result)
    return results


__all__ = [
    "ROLL_AXES",
    "SPEED_TYPES",
    "TrimCondition",
    "TrimEquations",
    "TrimResult",
    "climb_pitch",
    "coordinated_bank",
    "sweep",
    "trim",
    "true_airspeed",
]
