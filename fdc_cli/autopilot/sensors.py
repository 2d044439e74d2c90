"""Sensor models of the autopilot (spec 07 §7.6, APILOT3) and the measured deviations.

The measured vector is z = [x(1..12); Ḣ] (layout.M_*); its deviations z − z0 from the trim
values go to the laws. With the APILOT3 sensors switched on:

- V: 0.4 s transport delay (pitot), H: 0.4 s (static pressure), Ḣ: 0.8 s (air-data computer),
  acting on the deviations with initial output 0 — Padé approximations (delay.py) integrated
  with the aircraft;
- H then passes a selector: continuous (default), a 4 ft quantiser y = u − rem(u, 1.2192 m)
  (MATLAB rem: truncation toward zero), or the quantiser followed by a 10-sample moving average
  at Ts = 0.033 s (a zero-initialised FIR filter, as FDC's discrete filter). Quantiser and
  moving average are evaluated once per integration step by the update kernel and held over the
  step (so the integrator sees no jump inside a step); the moving average samples at the
  first step at or after each multiple of its Ts.
- everything else is ideal.

The radio-navigation inputs come from the navigation kernels' output rows (layout of
fdc_cli/navigation/layout.py): the measured (indicated) deviations gs_dev and loc_dev, which
include the ICAO errors and receiver noise; the GS law and capture use ε in degrees
(07 §7.4 unit caveat, 07 §7.7).
"""

from __future__ import annotations

import math

from ..model._jit import inline_kernel, kernel
from ..navigation.layout import (
    O_CONE,
    O_GLOC,
    O_GS_DEV,
    O_GS_FLAG,
    O_HF,
    O_LOC_DEV,
    O_LOC_FLAG,
    O_LOC_SAT,
    O_QDR,
    O_VOR_RANGE,
)
from ..units import RAD_TO_DEG
from .delay import DELAY_WIDTH, pade_derivative, pade_output
from .layout import (
    ALT_AVERAGED,
    ALT_CONTINUOUS,
    B_DELAY,
    D_H_HELD,
    D_MA_BUF,
    D_MA_COUNT,
    D_MA_NEXT,
    D_MA_POS,
    DL_H,
    DL_HDOT,
    DL_V,
    M_H,
    M_HDOT,
    M_P,
    M_PHI,
    M_PSI,
    M_Q,
    M_R,
    M_THETA,
    M_V,
    P_ALT_MODE,
    P_ILS_ROW,
    P_MA_N,
    P_MA_TS,
    P_QUANT,
    P_SENSORS,
    P_VOR_ROW,
    P_Z0,
    S_OFF_SENS,
    Z_DH,
    Z_DHDOT,
    Z_DPHI,
    Z_DPSI,
    Z_DTHETA,
    Z_EPS_DEG,
    Z_GLOC,
    Z_GVOR,
    Z_H,
    Z_HF,
    Z_ILS_OK,
    Z_LOC_LIVE,
    Z_P,
    Z_PHI,
    Z_Q,
    Z_QDR,
    Z_R,
    Z_THETA,
    Z_V,
    Z_VOR_OK,
)

TWO_PI = 2.0 * math.pi
#: the used navigation output columns, exported for the loop's documentation
NAV_COLUMNS = (
    O_GLOC, O_GS_DEV, O_GS_FLAG, O_HF, O_LOC_DEV, O_LOC_FLAG, O_LOC_SAT, O_QDR, O_CONE, O_VOR_RANGE,
)  # fmt: skip


@kernel
def wrap(angle):
    """angle wrapped to [−π, π)."""
    return angle - TWO_PI * math.floor((angle + math.pi) / TWO_PI)


@kernel
def build_measurements(y, ydot, meas):
    """meas (N_MEAS,) from the aircraft state y[0:12] and its derivative (Ḣ = ydot[11])."""
    for j in range(12):
        meas[j] = y[j]
    meas[M_HDOT] = ydot[11]


@inline_kernel
def _block(prm, which):
    start = int(prm[B_DELAY]) + which * DELAY_WIDTH
    return prm[start : start + DELAY_WIDTH]


@kernel
def sensor_derivative(y, offset, prm, meas, ydot):
    """Padé states of the V, H, Ḣ sensor delays into ydot (nothing when sensors are ideal)."""
    if prm[P_SENSORS] == 0.0:
        return
    k = offset + int(prm[S_OFF_SENS])
    k += pade_derivative(y, k, _block(prm, DL_V), meas[M_V] - prm[P_Z0 + M_V], ydot)
    k += pade_derivative(y, k, _block(prm, DL_H), meas[M_H] - prm[P_Z0 + M_H], ydot)
    pade_derivative(y, k, _block(prm, DL_HDOT), meas[M_HDOT] - prm[P_Z0 + M_HDOT], ydot)


