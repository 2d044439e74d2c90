"""The float64 vectors that carry the autopilot into compiled code (spec 07 §7.2, §7.7).

Four vectors, each with named index constants:

- the measurement vector `meas` (N_MEAS), built by the loop from the aircraft state and its
  derivative: z = [x(1..12); Ḣ] of spec 07 §7.6 (true values; the sensor models act on them);
- the parameter vector `prm` (float64, one per member): a header of P_* columns, then blocks
  (delays, actuators, reference pieces, events) at offsets stored in the header;
- the discrete state `disc` (D_* columns): modes, armed/coupled flags, capture times, held
  sensor samples, the discrete FCC's filter states and command queue, the mode-change log;
- the continuous states: a slice of the combined state y starting at `offset`, laid out by
  the S_OFF_* header columns of prm.

Mode codes per axis (spec 07 §7.2; GA from 07 §7.7):
  symmetric:  SYM_OFF, PAH, ALH, ALS, GS, GA
  asymmetric: ASYM_OFF, RAH, HH, NAV, LOC
A mode's phase is 0 (armed, or ALS climbing) or 1 (coupled, or ALS captured into ALH).
The derived on/off vectors ymodS = [on, outer, ALH, ALS, GS], ymodA = [on, outer, HH, NAV,
LOC] (07 §7.2) are kept in disc (D_YMOD_S, D_YMOD_A) for the laws.
"""

from __future__ import annotations

import math

DEG = math.pi / 180.0
VOLT = DEG  # 1 V ≙ 1° = π/180 rad (spec 07 §7.1)

# --- measurement vector (z of spec 07 §7.6) ---------------------------------------------------
M_V, M_ALPHA, M_BETA, M_P, M_Q, M_R, M_PSI, M_THETA, M_PHI, M_XE, M_YE, M_H, M_HDOT = range(13)
N_MEAS = 13
MEAS_NAMES = ("V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi", "xe", "ye", "H", "Hdot")
MEAS_UNITS = ("m/s", "rad", "rad", "rad/s", "rad/s", "rad/s", "rad", "rad", "rad", "m", "m", "m",
              "m/s")  # fmt: skip

# --- modes -----------------------------------------------------------------------------------
SYM_OFF, PAH, ALH, ALS, GS, GA = 0, 1, 2, 3, 4, 5
ASYM_OFF, RAH, HH, NAV, LOC = 0, 1, 2, 3, 4
SYM_MODES = {"PAH": PAH, "ALH": ALH, "ALS": ALS, "GS": GS, "GA": GA}
ASYM_MODES = {"RAH": RAH, "HH": HH, "HS": HH, "NAV": NAV, "LOC": LOC}
SYM_NAMES = ("off", "PAH", "ALH", "ALS", "GS", "GA")
ASYM_NAMES = ("off", "RAH", "HH", "NAV", "LOC")
UNCHANGED = -1.0  # event column value: leave the axis as it is

# --- reference channels (absolute values, SI/rad) ---------------------------------------------
R_THETA, R_H, R_HDOT, R_PHI, R_PSI, R_COURSE = range(6)
N_REF = 6
REF_NAMES = ("theta_ref", "H_ref", "Hdot_ref", "phi_ref", "psi_ref", "course_ref")
REF_UNITS = ("rad", "m", "m/s", "rad", "rad", "rad")
#: reference piece row: channel, kind (PIECE_*), start time, duration (ramps), size or rate
PIECE_STEP, PIECE_RAMP = 0, 1
PIECE_WIDTH = 5

# --- events ----------------------------------------------------------------------------------
#: event row: trigger (EV_*), source (SRC_*), index a, index b, threshold, not-before time,
#: symmetric mode (or UNCHANGED), asymmetric mode (or UNCHANGED)
EV_TIME, EV_BELOW, EV_ABOVE, EV_CAPTURED = 0, 1, 2, 3
SRC_MEAS, SRC_NAV, SRC_FLAG = 0, 1, 2
FLAG_LOC, FLAG_GS, FLAG_NAV, FLAG_ALT = 0, 1, 2, 3
FLAG_NAMES = {"LOC": FLAG_LOC, "GS": FLAG_GS, "NAV": FLAG_NAV, "ALT": FLAG_ALT}
EVENT_WIDTH = 8
MAX_EVENTS = 32

