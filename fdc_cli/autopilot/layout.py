"""The float64 vectors that carry the autopilot into compiled code (spec 07 §7.2, §7.7).

Every vector and row is described once as a `fdc_cli.layout.Layout` (named blocks); the
index constants the kernels use are derived from those descriptions (compile-time constants
for numba), never numbered by hand:

- the measurement vector `meas` (MEASUREMENTS): z = [x(1..12); Ḣ] of spec 07 §7.6, built by
  the loop from the aircraft state and its derivative (true values; the sensors act on them);
- the parameter vector `prm` (one per member): the HEADER (P_* columns), then blocks (delays,
  actuators, reference pieces, events) at offsets stored in the header (B_* columns);
- the discrete state `disc` (DISCRETE, D_* columns): modes, armed/coupled flags, capture
  times, held sensor samples, the discrete FCC's filter states and command queue, the
  mode-change log (LOG_ROW rows);
- the continuous states: a slice of the combined state y starting at `offset`, laid out by
  the S_OFF_* header columns of prm.

Mode codes per axis come from mode_table (symmetric: SYM_OFF, PAH, ALH, ALS, GS, GA;
asymmetric: ASYM_OFF, RAH, HH, NAV, LOC). A mode's phase is 0 (armed, or ALS climbing) or 1
(coupled, or ALS captured into ALH). The derived on/off vectors ymodS = [on, outer, ALH, ALS,
GS], ymodA = [on, outer, HH, NAV, LOC] (07 §7.2) are kept in disc (D_YMOD_S, D_YMOD_A).
"""

from __future__ import annotations

from ..layout import Layout
from ..model.signals import STATE_NAMES, STATES
from ..units import DEG
from .mode_table import ASYMMETRIC, SYMMETRIC, codes

VOLT = DEG  # 1 V ≙ 1° = π/180 rad (spec 07 §7.1)

# --- measurement vector (z of spec 07 §7.6) ---------------------------------------------------
MEAS_NAMES = (*STATE_NAMES, "Hdot")  # the aircraft's states, then the climb rate
MEAS_UNITS = (*(signal.units for signal in STATES), "m/s")
MEASUREMENTS = Layout(*MEAS_NAMES)
M_V = MEASUREMENTS.offset("V")
M_ALPHA = MEASUREMENTS.offset("alpha")
M_BETA = MEASUREMENTS.offset("beta")
M_P = MEASUREMENTS.offset("p")
M_Q = MEASUREMENTS.offset("q")
M_R = MEASUREMENTS.offset("r")
M_PSI = MEASUREMENTS.offset("psi")
M_THETA = MEASUREMENTS.offset("theta")
M_PHI = MEASUREMENTS.offset("phi")
M_XE = MEASUREMENTS.offset("xe")
M_YE = MEASUREMENTS.offset("ye")
M_H = MEASUREMENTS.offset("H")
M_HDOT = MEASUREMENTS.offset("Hdot")
N_MEAS = MEASUREMENTS.size

# --- modes (mode_table) ----------------------------------------------------------------------
SYM_MODES = codes(SYMMETRIC)  # {name or alias: code}, the modes a scenario can engage
ASYM_MODES = codes(ASYMMETRIC)
SYM_NAMES = tuple(m.name for m in SYMMETRIC)  # by code
ASYM_NAMES = tuple(m.name for m in ASYMMETRIC)
SYM_OFF = SYM_NAMES.index("off")
PAH, ALH, ALS, GS, GA = (SYM_MODES[m] for m in ("PAH", "ALH", "ALS", "GS", "GA"))
ASYM_OFF = ASYM_NAMES.index("off")
RAH, HH, NAV, LOC = (ASYM_MODES[m] for m in ("RAH", "HH", "NAV", "LOC"))
UNCHANGED = -1.0  # event column value: leave the axis as it is

#: the on/off vectors ymodS, ymodA: axis on, outer loop on, then one flag per outer loop
YMOD_S = Layout("on", "outer", "ALH", "ALS", "GS")
YMOD_A = Layout("on", "outer", "HH", "NAV", "LOC")
N_YMOD_S, N_YMOD_A = YMOD_S.size, YMOD_A.size

# --- reference channels (absolute values, SI/rad) ---------------------------------------------
REF_NAMES = ("theta_ref", "H_ref", "Hdot_ref", "phi_ref", "psi_ref", "course_ref")
REF_UNITS = ("rad", "m", "m/s", "rad", "rad", "rad")
REFERENCES = Layout(*REF_NAMES)
R_THETA = REFERENCES.offset("theta_ref")
R_H = REFERENCES.offset("H_ref")
R_HDOT = REFERENCES.offset("Hdot_ref")
R_PHI = REFERENCES.offset("phi_ref")
R_PSI = REFERENCES.offset("psi_ref")
R_COURSE = REFERENCES.offset("course_ref")
N_REF = REFERENCES.size

