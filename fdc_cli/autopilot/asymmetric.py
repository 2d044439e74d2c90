"""Asymmetric (lateral) control laws of the Beaver autopilot (spec 07 §7.5, §7.7; 05 §5.4).

Outer loops, gated by ymodA (HH, NAV, LOC) and summed into Δφ_ref,outer:

    u_HH  = Kψ(V)·wrap(Δψ_ref − Δψ)
    u_NAV = −KΓ,VOR(V)·x_lag + Kψ(V)·(e_ψ − x_wo),   x_lag' = Γ_VOR − x_lag      (1/(s + 1))
            e_ψ = wrap(Δψ_NAV − Δψ), Δψ_NAV = CD − ψ0,  x_wo' = (e_ψ − x_wo)/15  (15s/(15s + 1))
    u_LOC = KΓ,loc(V)·R̂loc·(Γ_loc + 10·Γ̇_loc),   R̂loc = (H − HRW)/sin|γgs| + x_loc
            Γ̇_loc from the differentiating filter s/(s + 1) (07 §7.7)

Sign of the NAV term: fdc's VOR deviation Γ_VOR is positive when the selected course lies to
the right (fly right, the CDI convention of fdc_cli/navigation/vor.py), the opposite sense of
Γ_loc (positive right of the centreline: fly left). FDC's KΓ,VOR < 0 was written for a
deviation in the Γ_loc sense, so the law uses −KΓ,VOR·Γ_VOR: a positive deviation banks
right. Γ_VOR is recomputed here from the indicated radial QDR and the selected course CD (the
`course` reference, by default the VOR's course datum), with the receiver's scale factor,
TO/FROM sense (course mode) and CDI limit.

Roll-attitude-hold core and turn coordinator:

    Δφ_r = sat±30°(outer on ? Δφ_ref,outer : Δφ_ref,RAH)
    u1 = sat±3.75V(Kφ(V)·(Δφ_r − Δφ)),  I' = 0.25·u1 with I clamped to ±1 V
    δa_cmd = [u1 + I + dar·r]·on,  dar = 0.165
    δr_cmd = [Kr·(g0/V)·sinφ + (drr(V) − Kr)·r]·on,  Kr = −4

The go-around's lateral part is RAH with φ_ref = 0 (wings level) or HH at the heading at
engagement (modes.py).
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel
from ..units import DEG
from .layout import (
    D_WINGS_LEVEL,
    D_YA_HH,
    D_YA_LOC,
    D_YA_NAV,
    D_YA_ON,
    D_YA_OUTER,
    F_I_PHI,
    F_LOC_DIFF,
    F_NAV_LAG,
    F_NAV_WO,
    M_PHI,
    M_PSI,
    P_G0,
    P_HRW,
    P_SIN_GS,
    P_VOR_CDI,
    P_VOR_MODE,
    P_VOR_SCALE,
    P_XLOC,
    P_Z0,
    R_COURSE,
    R_PHI,
    R_PSI,
    VOLT,
    W_CMD_A,
    W_CMD_R,
    W_DPHI_R,
    W_GVOR,
    W_U_HH,
    W_U_LOC,
    W_U_NAV,
    Z_DPHI,
    Z_DPSI,
    Z_GLOC,
    Z_H,
    Z_PHI,
    Z_QDR,
    Z_R,
    Z_V,
)
from .limiters import clamped_rate, saturate
from .references import reference
from .schedules import G_DAR, G_DRR, G_KGAMMA_LOC, G_KGAMMA_VOR, G_KI_RAH, G_KPHI, G_KPSI, G_KR
from .sensors import wrap

PHI_R_LIMIT = 30.0 * DEG
U1_LIMIT = 3.75 * VOLT
I_LIMIT = 1.0 * VOLT
NAV_LAG_POLE = 1.0
NAV_WASHOUT_T = 15.0
LOC_DIFF_POLE = 1.0
LOC_LEAD = 10.0
HALF_PI = 0.5 * math.pi


@kernel
def vor_deviation(course, qdr, scale, cdi, mode):
    """Course deviation Γ_VOR [rad] for a selected course (positive: fly right), as the
    receiver of fdc_cli/navigation/vor.py computes it: radial mode (0) Γ = wrap(CD − QDR);
    course mode (1) the same when FROM, wrap(π − (CD − QDR)) when TO; then the scale factor
    and the CDI limit."""
    d = wrap(course - qdr)
    if mode != 0.0 and abs(d) > HALF_PI:
        d = wrap(math.pi - d)
    return saturate(scale * d, cdi)


@kernel
def asymmetric_law(t, prm, disc, z, g, f, fdot, w):
    """Aileron and rudder commands [rad ≙ V] (before delay and limiter), returned as a pair;
    filter derivatives into fdot[F_I_PHI, F_NAV_LAG, F_NAV_WO, F_LOC_DIFF]; signals into w."""
    on = disc[D_YA_ON]
    outer = disc[D_YA_OUTER]
    f_hh, f_nav, f_loc = disc[D_YA_HH], disc[D_YA_NAV], disc[D_YA_LOC]
    Kpsi = g[G_KPSI]
    dpsi = z[Z_DPSI]
    psi0 = prm[P_Z0 + M_PSI]

    u_hh = 0.0
    if f_hh != 0.0:
        u_hh = Kpsi * wrap(reference(t, prm, disc, np.int64(R_PSI)) - psi0 - dpsi)
    course = reference(t, prm, disc, np.int64(R_COURSE))
    gamma_vor = vor_deviation(course, z[Z_QDR], prm[P_VOR_SCALE], prm[P_VOR_CDI], prm[P_VOR_MODE])
    fdot[F_NAV_LAG] = NAV_LAG_POLE * (gamma_vor - f[F_NAV_LAG])
    e_psi = wrap(course - psi0 - dpsi)
    fdot[F_NAV_WO] = (e_psi - f[F_NAV_WO]) / NAV_WASHOUT_T
    u_nav = 0.0
    if f_nav != 0.0:
        u_nav = -g[G_KGAMMA_VOR] * f[F_NAV_LAG] + Kpsi * (e_psi - f[F_NAV_WO])
    gamma_loc = z[Z_GLOC]
    fdot[F_LOC_DIFF] = LOC_DIFF_POLE * (gamma_loc - f[F_LOC_DIFF])
    u_loc = 0.0
    if f_loc != 0.0:
        rate = LOC_DIFF_POLE * (gamma_loc - f[F_LOC_DIFF])
        R_loc = (z[Z_H] - prm[P_HRW]) / prm[P_SIN_GS] + prm[P_XLOC]
        u_loc = g[G_KGAMMA_LOC] * R_loc * (gamma_loc + LOC_LEAD * rate)

    if outer != 0.0:
        dphi_r = u_hh + u_nav + u_loc
    elif disc[D_WINGS_LEVEL] != 0.0:
        dphi_r = -prm[P_Z0 + M_PHI]
    else:
        dphi_r = reference(t, prm, disc, np.int64(R_PHI)) - prm[P_Z0 + M_PHI]
    dphi_r = saturate(dphi_r, PHI_R_LIMIT)
    u1 = saturate(g[G_KPHI] * (dphi_r - z[Z_DPHI]), U1_LIMIT)
    integral = f[F_I_PHI]
    fdot[F_I_PHI] = clamped_rate(integral, g[G_KI_RAH] * u1 * on, I_LIMIT)
    r = z[Z_R]
    cmd_a = (u1 + saturate(integral, I_LIMIT) + g[G_DAR] * r) * on
    Kr = g[G_KR]
    cmd_r = (Kr * prm[P_G0] / z[Z_V] * math.sin(z[Z_PHI]) + (g[G_DRR] - Kr) * r) * on

    w[W_DPHI_R] = dphi_r
    w[W_U_HH] = u_hh
    w[W_U_NAV] = u_nav
    w[W_U_LOC] = u_loc
    w[W_GVOR] = gamma_vor
    w[W_CMD_A] = cmd_a
    w[W_CMD_R] = cmd_r
    return cmd_a, cmd_r
