"""The twelve nonlinear state equations of the Beaver model (spec 02, FDC's BEAVER system).

    x = [V, alpha, beta, p, q, r, psi, theta, phi, xe, ye, H]      (SI, rad)
    u = [deltae, deltaa, deltar, deltaf, n, pz]                    (rad, rpm, inHg)
    w = [uw, vw, ww, uwdot, vwdot, wwdot]                          (body axes, m/s, m/s^2)

Rigid body, constant mass, flat non-rotating Earth. Forces and moments: aerodynamic and
propulsive (through coefficients), gravity with g(H), and the wind correction forces of a
non-steady atmosphere. One scalar function, `evaluate`, holds the physics; the kernels below
apply it to one state or to an ensemble of N states.

Parameter vector layout (built by Aircraft): see the P_* indices.
"""

from __future__ import annotations

import numpy as np

from ._jit import address_at, call_term_code, inline_kernel, kernel, managed_kernel
from .aerodynamics import N_COEFFICIENTS, ONE, TABLE_SLOTS, coefficients
from .airdata import air_data
from .atmosphere import atmosphere
from .constants import G0
from .propulsion import N_ENGINE, engine
from .signals import OUTPUT_NAMES
from .tables import table_count, table_values

P_CBAR, P_SPAN, P_AREA, P_MASS = 0, 1, 2, 3
P_GM2 = 4  # 27 values: the 3x9 inertia-coefficient matrix, row-major
P_ENGINE = P_GM2 + 27
P_TERMS = P_ENGINE + N_ENGINE  # term values follow
N_OUTPUTS = len(OUTPUT_NAMES)


@inline_kernel
def _attitude_rates(p, q, r, sth, cth, sph, cph, xdot):
    """psidot, thetadot, phidot of the 3-2-1 Euler angles into xdot[6:9]."""
    psidot = (q * sph + r * cph) / cth
    xdot[6] = psidot
    xdot[7] = q * cph - r * sph
    xdot[8] = p + psidot * sth


@inline_kernel
def _position_rates(us, vs, ws, sth, cth, sph, cph, sps, cps):
    """(xedot, yedot, Hdot) [m/s] of the ground-referenced body-axis velocity (us, vs, ws)."""
    t1 = us * cth + (vs * sph + ws * cph) * sth
    t2 = vs * cph - ws * sph
    return t1 * cps - t2 * sps, t1 * sps + t2 * cps, us * sth - (vs * sph + ws * cph) * cth


@inline_kernel
def gravity_and_wind_forces(m, g, p, q, r, w, sth, cth, sph, cph):
    """Body-axis gravity (Xgr, Ygr, Zgr) and the wind correction forces of a non-steady
    atmosphere (Xw, Yw, Zw) [N] (spec 02 §2.3); w the body-axis wind and its rates."""
    uw, vw, ww, uwdot, vwdot, wwdot = w[0], w[1], w[2], w[3], w[4], w[5]
    mg = m * g
    Xgr, Ygr, Zgr = -mg * sth, mg * cth * sph, mg * cth * cph
    Xw, Yw, Zw = (
        -m * (uwdot + q * ww - r * vw),
        -m * (vwdot - p * ww + r * uw),
        -m * (wwdot + p * vw - q * uw),
    )
    return Xgr, Ygr, Zgr, Xw, Yw, Zw


@inline_kernel
def translation(V, p, q, r, Fx, Fy, Fz, m, sa, ca, sb, cb, divisor):
    """(Vdot, alphadot, betadot) of the total body-axis force (Fx, Fy, Fz) [N]; the sideslip
    rate divided by `divisor` (the implicit CY_betadot term, spec 02 §2.4)."""
    Vdot = (Fx * ca * cb + Fy * sb + Fz * sa * cb) / m
    alphadot = (-Fx * sa + Fz * ca) / (m * V * cb) + q - sb / cb * (p * ca + r * sa)
    betadot0 = (-Fx * ca * sb + Fy * cb - Fz * sa * sb) / (m * V) + p * sa - r * ca
    # a divisor near zero means a non-physical CY_betadot: NaN stops a simulation there
    betadot = betadot0 / divisor if divisor > 0.2 else np.nan
    return Vdot, alphadot, betadot