#: reference piece row (references.py): channel R_*, kind PIECE_*, start time [s], duration
#: [s] (ramps), size (steps) or rate (ramps) in SI per second
PIECE = Layout("channel", "kind", "start", "duration", "size")
PC_CHANNEL = PIECE.offset("channel")
PC_KIND = PIECE.offset("kind")
PC_START = PIECE.offset("start")
PC_DURATION = PIECE.offset("duration")
PC_SIZE = PIECE.offset("size")
PIECE_WIDTH = PIECE.size
PIECE_STEP, PIECE_RAMP = 0, 1

# --- events ----------------------------------------------------------------------------------
#: event row (modes.py): trigger EV_*, source SRC_*, indices a and b of the source, threshold
#: (or the time of an EV_TIME event), not-before time, symmetric and asymmetric mode to engage
#: (or UNCHANGED)
EVENT = Layout("trigger", "source", "index_a", "index_b", "threshold", "not_before", "sym",
               "asym")  # fmt: skip
E_TRIGGER = EVENT.offset("trigger")
E_SOURCE = EVENT.offset("source")
E_INDEX_A = EVENT.offset("index_a")
E_INDEX_B = EVENT.offset("index_b")
E_THRESHOLD = EVENT.offset("threshold")
E_NOT_BEFORE = EVENT.offset("not_before")
E_SYM = EVENT.offset("sym")
E_ASYM = EVENT.offset("asym")
EVENT_WIDTH = EVENT.size
EV_TIME, EV_BELOW, EV_ABOVE, EV_CAPTURED = 0, 1, 2, 3
SRC_MEAS, SRC_NAV, SRC_FLAG = 0, 1, 2
FLAG_LOC, FLAG_GS, FLAG_NAV, FLAG_ALT = 0, 1, 2, 3
FLAG_NAMES = {"LOC": FLAG_LOC, "GS": FLAG_GS, "NAV": FLAG_NAV, "ALT": FLAG_ALT}
MAX_EVENTS = 32

# --- sensor altitude processing (spec 07 §7.6) -----------------------------------------------
ALT_CONTINUOUS, ALT_QUANTISED, ALT_AVERAGED = 0, 1, 2
MA_MAX = 32  # longest moving average

