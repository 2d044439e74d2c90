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

from functools import cache

import numpy as np

from . import _jit
from ._jit import inline_kernel, kernel, managed_kernel
from .atmosphere import atmosphere, stevens_lewis_atmosphere
from .constants import AIRDATA_GAMMA_R
from .equations_of_motion import (
    N_OUTPUTS,
    P_AREA,
    P_CBAR,
    P_GM2,
    P_MASS,
    P_SPAN,
    rigid_body,
    term_coefficients,
    work_size,
    write_outputs,
)
from .jet_engine import J_MOMENTUM, N_JET, THRUST_TABLES, commanded_power, power_rate, thrust
from .signals import OUTPUT_NAMES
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
#: the outputs (signals.OUTPUTS) this model defines: all but the piston engine's
JET_OUTPUT_NAMES = tuple(n for n in OUTPUT_NAMES if n not in ("dpt", "P"))


@kernel
def evaluate(x, u, w, prm, terms, code, xdot, engine_at, out, work):
    """Fill xdot with the state derivative: the rigid body's twelve, then the power level's
    at index engine_at (x[engine_at] is `pow`: 12 in the aircraft's own state vector, after
    the loop's other states in the simulation); fill out (N_OUTPUTS, signals.OUTPUTS) unless
    it is empty (JET_OUTPUT_NAMES are defined, the piston engine's dpt and P are NaN)."""
    V, alpha, beta, p, q, r = x[0], x[1], x[2], x[3], x[4], x[5]
    psi, theta, phi, H, power = x[6], x[7], x[8], x[11], x[engine_at]
    cbar, b, S, m = prm[P_CBAR], prm[P_SPAN], prm[P_AREA], prm[P_MASS]
    e = prm[P_JET:P_ATMOSPHERE]

    if prm[P_ATMOSPHERE] == 1.0:
        g, T, ps, rho, mu, a = stevens_lewis_atmosphere(H)
    else:
        g, T, ps, rho, mu = atmosphere(H)
        a = np.sqrt(AIRDATA_GAMMA_R * T)
    qdyn = 0.5 * rho * V * V
    tables_at = P_TERMS + terms.shape[0]
    first_thrust = table_count(prm, tables_at) - N_THRUST_TABLES
    thrust_force = thrust(power, H, V / a, prm, tables_at, first_thrust)
    xdot[engine_at] = power_rate(power, commanded_power(u[4], e))

    pb2V, qc_V, rb2V = p * b / (2.0 * V), q * cbar / V, r * b / (2.0 * V)
    C, CYbetadot = term_coefficients(alpha, beta, pb2V, qc_V, rb2V, u, 0.0, prm, P_TERMS, terms,
                                     first_thrust, work, code)  # fmt: skip
    qS = qdyn * S
    Xa, Ya, Za = qS * C[0], qS * C[1], qS * C[2]
    arm = (prm[P_XCG_REF] - prm[P_XCG]) * cbar  # [m]
    he = e[J_MOMENTUM]
    La = qS * b * C[3]
    Ma = qS * cbar * C[4] + Za * arm  # about the centre of gravity
    Na = qS * b * C[5] - Ya * arm
    Mp, Np = -r * he, q * he  # the engine's gyroscopic moment

    (sa, ca, sb, cb, cth, sph, Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz,
     Vdot, alphadot, betadot, xedot, yedot, Hdot) = rigid_body(
        prm, V, alpha, beta, p, q, r, psi, theta, phi, w, m, g, rho, b, S,
        Xa + thrust_force, Ya, Za, La, Ma + Mp, Na + Np, CYbetadot, xdot,
    )  # fmt: skip

    if out.shape[0] == 0:
        return
    # the outputs' moment coefficients about the centre of gravity; the thrust and the
    # gyroscopic moment as the propulsive force and moments
    C[4], C[5] = Ma / (qS * cbar), Na / (qS * b)
    C[6], C[7], C[8], C[9] = thrust_force / qS, 0.0, 0.0, 0.0
    C[10], C[11] = Mp / (qS * cbar), Np / (qS * b)
    write_outputs(
        out, V, m, cbar, (sa, ca, sb, cb, cth, sph), (Vdot, alphadot, betadot, xedot, yedot, Hdot),
        (pb2V, qc_V, rb2V, np.nan, np.nan), C, (Xa, Ya, Za, La, Ma, Na),
        (thrust_force, 0.0, 0.0, 0.0, Mp, Np), (Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz),
        (rho, ps, T, mu, g),
    )  # fmt: skip