@inline_kernel
def rotation(prm, L, Mm, N, p, q, r, xdot):
    """pdot, qdot, rdot into xdot[3:6] from the moments [N m] and the inertia coefficients."""
    rates = (L, Mm, N, p * p, p * q, p * r, q * q, q * r, r * r)
    for i in range(3):
        acc = 0.0
        for j in range(9):
            acc += prm[P_GM2 + 9 * i + j] * rates[j]
        xdot[3 + i] = acc


@inline_kernel
def kinematics(V, p, q, r, w, sa, ca, sb, cb, sth, cth, sph, cph, sps, cps, xdot):
    """Attitude rates into xdot[6:9]; return (xedot, yedot, Hdot) [m/s] of the
    ground-referenced velocity (the airspeed vector plus the wind)."""
    _attitude_rates(p, q, r, sth, cth, sph, cph, xdot)
    us, vs, ws = V * ca * cb + w[0], V * sb + w[1], V * sa * cb + w[2]
    return _position_rates(us, vs, ws, sth, cth, sph, cph, sps, cps)


@kernel
def work_size(prm, table):
    """The length of the scratch vector `evaluate` needs: the term model's variables, the
    values of every table and the coefficients (the caller allocates it once, outside the
    loops; an allocation per evaluation cost about 10 % of a derivative)."""
    return TABLE_SLOTS + table_count(prm, P_TERMS + table.shape[0]) + N_COEFFICIENTS + 1


@inline_kernel
def term_coefficients(alpha, beta, pb2V, qc_V, rb2V, u, dpt, prm, values_at, terms, n_tab,
                      work, code):  # fmt: skip
    """The coefficients C of the term model and CY_betadot; C is a view of `work` (at least
    work_size long). prm: the parameters, with the term values from values_at, then the
    tables (the first n_tab of them are the terms'); terms: the term table; code: the
    address of its compiled sums (term_code.py), or 0: the table is summed."""
    tables_at = values_at + terms.shape[0]
    split = TABLE_SLOTS + n_tab
    variables, C = work[:split], work[split : split + N_COEFFICIENTS + 1]
    variables[0], variables[1] = alpha, beta
    variables[2], variables[3], variables[4] = pb2V, qc_V, rb2V
    variables[5], variables[6], variables[7], variables[8] = u[0], u[1], u[2], u[3]
    variables[9], variables[10], variables[ONE] = dpt, 0.0, 1.0
    table_values(variables, TABLE_SLOTS, prm, tables_at, n_tab)
    if code != 0:
        CYbetadot = call_term_code(code, address_at(work, 0), address_at(prm, 0),
                                   address_at(work, split))  # fmt: skip
    else:
        CYbetadot = coefficients(variables, prm[values_at:], terms, C)
    return C, CYbetadot