# --- parameter header -------------------------------------------------------------------------
HEADER = Layout(
    "fcc",  # 0 continuous, 1 discrete
    "ts",  # discrete FCC sample time [s]
    "tdelay",  # computational delay [s] (0.03)
    "limit",  # command limiter [rad] (10 V)
    "sensors",  # 1: APILOT3 sensor delays on V, H, Hdot
    "alt_mode",  # ALT_* altitude processing
    "quant",  # altitude quantum [m] (4 ft)
    "ma_n",  # moving-average length [samples]
    "ma_ts",  # moving-average sample time [s]
    "ils_row",  # row of the ILS in the navigation output (-1: none)
    "vor_row",  # row of the VOR (-1: none)
    "hrw",  # threshold elevation [m]
    "sin_gs",  # sin|γgs|
    "xgs",  # glideslope antenna distance x_gs [m]
    "xloc",  # localizer antenna distance x_loc [m]
    "vor_scale",  # VOR scale factor 1 + e/100
    "vor_cdi",  # CDI limit [rad]
    "vor_mode",  # 0 radial, 1 course
    "vor_course",  # the VOR's course datum [rad] (default selected course)
    "ga_theta",  # go-around pitch attitude above trim [rad]
    "ga_lateral",  # 0 wings level, 1 heading hold of the heading at engagement
    "als_tau",  # ALS capture: |H_sel - H| < |Hdot| * tau
    "als_band",  # ALS capture: minimum band [m]
    "als_target",  # 1: ALS flies toward the altitude reference; 0: rate hold (FDC)
    "gs_threshold",  # GS capture |eps| [deg] (0.005)
    "loc_threshold",  # LOC prediction threshold [rad] (1e-4)
    "loc_horizon",  # LOC prediction horizon [s] (10)
    "nav_threshold",  # NAV capture |Gamma| [rad] (1e-4)
    "cb",  # chord cbar [m]
    "b",  # span b [m]
    "g0",  # standard gravity [m/s²]
    "n_pieces",  # number of reference pieces
    "n_events",  # number of events
    "sym0",  # symmetric mode at t = 0
    "asym0",  # asymmetric mode at t = 0
    "s_off_sens",  # continuous-state offsets (relative to `offset`): sensor delays
    "s_off_filt",  # FCC filter states (continuous FCC only; -1: in disc)
    "s_off_delay",  # computational-delay Padé states (continuous FCC only)
    "s_off_act",  # actuator states
    "s_count",  # number of continuous states
    "b_delay",  # offset in prm of the delay blocks
    "b_act",  # offset in prm of the actuator blocks
    "b_pieces",  # offset in prm of the reference pieces
    "b_events",  # offset in prm of the events
    ("z0", N_MEAS),  # trim state (12) and Hdot0
    ("ref_fixed", N_REF),  # 1: the channel has an absolute value (never synced)
    ("ref_value", N_REF),  # absolute values (used when fixed)
    ("ref_used", N_REF),  # 1: the scenario defines the channel
)
P_FCC = HEADER.offset("fcc")
P_TS = HEADER.offset("ts")
P_TDELAY = HEADER.offset("tdelay")
P_LIMIT = HEADER.offset("limit")
P_SENSORS = HEADER.offset("sensors")
P_ALT_MODE = HEADER.offset("alt_mode")
P_QUANT = HEADER.offset("quant")
P_MA_N = HEADER.offset("ma_n")
P_MA_TS = HEADER.offset("ma_ts")
P_ILS_ROW = HEADER.offset("ils_row")
P_VOR_ROW = HEADER.offset("vor_row")
P_HRW = HEADER.offset("hrw")
P_SIN_GS = HEADER.offset("sin_gs")
P_XGS = HEADER.offset("xgs")
P_XLOC = HEADER.offset("xloc")
P_VOR_SCALE = HEADER.offset("vor_scale")
P_VOR_CDI = HEADER.offset("vor_cdi")
P_VOR_MODE = HEADER.offset("vor_mode")
P_VOR_COURSE = HEADER.offset("vor_course")
P_GA_THETA = HEADER.offset("ga_theta")
P_GA_LATERAL = HEADER.offset("ga_lateral")
P_ALS_TAU = HEADER.offset("als_tau")
P_ALS_BAND = HEADER.offset("als_band")
P_ALS_TARGET = HEADER.offset("als_target")
P_GS_THRESHOLD = HEADER.offset("gs_threshold")
P_LOC_THRESHOLD = HEADER.offset("loc_threshold")
P_LOC_HORIZON = HEADER.offset("loc_horizon")
P_NAV_THRESHOLD = HEADER.offset("nav_threshold")
P_CB = HEADER.offset("cb")
P_B = HEADER.offset("b")
P_G0 = HEADER.offset("g0")
P_N_PIECES = HEADER.offset("n_pieces")
P_N_EVENTS = HEADER.offset("n_events")
P_SYM0 = HEADER.offset("sym0")
P_ASYM0 = HEADER.offset("asym0")
S_OFF_SENS = HEADER.offset("s_off_sens")
S_OFF_FILT = HEADER.offset("s_off_filt")
S_OFF_DELAY = HEADER.offset("s_off_delay")
S_OFF_ACT = HEADER.offset("s_off_act")
S_COUNT = HEADER.offset("s_count")
B_DELAY = HEADER.offset("b_delay")
B_ACT = HEADER.offset("b_act")
B_PIECES = HEADER.offset("b_pieces")
B_EVENTS = HEADER.offset("b_events")
P_Z0 = HEADER.offset("z0")
P_REF_FIXED = HEADER.offset("ref_fixed")
P_REF_VALUE = HEADER.offset("ref_value")
P_REF_USED = HEADER.offset("ref_used")
N_HEADER = HEADER.size

#: delay blocks (delay.py): V, H, Hdot sensor delays, then elevator, aileron, rudder
DELAYS = Layout("V", "H", "Hdot", "e", "a", "r")
DL_V, DL_H, DL_HDOT = DELAYS.offset("V"), DELAYS.offset("H"), DELAYS.offset("Hdot")
DL_E, DL_A, DL_R = DELAYS.offset("e"), DELAYS.offset("a"), DELAYS.offset("r")
N_DELAY_BLOCKS = DELAYS.size

# --- FCC filter states (symmetric.py, asymmetric.py; state names f_<block>) ------------------
FILTERS = Layout("als", "washout", "i_theta", "gs_diff", "i_phi", "nav_lag", "nav_washout",
                 "loc_diff")  # fmt: skip