@kernel
def delayed_air_data(y, offset, prm, meas, out):
    """out[0:3] = sensed deviations ΔV, ΔH (before quantising), ΔḢ."""
    dV = meas[M_V] - prm[P_Z0 + M_V]
    dH = meas[M_H] - prm[P_Z0 + M_H]
    dHdot = meas[M_HDOT] - prm[P_Z0 + M_HDOT]
    if prm[P_SENSORS] == 0.0:
        out[0], out[1], out[2] = dV, dH, dHdot
        return
    k = offset + int(prm[S_OFF_SENS])
    b = _block(prm, DL_V)
    out[0] = pade_output(y, k, b, dV)
    k += int(b[0])
    b = _block(prm, DL_H)
    out[1] = pade_output(y, k, b, dH)
    k += int(b[0])
    out[2] = pade_output(y, k, _block(prm, DL_HDOT), dHdot)


@kernel
def quantise(value, quantum):
    """value − rem(value, quantum) (truncation toward zero, MATLAB's rem)."""
    if quantum <= 0.0:
        return value
    steps = math.floor(abs(value) / quantum)
    return math.copysign(steps * quantum, value) if steps > 0 else 0.0


@kernel
def altitude_update(t, y, offset, prm, disc, meas, scratch):
    """Per-step altitude processing: quantiser, moving average; updates disc[D_H_HELD].

    Returns 1 when the held value changed."""
    mode = int(prm[P_ALT_MODE])
    if mode == ALT_CONTINUOUS:
        return 0
    delayed_air_data(y, offset, prm, meas, scratch)
    q = quantise(scratch[1], prm[P_QUANT])
    old = disc[D_H_HELD]
    if mode != ALT_AVERAGED:
        disc[D_H_HELD] = q
        return 1 if q != old else 0
    n = int(prm[P_MA_N])
    changed = 0
    while t >= disc[D_MA_NEXT] - 1e-9:
        pos = int(disc[D_MA_POS])
        disc[D_MA_BUF + pos] = q
        disc[D_MA_POS] = (pos + 1) % n
        disc[D_MA_COUNT] = min(disc[D_MA_COUNT] + 1.0, n)
        disc[D_MA_NEXT] += prm[P_MA_TS]
        changed = 1
    if changed:
        acc = 0.0
        for j in range(n):
            acc += disc[D_MA_BUF + j]
        disc[D_H_HELD] = acc / n
    return 1 if disc[D_H_HELD] != old else 0


@kernel
def measured_deviations(y, offset, prm, disc, meas, nav, z, scratch):
    """Fill z (N_Z,) with what the laws see: sensed air data, deviations of the attitudes from
    trim, the absolute rates and angles, and the radio-navigation deviations."""
    delayed_air_data(y, offset, prm, meas, scratch)
    z[Z_V] = prm[P_Z0 + M_V] + scratch[0]
    z[Z_DH] = scratch[1] if prm[P_ALT_MODE] == ALT_CONTINUOUS else disc[D_H_HELD]
    z[Z_DHDOT] = scratch[2]
    z[Z_H] = prm[P_Z0 + M_H] + z[Z_DH]
    z[Z_DTHETA] = meas[M_THETA] - prm[P_Z0 + M_THETA]
    z[Z_DPHI] = meas[M_PHI] - prm[P_Z0 + M_PHI]
    z[Z_DPSI] = wrap(meas[M_PSI] - prm[P_Z0 + M_PSI])
    z[Z_P] = meas[M_P]
    z[Z_Q] = meas[M_Q]
    z[Z_R] = meas[M_R]
    z[Z_THETA] = meas[M_THETA]
    z[Z_PHI] = meas[M_PHI]
    ils = int(prm[P_ILS_ROW])
    if ils >= 0:
        z[Z_EPS_DEG] = nav[ils, O_GS_DEV] * RAD_TO_DEG
        z[Z_GLOC] = nav[ils, O_LOC_DEV]
        z[Z_HF] = nav[ils, O_HF]
        z[Z_ILS_OK] = 1.0 if nav[ils, O_GS_FLAG] < 0.5 and nav[ils, O_LOC_FLAG] < 0.5 else 0.0
        z[Z_LOC_LIVE] = 1.0 if nav[ils, O_LOC_SAT] < 0.5 else 0.0
    else:
        z[Z_EPS_DEG] = 0.0
        z[Z_GLOC] = 0.0
        z[Z_HF] = 0.0
        z[Z_ILS_OK] = 0.0
        z[Z_LOC_LIVE] = 0.0
    vor = int(prm[P_VOR_ROW])
    if vor >= 0:
        z[Z_QDR] = nav[vor, O_QDR]
        z[Z_VOR_OK] = 1.0 if nav[vor, O_CONE] < 0.5 and nav[vor, O_VOR_RANGE] < 0.5 else 0.0
    else:
        z[Z_QDR] = 0.0
        z[Z_VOR_OK] = 0.0
    z[Z_GVOR] = 0.0  # filled by the lateral law from the selected course
