"""The state equations of an aircraft with a thrust engine of its own states (jet_engine.py):
the rigid body of equations_of_motion.py and the engine's power level.

    x = [V, alpha, beta, p, q, r, psi, theta, phi, xe, ye, H, pow]   (SI, rad; pow percent)
    u = [deltae, deltaa, deltar, deltaf, throttle]                   (rad; throttle 0..1)
    w = [uw, vw, ww, uwdot, vwdot, wwdot]                            (body axes, m/s, m/s^2)

Against the Beaver's equations: the thrust [N] acts along body x through the centre of
gravity (no propulsive coefficients); the engine's angular momentum adds its gyroscopic
moment; the aerodynamic moments are taken about the centre of gravity at xcg (a fraction of
the chord, aft of the leading edge) from the coefficients' reference point at xcg_ref:
Cm += CZ (xcg_ref - xcg), Cn -= CY (xcg_ref - xcg) cbar/b, as Stevens & Lewis write it; the
atmosphere is the aircraft's choice (ATMOSPHERES). The coefficient terms and their tables are
the same model as the Beaver's; the engine's three thrust tables are the last of the packed
tables.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel
from .atmosphere import atmosphere, stevens_lewis_atmosphere
from .constants import AIRDATA_GAMMA_R
from .equations_of_motion import (
    P_AREA,
    P_CBAR,
    P_GM2,
    P_MASS,
    P_SPAN,
    rigid_body,
    term_coefficients,
)
from .jet_engine import J_MOMENTUM, N_JET, THRUST_TABLES, commanded_power, power_rate, thrust
from .tables import table_count

#: the atmosphere models an aircraft may choose, by code
ATMOSPHERES = ("fdc-troposphere", "stevens-lewis")
P_JET = P_GM2 + 27  # the engine parameters (jet_engine.JET_PARAMETERS)
P_ATMOSPHERE = P_JET + N_JET  # the atmosphere's code in ATMOSPHERES
P_XCG = P_ATMOSPHERE + 1  # centre of gravity, fraction of cbar aft of the leading edge
P_XCG_REF = P_XCG + 1  # the moment reference point of the coefficients, likewise
P_TERMS = P_XCG_REF + 1  # term values follow
N_STATES, N_INPUTS = 13, 5
N_THRUST_TABLES = len(THRUST_TABLES)


@kernel
def evaluate(x, u, w, prm, terms, xdot):
    """Fill xdot (13,) with the state derivative (rigid body, then the power level)."""
    V, alpha, beta, p, q, r = x[0], x[1], x[2], x[3], x[4], x[5]
    psi, theta, phi, H, power = x[6], x[7], x[8], x[11], x[12]
    cbar, b, S, m = prm[P_CBAR], prm[P_SPAN], prm[P_AREA], prm[P_MASS]
    e = prm[P_JET:P_ATMOSPHERE]

    if prm[P_ATMOSPHERE] == 1.0:
        g, T, _, rho, _, a = stevens_lewis_atmosphere(H)
    else:
        g, T, _, rho, _ = atmosphere(H)
        a = np.sqrt(AIRDATA_GAMMA_R * T)
    qdyn = 0.5 * rho * V * V
    tables_at = P_TERMS + terms.shape[0]
    first_thrust = table_count(prm, tables_at) - N_THRUST_TABLES
    thrust_force = thrust(power, H, V / a, prm, tables_at, first_thrust)
    xdot[12] = power_rate(power, commanded_power(u[4], e))

    pb2V, qc_V, rb2V = p * b / (2.0 * V), q * cbar / V, r * b / (2.0 * V)
    C, CYbetadot = term_coefficients(
        alpha, beta, pb2V, qc_V, rb2V, u, 0.0, prm, P_TERMS, terms, first_thrust
    )
    qS = qdyn * S
    Xa, Ya, Za = qS * C[0], qS * C[1], qS * C[2]
    arm = (prm[P_XCG_REF] - prm[P_XCG]) * cbar  # [m]
    he = e[J_MOMENTUM]
    L = qS * b * C[3]
    Mm = qS * cbar * C[4] + Za * arm - r * he
    N = qS * b * C[5] - Ya * arm + q * he

    rigid_body(
        prm, V, alpha, beta, p, q, r, psi, theta, phi, w, m, g, rho, b, S,
        Xa + thrust_force, Ya, Za, L, Mm, N, CYbetadot, xdot,
    )  # fmt: skip


@kernel
def derivatives_many(X, U, W, prm, terms):
    """State derivatives (N, 13) of an ensemble; X (N, 13), U (N, 5), W (N, 6)."""
    n = X.shape[0]
    Xdot = np.empty((n, N_STATES))
    for i in range(n):
        evaluate(X[i], U[i], W[i], prm, terms, Xdot[i])
    return Xdot