# --- sensor altitude processing (spec 07 §7.6) -----------------------------------------------
ALT_CONTINUOUS, ALT_QUANTISED, ALT_AVERAGED = 0, 1, 2
MA_MAX = 32  # longest moving average

# --- parameter header -------------------------------------------------------------------------
(
    P_FCC,  # 0 continuous, 1 discrete
    P_TS,  # discrete FCC sample time [s]
    P_TDELAY,  # computational delay [s] (0.03)
    P_LIMIT,  # command limiter [rad] (10 V)
    P_SENSORS,  # 1: APILOT3 sensor delays on V, H, Hdot
    P_ALT_MODE,  # ALT_* altitude processing
    P_QUANT,  # altitude quantum [m] (4 ft)
    P_MA_N,  # moving-average length [samples]
    P_MA_TS,  # moving-average sample time [s]
    P_ILS_ROW,  # row of the ILS in the navigation output (-1: none)
    P_VOR_ROW,  # row of the VOR (-1: none)
    P_HRW,  # threshold elevation [m]
    P_SIN_GS,  # sin|γgs|
    P_XGS,  # glideslope antenna distance x_gs [m]
    P_XLOC,  # localizer antenna distance x_loc [m]
    P_VOR_SCALE,  # VOR scale factor 1 + e/100
    P_VOR_CDI,  # CDI limit [rad]
    P_VOR_MODE,  # 0 radial, 1 course
    P_VOR_COURSE,  # the VOR's course datum [rad] (default selected course)
    P_GA_THETA,  # go-around pitch attitude above trim [rad]
    P_GA_LATERAL,  # 0 wings level, 1 heading hold of the heading at engagement
    P_ALS_TAU,  # ALS capture: |H_sel - H| < |Hdot| * tau
    P_ALS_BAND,  # ALS capture: minimum band [m]
    P_ALS_TARGET,  # 1: ALS flies toward the altitude reference; 0: rate hold (FDC)
    P_GS_THRESHOLD,  # GS capture |eps| [deg] (0.005)
    P_LOC_THRESHOLD,  # LOC prediction threshold [rad] (1e-4)
    P_LOC_HORIZON,  # LOC prediction horizon [s] (10)
    P_NAV_THRESHOLD,  # NAV capture |Gamma| [rad] (1e-4)
    P_CB,  # chord cbar [m]
    P_B,  # span b [m]
    P_G0,  # standard gravity [m/s²]
    P_N_PIECES,  # number of reference pieces
    P_N_EVENTS,  # number of events
    P_SYM0,  # symmetric mode at t = 0
    P_ASYM0,  # asymmetric mode at t = 0
    S_OFF_SENS,  # continuous-state offsets (relative to `offset`)
    S_OFF_FILT,  # FCC filter states (continuous FCC only; -1: in disc)
    S_OFF_DELAY,  # computational-delay Padé states (continuous FCC only)
    S_OFF_ACT,  # actuator states
    S_COUNT,  # number of continuous states
    B_DELAY,  # offset in prm of the delay blocks
    B_ACT,  # offset in prm of the actuator blocks
    B_PIECES,  # offset in prm of the reference pieces
    B_EVENTS,  # offset in prm of the events
) = range(44)
P_Z0 = 44  # z0: trim state (12) and Hdot0 (13 values)
P_REF_FIXED = P_Z0 + N_MEAS  # N_REF flags: 1 = the channel has an absolute value (never synced)
P_REF_VALUE = P_REF_FIXED + N_REF  # N_REF absolute values (used when fixed)
P_REF_USED = P_REF_VALUE + N_REF  # N_REF flags: 1 = the scenario defines the channel
N_HEADER = P_REF_USED + N_REF

# delay blocks (delay.py): V, H, Hdot sensor delays, then elevator, aileron, rudder
DL_V, DL_H, DL_HDOT, DL_E, DL_A, DL_R = range(6)
N_DELAY_BLOCKS = 6

