"""The autopilot's top-level compiled kernels, called by the integration loop (spec 07 §7.1,
§7.6, §7.7).

Signal flow: sensors → control laws → computational delay → ±10 V limiters → actuators and
cables → Δδe, Δδa, Δδr added to the trim inputs.

    autopilot_deflections(y, offset, prm, u_command)
        Δδe, Δδa, Δδr [rad] from the actuator states (a function of the state only): call it
        before the aircraft model and add u_command to the trim inputs u0[0:3].
    autopilot_derivative(t, y, offset, prm, disc, meas, nav, u_command, ydot, work)
        every autopilot state derivative into ydot[offset : offset + S_COUNT]; also fills
        u_command. meas: build_measurements(y, ydot, meas) after the aircraft model (Ḣ).
    autopilot_update(t, y, offset, prm, disc, meas, nav, work) -> int
        the discrete logic at each step boundary t_k: events, captures, the held
        altitude sample, and (discrete FCC) the sampled control laws and their command queue.
        Returns CHANGED_* bits: CHANGED_DERIVATIVE means the derivative at (t, y) computed
        before the call is stale and must be re-evaluated. May reset FCC filter states in y at
        a mode engagement (a discrete reset at the step boundary).
    autopilot_signals(t, y, offset, prm, disc, meas, nav, work, sig)
        the recorded signals into sig (N_SIGNALS,), in the order of SIGNALS (this module;
        recorded as /autopilot/<name>); the SIG_* indices derive from that table.

Continuous FCC (FDC's structure): the law filters are states in y, the 0.03 s delay is a Padé
approximation per channel. Discrete FCC: the laws run at the sample instants on their own
(forward-Euler) filter states in disc, the commands take effect T later (queue) and are held
(zero-order hold); only the sensors and the actuators are continuous.
"""

from __future__ import annotations

import numpy as np

from ..layout import Layout
from ..model._jit import inline_kernel, kernel, managed_kernel
from .actuators import ACT_WIDTH, N_ACT_STATES, actuator_derivative, actuator_output
from .asymmetric import asymmetric_law
from .delay import DELAY_WIDTH, pade_derivative, pade_output, queue_pop_due, queue_push
from .layout import (
    B_ACT,
    B_DELAY,
    CHANGED_DERIVATIVE,
    D_ALT_CAPT,
    D_ASYM,
    D_ASYM_PHASE,
    D_FCC_NEXT,
    D_FILT,
    D_GS_CAPT,
    D_HELD_E,
    D_LOC_CAPT,
    D_NAV_CAPT,
    D_Q_COUNT,
    D_QUEUE,
    D_SYM,
    D_SYM_PHASE,
    D_T_ASYM,
    D_T_SYM,
    DL_E,
    GA,
    M_P,
    M_Q,
    M_R,
    M_THETA,
    M_V,
    N_FILTERS,
    N_REF,
    N_W,
    N_Z,
    P_B,
    P_CB,
    P_FCC,
    P_GA_THETA,
    P_LIMIT,
    P_TDELAY,
    P_TS,
    P_Z0,
    Q_MAX,
    Q_WIDTH,
    REF_NAMES,
    S_OFF_ACT,
    S_OFF_DELAY,
    S_OFF_FILT,
    W_CMD_A,
    W_CMD_E,
    W_CMD_R,
    W_DPHI_R,
    W_DTHETA_R,
    W_GVOR,
    Z_DH,
    Z_DHDOT,
    Z_V,
)
from .limiters import saturate
from .mode_table import ASYMMETRIC, SYMMETRIC, code_list
from .modes import mode_update
from .references import reference
from .schedules import N_GAINS, gains
from .sensors import altitude_update, measured_deviations, sensor_derivative
from .symmetric import symmetric_law

#: the work vector of the kernels: measured deviations z, gains g, law outputs w, scratch,
#: filter derivatives, the 3 commands before the delay, the 3 actuator inputs (delayed, limited)
N_SCRATCH = 8  # scratch of the sensor models (measured_deviations)
WORK = Layout(("z", N_Z), ("g", N_GAINS), ("w", N_W), ("scratch", N_SCRATCH),
              ("fdot", N_FILTERS), ("cmd", 3), ("lim", 3))  # fmt: skip
WK_Z, WK_G, WK_W = WORK.offset("z"), WORK.offset("g"), WORK.offset("w")
WK_S, WK_FDOT = WORK.offset("scratch"), WORK.offset("fdot")
WK_CMD, WK_LIM = WORK.offset("cmd"), WORK.offset("lim")
N_WORK = WORK.size

