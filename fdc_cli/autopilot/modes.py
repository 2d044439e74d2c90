"""The mode controller: engagement, armed → coupled captures, events (spec 07 §7.2, §7.7).

Per axis a selected mode and a phase (0 armed / ALS climbing, 1 coupled / ALS captured), from
which the on/off vectors of 07 §7.2 follow:

    PAH [1 0 0 0 0]   ALH [1 1 1 0 0]   ALS [1 1 0 1 0] → captured: ALH [1 1 1 0 0]
    GS armed = ALH [1 1 1 0 0] → coupled [1 1 0 0 1]   GA: PAH at the go-around attitude
    RAH [1 0 0 0 0]   HH/HS [1 1 1 0 0]   NAV, LOC armed = HH → coupled [1 1 0 1 0], [1 1 0 0 1]

Capture conditions (evaluated once per integration step, latched while the mode stays
engaged):

- GS (`gsswitch`): |ε_gs| < 0.005°, ε in degrees (07 §7.7); also when ε changes sign between
  two steps (the beam was crossed within one step — a documented equivalent that cannot be
  stepped over). Requires the ILS to be receivable (no coverage flag).
- LOC (`locswtch`): the 10 s prediction Γ + 10·Γ̇ has crossed to the other side of the beam:
  (Γ + 10Γ̇ > 1e-4 and Γ < 0) or (Γ + 10Γ̇ < −1e-4 and Γ > 0), with Γ̇ from the s/(s + 1) filter;
  only while the localizer current is below full scale (150 µA: the needle off its stop),
  i.e. inside the beam's proportional sector, as an autopilot arms on a "beam sensed" flag.
  FDC's logic had no such condition; fdc's deviation comes from the unsaturated current, so
  without it receiver noise alone (AGARD's, σ = 15 µA) makes Γ + 10Γ̇ cross far outside the
  sector. The condition bounds how early noise can trigger the capture; it does not filter the
  noise. Without noise it changes nothing in the bundled approaches (captures near 100 µA).
- NAV (`navswtch`): |Γ_VOR| < 1e-4 rad, or a sign change of Γ_VOR between steps; VOR in
  range and outside the cone of silence.
- ALS → ALH (07 §7.7, 09 row 19): within |Ḣ_ref|·τ of H_sel (τ = 5 s by default) ALS tapers
  its climb rate to (H_sel − H)/τ, an exponential approach, so the capture band scales with the
  climb rate; ALH engages when |H_sel − H| < band (2 m by default) and holds H_sel. Without
  an altitude reference ALS is FDC's rate hold and never captures.

Engaging a mode synchronises the bases of the reference channels it uses (references.py) and
clears its capture flag; engaging ALS clears the ALS filter, an axis switched on from off
clears its PI integrator (bumpless engagement; the filter states are in y for the continuous
FCC, in disc for the discrete one). GA engages PAH at the go-around pitch attitude and, unless
the event names a lateral mode, wings level (RAH, φ_ref = 0) or heading hold of the current
heading. Every change of mode or phase is appended to the log in disc (time, modes, phases),
which `mode_changes` decodes.
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel
from .asymmetric import vor_deviation
from .layout import (
    ALH,
    ALS,
    ASYM_OFF,
    B_EVENTS,
    CHANGED_DERIVATIVE,
    CHANGED_MODE,
    D_ALT_CAPT,
    D_ASYM,
    D_ASYM_PHASE,
    D_BASE,
    D_EVENT_DONE,
    D_FILT,
    D_GS_CAPT,
    D_LOC_CAPT,
    D_LOG,
    D_LOG_COUNT,
    D_NAV_CAPT,
    D_PREV_EPS,
    D_PREV_GVOR,
    D_SYM,
    D_SYM_PHASE,
    D_T_ALT,
    D_T_ASYM,
    D_T_GS,
    D_T_LOC,
    D_T_NAV,
    D_T_SYM,
    D_WINGS_LEVEL,
    D_YA_HH,
    D_YA_LOC,
    D_YA_NAV,
    D_YA_ON,
    D_YA_OUTER,
    D_YMOD_A,
    D_YMOD_S,
    D_YS_ALH,
    D_YS_ALS,
    D_YS_GS,
    D_YS_ON,
    D_YS_OUTER,
    E_ASYM,
    E_INDEX_A,
    E_INDEX_B,
    E_NOT_BEFORE,
    E_SOURCE,
    E_SYM,
    E_THRESHOLD,
    E_TRIGGER,
    EV_ABOVE,
    EV_BELOW,
    EV_CAPTURED,
    EV_TIME,
    EVENT_WIDTH,
    F_ALS,
    F_I_PHI,
    F_I_THETA,
    F_LOC_DIFF,
    FLAG_ALT,
    FLAG_GS,
    FLAG_LOC,
    FLAG_NAV,
    GA,
    GS,
    HH,
    L_ASYM,
    L_ASYM_PHASE,
    L_SYM,
    L_SYM_PHASE,
    L_TIME,
    LOC,
    LOG_MAX,
    LOG_WIDTH,
    M_HDOT,
    M_PHI,
    M_PSI,
    M_THETA,
    N_YMOD_A,
    N_YMOD_S,
    NAV,
    P_ALS_BAND,
    P_ALS_TARGET,
    P_FCC,
    P_GA_LATERAL,
    P_GS_THRESHOLD,
    P_LOC_HORIZON,
    P_LOC_THRESHOLD,
    P_N_EVENTS,
    P_NAV_THRESHOLD,
    P_REF_FIXED,
    P_VOR_CDI,
    P_VOR_MODE,
    P_VOR_SCALE,
    P_Z0,
    PAH,
    R_COURSE,
    R_H,
    R_HDOT,
    R_PHI,
    R_PSI,
    R_THETA,
    RAH,
    S_OFF_FILT,
    SRC_FLAG,
    SRC_MEAS,
    SRC_NAV,
    SYM_OFF,
    UNCHANGED,
    Z_DHDOT,
    Z_EPS_DEG,
    Z_GLOC,
    Z_H,
    Z_ILS_OK,
    Z_LOC_LIVE,
    Z_QDR,
    Z_VOR_OK,
)
from .mode_table import ASYMMETRIC, SYMMETRIC, label
from .references import reference, sync_base


@kernel
def gs_switch(eps_deg, previous, threshold):
    """True when the glideslope captures: |ε| < threshold [deg], or ε changed sign."""
    if abs(eps_deg) < threshold:
        return True
    return (not math.isnan(previous)) and (previous < 0.0) != (eps_deg < 0.0)


@kernel
def loc_switch(gamma, gamma_rate, horizon, threshold):
    """True when the localizer captures: the prediction Γ + horizon·Γ̇ is beyond the beam."""
    predicted = gamma + horizon * gamma_rate
    return (predicted > threshold and gamma < 0.0) or (predicted < -threshold and gamma > 0.0)


@kernel
def nav_switch(gamma, previous, threshold):
    """True when the VOR radial captures: |Γ| < threshold [rad], or Γ changed sign."""
    if abs(gamma) < threshold:
        return True
    return (not math.isnan(previous)) and (previous < 0.0) != (gamma < 0.0)


@kernel
def als_capture(to_go, band):
    """True when ALS captures its altitude: |H_sel − H| < band [m]."""
    return abs(to_go) < band


@kernel
def set_mode_vectors(disc):
    """ymodS and ymodA (07 §7.2) from the modes and phases."""
    for j in range(N_YMOD_S):
        disc[D_YMOD_S + j] = 0.0
    for j in range(N_YMOD_A):
        disc[D_YMOD_A + j] = 0.0
    s, sp = int(disc[D_SYM]), disc[D_SYM_PHASE]
    if s != SYM_OFF:
        disc[D_YS_ON] = 1.0
    if s == ALH or (s == ALS and sp != 0.0) or (s == GS and sp == 0.0):
        disc[D_YS_OUTER] = 1.0
        disc[D_YS_ALH] = 1.0
    elif s == ALS:
        disc[D_YS_OUTER] = 1.0
        disc[D_YS_ALS] = 1.0
    elif s == GS:
        disc[D_YS_OUTER] = 1.0
        disc[D_YS_GS] = 1.0
    a, ap = int(disc[D_ASYM]), disc[D_ASYM_PHASE]
    if a != ASYM_OFF:
        disc[D_YA_ON] = 1.0
    if a == HH or ((a == NAV or a == LOC) and ap == 0.0):  # noqa: SIM109 (compiled code)
        disc[D_YA_OUTER] = 1.0
        disc[D_YA_HH] = 1.0
    elif a == NAV:
        disc[D_YA_OUTER] = 1.0
        disc[D_YA_NAV] = 1.0
    elif a == LOC:
        disc[D_YA_OUTER] = 1.0
        disc[D_YA_LOC] = 1.0


@kernel
def log_change(t, disc):
    """Append the modes and phases at time t to the mode-change log (LOG_ROW rows)."""
    n = int(disc[D_LOG_COUNT])
    if n >= LOG_MAX:  # keep the latest entries
        for e in range(LOG_MAX - 1):
            for j in range(LOG_WIDTH):
                disc[D_LOG + e * LOG_WIDTH + j] = disc[D_LOG + (e + 1) * LOG_WIDTH + j]
        n = LOG_MAX - 1
    row = D_LOG + n * LOG_WIDTH
    disc[row + L_TIME] = t
    disc[row + L_SYM] = disc[D_SYM]
    disc[row + L_SYM_PHASE] = disc[D_SYM_PHASE]
    disc[row + L_ASYM] = disc[D_ASYM]
    disc[row + L_ASYM_PHASE] = disc[D_ASYM_PHASE]
    disc[D_LOG_COUNT] = n + 1


@kernel
def filter_state(y, offset, prm, disc, index):
    """Read FCC filter state `index` (in y for the continuous FCC, disc for the discrete)."""
    if prm[P_FCC] == 0.0:
        return y[offset + int(prm[S_OFF_FILT]) + index]
    return disc[D_FILT + index]


@kernel
def _set_filter(y, offset, prm, disc, index, value):
    if prm[P_FCC] == 0.0:
        y[offset + int(prm[S_OFF_FILT]) + index] = value
    else:
        disc[D_FILT + index] = value


@kernel
def engage_symmetric(t, y, offset, prm, disc, mode, meas, z):
    """Engage a symmetric mode (SYM_OFF..GA) now."""
    was_off = int(disc[D_SYM]) == SYM_OFF
    disc[D_SYM] = mode
    disc[D_SYM_PHASE] = 0.0
    disc[D_T_SYM] = t
    if mode == PAH:
        sync_base(disc, np.int64(R_THETA), meas[M_THETA], prm[P_REF_FIXED + R_THETA] != 0.0)
    elif mode == ALH or mode == GS:  # noqa: SIM109 (compiled code)
        sync_base(disc, np.int64(R_H), z[Z_H], prm[P_REF_FIXED + R_H] != 0.0)
    elif mode == ALS:
        sync_base(
            disc,
            np.int64(R_HDOT),
            prm[P_Z0 + M_HDOT] + z[Z_DHDOT],
            prm[P_REF_FIXED + R_HDOT] != 0.0,
        )
        if prm[P_ALS_TARGET] == 0.0:
            sync_base(disc, np.int64(R_H), z[Z_H], prm[P_REF_FIXED + R_H] != 0.0)
        _set_filter(y, offset, prm, disc, np.int64(F_ALS), 0.0)
    if mode == GS:
        disc[D_GS_CAPT] = 0.0
        disc[D_T_GS] = math.nan
        disc[D_PREV_EPS] = math.nan
    if mode == ALS:
        disc[D_ALT_CAPT] = 0.0
        disc[D_T_ALT] = math.nan
    if was_off and mode != SYM_OFF:
        _set_filter(y, offset, prm, disc, np.int64(F_I_THETA), 0.0)


@kernel
def engage_asymmetric(t, y, offset, prm, disc, mode, meas, z, wings_level):
    """Engage an asymmetric mode (ASYM_OFF..LOC) now."""
    was_off = int(disc[D_ASYM]) == ASYM_OFF
    disc[D_ASYM] = mode
    disc[D_ASYM_PHASE] = 0.0
    disc[D_T_ASYM] = t
    disc[D_WINGS_LEVEL] = 1.0 if wings_level else 0.0
    if mode == RAH:
        sync_base(disc, np.int64(R_PHI), meas[M_PHI], prm[P_REF_FIXED + R_PHI] != 0.0)
    elif mode == HH or mode == NAV or mode == LOC:  # noqa: SIM109 (compiled code)
        sync_base(disc, np.int64(R_PSI), meas[M_PSI], prm[P_REF_FIXED + R_PSI] != 0.0)
    if mode == LOC:
        disc[D_LOC_CAPT] = 0.0
        disc[D_T_LOC] = math.nan
    if mode == NAV:
        disc[D_NAV_CAPT] = 0.0
        disc[D_T_NAV] = math.nan
        disc[D_PREV_GVOR] = math.nan
    if was_off and mode != ASYM_OFF:
        _set_filter(y, offset, prm, disc, np.int64(F_I_PHI), 0.0)


@kernel
def engage(t, y, offset, prm, disc, sym, asym, meas, z):
    """Engage modes on both axes (UNCHANGED = −1 leaves an axis), GA's lateral part included."""
    if sym != UNCHANGED:
        engage_symmetric(t, y, offset, prm, disc, int(sym), meas, z)
        if int(sym) == GA and asym == UNCHANGED:
            if prm[P_GA_LATERAL] == 0.0:
                engage_asymmetric(t, y, offset, prm, disc, np.int64(RAH), meas, z, np.bool_(True))
            else:
                engage_asymmetric(t, y, offset, prm, disc, np.int64(HH), meas, z, np.bool_(False))
                disc[D_BASE + R_PSI] = meas[M_PSI]  # the heading at engagement, even if fixed
    if asym != UNCHANGED:
        engage_asymmetric(t, y, offset, prm, disc, int(asym), meas, z, np.bool_(False))
    set_mode_vectors(disc)
    log_change(t, disc)


