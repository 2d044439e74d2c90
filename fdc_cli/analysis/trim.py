"""Steady-state trim of the nonlinear aircraft model (spec 06 §6.1, after Stevens & Lewis).

A flight condition (`TrimCondition`) fixes the airspeed, altitude, heading, flaps, engine speed
and either the flight-path angle (then the manifold pressure pz is solved) or pz (then the
flight-path angle γ is solved), plus an optional steady turn, pull-up or roll. The unknowns

    z = [α, β, δe, δa, δr, pz or γ]          (rad, inch Hg)

are solved so that the six dynamic equations V̇ = α̇ = β̇ = ṗ = q̇ = ṙ = 0 hold, with the
attitude and body rates that the condition implies filled in by the constraints of 06 §6.1
(coordinated-turn bank angle, rate-of-climb pitch attitude, kinematic rates). The root solve
(scipy.optimize.root with a finite-difference Jacobian, Newton polish) reaches residuals at the
1e-13 level; FDC's Nelder–Mead minimisation of its weighted cost is available as method "fdc".

Units: SI and radians throughout (rates in rad/s); pz in inch Hg and n in rpm as in the model.
Frames: body axes for p, q, r; Euler angles ψ, θ, φ (3-2-1) of the body relative to the Earth.
Wind is zero during trim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

from ..errors import TrimError, UsageError
from ..model.atmosphere import atmosphere
from ..model.signals import DERIVATIVE_NAMES, INPUT_NAMES, STATE_NAMES

SPEED_TYPES = ("true", "indicated", "calibrated", "equivalent")
ROLL_AXES = ("stability", "body")
METHODS = ("root", "fdc")
TOLERANCE = 1e-10  # on the 2-norm of [V̇, α̇, β̇, ṗ, q̇, ṙ] (mixed units m/s^2, rad/s, rad/s^2)
BETA_MAX = math.radians(30.0)  # sideslip beyond this is outside any sane trim
NEAR_LIMIT = 0.05  # warn when a solved input is within this fraction of its range of a limit

# Air-data constants of spec 03 §3.2 (FDC's AIRDATA), used to convert EAS/CAS to TAS.
_GAMMA_R = 401.8743  # gamma * R [m^2/(s^2 K)]
_RHO0 = 2.0 / 1.63265  # sea-level density implied by FDC's Ve formula [kg/m^3]
_SEVEN_P0_OVER_RHO0 = 579000.0  # [m^2/s^2]
_P0 = 101325.0  # [Pa]

_LABELS = {
    "deltae": ("δe", "elevator", "rad"),
    "deltaa": ("δa", "aileron", "rad"),
    "deltar": ("δr", "rudder", "rad"),
    "deltaf": ("δf", "flap", "rad"),
    "n": ("n", "engine-speed", "rpm"),
    "pz": ("pz", "engine", "inHg"),
}


def true_airspeed(speed: float, speed_type: str, altitude: float) -> float:
    """True airspeed [m/s] from an indicated, calibrated, equivalent or true airspeed [m/s].

    Inverts the air-data model of 03 §3.2 exactly: equivalent Ve = V·√(ρ/ρ0); calibrated Vc
    from the impact pressure qc (compressible, subsonic). Indicated is taken as calibrated
    (the model has no position or instrument error).
    """
    if speed_type not in SPEED_TYPES:
        raise UsageError(f"airspeed type {speed_type!r}: expected one of {', '.join(SPEED_TYPES)}")
    if speed_type == "true":
        return float(speed)
    _, T, ps, rho, _ = atmosphere(float(altitude))
    if speed_type == "equivalent":
        return float(speed) * math.sqrt(_RHO0 / rho)
    qc = _P0 * ((1.0 + speed * speed / _SEVEN_P0_OVER_RHO0) ** 3.5 - 1.0)
    mach = math.sqrt(5.0 * ((qc / ps + 1.0) ** (1.0 / 3.5) - 1.0))
    return mach * math.sqrt(_GAMMA_R * T)


@dataclass(frozen=True)
class TrimCondition:
    """A steady flight condition to trim for (SI, rad, rad/s; pz in inch Hg, rpm in rpm).

    speed: airspeed of type `speed_type` (true, indicated, calibrated or equivalent) [m/s];
    altitude H [m]; heading ψ [rad]; flaps δf [rad]; rpm engine speed n.
    Vertical: at most one of gamma (flight-path angle [rad]), climb_rate (Ḣ [m/s]) or pz
    (manifold pressure, then γ is solved). None of them: level flight, γ = 0, pz solved.
    Turn: turn_rate ψ̇ [rad/s] or radius [m] (positive = right turn) for a coordinated turn;
    bank alone [rad] for a coordinated turn at that bank (ψ̇ solved); bank together with
    turn_rate or radius for an uncoordinated turn. Pull-up: pitch_rate θ̇ [rad/s].
    Roll: roll_rate φ̇ [rad/s] about the `roll_axis` ("stability" or "body").
    """

    speed: float = 45.0
    altitude: float = 0.0
    speed_type: str = "true"
    heading: float = 0.0
    flaps: float = 0.0
    rpm: float = 1800.0
    gamma: float | None = None
    climb_rate: float | None = None
    pz: float | None = None
    turn_rate: float | None = None
    radius: float | None = None
    bank: float | None = None
    pitch_rate: float = 0.0
    roll_rate: float = 0.0
    roll_axis: str = "stability"

    def __post_init__(self):
        problems = []
        given = [n for n in ("gamma", "climb_rate", "pz") if getattr(self, n) is not None]
        if len(given) > 1:
            problems.append(f"give at most one of gamma, climb rate and pz (got {given})")
        if self.turn_rate is not None and self.radius is not None:
            problems.append("give either a turn rate or a turn radius, not both")
        if self.radius is not None and not self.radius:
            problems.append("the turn radius must not be zero")
        kinds = [self.turning, self.pitch_rate != 0.0, self.roll_rate != 0.0]
        if sum(kinds) > 1:
            problems.append("a trim is a turn, a pull-up or a roll; combine none of them")
        if self.speed_type not in SPEED_TYPES:
            problems.append(f"airspeed type must be one of {', '.join(SPEED_TYPES)}")
        if self.roll_axis not in ROLL_AXES:
            problems.append(f"roll axis must be one of {', '.join(ROLL_AXES)}")
        if not self.speed > 0.0:
            problems.append(f"the airspeed must be positive (got {self.speed})")
        if self.bank is not None and abs(self.bank) >= math.radians(85.0):
            problems.append("the bank angle must be within ±85°")
        if problems:
            raise UsageError("; ".join(problems))

    @property
    def turning(self) -> bool:
        return bool(self.turn_rate) or self.radius is not None or bool(self.bank)

    @property
    def kind(self) -> str:
        """'wings-level', 'coordinated turn', 'uncoordinated turn', 'pull-up' or 'roll'."""
        if self.pitch_rate:
            return "pull-up"
        if self.roll_rate:
            return "roll"
        if self.bank and (self.turn_rate or self.radius is not None):
            return "uncoordinated turn"
        if self.turning:
            return "coordinated turn"
        return "wings-level"

    def true_airspeed(self) -> float:
        return true_airspeed(self.speed, self.speed_type, self.altitude)

    def describe(self) -> str:
        """Plain words, e.g. 'level flight at 60 m/s, 3000 m'."""
        speed = f"{self.speed:g} m/s" + (
            "" if self.speed_type == "true" else f" {self.speed_type} airspeed"
        )
        where = f"at {speed}, {self.altitude:g} m"
        if self.pz is not None:
            vertical = f"flight with pz = {self.pz:g} inch Hg"
        elif self.climb_rate:
            way = "climbing" if self.climb_rate > 0 else "descending"
            vertical = f"flight {way} at {abs(self.climb_rate):g} m/s"
        elif self.gamma:
            way = "climbing" if self.gamma > 0 else "descending"
            vertical = f"{way} flight (γ = {math.degrees(self.gamma):.3g}°)"
        else:
            vertical = "level flight"
        extra = {
            "wings-level": "",
            "pull-up": f" in a {math.degrees(self.pitch_rate):.3g}°/s pull-up",
            "roll": f" rolling at {math.degrees(self.roll_rate):.3g}°/s",
        }.get(self.kind, f" in a {self.kind}")
        return f"{vertical}{extra} {where}"

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass
class TrimResult:
    """A trimmed flight condition: state x (12), inputs u (6), derivative xdot (12).

    residual: [V̇, α̇, β̇, ṗ, q̇, ṙ] at the solution (m/s^2, rad/s, rad/s^2); the remaining
    derivatives (ψ̇, θ̇, φ̇, ẋe, ẏe, Ḣ) are the intended steady motion.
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

    @property
    def residual(self) -> np.ndarray:
        return self.xdot[:6].copy()

    @property
    def residual_norm(self) -> float:
        return float(np.linalg.norm(self.xdot[:6]))

    @property
    def state(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(STATE_NAMES, self.x)}

    @property
    def inputs(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(INPUT_NAMES, self.u)}

    @property
    def gamma(self) -> float:
        """Flight-path angle [rad] (Ḣ = V sin γ)."""
        return math.asin(max(-1.0, min(1.0, self.xdot[11] / self.x[0])))

    def to_dict(self) -> dict:
        """JSON-ready: state, inputs, residual (by derivative name), converged, warnings, ..."""
        return {
            "state": self.state,
            "inputs": self.inputs,
            "residual": {n: float(v) for n, v in zip(DERIVATIVE_NAMES[:6], self.xdot[:6])},
            "residual_norm": self.residual_norm,
            "converged": bool(self.converged),
            "warnings": list(self.warnings),
            "condition": self.condition.to_dict(),
            "derivatives": {n: float(v) for n, v in zip(DERIVATIVE_NAMES, self.xdot)},
            "gamma": self.gamma,
            "method": self.method,
        }