F_ALS = FILTERS.offset("als")
F_WASHOUT = FILTERS.offset("washout")
F_I_THETA = FILTERS.offset("i_theta")
F_GS_DIFF = FILTERS.offset("gs_diff")
F_I_PHI = FILTERS.offset("i_phi")
F_NAV_LAG = FILTERS.offset("nav_lag")
F_NAV_WO = FILTERS.offset("nav_washout")
F_LOC_DIFF = FILTERS.offset("loc_diff")
N_FILTERS = FILTERS.size

# --- measured deviations passed to the laws (sensors.py) ------------------------------------
DEVIATIONS = Layout(
    "V", "dH", "dHdot", "dtheta", "dphi", "dpsi", "p", "q", "r", "theta", "phi", "H",
    "eps_deg", "gloc", "gvor", "qdr", "Hf", "ils_ok", "vor_ok",
    "loc_live",  # 1 while the localizer current is below full scale (off the stop)
)  # fmt: skip
Z_V = DEVIATIONS.offset("V")
Z_DH = DEVIATIONS.offset("dH")
Z_DHDOT = DEVIATIONS.offset("dHdot")
Z_DTHETA = DEVIATIONS.offset("dtheta")
Z_DPHI = DEVIATIONS.offset("dphi")
Z_DPSI = DEVIATIONS.offset("dpsi")
Z_P = DEVIATIONS.offset("p")
Z_Q = DEVIATIONS.offset("q")
Z_R = DEVIATIONS.offset("r")
Z_THETA = DEVIATIONS.offset("theta")
Z_PHI = DEVIATIONS.offset("phi")
Z_H = DEVIATIONS.offset("H")
Z_EPS_DEG = DEVIATIONS.offset("eps_deg")
Z_GLOC = DEVIATIONS.offset("gloc")
Z_GVOR = DEVIATIONS.offset("gvor")
Z_QDR = DEVIATIONS.offset("qdr")
Z_HF = DEVIATIONS.offset("Hf")
Z_ILS_OK = DEVIATIONS.offset("ils_ok")
Z_VOR_OK = DEVIATIONS.offset("vor_ok")
Z_LOC_LIVE = DEVIATIONS.offset("loc_live")
N_Z = DEVIATIONS.size

# --- law outputs (w of the laws) -------------------------------------------------------------
LAW_OUTPUTS = Layout("dtheta_r", "dphi_r", "cmd_e", "cmd_a", "cmd_r", "u_alh", "u_als", "u_gs",
                     "u_hh", "u_nav", "u_loc", "gvor")  # fmt: skip
W_DTHETA_R = LAW_OUTPUTS.offset("dtheta_r")
W_DPHI_R = LAW_OUTPUTS.offset("dphi_r")
W_CMD_E = LAW_OUTPUTS.offset("cmd_e")
W_CMD_A = LAW_OUTPUTS.offset("cmd_a")
W_CMD_R = LAW_OUTPUTS.offset("cmd_r")
W_U_ALH = LAW_OUTPUTS.offset("u_alh")
W_U_ALS = LAW_OUTPUTS.offset("u_als")
W_U_GS = LAW_OUTPUTS.offset("u_gs")
W_U_HH = LAW_OUTPUTS.offset("u_hh")
W_U_NAV = LAW_OUTPUTS.offset("u_nav")
W_U_LOC = LAW_OUTPUTS.offset("u_loc")
W_GVOR = LAW_OUTPUTS.offset("gvor")
N_W = LAW_OUTPUTS.size

# --- discrete state ---------------------------------------------------------------------------
Q_MAX = 16  # command queue capacity (entries of QUEUE_ROW)
QUEUE_ROW = Layout("time", ("commands", 3))  # effective time, elevator, aileron, rudder command
Q_WIDTH = QUEUE_ROW.size
LOG_MAX = 64
LOG_ROW = Layout("time", "sym", "sym_phase", "asym", "asym_phase")  # one mode-change entry
L_TIME = LOG_ROW.offset("time")
L_SYM = LOG_ROW.offset("sym")
L_SYM_PHASE = LOG_ROW.offset("sym_phase")
L_ASYM = LOG_ROW.offset("asym")
L_ASYM_PHASE = LOG_ROW.offset("asym_phase")
LOG_WIDTH = LOG_ROW.size