@kernel
def _flag(disc, which):
    if which == FLAG_LOC:
        return disc[D_LOC_CAPT]
    if which == FLAG_GS:
        return disc[D_GS_CAPT]
    if which == FLAG_NAV:
        return disc[D_NAV_CAPT]
    if which == FLAG_ALT:
        return disc[D_ALT_CAPT]
    return 0.0


@kernel
def event_due(t, prm, disc, e, meas, nav):
    """True when event e (not yet fired) fires at time t."""
    row = int(prm[B_EVENTS]) + e * EVENT_WIDTH
    trigger = int(prm[row + E_TRIGGER])
    if trigger == EV_TIME:
        return t >= prm[row + E_THRESHOLD] - 1e-9
    if t < prm[row + E_NOT_BEFORE] - 1e-9:
        return False
    source, a = int(prm[row + E_SOURCE]), int(prm[row + E_INDEX_A])
    b = int(prm[row + E_INDEX_B])
    if trigger == EV_CAPTURED:
        return _flag(disc, a) != 0.0
    if source == SRC_MEAS:
        value = meas[a]
    elif source == SRC_NAV:
        if a >= nav.shape[0]:
            return False
        value = nav[a, b]
    elif source == SRC_FLAG:
        value = _flag(disc, a)
    else:
        return False
    if trigger == EV_BELOW:
        return value < prm[row + E_THRESHOLD]
    if trigger == EV_ABOVE:
        return value > prm[row + E_THRESHOLD]
    return False


