"""Encoding an `autopilot:` section for the compiled loop (spec 07 §7.7).

    enc = encode_autopilot(section, x0, u0, navaids_encoded)
    # combined state: y[offset : offset + enc.n_states] = enc.y0;  disc = enc.discrete.copy()

EncodedAutopilot carries the parameter vector, the initial continuous states and discrete
state, the state names, and the names, units and descriptions of the recorded signals
(/autopilot/<name>). All SI and radians; the initial modes are engaged (and logged) at t = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..model.constants import G0
from ..navigation.layout import (
    DME_NOISE,
    ILS_GAMMA,
    ILS_H,
    ILS_NOISE_GS,
    ILS_NOISE_LOC,
    ILS_XGS,
    ILS_XLOC,
    N_OUT,
    O_GS_DEV,
    O_LOC_DEV,
    O_QDR,
    SIGNALS_OF,
    VOR_CDI,
    VOR_COURSE,
    VOR_MODE,
    VOR_NOISE,
    VOR_SCALE,
)
from ..units import DEG
from . import actuators, delay
from .asymmetric import vor_deviation
from .kernels import N_SCRATCH, SIGNALS
from .layout import (
    ALT_AVERAGED,
    ALT_CONTINUOUS,
    ALT_QUANTISED,
    ASYM_MODES,
    ASYM_OFF,
    B_ACT,
    B_DELAY,
    B_EVENTS,
    B_PIECES,
    D_BASE,
    D_FILT,
    D_PREV_EPS,
    D_PREV_GVOR,
    D_T_ALT,
    D_T_GS,
    D_T_LOC,
    D_T_NAV,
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
    F_GS_DIFF,
    F_LOC_DIFF,
    F_NAV_LAG,
    F_NAV_WO,
    FILTERS,
    FLAG_NAMES,
    M_H,
    M_HDOT,
    M_PHI,
    M_PSI,
    M_THETA,
    M_V,
    MA_MAX,
    MEAS_NAMES,
    N_DELAY_BLOCKS,
    N_DISCRETE,
    N_FILTERS,
    N_HEADER,
    N_MEAS,
    N_REF,
    N_Z,
    P_ALS_BAND,
    P_ALS_TARGET,
    P_ALS_TAU,
    P_ALT_MODE,
    P_ASYM0,
    P_B,
    P_CB,
    P_FCC,
    P_G0,
    P_GA_LATERAL,
    P_GA_THETA,
    P_GS_THRESHOLD,
    P_HRW,
    P_ILS_ROW,
    P_LIMIT,
    P_LOC_HORIZON,
    P_LOC_THRESHOLD,
    P_MA_N,
    P_MA_TS,
    P_N_EVENTS,
    P_N_PIECES,
    P_NAV_THRESHOLD,
    P_QUANT,
    P_REF_FIXED,
    P_REF_USED,
    P_REF_VALUE,
    P_SENSORS,
    P_SIN_GS,
    P_SYM0,
    P_TDELAY,
    P_TS,
    P_VOR_CDI,
    P_VOR_COURSE,
    P_VOR_MODE,
    P_VOR_ROW,
    P_VOR_SCALE,
    P_XGS,
    P_XLOC,
    P_Z0,
    PIECE_RAMP,
    PIECE_STEP,
    PIECE_WIDTH,
    R_COURSE,
    R_H,
    R_HDOT,
    R_PHI,
    R_PSI,
    R_THETA,
    S_COUNT,
    S_OFF_ACT,
    S_OFF_DELAY,
    S_OFF_FILT,
    S_OFF_SENS,
    SRC_MEAS,
    SRC_NAV,
    SYM_MODES,
    SYM_OFF,
    UNCHANGED,
    VOLT,
)
from .modes import engage
from .schema import REFERENCE_FIELDS, AutopilotSection, check_navaids
from .sensors import measured_deviations

CHANNEL_OF = {"theta": R_THETA, "H": R_H, "Hdot": R_HDOT, "phi": R_PHI, "psi": R_PSI,
              "course": R_COURSE}  # fmt: skip
ALTITUDE_MODES = {"continuous": ALT_CONTINUOUS, "quantised": ALT_QUANTISED,
                  "averaged": ALT_AVERAGED}  # fmt: skip
SENSOR_DELAYS = (0.4, 0.4, 0.8)  # V, H, Hdot [s] (07 §7.6)
QUANTUM = 1.2192  # 4 ft [m]
MA_SAMPLES, MA_TS = 10, 0.033
BEAVER_CHORD, BEAVER_SPAN = 1.5875, 14.63


@dataclass
class EncodedAutopilot:
    """An autopilot section encoded for compiled code."""

    params: np.ndarray  # (n_params,) float64
    y0: np.ndarray  # (n_states,) initial continuous states
    discrete: np.ndarray  # (N_DISCRETE,) initial discrete state
    state_names: tuple[str, ...]
    signal_names: tuple[str, ...] = tuple(s[0] for s in SIGNALS)
    signal_units: tuple[str, ...] = tuple(s[1] for s in SIGNALS)
    signal_descriptions: tuple[str, ...] = tuple(s[2] for s in SIGNALS)
    actuator_set: int = 45
    navaids: dict[str, str] = field(default_factory=dict)  # {"ils": name, "vor": name}

    @property
    def n_states(self) -> int:
        return len(self.y0)


def climb_rate(x: np.ndarray) -> float:
    """Ḣ [m/s] of a state in still air (the kinematic equation)."""
    V, a, b, _, _, _, _, th, ph = x[:9]
    u, v, w = V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b)
    return u * math.sin(th) - v * math.sin(ph) * math.cos(th) - w * math.cos(ph) * math.cos(th)


def _nominal_nav(navaids, x0) -> np.ndarray:
    """Navigation outputs at x0 without noise: (n_aids, N_OUT)."""
    from ..navigation.signals import all_navaid_signals

    if navaids is None or len(navaids) == 0:
        return np.zeros((0, N_OUT))
    p = navaids.params.copy()
    p[:, [ILS_NOISE_LOC, ILS_NOISE_GS, VOR_NOISE, DME_NOISE]] = -1.0
    out = np.zeros((len(navaids), N_OUT))
    all_navaid_signals(0.0, x0, p, np.zeros((0, 1)), np.ones(0), np.zeros(0, np.int64), out)
    return out


def _event_row(event, navaids) -> np.ndarray:
    """The EVENT row of a scenario event (trigger, source, threshold, modes to engage)."""
    row = np.zeros(EVENT_WIDTH)
    if event.at is not None:
        row[E_TRIGGER], row[E_THRESHOLD] = EV_TIME, event.at
    else:
        c = event.when
        row[E_NOT_BEFORE] = c.not_before
        if c.captured is not None:
            row[E_TRIGGER], row[E_INDEX_A] = EV_CAPTURED, FLAG_NAMES[c.captured]
        else:
            row[E_TRIGGER] = EV_BELOW if c.below is not None else EV_ABOVE
            row[E_THRESHOLD] = c.below if c.below is not None else c.above
            if "." in c.signal:
                aid, name = c.signal.split(".", 1)
                k = navaids.names.index(aid)
                names = [s.name for s in SIGNALS_OF[navaids.kinds[k]]]
                if name not in names:
                    raise ValueError(
                        f"event condition on {c.signal!r}: {aid} has no signal {name!r} "
                        f"(allowed: {', '.join(names)})"
                    )
                row[E_SOURCE], row[E_INDEX_A], row[E_INDEX_B] = SRC_NAV, k, names.index(name)
            else:
                row[E_SOURCE], row[E_INDEX_A] = SRC_MEAS, MEAS_NAMES.index(c.signal)
    sym = next((SYM_MODES[m] for m in event.engage if m in SYM_MODES), UNCHANGED)
    asym = next((ASYM_MODES[m] for m in event.engage if m in ASYM_MODES), UNCHANGED)
    if "symmetric" in event.disengage:
        sym = SYM_OFF
    if "asymmetric" in event.disengage:
        asym = ASYM_OFF
    row[E_SYM], row[E_ASYM] = sym, asym
    return row


def _encode_hardware(head: np.ndarray, section: AutopilotSection) -> None:
    """Header: the FCC (continuous or discrete, delay), the limiters and the sensor models."""
    head[P_FCC] = 1.0 if section.fcc.type == "discrete" else 0.0
    head[P_TS] = 1.0 / section.fcc.sample_rate
    head[P_TDELAY] = section.fcc.delay
    head[P_LIMIT] = section.limit_volts * VOLT
    s = section.sensors
    head[P_SENSORS] = 1.0 if s.delays else 0.0
    head[P_ALT_MODE] = ALTITUDE_MODES[s.altitude]
    head[P_QUANT], head[P_MA_N], head[P_MA_TS] = QUANTUM, MA_SAMPLES, MA_TS


def _encode_radio(head: np.ndarray, chosen: dict[str, str], navaids) -> None:
    """Header: the rows and geometry of the ILS and the VOR the radio modes read (defaults
    without them: a 3° glideslope, antennas 300 m and 2200 m beyond the threshold)."""
    head[P_ILS_ROW] = head[P_VOR_ROW] = -1.0
    head[P_SIN_GS] = math.sin(3.0 * DEG)
    head[P_XGS], head[P_XLOC] = 300.0, 2200.0
    head[P_VOR_SCALE], head[P_VOR_CDI] = 1.0, 10.0 * DEG
    if "ils" in chosen:
        k = navaids.names.index(chosen["ils"])
        p = navaids.params[k]
        head[P_ILS_ROW] = k
        head[P_HRW] = p[ILS_H]
        head[P_SIN_GS] = math.sin(abs(p[ILS_GAMMA]))
        head[P_XGS], head[P_XLOC] = p[ILS_XGS], p[ILS_XLOC]
    elif navaids is not None and "ils" in navaids.kinds:
        head[P_ILS_ROW] = navaids.kinds.index("ils")
    if "vor" in chosen:
        k = navaids.names.index(chosen["vor"])
        p = navaids.params[k]
        head[P_VOR_ROW] = k
        head[P_VOR_SCALE], head[P_VOR_CDI] = p[VOR_SCALE], p[VOR_CDI]
        head[P_VOR_MODE], head[P_VOR_COURSE] = p[VOR_MODE], p[VOR_COURSE]


def _encode_mode_logic(head: np.ndarray, section: AutopilotSection) -> None:
    """Header: the modes at t = 0, the go-around and the capture thresholds (07 §7.7)."""
    head[P_GA_THETA] = section.go_around_pitch_deg * DEG
    head[P_GA_LATERAL] = 0.0 if section.go_around_lateral == "wings_level" else 1.0
    head[P_ALS_TAU], head[P_ALS_BAND] = section.als_capture_time, section.als_capture_band
    head[P_ALS_TARGET] = 1.0 if section.references.altitude is not None else 0.0
    head[P_GS_THRESHOLD], head[P_LOC_THRESHOLD] = 0.005, 1e-4
    head[P_LOC_HORIZON], head[P_NAV_THRESHOLD] = 10.0, 1e-4
    head[P_SYM0] = next((SYM_MODES[m] for m in section.modes if m in SYM_MODES), SYM_OFF)
    head[P_ASYM0] = next((ASYM_MODES[m] for m in section.modes if m in ASYM_MODES), ASYM_OFF)


def _encode_trim(head: np.ndarray, aircraft, x0: np.ndarray, hdot0: float) -> None:
    """Header: the aircraft's c̄ and b, g0, and the trim values z0 = [x0; Ḣ0]."""
    cbar = aircraft.cbar if aircraft is not None else BEAVER_CHORD
    span = aircraft.span if aircraft is not None else BEAVER_SPAN
    head[P_CB], head[P_B], head[P_G0] = cbar, span, G0
    head[P_Z0 : P_Z0 + 12] = x0
    head[P_Z0 + M_HDOT] = hdot0