#: recorded signals (name, unit, description), in the order of autopilot_signals
SIGNALS = (
    ("sym_mode", "1", f"symmetric mode code: {code_list(SYMMETRIC)}"),
    ("sym_phase", "1", "symmetric phase: 0 armed (ALS climbing), 1 coupled (ALS captured)"),
    ("asym_mode", "1", f"asymmetric mode code: {code_list(ASYMMETRIC)}"),
    ("asym_phase", "1", "asymmetric phase: 0 armed, 1 coupled"),
    ("loc_captured", "1", "localizer captured"),
    ("gs_captured", "1", "glideslope captured"),
    ("nav_captured", "1", "VOR radial captured"),
    ("alt_captured", "1", "ALS altitude captured (ALH engaged)"),
    ("t_sym_change", "s", "time of the last symmetric mode change"),
    ("t_asym_change", "s", "time of the last asymmetric mode change"),
    ("theta_ref", "rad", "pitch attitude reference"),
    ("H_ref", "m", "altitude reference (ALH, ALS target)"),
    ("Hdot_ref", "m/s", "climb-rate reference (ALS)"),
    ("phi_ref", "rad", "roll attitude reference"),
    ("psi_ref", "rad", "heading reference"),
    ("course_ref", "rad", "selected VOR course"),
    ("dtheta_r", "rad", "pitch attitude command of the inner loop, limited (Δθ_r)"),
    ("dphi_r", "rad", "roll attitude command of the inner loop, limited (Δφ_r)"),
    ("Gamma_vor_sel", "rad", "VOR deviation from the selected course (positive: fly right)"),
    ("cmd_e", "rad", "elevator command before delay and limiter (1 V = 1 deg)"),
    ("cmd_a", "rad", "aileron command before delay and limiter (1 V = 1 deg)"),
    ("cmd_r", "rad", "rudder command before delay and limiter (1 V = 1 deg)"),
    ("act_in_e", "rad", "elevator actuator input: delayed and limited command"),
    ("act_in_a", "rad", "aileron actuator input: delayed and limited command"),
    ("act_in_r", "rad", "rudder actuator input: delayed and limited command"),
    ("ddeltae_ap", "rad", "elevator deflection added by the autopilot"),
    ("ddeltaa_ap", "rad", "aileron deflection added by the autopilot"),
    ("ddeltar_ap", "rad", "rudder deflection added by the autopilot"),
    ("V_meas", "m/s", "sensed airspeed"),
    ("dH_meas", "m", "sensed altitude deviation (delay, quantiser, moving average)"),
    ("dHdot_meas", "m/s", "sensed climb-rate deviation"),
)
SIGNAL_NAMES = tuple(name for name, _, _ in SIGNALS)
SIGNAL_INDEX = {name: j for j, name in enumerate(SIGNAL_NAMES)}
N_SIGNALS = len(SIGNALS)


def _run(names: tuple[str, ...]) -> int:
    """Index of the first of `names`, which the kernels write as a block (checked in order)."""
    first = SIGNAL_INDEX[names[0]]
    if SIGNAL_NAMES[first : first + len(names)] != names:
        raise ValueError(f"autopilot SIGNALS: {', '.join(names)} must follow each other")
    return first


SIG_SYM_MODE = SIGNAL_INDEX["sym_mode"]
SIG_SYM_PHASE = SIGNAL_INDEX["sym_phase"]
SIG_ASYM_MODE = SIGNAL_INDEX["asym_mode"]
SIG_ASYM_PHASE = SIGNAL_INDEX["asym_phase"]
SIG_LOC_CAPTURED = SIGNAL_INDEX["loc_captured"]
SIG_GS_CAPTURED = SIGNAL_INDEX["gs_captured"]
SIG_NAV_CAPTURED = SIGNAL_INDEX["nav_captured"]
SIG_ALT_CAPTURED = SIGNAL_INDEX["alt_captured"]
SIG_T_SYM_CHANGE = SIGNAL_INDEX["t_sym_change"]
SIG_T_ASYM_CHANGE = SIGNAL_INDEX["t_asym_change"]
SIG_REFERENCES = _run(REF_NAMES)  # the N_REF references, in channel (R_*) order
SIG_THETA_REF = SIGNAL_INDEX["theta_ref"]
SIG_DTHETA_R = SIGNAL_INDEX["dtheta_r"]
SIG_DPHI_R = SIGNAL_INDEX["dphi_r"]
SIG_GAMMA_VOR_SEL = SIGNAL_INDEX["Gamma_vor_sel"]
SIG_CMD_E = SIGNAL_INDEX["cmd_e"]
SIG_CMD_A = SIGNAL_INDEX["cmd_a"]
SIG_CMD_R = SIGNAL_INDEX["cmd_r"]
SIG_ACT_IN = _run(("act_in_e", "act_in_a", "act_in_r"))  # per channel e, a, r
SIG_DEFLECTIONS = _run(("ddeltae_ap", "ddeltaa_ap", "ddeltar_ap"))  # per channel e, a, r
SIG_V_MEAS = SIGNAL_INDEX["V_meas"]
SIG_DH_MEAS = SIGNAL_INDEX["dH_meas"]
SIG_DHDOT_MEAS = SIGNAL_INDEX["dHdot_meas"]


