"""ILS localizer and glideslope signals (spec 05 §5.1–5.2; ICAO Annex 10 Vol. I §3.1).

Runway frame: origin at the threshold, xf along the landing direction, yf to the right, Hf up.

    xf = (xe − XRW)·cosψRW + (ye − YRW)·sinψRW      yf = −(xe − XRW)·sinψRW + (ye − YRW)·cosψRW
    R_loc = √(yf² + (x_loc − xf)²)        Γ_loc = arcsin(yf/R_loc)       (positive right)
    R_gs = √((x_gs − xf)² + (yf − y_gs)²)  Γ_gs = arcsin((yf − y_gs)/R_gs)  (coverage only)
    ε_gs = γgs + arctan(Hf/R_gs)          d_gs = (R_gs·tanγgs + Hf)·cosγgs   (positive above)

Currents: i = K_S·(S·angle + D) + noise [µA], S_loc = 1.4·x_loc, S_gs = 625/|γgs| µA/rad; the
indicator saturates at ±150 µA; DDM = i/150·0.155 (LOC), i/150·0.175 (GS) and the deviation
angles loc_dev = i/S_loc, gs_dev = i/S_gs are from the unsaturated current (what the receiver
measures; they grow on past full scale, the indicated i_loc, i_gs do not). Coverage flags (ICAO,
NM = 1852 m, absolute angles): localizer (|Γ_loc| > 35° and R_loc > 10 NM) or (|Γ_loc| > 10° and
R_loc > 17 NM) or R_loc > 25 NM; glideslope |Γ_gs| > 8° or R_gs > 10 NM.

The kernel `ils_signals` works on one position and a parameter vector (layout.ILS_*); the
category errors (ICAO tolerances) are folded into K_S and D by `category_errors` when encoding.
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel
from ..units import DEG, NM
from .layout import (
    DDM_GS_FULL,
    DDM_LOC_FULL,
    FULL_SCALE_UA,
    ILS_COS,
    ILS_DGS,
    ILS_DLOC,
    ILS_GAMMA,
    ILS_H,
    ILS_KGS,
    ILS_KLOC,
    ILS_SGS,
    ILS_SIGNALS,
    ILS_SIN,
    ILS_SLOC,
    ILS_X,
    ILS_XGS,
    ILS_XLOC,
    ILS_Y,
    ILS_YGS,
    O_DDM_GS,
    O_DDM_LOC,
    O_DGS,
    O_EPS,
    O_GGS,
    O_GLOC,
    O_GS_DEV,
    O_GS_FLAG,
    O_GS_SAT,
    O_HF,
    O_IGS,
    O_IGS_UNSAT,
    O_ILOC,
    O_ILOC_UNSAT,
    O_LOC_DEV,
    O_LOC_FLAG,
    O_LOC_SAT,
    O_RGS,
    O_RLOC,
    O_XF,
    O_YF,
    named,
)

LOC_WIDE, LOC_MID = 35.0 * DEG, 10.0 * DEG  # localizer coverage sector half-angles
LOC_R_WIDE, LOC_R_MID, LOC_R_MAX = 10.0 * NM, 17.0 * NM, 25.0 * NM
GS_SECTOR, GS_R_MAX = 8.0 * DEG, 10.0 * NM

# ICAO tolerances per category (spec 05 §5.2): fraction of γgs for the GS misalignment, threshold
# displacement [m] for the LOC misalignment, and the sensitivity tolerances (fractions).
CATEGORIES = ("I", "II", "III")
GS_MISALIGNMENT = {"I": 0.075, "II": 0.075, "III": 0.04}
GS_SENSITIVITY = {"I": 0.25, "II": 0.20, "III": 0.15}
LOC_MISALIGNMENT_M = {"I": 10.5, "II": 7.5, "III": 3.0}
LOC_SENSITIVITY = {"I": 0.17, "II": 0.17, "III": 0.10}


def sensitivities(x_loc: float, gamma_gs: float) -> tuple[float, float]:
    """(S_loc, S_gs) [µA/rad] of a localizer x_loc [m] beyond the threshold, glide path γgs."""
    return 1.4 * x_loc, 625.0 / abs(gamma_gs)


def category_errors(
    category: str,
    x_loc: float,
    gamma_gs: float,
    sensitivity_percent: float = 100.0,
    misalignment_percent: float = 100.0,
) -> dict[str, float]:
    """ICAO steady-state errors: K_S and D [µA] of localizer and glideslope (i = K_S·(i + D)).

    Signs as FDC at positive percentages: D_gs < 0 (on the geometric path the glideslope reads
    "below": the indicated path is steeper by 7.5 % (Cat III 4 %) of γgs), D_loc > 0 (on the
    centreline the localizer reads "right": the indicated course lies 10.5 m, 7.5 m or 3 m left
    at the threshold). Negative percentages reverse the offsets and reduce the sensitivity.
    """
    if category not in CATEGORIES:
        raise ValueError(f"unknown ILS category {category!r} (allowed: I, II, III)")
    S_loc, S_gs = sensitivities(x_loc, gamma_gs)
    pS, pD = sensitivity_percent / 100.0, misalignment_percent / 100.0
    return {
        "K_loc": 1.0 + LOC_SENSITIVITY[category] * pS,
        "D_loc": S_loc * math.atan(LOC_MISALIGNMENT_M[category] / x_loc) * pD,
        "K_gs": 1.0 + GS_SENSITIVITY[category] * pS,
        "D_gs": S_gs * GS_MISALIGNMENT[category] * gamma_gs * pD,
    }


@kernel
def _saturate(i):
    if i > FULL_SCALE_UA:
        return FULL_SCALE_UA
    if i < -FULL_SCALE_UA:
        return -FULL_SCALE_UA
    return i


@kernel
def ils_signals(xe, ye, H, prm, noise_loc, noise_gs, out):
    """Fill `out` (at least len(ILS_SIGNALS)) with the ILS signals at (xe, ye, H) [m].

    prm: the aid's parameter vector (layout.ILS_*); noise_loc, noise_gs: receiver noise added to
    the currents [µA] (0 for none). Order of `out`: layout.ILS_SIGNALS (indices O_*)."""
    c, s = prm[ILS_COS], prm[ILS_SIN]
    dx, dy = xe - prm[ILS_X], ye - prm[ILS_Y]
    xf = dx * c + dy * s
    yf = -dx * s + dy * c
    Hf = H - prm[ILS_H]
    x_loc, x_gs, y_gs, gamma = prm[ILS_XLOC], prm[ILS_XGS], prm[ILS_YGS], prm[ILS_GAMMA]

    a_loc = x_loc - xf
    R_loc = math.sqrt(yf * yf + a_loc * a_loc)
    Gamma_loc = math.atan2(yf, abs(a_loc))  # = arcsin(yf/R_loc), defined at R_loc = 0
    a_gs, b_gs = x_gs - xf, yf - y_gs
    R_gs = math.sqrt(a_gs * a_gs + b_gs * b_gs)
    Gamma_gs = math.atan2(b_gs, abs(a_gs))
    eps = gamma + math.atan2(Hf, R_gs)  # = γ + arctan(Hf/R_gs) for R_gs > 0
    d_gs = (R_gs * math.tan(gamma) + Hf) * math.cos(gamma)

    S_loc, S_gs = prm[ILS_SLOC], prm[ILS_SGS]
    i_loc = prm[ILS_KLOC] * (S_loc * Gamma_loc + prm[ILS_DLOC]) + noise_loc
    i_gs = prm[ILS_KGS] * (S_gs * eps + prm[ILS_DGS]) + noise_gs

    g = abs(Gamma_loc)
    loc_flag = (
        (g > LOC_WIDE and R_loc > LOC_R_WIDE)
        or (g > LOC_MID and R_loc > LOC_R_MID)
        or R_loc > LOC_R_MAX
    )
    gs_flag = abs(Gamma_gs) > GS_SECTOR or R_gs > GS_R_MAX

    out[O_XF] = xf
    out[O_YF] = yf
    out[O_HF] = Hf
    out[O_RLOC] = R_loc
    out[O_RGS] = R_gs
    out[O_GLOC] = Gamma_loc
    out[O_GGS] = Gamma_gs
    out[O_EPS] = eps
    out[O_DGS] = d_gs
    out[O_ILOC] = _saturate(i_loc)
    out[O_ILOC_UNSAT] = i_loc
    out[O_DDM_LOC] = i_loc / FULL_SCALE_UA * DDM_LOC_FULL
    out[O_LOC_DEV] = i_loc / S_loc
    out[O_LOC_SAT] = 1.0 if abs(i_loc) >= FULL_SCALE_UA else 0.0
    out[O_LOC_FLAG] = 1.0 if loc_flag else 0.0
    out[O_IGS] = _saturate(i_gs)
    out[O_IGS_UNSAT] = i_gs
    out[O_DDM_GS] = i_gs / FULL_SCALE_UA * DDM_GS_FULL
    out[O_GS_DEV] = i_gs / S_gs
    out[O_GS_SAT] = 1.0 if abs(i_gs) >= FULL_SCALE_UA else 0.0
    out[O_GS_FLAG] = 1.0 if gs_flag else 0.0


@kernel
def _ils_many(xe, ye, H, prm, noise_loc, noise_gs, out):
    for k in range(xe.shape[0]):
        ils_signals(xe[k], ye[k], H[k], prm, noise_loc[k], noise_gs[k], out[k])


def ils(xe, ye, H, prm, noise_loc=0.0, noise_gs=0.0) -> dict[str, np.ndarray]:
    """ILS signals at positions of any (broadcast) shape: name -> array (units: ILS_UNITS)."""
    xe, ye, H, nl, ng = np.broadcast_arrays(
        *(np.asarray(v, dtype=np.float64) for v in (xe, ye, H, noise_loc, noise_gs))
    )
    shape = xe.shape
    flat = [np.ascontiguousarray(v).reshape(-1) for v in (xe, ye, H, nl, ng)]
    out = np.empty((flat[0].size, len(ILS_SIGNALS)))
    _ils_many(*flat[:3], np.ascontiguousarray(prm, dtype=np.float64), flat[3], flat[4], out)
    return named(out, ILS_SIGNALS, shape)


@kernel
def _ils_each(xe, ye, H, prm, out):
    for k in range(xe.shape[0]):
        ils_signals(xe[k], ye[k], H[k], prm[k], 0.0, 0.0, out[k])


def ils_each(xe, ye, H, prm) -> dict[str, np.ndarray]:
    """ILS signals without noise at (N,) positions, each of its own aid placement: prm (N,
    N_PARAMS) the aids' parameter vectors (ensemble members placed from their own initial
    states): name -> (N,) array (units: ILS_UNITS)."""
    xe, ye, H = (np.ascontiguousarray(v, dtype=np.float64) for v in (xe, ye, H))
    out = np.empty((xe.size, len(ILS_SIGNALS)))
    _ils_each(xe, ye, H, np.ascontiguousarray(prm, dtype=np.float64), out)
    return named(out, ILS_SIGNALS, xe.shape)


ILS_UNITS = {s.name: s.units for s in ILS_SIGNALS}