# --- FCC filter states (symmetric.py, asymmetric.py) ----------------------------------------
F_ALS, F_WASHOUT, F_I_THETA, F_GS_DIFF, F_I_PHI, F_NAV_LAG, F_NAV_WO, F_LOC_DIFF = range(8)
N_FILTERS = 8

# --- measured deviations passed to the laws (sensors.py) ------------------------------------
(Z_V, Z_DH, Z_DHDOT, Z_DTHETA, Z_DPHI, Z_DPSI, Z_P, Z_Q, Z_R, Z_THETA, Z_PHI, Z_H,
 Z_EPS_DEG, Z_GLOC, Z_GVOR, Z_QDR, Z_HF, Z_ILS_OK, Z_VOR_OK, Z_LOC_LIVE) = range(20)  # fmt: skip
N_Z = 20  # Z_LOC_LIVE: 1 while the localizer current is below full scale (off the stop)

# --- law outputs (sig of the laws) -----------------------------------------------------------
(W_DTHETA_R, W_DPHI_R, W_CMD_E, W_CMD_A, W_CMD_R, W_U_ALH, W_U_ALS, W_U_GS, W_U_HH, W_U_NAV,
 W_U_LOC, W_GVOR) = range(12)  # fmt: skip
N_W = 12

# --- discrete state ---------------------------------------------------------------------------
(
    D_SYM,  # symmetric mode code
    D_SYM_PHASE,  # 0 armed / ALS climbing, 1 coupled / ALS captured
    D_ASYM,
    D_ASYM_PHASE,
    D_WINGS_LEVEL,  # 1: RAH holds phi = 0 (go-around lateral part)
    D_LOC_CAPT,  # capture flags (latched while the mode stays engaged)
    D_GS_CAPT,
    D_NAV_CAPT,
    D_ALT_CAPT,
    D_T_LOC,  # capture times (nan: not captured)
    D_T_GS,
    D_T_NAV,
    D_T_ALT,
    D_T_SYM,  # time of the last symmetric / asymmetric mode change
    D_T_ASYM,
    D_PREV_EPS,  # previous GS deviation [deg] (crossing detection; nan: none)
    D_PREV_GVOR,  # previous VOR deviation [rad]
    D_H_HELD,  # held altitude deviation sample (quantised / averaged)
    D_MA_NEXT,  # next moving-average sample time
    D_MA_COUNT,  # samples in the moving-average buffer
    D_MA_POS,  # next write position
    D_FCC_NEXT,  # next discrete-FCC sample time
    D_Q_COUNT,  # entries in the command queue
    D_HELD_E,  # command held at the actuator inputs (discrete FCC), before limiting
    D_HELD_A,
    D_HELD_R,
    D_LOG_COUNT,  # mode-change log entries
    D_INIT,  # 1 after the first update
) = range(28)
D_YMOD_S = 28  # 5 flags
D_YMOD_A = 33  # 5 flags
D_BASE = 38  # N_REF reference bases (absolute)
D_EVENT_DONE = D_BASE + N_REF  # MAX_EVENTS flags
D_MA_BUF = D_EVENT_DONE + MAX_EVENTS  # MA_MAX samples
D_FILT = D_MA_BUF + MA_MAX  # N_FILTERS filter states of the discrete FCC
Q_MAX = 16  # command queue capacity (entries of Q_WIDTH)
Q_WIDTH = 4  # effective time, elevator, aileron, rudder command
D_QUEUE = D_FILT + N_FILTERS
LOG_MAX = 64
LOG_WIDTH = 5  # time, symmetric mode, phase, asymmetric mode, phase
D_LOG = D_QUEUE + Q_MAX * Q_WIDTH
N_DISCRETE = D_LOG + LOG_MAX * LOG_WIDTH

# update() return bits
CHANGED_DERIVATIVE = 1  # something that the derivative reads changed: re-evaluate f(t_k)
CHANGED_MODE = 2  # a mode or phase changed (logged)