@managed_kernel
def new_work():
    """Scratch space of the kernels (one per member and thread)."""
    return np.zeros(N_WORK)


@inline_kernel
def _delay_block(prm, channel):
    start = int(prm[B_DELAY]) + (DL_E + channel) * DELAY_WIDTH
    return prm[start : start + DELAY_WIDTH]


@inline_kernel
def _act_block(prm, channel):
    start = int(prm[B_ACT]) + channel * ACT_WIDTH
    return prm[start : start + ACT_WIDTH]


@kernel
def autopilot_deflections(y, offset, prm, u_command):
    """u_command[0:3] = Δδe, Δδa, Δδr [rad] of the actuator outputs."""
    k = offset + int(prm[S_OFF_ACT])
    for c in range(3):
        u_command[c] = actuator_output(y, k + N_ACT_STATES * c, _act_block(prm, c))


@kernel
def _laws(t, prm, disc, z, g, f, fdot, w, cmd):
    gains(z[Z_V], g)
    cmd[0] = symmetric_law(t, prm, disc, z, g, f, fdot, w)
    a, r = asymmetric_law(t, prm, disc, z, g, f, fdot, w)
    cmd[1] = a
    cmd[2] = r


@kernel
def _actuator_inputs(y, offset, prm, disc, cmd, lim, ydot, derivatives):
    """lim[0:3]: the delayed, limited commands; Padé derivatives when `derivatives`."""
    if prm[P_FCC] == 0.0:
        k = offset + int(prm[S_OFF_DELAY])
        for c in range(3):
            block = _delay_block(prm, c)
            delayed = pade_output(y, k, block, cmd[c])
            if derivatives:
                pade_derivative(y, k, block, cmd[c], ydot)
            k += int(block[0])
            lim[c] = saturate(delayed, prm[P_LIMIT])
    else:
        for c in range(3):
            lim[c] = saturate(disc[D_HELD_E + c], prm[P_LIMIT])


@inline_kernel
def _views(work):
    """The parts of the work array: (z, g, w, scratch, fdot, cmd, lim)."""
    return (work[WK_Z : WK_Z + N_Z], work[WK_G : WK_G + N_GAINS], work[WK_W : WK_W + N_W],
            work[WK_S : WK_S + N_SCRATCH], work[WK_FDOT : WK_FDOT + N_FILTERS],
            work[WK_CMD : WK_CMD + 3], work[WK_LIM : WK_LIM + 3])  # fmt: skip


@kernel
def autopilot_derivative(t, y, offset, prm, disc, meas, nav, u_command, ydot, work):
    """State derivatives of sensors, FCC filters, delays and actuators into ydot; u_command."""
    z, g, w, scratch, _, cmd, lim = _views(work)
    sensor_derivative(y, offset, prm, meas, ydot)
    if prm[P_FCC] == 0.0:
        measured_deviations(y, offset, prm, disc, meas, nav, z, scratch)
        k = offset + int(prm[S_OFF_FILT])
        _laws(t, prm, disc, z, g, y[k : k + N_FILTERS], ydot[k : k + N_FILTERS], w, cmd)
    _actuator_inputs(y, offset, prm, disc, cmd, lim, ydot, np.bool_(True))
    V0 = prm[P_Z0 + M_V]
    V = meas[M_V]
    rates = (
        prm[P_CB] * (meas[M_Q] / V - prm[P_Z0 + M_Q] / V0),
        0.5 * prm[P_B] * (meas[M_P] / V - prm[P_Z0 + M_P] / V0),
        0.5 * prm[P_B] * (meas[M_R] / V - prm[P_Z0 + M_R] / V0),
    )
    k = offset + int(prm[S_OFF_ACT])
    for c in range(3):
        block = _act_block(prm, c)
        actuator_derivative(y, k + N_ACT_STATES * c, block, lim[c], rates[c], ydot)
        u_command[c] = actuator_output(y, k + N_ACT_STATES * c, block)