# --- the constraint equations (06 §6.1), vectorised over candidates -------------------------


def coordinated_bank(G, alpha, beta, gamma):
    """Bank angle φ [rad] of a coordinated turn, G = ψ̇·V/g(H) (06 §6.1 constraint 1)."""
    ta = np.tan(alpha)
    a = 1.0 - G * ta * np.sin(beta)
    b = np.sin(gamma) / np.cos(beta)
    c = 1.0 + G**2 * np.cos(beta) ** 2
    num = (
        G
        * np.cos(beta)
        * ((a - b**2) + b * ta * np.sqrt(c * (1.0 - b**2) + G**2 * np.sin(beta) ** 2))
    )
    den = np.cos(alpha) * (a**2 - b**2 * (1.0 + c * ta**2))
    return np.arctan(num / den)


def climb_pitch(alpha, beta, phi, gamma):
    """Pitch attitude θ [rad] that gives flight-path angle γ (06 §6.1 constraint 2)."""
    a = np.cos(alpha) * np.cos(beta)
    b = np.sin(phi) * np.sin(beta) + np.cos(phi) * np.sin(alpha) * np.cos(beta)
    sg = np.sin(gamma)
    # arctan2 keeps θ on the right branch when sin γ exceeds cos α cos β (steep paths)
    return np.arctan2(a * b + sg * np.sqrt(a**2 - sg**2 + b**2), a**2 - sg**2)


