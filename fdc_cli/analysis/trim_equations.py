"""The trim equations of spec 06 §6.1: constraints and residuals, vectorised over candidates.

The unknowns z = [α, β, δe, δa, δr, thrust input or γ (, ψ̇)] (rad, the engine's unit, rad/s)
fill a state and input vector through the constraint equations (coordinated-turn bank angle,
rate-of-climb pitch attitude, kinematic body rates); the residuals are the six dynamic
derivatives [V̇, α̇, β̇, ṗ, q̇, ṙ] there (and the bank equation when ψ̇ is solved).

The thrust input is the propulsion model's (THRUST_INPUTS): the Beaver's manifold pressure pz
(its engine speed n fixed by the condition), the jet engine's throttle. A propulsion model's
own states (the jet engine's power level) are held at their equilibrium with the inputs
(`Aircraft.steady_engine_states`), so their derivatives are zero by construction.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import UsageError
from .trim_condition import TrimCondition

#: propulsion model -> (the input a trim solves for thrust, its start value; None: nominal)
THRUST_INPUTS = {"piston-dpt": ("pz", 25.0), "jet-power-lag": ("throttle", None)}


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


class TrimEquations:
    """The trim equations F(z) = 0 for one resolved condition (speed and rpm set).

    `speed` is the true airspeed [m/s]; the unknowns z are [α, β, δe, δa, δr, thrust input
    (pz, throttle) or γ] and, for a coordinated turn at a given bank, ψ̇ [rad/s].
    """

    def __init__(self, aircraft, condition: TrimCondition, speed: float):
        self.ac = aircraft
        self.c = condition
        self.V = speed
        self.H = condition.altitude
        self.g = aircraft.gravity(self.H)
        self.thrust_input, guess = THRUST_INPUTS[aircraft.propulsion.type]
        self.thrust_guess = aircraft.nominal.input(self.thrust_input) if guess is None else guess
        names = aircraft.input_names
        self._columns = [names.index(n) for n in ("deltae", "deltaa", "deltar", "deltaf")]
        self._thrust = names.index(self.thrust_input)
        self._rpm = names.index("n") if "n" in names else None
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
        """States (N, n_x) and inputs (N, n_u) of the aircraft for candidate unknowns Z
        (N, size)."""
        c = self.c
        n = Z.shape[0]
        alpha, beta = Z[:, 0], Z[:, 1]
        gamma = Z[:, 5] if self.solve_gamma else np.full(n, self.gamma)
        thrust = np.full(n, c.pz) if self.solve_gamma else Z[:, 5]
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
        X = np.zeros((n, len(self.ac.states)))
        X[:, 0] = self.V
        X[:, 1], X[:, 2] = alpha, beta
        X[:, 3] = phidot * ca - psidot * sth
        X[:, 4] = thetadot * cphi + psidot * sphi * cth
        X[:, 5] = -thetadot * sphi + psidot * cphi * cth + phidot * sa
        X[:, 6], X[:, 7], X[:, 8] = c.heading, theta, phi
        X[:, 11] = self.H
        U = np.empty((n, len(self.ac.inputs)))
        for k, column in enumerate(self._columns[:3]):
            U[:, column] = Z[:, 2 + k]
        U[:, self._columns[3]] = c.flaps
        if self._rpm is not None:
            U[:, self._rpm] = c.rpm
        U[:, self._thrust] = thrust
        X[:, 12:] = self.ac.steady_engine_states(U)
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
        Z[:, 5] = 0.0 if self.solve_gamma else self.thrust_guess
        if self.solve_psidot:
            Z[:, 6] = self.g * math.tan(self.c.bank) / self.V
        F = self.residuals(Z)
        z = Z[int(np.argmin(np.abs(F[:, 1])))]
        return z