@kernel
def run_events(t, y, offset, prm, disc, meas, nav, z):
    """Fire the due events in their order; returns the number fired."""
    fired = 0
    for e in range(int(prm[P_N_EVENTS])):
        if disc[D_EVENT_DONE + e] != 0.0:
            continue
        if event_due(t, prm, disc, e, meas, nav):
            disc[D_EVENT_DONE + e] = 1.0
            row = int(prm[B_EVENTS]) + e * EVENT_WIDTH
            engage(t, y, offset, prm, disc, prm[row + E_SYM], prm[row + E_ASYM], meas, z)
            fired += 1
    return fired


@kernel
def captures(t, y, offset, prm, disc, z):
    """Armed → coupled transitions at time t; returns the number of transitions."""
    changed = 0
    s = int(disc[D_SYM])
    if s == GS and disc[D_SYM_PHASE] == 0.0 and z[Z_ILS_OK] != 0.0:
        eps = z[Z_EPS_DEG]
        if gs_switch(eps, disc[D_PREV_EPS], prm[P_GS_THRESHOLD]):
            disc[D_SYM_PHASE] = 1.0
            disc[D_GS_CAPT] = 1.0
            disc[D_T_GS] = t
            changed += 1
        disc[D_PREV_EPS] = eps
    elif (
        s == ALS
        and disc[D_SYM_PHASE] == 0.0
        and prm[P_ALS_TARGET] != 0.0
        and als_capture(reference(t, prm, disc, np.int64(R_H)) - z[Z_H], prm[P_ALS_BAND])
    ):
        disc[D_SYM_PHASE] = 1.0
        disc[D_ALT_CAPT] = 1.0
        disc[D_T_ALT] = t
        changed += 1
    a = int(disc[D_ASYM])
    if a == LOC and disc[D_ASYM_PHASE] == 0.0 and z[Z_ILS_OK] != 0.0 and z[Z_LOC_LIVE] != 0.0:
        gamma = z[Z_GLOC]
        rate = gamma - filter_state(y, offset, prm, disc, F_LOC_DIFF)
        if loc_switch(gamma, rate, prm[P_LOC_HORIZON], prm[P_LOC_THRESHOLD]):
            disc[D_ASYM_PHASE] = 1.0
            disc[D_LOC_CAPT] = 1.0
            disc[D_T_LOC] = t
            changed += 1
    elif a == NAV and disc[D_ASYM_PHASE] == 0.0 and z[Z_VOR_OK] != 0.0:
        gamma = vor_deviation(
            reference(t, prm, disc, np.int64(R_COURSE)), z[Z_QDR], prm[P_VOR_SCALE], prm[P_VOR_CDI],
            prm[P_VOR_MODE],
        )  # fmt: skip
        if nav_switch(gamma, disc[D_PREV_GVOR], prm[P_NAV_THRESHOLD]):
            disc[D_ASYM_PHASE] = 1.0
            disc[D_NAV_CAPT] = 1.0
            disc[D_T_NAV] = t
            changed += 1
        disc[D_PREV_GVOR] = gamma
    if changed:
        set_mode_vectors(disc)
        log_change(t, disc)
    return changed


@kernel
def mode_update(t, y, offset, prm, disc, meas, nav, z):
    """Events, then captures; returns CHANGED_* bits."""
    n = run_events(t, y, offset, prm, disc, meas, nav, z)
    n += captures(t, y, offset, prm, disc, z)
    return (CHANGED_DERIVATIVE | CHANGED_MODE) if n else 0


def mode_changes(disc: np.ndarray) -> list[dict]:
    """The mode-change log of one autopilot's discrete state (N_DISCRETE,): one entry per
    change, {"time": t [s], "symmetric": "GS armed", "asymmetric": "LOC coupled"}, oldest
    first (the latest LOG_MAX changes)."""
    count = int(disc[D_LOG_COUNT])
    rows = np.asarray(disc[D_LOG : D_LOG + count * LOG_WIDTH]).reshape(-1, LOG_WIDTH)
    return [
        {
            "time": float(r[L_TIME]),
            "symmetric": label(SYMMETRIC, r[L_SYM], r[L_SYM_PHASE]),
            "asymmetric": label(ASYMMETRIC, r[L_ASYM], r[L_ASYM_PHASE]),
        }
        for r in rows
    ]