@kernel
def autopilot_update(t, y, offset, prm, disc, meas, nav, work):
    """The discrete logic at the step boundary t; returns CHANGED_* bits."""
    z, g, w, scratch, fdot, cmd, _ = _views(work)
    changed = 0
    if altitude_update(t, y, offset, prm, disc, meas, scratch):
        changed |= CHANGED_DERIVATIVE
    measured_deviations(y, offset, prm, disc, meas, nav, z, scratch)
    changed |= mode_update(t, y, offset, prm, disc, meas, nav, z)
    if prm[P_FCC] != 0.0:
        Ts = prm[P_TS]
        f = disc[D_FILT : D_FILT + N_FILTERS]
        while t >= disc[D_FCC_NEXT] - 1e-9:
            _laws(t, prm, disc, z, g, f, fdot, w, cmd)
            for j in range(N_FILTERS):
                f[j] += Ts * fdot[j]
            queue_push(disc, D_QUEUE, Q_MAX, Q_WIDTH, D_Q_COUNT, disc[D_FCC_NEXT] + prm[P_TDELAY],
                       cmd)  # fmt: skip
            disc[D_FCC_NEXT] += Ts
        if queue_pop_due(disc, D_QUEUE, Q_WIDTH, D_Q_COUNT, t, disc[D_HELD_E : D_HELD_E + 3]):
            changed |= CHANGED_DERIVATIVE
    return changed


@kernel
def autopilot_signals(t, y, offset, prm, disc, meas, nav, work, sig):
    """The recorded signals (SIGNALS order) at (t, y) into sig (N_SIGNALS,)."""
    z, g, w, scratch, fdot, cmd, lim = _views(work)
    measured_deviations(y, offset, prm, disc, meas, nav, z, scratch)
    if prm[P_FCC] == 0.0:
        k = offset + int(prm[S_OFF_FILT])
        f = y[k : k + N_FILTERS]
    else:
        f = disc[D_FILT : D_FILT + N_FILTERS]
    _laws(t, prm, disc, z, g, f, fdot, w, cmd)
    _actuator_inputs(y, offset, prm, disc, cmd, lim, fdot, np.bool_(False))
    sig[SIG_SYM_MODE] = disc[D_SYM]
    sig[SIG_SYM_PHASE] = disc[D_SYM_PHASE]
    sig[SIG_ASYM_MODE] = disc[D_ASYM]
    sig[SIG_ASYM_PHASE] = disc[D_ASYM_PHASE]
    sig[SIG_LOC_CAPTURED] = disc[D_LOC_CAPT]
    sig[SIG_GS_CAPTURED] = disc[D_GS_CAPT]
    sig[SIG_NAV_CAPTURED] = disc[D_NAV_CAPT]
    sig[SIG_ALT_CAPTURED] = disc[D_ALT_CAPT]
    sig[SIG_T_SYM_CHANGE] = disc[D_T_SYM]
    sig[SIG_T_ASYM_CHANGE] = disc[D_T_ASYM]
    for c in range(N_REF):
        sig[SIG_REFERENCES + c] = reference(t, prm, disc, c)
    if int(disc[D_SYM]) == GA:  # GA flies PAH at the go-around attitude, not θ_ref
        sig[SIG_THETA_REF] = prm[P_Z0 + M_THETA] + prm[P_GA_THETA]
    sig[SIG_DTHETA_R] = w[W_DTHETA_R]
    sig[SIG_DPHI_R] = w[W_DPHI_R]
    sig[SIG_GAMMA_VOR_SEL] = w[W_GVOR]
    sig[SIG_CMD_E] = w[W_CMD_E]
    sig[SIG_CMD_A] = w[W_CMD_A]
    sig[SIG_CMD_R] = w[W_CMD_R]
    for c in range(3):
        sig[SIG_ACT_IN + c] = lim[c]
    k = offset + int(prm[S_OFF_ACT])
    for c in range(3):
        sig[SIG_DEFLECTIONS + c] = actuator_output(y, k + N_ACT_STATES * c, _act_block(prm, c))
    sig[SIG_V_MEAS] = z[Z_V]
    sig[SIG_DH_MEAS] = z[Z_DH]
    sig[SIG_DHDOT_MEAS] = z[Z_DHDOT]