def _encode_references(head: np.ndarray, section: AutopilotSection) -> list[tuple]:
    """Header: which channels are used and fixed (absolute values); returns the PIECE rows of
    their steps and ramps. The selected course defaults to the VOR's (header P_VOR_COURSE)."""
    pieces = []
    for name, ref in section.references.items():
        channel_name, _, factor = REFERENCE_FIELDS[name]
        c = CHANNEL_OF[channel_name]
        head[P_REF_USED + c] = 1.0
        if ref.value is not None:
            head[P_REF_FIXED + c] = 1.0
            head[P_REF_VALUE + c] = ref.value * factor
        pieces += [(c, PIECE_STEP, st.at, 0.0, st.size * factor) for st in ref.steps]
        pieces += [(c, PIECE_RAMP, r.at, r.duration, r.rate * factor) for r in ref.ramps]
    if section.references.course_deg is None or section.references.course_deg.value is None:
        head[P_REF_FIXED + R_COURSE] = 1.0
        head[P_REF_VALUE + R_COURSE] = head[P_VOR_COURSE]
    head[P_N_PIECES] = len(pieces)
    return pieces


def _delay_orders(section: AutopilotSection) -> tuple[int, int]:
    """Padé orders of the sensor delays and of the computational delay (0: none)."""
    n_sens = section.sensors.pade_order if section.sensors.delays else 0
    n_cmd = 0 if section.fcc.type == "discrete" else section.fcc.pade_order
    return n_sens, n_cmd


