"""Symmetric (longitudinal) control laws of the Beaver autopilot (spec 07 §7.4, §7.7).

Δ is the measured value minus its trim value; V, q, r, φ, H are measured values. Signals
between the laws and the actuators are "volts" carried as radians, 1 V ≙ 1° (07 §7.1).

Outer loops, gated by ymodS (ALH, ALS, GS), summed and divided by Kθ(V):

    u_ALH = KH(V)·(ΔH_ref − ΔH)
    u_ALS = KḢ(V)·x_ALS,  x_ALS' = −0.15·x_ALS + (ΔḢ_ref − ΔḢ)          F(s) = 1/(s + 0.15)
    u_GS  = (π/180)·Kε,gs(V)·R̂gs·(ε_deg + ε̇_deg),  R̂gs = (H − HRW)/sin|γgs| + x_gs
            ε̇_deg from the differentiating filter s/(s + 1) (07 §7.7, 09 row 7); ε in degrees
            as the gain was tuned (07 §7.4 unit caveat, 09 row 8)
    Δθ_ref,outer = (u_ALH + u_ALS + u_GS)/Kθ(V)

Pitch-attitude-hold core:

    Δθ_r = sat[−8°, +18°](outer on ? Δθ_ref,outer : Δθ_ref,PAH)
    θ_fb = Δθ (outer off), Δθ − sat±20°(x_wo) (outer on),  x_wo' = a0(V)·(Δθ − x_wo)
    u1 = sat±2V(Kθ(V)·(Δθ_r − θ_fb)),  I' = 0.5·u1 with I clamped to ±10 V
    q_tc = r·tanφ + Kt,PAH(V)·(1/cosφ − 1)               (outer loops off)
    q_tc = r·tanφ + Kt,ALH(V)·(1/cos(φ + 0.03491) − 1)   (outer loops on; 09 row 9: FDC 1.3.3
                                                          always used the PAH formula)
    δe_cmd = [u1 + I − Kq(V)·(q − q_tc)]·(symmetric AP on)

Mode-specific references: ALH holds H_ref; ALS (07 §7.7) climbs at |Ḣ_ref| toward the
altitude reference, tapers the climb rate to (H_sel − H)/τ near it, and is captured into ALH by
the mode logic (modes.py) once within the capture band; without an altitude reference it holds
Ḣ_ref, FDC's rate hold. F(s) has no integrator, but with the outer loops on, the washout makes
the PAH integrator integrate Δθ_r, so the climb-rate error still goes to zero (the climb power
is the pilot's: there is no autothrottle). GS armed is ALH; GA is PAH at the go-around pitch
attitude. The ALS filter is driven only while ALS is active, the PI integrator only while the
symmetric autopilot is on; the washout and the GS differentiating filter always run.
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel
from ..units import DEG
from .layout import (
    ALS,
    D_SYM,
    D_SYM_PHASE,
    D_YS_ALH,
    D_YS_ALS,
    D_YS_GS,
    D_YS_ON,
    D_YS_OUTER,
    F_ALS,
    F_GS_DIFF,
    F_I_THETA,
    F_WASHOUT,
    GA,
    M_H,
    M_HDOT,
    M_THETA,
    P_ALS_TARGET,
    P_ALS_TAU,
    P_GA_THETA,
    P_HRW,
    P_SIN_GS,
    P_XGS,
    P_Z0,
    R_H,
    R_HDOT,
    R_THETA,
    VOLT,
    W_CMD_E,
    W_DTHETA_R,
    W_U_ALH,
    W_U_ALS,
    W_U_GS,
    Z_DH,
    Z_DHDOT,
    Z_DTHETA,
    Z_EPS_DEG,
    Z_H,
    Z_PHI,
    Z_Q,
    Z_R,
)
from .limiters import clamped_rate, saturate, saturate2
from .references import reference
from .schedules import (
    G_A0,
    G_KEPS_GS,
    G_KH,
    G_KHDOT,
    G_KI_PAH,
    G_KQ,
    G_KT_ALH,
    G_KT_PAH,
    G_KTHETA,
)

THETA_R_LOW, THETA_R_HIGH = -8.0 * DEG, 18.0 * DEG
WASHOUT_LIMIT = 20.0 * DEG
U1_LIMIT = 2.0 * VOLT
I_LIMIT = 10.0 * VOLT
ALS_POLE = 0.15
GS_DIFF_POLE = 1.0
TC_OFFSET = 0.03491  # rad (2°) of the ALH turn-compensation formula


@kernel
def turn_compensation(r, phi, Kt, offset):
    """q_tc = r·tanφ + Kt·(1/cos(φ + offset) − 1) [rad/s]."""
    c = math.cos(phi + offset)
    if abs(c) < 0.05:
        c = math.copysign(0.05, c)
    return r * math.tan(phi) + Kt * (1.0 / c - 1.0)


@kernel
def climb_rate_reference(t, prm, disc, z):
    """ΔḢ_ref of ALS: toward the altitude reference at |Ḣ_ref|, tapering to (H_sel − H)/τ
    within |Ḣ_ref|·τ of it (an exponential approach, τ = als_capture_time); or Ḣ_ref, FDC's
    rate hold, without an altitude reference."""
    rate = reference(t, prm, disc, np.int64(R_HDOT))
    if prm[P_ALS_TARGET] != 0.0:
        to_go = reference(t, prm, disc, np.int64(R_H)) - z[Z_H]
        rate = math.copysign(min(abs(rate), abs(to_go) / prm[P_ALS_TAU]), to_go)
    return rate - prm[P_Z0 + M_HDOT]


@kernel
def symmetric_law(t, prm, disc, z, g, f, fdot, w):
    """Elevator command [rad ≙ V] (before delay and limiter); filter derivatives into
    fdot[F_ALS, F_WASHOUT, F_I_THETA, F_GS_DIFF]; internal signals into w."""
    on = disc[D_YS_ON]
    outer = disc[D_YS_OUTER]
    f_alh, f_als, f_gs = disc[D_YS_ALH], disc[D_YS_ALS], disc[D_YS_GS]
    mode = int(disc[D_SYM])
    Ktheta = g[G_KTHETA]

    # outer loops
    u_alh = 0.0
    if f_alh != 0.0:
        u_alh = g[G_KH] * (reference(t, prm, disc, np.int64(R_H)) - prm[P_Z0 + M_H] - z[Z_DH])
    if f_als != 0.0 and mode == ALS and disc[D_SYM_PHASE] == 0.0:
        fdot[F_ALS] = -ALS_POLE * f[F_ALS] + (climb_rate_reference(t, prm, disc, z) - z[Z_DHDOT])
    else:
        fdot[F_ALS] = -ALS_POLE * f[F_ALS]
    u_als = g[G_KHDOT] * f[F_ALS] * f_als
    eps = z[Z_EPS_DEG]
    fdot[F_GS_DIFF] = GS_DIFF_POLE * (eps - f[F_GS_DIFF])
    u_gs = 0.0
    if f_gs != 0.0:
        eps_rate = GS_DIFF_POLE * (eps - f[F_GS_DIFF])
        R_gs = (z[Z_H] - prm[P_HRW]) / prm[P_SIN_GS] + prm[P_XGS]
        u_gs = DEG * g[G_KEPS_GS] * R_gs * (eps + eps_rate)

    # pitch attitude hold core
    dtheta = z[Z_DTHETA]
    fdot[F_WASHOUT] = g[G_A0] * (dtheta - f[F_WASHOUT])
    if outer != 0.0:
        dtheta_r = (u_alh + u_als + u_gs) / Ktheta
        theta_fb = dtheta - saturate(f[F_WASHOUT], WASHOUT_LIMIT)
        q_tc = turn_compensation(z[Z_R], z[Z_PHI], g[G_KT_ALH], TC_OFFSET)
    else:
        if mode == GA:
            dtheta_r = prm[P_GA_THETA]
        else:
            dtheta_r = reference(t, prm, disc, np.int64(R_THETA)) - prm[P_Z0 + M_THETA]
        theta_fb = dtheta
        q_tc = turn_compensation(z[Z_R], z[Z_PHI], g[G_KT_PAH], 0.0)
    dtheta_r = saturate2(dtheta_r, THETA_R_LOW, THETA_R_HIGH)
    u1 = saturate(Ktheta * (dtheta_r - theta_fb), U1_LIMIT)
    integral = f[F_I_THETA]
    fdot[F_I_THETA] = clamped_rate(integral, g[G_KI_PAH] * u1 * on, I_LIMIT)
    cmd = (u1 + saturate(integral, I_LIMIT) - g[G_KQ] * (z[Z_Q] - q_tc)) * on

    w[W_DTHETA_R] = dtheta_r
    w[W_U_ALH] = u_alh
    w[W_U_ALS] = u_als
    w[W_U_GS] = u_gs
    w[W_CMD_E] = cmd
    return cmd