@inline_kernel
def rigid_body(prm, V, alpha, beta, p, q, r, psi, theta, phi, w, m, g, rho, b, S,
               X, Y, Z, L, Mm, N, CYbetadot, xdot):  # fmt: skip
    """The rigid body's twelve state derivatives into xdot[:12] from the aerodynamic and
    propulsive force (X, Y, Z) [N] and moment (L, Mm, N) [N m], with gravity and the wind
    correction forces; returns the trigonometric values, those forces, the totals and the
    rates the outputs are made of."""
    sa, ca = np.sin(alpha), np.cos(alpha)
    sb, cb = np.sin(beta), np.cos(beta)
    sth, cth = np.sin(theta), np.cos(theta)
    sph, cph = np.sin(phi), np.cos(phi)
    sps, cps = np.sin(psi), np.cos(psi)

    Xgr, Ygr, Zgr, Xw, Yw, Zw = gravity_and_wind_forces(m, g, p, q, r, w, sth, cth, sph, cph)
    Fx = X + Xgr + Xw
    Fy = Y + Ygr + Yw
    Fz = Z + Zgr + Zw

    # Translational equations; the implicit CY_betadot term on the left-hand side.
    divisor = 1.0 - rho * b * S * CYbetadot * cb / (4.0 * m)
    Vdot, alphadot, betadot = translation(V, p, q, r, Fx, Fy, Fz, m, sa, ca, sb, cb, divisor)
    rotation(prm, L, Mm, N, p, q, r, xdot)
    xedot, yedot, Hdot = kinematics(
        V, p, q, r, w, sa, ca, sb, cb, sth, cth, sph, cph, sps, cps, xdot
    )
    xdot[0], xdot[1], xdot[2] = Vdot, alphadot, betadot
    xdot[9], xdot[10], xdot[11] = xedot, yedot, Hdot
    return (sa, ca, sb, cb, cth, sph, Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz,
            Vdot, alphadot, betadot, xedot, yedot, Hdot)  # fmt: skip


@kernel
def evaluate(x, u, w, prm, table, code, xdot, out, work):
    """Fill xdot (12,) with the state derivative; fill out (N_OUTPUTS,) unless it is empty.

    prm: the parameters (P_*: then the term values, then any gridded tables, packed);
    table: the term table, code the address of its compiled sums or 0 (aircraft.ModelArrays);
    work: scratch, at least work_size(prm, table) long."""
    V, alpha, beta, p, q, r = x[0], x[1], x[2], x[3], x[4], x[5]
    psi, theta, phi, H = x[6], x[7], x[8], x[11]
    cbar, b, S, m = prm[P_CBAR], prm[P_SPAN], prm[P_AREA], prm[P_MASS]

    # Atmosphere, air data, engine.
    g, T, ps, rho, mu = atmosphere(H)
    qdyn = 0.5 * rho * V * V
    P, dpt = engine(u[4], u[5], rho, V, prm[P_ENGINE:P_TERMS])

    # Force and moment coefficients from the generic term model.
    pb2V, qc_V, rb2V = p * b / (2.0 * V), q * cbar / V, r * b / (2.0 * V)
    n_tab = table_count(prm, P_TERMS + table.shape[0])
    C, CYbetadot = term_coefficients(
        alpha, beta, pb2V, qc_V, rb2V, u, dpt, prm, P_TERMS, table, n_tab, work, code
    )

    # Forces [N] and moments [N m], body axes.
    qS = qdyn * S
    Xa, Ya, Za = qS * C[0], qS * C[1], qS * C[2]
    La, Ma, Na = qS * b * C[3], qS * cbar * C[4], qS * b * C[5]
    Xp, Yp, Zp = qS * C[6], qS * C[7], qS * C[8]
    Lp, Mp, Np = qS * b * C[9], qS * cbar * C[10], qS * b * C[11]

    (sa, ca, sb, cb, cth, sph, Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz,
     Vdot, alphadot, betadot, xedot, yedot, Hdot) = rigid_body(
        prm, V, alpha, beta, p, q, r, psi, theta, phi, w, m, g, rho, b, S,
        Xa + Xp, Ya + Yp, Za + Zp, La + Lp, Ma + Mp, Na + Np, CYbetadot, xdot,
    )  # fmt: skip

    if out.shape[0] == 0:
        return
    write_outputs(
        out, V, m, cbar, (sa, ca, sb, cb, cth, sph), (Vdot, alphadot, betadot, xedot, yedot, Hdot),
        (pb2V, qc_V, rb2V, dpt, P), C, (Xa, Ya, Za, La, Ma, Na), (Xp, Yp, Zp, Lp, Mp, Np),
        (Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz), (rho, ps, T, mu, g),
    )  # fmt: skip