def _encode_delays(section: AutopilotSection) -> list[np.ndarray]:
    """The DELAYS blocks: V, H, Ḣ sensor delays, then the elevator, aileron, rudder commands."""
    n_sens, n_cmd = _delay_orders(section)
    blocks = [delay.encode_delay(T, n_sens) for T in SENSOR_DELAYS]
    blocks += [delay.encode_delay(section.fcc.delay, n_cmd) for _ in range(3)]
    assert len(blocks) == N_DELAY_BLOCKS
    return blocks


def _encode_actuators(section: AutopilotSection, speed: float) -> tuple[int, list[np.ndarray]]:
    """The actuator-and-cable set (nearest the trim speed [m/s] for `auto`) and its blocks."""
    act_set = actuators.nearest_set(speed) if section.actuators == "auto" else section.actuators
    return act_set, [actuators.encode_channel(act_set, ch) for ch in actuators.CHANNELS]


def _state_layout(head: np.ndarray, section: AutopilotSection) -> tuple[str, ...]:
    """Header S_* columns: the continuous states (sensor delays, FCC filters of the
    continuous FCC, computational delays, actuators); returns their names."""
    n_sens, n_cmd = _delay_orders(section)
    discrete_fcc = section.fcc.type == "discrete"
    names = []
    head[S_OFF_SENS] = 0
    for label in ("V", "H", "Hdot"):
        names += [f"sensor_{label}_delay{j}" for j in range(n_sens)]
    head[S_OFF_FILT] = len(names) if not discrete_fcc else -1
    if not discrete_fcc:
        names += [f"f_{name}" for name in FILTERS.names]
    head[S_OFF_DELAY] = len(names)
    for label in ("e", "a", "r"):
        names += [f"delay_{label}{j}" for j in range(n_cmd)]
    head[S_OFF_ACT] = len(names)
    for label in ("e", "a", "r"):
        names += [f"actuator_{label}{j}" for j in range(actuators.N_ACT_STATES)]
    head[S_COUNT] = len(names)
    return tuple(names)