# --- the equations as a function of their own, called at its address ------------------------


def _equations_signature():
    """(x, n_x, u, n_u, w, prm, n_prm, terms, n_terms, columns, code, xdot, engine_at, out,
    n_out, work, n_work): pointers to the first elements of evaluate's arrays, their sizes."""
    from numba.core import types

    f8, i8 = types.CPointer(types.float64), types.int64
    return types.void(f8, i8, f8, i8, f8, f8, i8, types.CPointer(types.int64), i8, i8, i8, f8, i8,
                      f8, i8, f8, i8)  # fmt: skip


def _equations_code(x, n_x, u, n_u, w, prm, n_prm, terms, n_terms, columns, code, xdot,
                    engine_at, out, n_out, work, n_work):  # fmt: skip
    """evaluate on the arrays at these addresses (compiled_equations)."""
    carray = _jit.carray
    evaluate(carray(x, n_x), carray(u, n_u), carray(w, 6), carray(prm, n_prm),
             carray(terms, (n_terms, columns)), code, carray(xdot, n_x), engine_at,
             carray(out, n_out), carray(work, n_work))  # fmt: skip


@cache
def compiled_equations() -> int:
    """The address of `evaluate` compiled as a C-callable function of its own (numba's
    cfunc, cached on disk; 0 without compiled code). The simulation loop calls it there
    (evaluate_at) and so leaves these equations out of its own compile, about 15 s for
    every kind of run, Beaver runs included; the call costs a few nanoseconds."""
    if not _jit.JIT_ENABLED:
        return 0
    return _jit.compiled_function(_equations_signature())(_equations_code).address


if _jit.JIT_ENABLED:

    @inline_kernel
    def evaluate_at(address, x, u, w, prm, terms, code, xdot, engine_at, out, work):
        """evaluate, through the compiled function at `address` (compiled_equations)."""
        at = _jit.address
        _jit.call_equations_code(address, at(x), x.shape[0], at(u), u.shape[0], at(w), at(prm),
                                 prm.shape[0], at(terms), terms.shape[0], terms.shape[1], code,
                                 at(xdot), engine_at, at(out), out.shape[0], at(work),
                                 work.shape[0])  # fmt: skip

else:

    def evaluate_at(address, x, u, w, prm, terms, code, xdot, engine_at, out, work):
        """evaluate (interpreted: there is no compiled function)."""
        evaluate(x, u, w, prm, terms, code, xdot, engine_at, out, work)


@managed_kernel
def derivatives_one(x, u, w, prm, terms, code):
    """State derivative (13,) of one state (the model: the fields of ModelArrays)."""
    xdot = np.empty(N_STATES)
    evaluate(x, u, w, prm, terms, code, xdot, N_STATES - 1, np.empty(0),
             np.empty(work_size(prm, terms)))  # fmt: skip
    return xdot


@managed_kernel
def derivatives_many(X, U, W, prm, terms, code):
    """State derivatives (N, 13) of an ensemble; X (N, 13), U (N, 5), W (N, 6)."""
    n = X.shape[0]
    Xdot = np.empty((n, N_STATES))
    no_outputs, work = np.empty(0), np.empty(work_size(prm, terms))
    for i in range(n):
        evaluate(X[i], U[i], W[i], prm, terms, code, Xdot[i], N_STATES - 1, no_outputs, work)
    return Xdot


@managed_kernel
def outputs_many(X, U, W, prm, terms, code):
    """State derivatives (N, 13) and the outputs (N, N_OUTPUTS) of an ensemble."""
    n = X.shape[0]
    Xdot = np.empty((n, N_STATES))
    Y = np.empty((n, N_OUTPUTS))
    work = np.empty(work_size(prm, terms))
    for i in range(n):
        evaluate(X[i], U[i], W[i], prm, terms, code, Xdot[i], N_STATES - 1, Y[i], work)
    return Xdot, Y