class _Problem:
    """The trim equations F(z) = 0 for one resolved condition (internal)."""

    def __init__(self, aircraft, condition: TrimCondition, speed: float):
        self.ac = aircraft
        self.c = condition
        self.V = speed
        self.H = condition.altitude
        self.g = float(atmosphere(self.H)[0])
        psidot = condition.turn_rate or 0.0
        if condition.radius is not None:
            psidot = speed / condition.radius
        self.psidot = psidot
        self.solve_psidot = bool(condition.bank) and not psidot  # bank given, ψ̇ solved
        self.solve_gamma = condition.pz is not None
        gamma = condition.gamma or 0.0
        if condition.climb_rate is not None:
            if abs(condition.climb_rate) >= speed:
                raise UsageError(
                    f"a climb rate of {condition.climb_rate:g} m/s is impossible at {speed:.4g} m/s"
                )
            gamma = math.asin(condition.climb_rate / speed)
        self.gamma = gamma
        self.size = 7 if self.solve_psidot else 6
        self.evaluations = 0

    def assemble(self, Z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """States (N, 12) and inputs (N, 6) for candidate unknowns Z (N, size)."""
        c = self.c
        n = Z.shape[0]
        alpha, beta = Z[:, 0], Z[:, 1]
        gamma = Z[:, 5] if self.solve_gamma else np.full(n, self.gamma)
        pz = np.full(n, c.pz) if self.solve_gamma else Z[:, 5]
        psidot = Z[:, 6] if self.solve_psidot else np.full(n, self.psidot)
        if c.bank:
            phi = np.full(n, c.bank)
        elif self.psidot:
            phi = coordinated_bank(psidot * self.V / self.g, alpha, beta, gamma)
        else:
            phi = np.zeros(n)
        theta = climb_pitch(alpha, beta, phi, gamma)
        thetadot, phidot = c.pitch_rate, c.roll_rate
        if c.roll_axis == "body":
            ca, sa = 1.0, 0.0
        else:
            ca, sa = np.cos(alpha), np.sin(alpha)
        sphi, cphi, sth, cth = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
        X = np.zeros((n, 12))
        X[:, 0] = self.V
        X[:, 1], X[:, 2] = alpha, beta
        X[:, 3] = phidot * ca - psidot * sth
        X[:, 4] = thetadot * cphi + psidot * sphi * cth
        X[:, 5] = -thetadot * sphi + psidot * cphi * cth + phidot * sa
        X[:, 6], X[:, 7], X[:, 8] = c.heading, theta, phi
        X[:, 11] = self.H
        U = np.empty((n, 6))
        U[:, 0:3] = Z[:, 2:5]
        U[:, 3], U[:, 4], U[:, 5] = c.flaps, c.rpm, pz
        return X, U

    def residuals(self, Z: np.ndarray) -> np.ndarray:
        """F (N, size): [V̇, α̇, β̇, ṗ, q̇, ṙ] (and the bank equation when ψ̇ is solved)."""
        X, U = self.assemble(Z)
        F = self.ac.derivatives(X, U)[:, :6]
        if self.solve_psidot:
            phi = coordinated_bank(Z[:, 6] * self.V / self.g, Z[:, 0], Z[:, 1], self._gammas(Z))
            F = np.column_stack([F, phi - self.c.bank])
        self.evaluations += Z.shape[0]
        return F

    def _gammas(self, Z):
        return Z[:, 5] if self.solve_gamma else np.full(Z.shape[0], self.gamma)

    def fun(self, z: np.ndarray) -> np.ndarray:
        return self.residuals(z[None, :])[0]

    def fun_and_jac(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """F(z) and its Jacobian by central differences, in one ensemble evaluation."""
        k = self.size
        h = 1e-6 * np.maximum(1.0, np.abs(z))
        Z = np.tile(z, (2 * k + 1, 1))
        Z[1 : k + 1] += np.diag(h)
        Z[k + 1 :] -= np.diag(h)
        F = self.residuals(Z)
        J = (F[1 : k + 1] - F[k + 1 :]).T / (2.0 * h)
        return F[0], J

    def guess(self) -> np.ndarray:
        """Initial unknowns: α from a scan for α̇ = 0, everything else neutral."""
        alphas = np.linspace(-0.1, 0.5, 61)
        Z = np.zeros((alphas.size, self.size))
        Z[:, 0] = alphas
        Z[:, 5] = 0.0 if self.solve_gamma else 25.0
        if self.solve_psidot:
            Z[:, 6] = self.g * math.tan(self.c.bank) / self.V
        F = self.residuals(Z)
        z = Z[int(np.argmin(np.abs(F[:, 1])))]
        return z


def _solve_root(problem: _Problem, z0: np.ndarray) -> np.ndarray:
    """Root solve (MINPACK hybrd with our Jacobian), then Newton polish to round-off."""
    from scipy.optimize import root

    sol = root(problem.fun_and_jac, z0, jac=True, method="hybr", options={"xtol": 1e-13})
    z = sol.x
    return _newton(problem, z, iterations=4)


def _newton(problem: _Problem, z: np.ndarray, iterations: int) -> np.ndarray:
    """A few damped Newton steps; keeps the best point."""
    best_z, best = z, np.linalg.norm(problem.fun(z))
    for _ in range(iterations):
        if not np.all(np.isfinite(z)) or best <= 1e-14:
            break
        f, J = problem.fun_and_jac(z)
        try:
            dz = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            break
        step = 1.0
        for _ in range(20):
            trial = z + step * dz
            norm = np.linalg.norm(problem.fun(trial))
            if np.isfinite(norm) and norm < np.linalg.norm(f):
                break
            step *= 0.5
        else:
            break
        z = trial
        if norm < best:
            best_z, best = z, norm
    return best_z


def _solve_fdc(problem: _Problem, z0: np.ndarray) -> np.ndarray:
    """FDC's ACTRIM: Nelder–Mead on J = V̇² + 2(α̇² + β̇²) + 5(ṗ² + q̇² + ṙ²)."""
    from scipy.optimize import minimize

    weights = np.array([1.0, 2.0, 2.0, 5.0, 5.0, 5.0] + [1.0] * (problem.size - 6))

    def cost(z):
        f = problem.fun(z)
        return float(np.dot(weights, f * f)) if np.all(np.isfinite(f)) else 1e30

    sol = minimize(
        cost,
        z0,
        method="Nelder-Mead",
        options={"xatol": 1e-10, "fatol": 1e-10, "maxiter": 20000, "maxfev": 20000},
    )
    return sol.x


def _continuation(problem_for, condition: TrimCondition, solve, stages: int = 8):
    """Walk from 45 m/s straight flight to the requested condition (warm starts)."""
    nominal = replace(
        condition,
        speed=45.0,
        speed_type="true",
        turn_rate=None,
        radius=None,
        bank=None,
        pitch_rate=0.0,
        roll_rate=0.0,
    )
    nominal_problem = problem_for(nominal)
    z = solve(nominal_problem, nominal_problem.guess())
    target = problem_for(condition)
    V_target = target.V
    for s in np.linspace(0.0, 1.0, stages + 1)[1:]:
        stage = replace(
            condition,
            speed=45.0 + s * (V_target - 45.0),
            speed_type="true",
            turn_rate=None if condition.turn_rate is None else s * condition.turn_rate,
            radius=None if condition.radius is None else condition.radius / s,
            bank=None if condition.bank is None else s * condition.bank,
            pitch_rate=s * condition.pitch_rate,
            roll_rate=s * condition.roll_rate,
        )
        problem = problem_for(stage)
        if problem.size > z.size:
            z = np.append(z, problem.g * math.tan(stage.bank) / problem.V)
        z = solve(problem, z)
    return z


def trim(
    aircraft,
    condition: TrimCondition | None = None,
    *,
    method: str = "root",
    guess: np.ndarray | None = None,
    tolerance: float = TOLERANCE,
) -> TrimResult:
    """Trim `aircraft` at `condition` (default: level, wings-level flight at 45 m/s, H = 0).

    Raises TrimError with a plain-words reason when no steady condition exists within the
    model's validity and the aircraft's limits, and UsageError for an impossible request.
    """
    condition = condition or TrimCondition()
    if method not in METHODS:
        raise UsageError(f"trim method {method!r}: expected one of {', '.join(METHODS)}")
    _check_given(aircraft, condition)
    speed = condition.true_airspeed()
    problem = _Problem(aircraft, condition, speed)
    solve = _solve_fdc if method == "fdc" else _solve_root
    z0 = problem.guess() if guess is None or len(guess) != problem.size else np.asarray(guess)
    z = solve(problem, z0)
    evaluations = problem.evaluations
    if method == "root" and not _good(problem, z, tolerance, aircraft):
        try:
            z_cont = _continuation(
                lambda c: _Problem(aircraft, c, c.true_airspeed()), condition, solve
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
    env = aircraft.envelope
    if not 0.0 <= c.altitude <= env.altitude_max:
        raise UsageError(
            f"altitude {c.altitude:g} m is outside the atmosphere model "
            f"(0 to {env.altitude_max:g} m)"
        )
    limits = env.input_limits
    for name, value in (("deltaf", c.flaps), ("n", c.rpm), ("pz", c.pz)):
        if value is None or name not in limits:
            continue
        lo, hi = limits[name]
        if not lo <= value <= hi:
            raise UsageError(
                f"the requested {_describe_value(name, value)} is outside its "
                f"limits {_fmt(name, lo)} to {_fmt(name, hi)}"
            )


def _fmt(name: str, value: float) -> str:
    unit = _LABELS[name][2]
    if unit == "rad":
        return f"{math.degrees(value):.1f}°"
    return f"{value:.1f} inch Hg" if unit == "inHg" else f"{value:.0f} rpm"


def _describe_value(name: str, value: float) -> str:
    symbol, what, _ = _LABELS[name]
    return f"{what} {symbol} = {_fmt(name, value)}"


def _finish(aircraft, problem: _Problem, z, method, tolerance, evaluations) -> TrimResult:
    c = problem.c
    what = c.describe()
    X, U = problem.assemble(np.asarray(z, dtype=float)[None, :])
    x, u = X[0], U[0]
    xdot = aircraft.derivatives(x, u)
    norm = float(np.linalg.norm(xdot[:6]))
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
        raise TrimError(
            f"no steady {what} found: the solver stopped with residual {norm:.2g} "
            f"(the aircraft cannot hold this condition){hint}"
        )
    if problem.solve_gamma and abs(xdot[11] / V) > 0.95:
        raise TrimError(f"{what} has no sensible flight-path angle")
    for k, name in enumerate(INPUT_NAMES):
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
        if k not in (3, 4) and (value - lo < margin or hi - value < margin):
            near = lo if value - lo < margin else hi
            warnings.append(
                f"{_describe_value(name, value)} is close to its limit {_fmt(name, near)}"
            )
    if not low <= V <= high:
        warnings.append(
            f"airspeed {V:.4g} m/s is outside the model's valid range "
            f"{low:g}–{high:g} m/s (true airspeed); results are extrapolated"
        )
    power = aircraft.outputs(x, u)["P"]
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
    )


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
    "SPEED_TYPES",
    "TrimCondition",
    "TrimResult",
    "climb_pitch",
    "coordinated_bank",
    "sweep",
    "trim",
    "true_airspeed",
]