def _parameter_vector(head, delays, acts, pieces, events) -> np.ndarray:
    """prm: the header, then the delay, actuator, reference-piece and event blocks, their
    offsets in the header's B_* columns."""
    head[P_N_EVENTS] = len(events)
    offset = N_HEADER
    head[B_DELAY] = offset
    offset += len(delays) * delay.DELAY_WIDTH
    head[B_ACT] = offset
    offset += len(acts) * actuators.ACT_WIDTH
    head[B_PIECES] = offset
    offset += len(pieces) * PIECE_WIDTH
    head[B_EVENTS] = offset
    rows = [np.array(p, dtype=np.float64) for p in pieces]
    return np.concatenate([head, *delays, *acts, *rows, *events])


def _initial_discrete(head: np.ndarray, x0: np.ndarray, hdot0: float) -> np.ndarray:
    """The discrete state before the initial engagement: no captures, the reference bases
    (absolute values where fixed, else the trim values)."""
    disc = np.zeros(N_DISCRETE)
    disc[[D_T_LOC, D_T_GS, D_T_NAV, D_T_ALT, D_PREV_EPS, D_PREV_GVOR]] = math.nan
    base = np.zeros(N_REF)
    base[[R_THETA, R_H, R_HDOT, R_PHI, R_PSI, R_COURSE]] = (
        x0[M_THETA], x0[M_H], hdot0, x0[M_PHI], x0[M_PSI], head[P_VOR_COURSE]
    )  # fmt: skip
    for c in range(N_REF):
        disc[D_BASE + c] = head[P_REF_VALUE + c] if head[P_REF_FIXED + c] else base[c]
    return disc