@inline_kernel
def write_outputs(out, V, m, cbar, angles, rates, rates_and_engine, C, aerodynamic,
                  propulsive, gravity_wind_totals, atmosphere_values):  # fmt: skip
    """Fill out (N_OUTPUTS, signals.OUTPUTS) from what the state equations computed: the
    sines and cosines (sa, ca, sb, cb, cth, sph), the rates (Vdot, alphadot, betadot, xedot,
    yedot, Hdot), (pb2V, qc_V, rb2V, dpt, P), the coefficients C (12: the aerodynamic, then
    the propulsive ones), the aerodynamic and propulsive forces [N] and moments [N m],
    (Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz) [N] and (rho, ps, T, mu, g). (Grouped in tuples:
    numba inlines no call of more than 30 arguments.)"""
    sa, ca, sb, cb, cth, sph = angles
    Vdot, alphadot, betadot, xedot, yedot, Hdot = rates
    pb2V, qc_V, rb2V, dpt, P = rates_and_engine
    Xa, Ya, Za, La, Ma, Na = aerodynamic
    Xp, Yp, Zp, Lp, Mp, Np = propulsive
    Xgr, Ygr, Zgr, Xw, Yw, Zw, Fx, Fy, Fz = gravity_wind_totals
    rho, ps, T, mu, g = atmosphere_values
    a, M, qdyn, qc, Ve, Vc, Tt, Re, Rc = air_data(V, rho, ps, T, mu, cbar)

    mg0 = m * G0
    ratio = Hdot / V
    ratio = min(max(ratio, -1.0), 1.0)
    Phi_arg = min(max(sph * cth, -1.0), 1.0)
    values = (
        V * ca * cb, V * sb, V * sa * cb,
        Vdot * ca * cb - V * (alphadot * sa * cb + betadot * ca * sb),
        Vdot * sb + V * cb * betadot,
        Vdot * sa * cb + V * (alphadot * ca * cb - betadot * sa * sb),
        pb2V, qc_V, rb2V,
        np.arcsin(ratio), Vdot / G0, np.arctan2(yedot, xedot), np.arcsin(Phi_arg),
        dpt, P,
        (Xa + Xp) / mg0, (Ya + Yp) / mg0, (Za + Zp) / mg0,
        Fx / mg0, Fy / mg0, Fz / mg0,
        C[0], C[1], C[2], C[3], C[4], C[5],
        C[6], C[7], C[8], C[9], C[10], C[11],
        Xa, Ya, Za, La, Ma, Na,
        Xp, Yp, Zp, Lp, Mp, Np,
        Xgr, Ygr, Zgr, Xw, Yw, Zw,
        Hdot, rho, ps, T, mu, g,
        a, M, qdyn, qc, Ve, Vc, Tt, Re, Rc,
    )  # fmt: skip
    for k in range(N_OUTPUTS):
        out[k] = values[k]


@managed_kernel
def derivatives_one(x, u, w, prm, table, code):
    """State derivative (12,) of one state (the model: the fields of ModelArrays)."""
    xdot = np.empty(12)
    evaluate(x, u, w, prm, table, code, xdot, np.empty(0), np.empty(work_size(prm, table)))
    return xdot


@managed_kernel
def derivatives_many(X, U, W, prm, table, code):
    """State derivatives (N, 12) of an ensemble; X (N, 12), U (N, 6), W (N, 6)."""
    n = X.shape[0]
    Xdot = np.empty((n, 12))
    no_outputs, work = np.empty(0), np.empty(work_size(prm, table))
    for i in range(n):
        evaluate(X[i], U[i], W[i], prm, table, code, Xdot[i], no_outputs, work)
    return Xdot


@managed_kernel
def outputs_many(X, U, W, prm, table, code):
    """State derivatives (N, 12) and additional outputs (N, N_OUTPUTS) of an ensemble."""
    n = X.shape[0]
    Xdot = np.empty((n, 12))
    Y = np.empty((n, N_OUTPUTS))
    work = np.empty(work_size(prm, table))
    for i in range(n):
        evaluate(X[i], U[i], W[i], prm, table, code, Xdot[i], Y[i], work)
    return Xdot, Y