DISCRETE = Layout(
    "sym",  # symmetric mode code
    "sym_phase",  # 0 armed / ALS climbing, 1 coupled / ALS captured
    "asym",
    "asym_phase",
    "wings_level",  # 1: RAH holds phi = 0 (go-around lateral part)
    "loc_capt",  # capture flags (latched while the mode stays engaged)
    "gs_capt",
    "nav_capt",
    "alt_capt",
    "t_loc",  # capture times (nan: not captured)
    "t_gs",
    "t_nav",
    "t_alt",
    "t_sym",  # time of the last symmetric / asymmetric mode change
    "t_asym",
    "prev_eps",  # previous GS deviation [deg] (crossing detection; nan: none)
    "prev_gvor",  # previous VOR deviation [rad]
    "h_held",  # held altitude deviation sample (quantised / averaged)
    "ma_next",  # next moving-average sample time
    "ma_count",  # samples in the moving-average buffer
    "ma_pos",  # next write position
    "fcc_next",  # next discrete-FCC sample time
    "q_count",  # entries in the command queue
    ("held", 3),  # elevator, aileron, rudder command held at the actuator inputs (discrete
    #               FCC), before limiting
    "log_count",  # mode-change log entries
    "init",  # 1 after the first update
    ("ymod_s", N_YMOD_S),  # ymodS flags
    ("ymod_a", N_YMOD_A),  # ymodA flags
    ("base", N_REF),  # reference bases (absolute)
    ("event_done", MAX_EVENTS),  # 1: the event has fired
    ("ma_buf", MA_MAX),  # moving-average samples
    ("filt", N_FILTERS),  # filter states of the discrete FCC
    ("queue", Q_MAX * Q_WIDTH),  # command queue
    ("log", LOG_MAX * LOG_WIDTH),  # mode-change log
)
D_SYM = DISCRETE.offset("sym")
D_SYM_PHASE = DISCRETE.offset("sym_phase")
D_ASYM = DISCRETE.offset("asym")
D_ASYM_PHASE = DISCRETE.offset("asym_phase")
D_WINGS_LEVEL = DISCRETE.offset("wings_level")
D_LOC_CAPT = DISCRETE.offset("loc_capt")
D_GS_CAPT = DISCRETE.offset("gs_capt")
D_NAV_CAPT = DISCRETE.offset("nav_capt")
D_ALT_CAPT = DISCRETE.offset("alt_capt")
D_T_LOC = DISCRETE.offset("t_loc")
D_T_GS = DISCRETE.offset("t_gs")
D_T_NAV = DISCRETE.offset("t_nav")
D_T_ALT = DISCRETE.offset("t_alt")
D_T_SYM = DISCRETE.offset("t_sym")
D_T_ASYM = DISCRETE.offset("t_asym")
D_PREV_EPS = DISCRETE.offset("prev_eps")
D_PREV_GVOR = DISCRETE.offset("prev_gvor")
D_H_HELD = DISCRETE.offset("h_held")
D_MA_NEXT = DISCRETE.offset("ma_next")
D_MA_COUNT = DISCRETE.offset("ma_count")
D_MA_POS = DISCRETE.offset("ma_pos")
D_FCC_NEXT = DISCRETE.offset("fcc_next")
D_Q_COUNT = DISCRETE.offset("q_count")
D_HELD_E = DISCRETE.offset("held")  # then aileron, rudder
D_LOG_COUNT = DISCRETE.offset("log_count")
D_INIT = DISCRETE.offset("init")
D_YMOD_S = DISCRETE.offset("ymod_s")
D_YMOD_A = DISCRETE.offset("ymod_a")
D_BASE = DISCRETE.offset("base")
D_EVENT_DONE = DISCRETE.offset("event_done")
D_MA_BUF = DISCRETE.offset("ma_buf")
D_FILT = DISCRETE.offset("filt")
D_QUEUE = DISCRETE.offset("queue")
D_LOG = DISCRETE.offset("log")
N_DISCRETE = DISCRETE.size

# the ymod flags in disc
D_YS_ON = D_YMOD_S + YMOD_S.offset("on")
D_YS_OUTER = D_YMOD_S + YMOD_S.offset("outer")
D_YS_ALH = D_YMOD_S + YMOD_S.offset("ALH")
D_YS_ALS = D_YMOD_S + YMOD_S.offset("ALS")
D_YS_GS = D_YMOD_S + YMOD_S.offset("GS")
D_YA_ON = D_YMOD_A + YMOD_A.offset("on")
D_YA_OUTER = D_YMOD_A + YMOD_A.offset("outer")
D_YA_HH = D_YMOD_A + YMOD_A.offset("HH")
D_YA_NAV = D_YMOD_A + YMOD_A.offset("NAV")
D_YA_LOC = D_YMOD_A + YMOD_A.offset("LOC")

# update() return bits
CHANGED_DERIVATIVE = 1  # something that the derivative reads changed: re-evaluate f(t_k)
CHANGED_MODE = 2  # a mode or phase changed (logged)