def _initial_filters(head, disc, nav0: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """FCC filter states at t = 0: the differentiating and VOR filters start at the radio
    deviations nav0 of x0 (noise-free), so that they start in steady state."""
    filters = np.zeros(N_FILTERS)
    if head[P_ILS_ROW] >= 0:
        k = int(head[P_ILS_ROW])
        filters[F_GS_DIFF] = nav0[k, O_GS_DEV] / DEG
        filters[F_LOC_DIFF] = nav0[k, O_LOC_DEV]
    if head[P_VOR_ROW] >= 0:
        k = int(head[P_VOR_ROW])
        filters[F_NAV_LAG] = vor_deviation(
            disc[D_BASE + R_COURSE], nav0[k, O_QDR], head[P_VOR_SCALE], head[P_VOR_CDI],
            head[P_VOR_MODE],
        )  # fmt: skip
    course = disc[D_BASE + R_COURSE]
    filters[F_NAV_WO] = (course - x0[M_PSI] + math.pi) % (2 * math.pi) - math.pi
    return filters


def _engage_initial_modes(prm, y0, disc, nav0, x0: np.ndarray, hdot0: float) -> np.ndarray:
    """Engage (and log) the modes of t = 0 as the loop would; returns the continuous states."""
    meas = np.concatenate([x0, [hdot0]])
    assert len(meas) == N_MEAS
    z = np.zeros(N_Z)
    full = np.concatenate([x0, y0])
    measured_deviations(full, 12, prm, disc, meas, nav0, z, np.zeros(N_SCRATCH))
    engage(0.0, full, 12, prm, disc, prm[P_SYM0], prm[P_ASYM0], meas, z)
    return full[12:].copy()


def encode_autopilot(
    section: AutopilotSection | dict,
    trim_state,
    trim_inputs,
    navaids_encoded=None,
    *,
    aircraft=None,
    trim_xdot=None,
) -> EncodedAutopilot:
    """Encode `section` about the trim (state x0 (12,), inputs u0 (6,)).

    navaids_encoded: fdc_cli.navigation.signals.EncodedNavaids of the scenario (None: no
    aids); its row order is the order of the `nav` array the loop passes. aircraft: for c̄ and
    b (default the Beaver's); trim_xdot: the trim derivative (Ḣ0 = xdot[11]; default the
    kinematic climb rate of x0 in still air). Raises ValueError for definitions that do not fit
    the navaids."""
    if not isinstance(section, AutopilotSection):
        section = AutopilotSection.model_validate(section)
    x0 = np.asarray(trim_state, dtype=np.float64).reshape(12)
    _ = np.asarray(trim_inputs, dtype=np.float64).reshape(6)
    kinds = {} if navaids_encoded is None else dict(zip(navaids_encoded.names,
                                                        navaids_encoded.kinds))  # fmt: skip
    chosen = check_navaids(section, kinds)
    hdot0 = float(trim_xdot[11]) if trim_xdot is not None else climb_rate(x0)

    head = np.zeros(N_HEADER)
    _encode_hardware(head, section)
    _encode_radio(head, chosen, navaids_encoded)
    _encode_mode_logic(head, section)
    _encode_trim(head, aircraft, x0, hdot0)
    pieces = _encode_references(head, section)
    events = [_event_row(e, navaids_encoded) for e in section.events]
    delays = _encode_delays(section)
    act_set, acts = _encode_actuators(section, float(x0[M_V]))
    names = _state_layout(head, section)
    prm = _parameter_vector(head, delays, acts, pieces, events)

    disc = _initial_discrete(head, x0, hdot0)
    y0 = np.zeros(len(names))
    nav0 = _nominal_nav(navaids_encoded, x0)
    filters = _initial_filters(head, disc, nav0, x0)
    if section.fcc.type == "discrete":
        disc[D_FILT : D_FILT + N_FILTERS] = filters
    else:
        k = int(head[S_OFF_FILT])
        y0[k : k + N_FILTERS] = filters
    y0 = _engage_initial_modes(prm, y0, disc, nav0, x0, hdot0)
    assert MA_MAX >= MA_SAMPLES
    return EncodedAutopilot(prm, y0, disc, names, actuator_set=act_set, navaids=chosen)
