"""Encoding a `navaids:` section into parameter vectors, and evaluating every aid's signals.

    encoded = encode_navaids(section, x0)             # positions resolved from the initial state
    table = noise_sequences(encoded, seed, duration, sample_time=step)
    nav = navigation_signals(encoded, time, X, seed)  # {aid: {signal: (n,) or (N, n) array}}
    signal_info(encoded)[aid]                         # NavSignal(name, units, description, flag)

Inside a compiled loop: `all_navaid_signals(t, x, encoded.params, table.values, table.dt,
table.count, out)` fills out (n_aids, N_OUT) for the state x (12,), one row per aid in the order
of encoded.names; or `navaid_signals(...)` for one aid (one row of params).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import UsageError
from ..model._jit import kernel
from ..seeds import member_seeds
from ..units import DEG, FT, NM
from .dme import dme_signals
from .ils import category_errors, ils_signals, sensitivities
from .layout import (
    DME,
    DME_BIAS,
    DME_H,
    DME_NOISE,
    DME_RANGE,
    DME_X,
    DME_Y,
    ILS,
    ILS_COS,
    ILS_DGS,
    ILS_DLOC,
    ILS_GAMMA,
    ILS_H,
    ILS_KGS,
    ILS_KLOC,
    ILS_NOISE_GS,
    ILS_NOISE_LOC,
    ILS_PSI,
    ILS_SGS,
    ILS_SIN,
    ILS_SLOC,
    ILS_X,
    ILS_XGS,
    ILS_XLOC,
    ILS_Y,
    ILS_YGS,
    N_OUT,
    N_PARAMS,
    P_TYPE,
    SIGNALS_OF,
    TYPE_CODES,
    VOR,
    VOR_BIAS,
    VOR_CDI,
    VOR_CONE,
    VOR_COURSE,
    VOR_H,
    VOR_MODE,
    VOR_NOISE,
    VOR_SCALE,
    VOR_SIGNALS,
    VOR_X,
    VOR_Y,
    VORDME,
    NavSignal,
)
from .navaids import DMEDefinition, ILSDefinition, NavaidsSection, StationPlacement
from .noise import (
    COMPONENT_DME,
    COMPONENT_GS,
    COMPONENT_LOC,
    COMPONENT_VOR,
    DEFAULT_SAMPLE_TIME,
    NASA_GS,
    NASA_LOC,
    NoiseFilter,
    NoiseTable,
    agard_filter,
    markov_filter,
    noise_at,
    noise_sequence,
    samples_for,
    stream_seed,
)
from .vor import MODES, vor_signals

N_VOR = len(VOR_SIGNALS)


@dataclass(frozen=True)
class NoiseChannel:
    """One noise stream: which aid and component, its filter and sample time (None: default)."""

    aid: str
    component: int
    filter: NoiseFilter
    sample_time: float | None


@dataclass
class EncodedNavaids:
    """A navaids section encoded for compiled code (positions resolved for one initial state)."""

    names: tuple[str, ...]
    kinds: tuple[str, ...]  # "ils", "vor", "dme", "vordme"
    params: np.ndarray  # (n_aids, N_PARAMS), layout.* columns
    channels: tuple[NoiseChannel, ...]  # row k of a noise table is channels[k]

    def row(self, name: str) -> np.ndarray:
        return self.params[self.names.index(name)]

    def __len__(self) -> int:
        return len(self.names)


def noise_channels(section: NavaidsSection) -> tuple[NoiseChannel, ...]:
    """The noise streams of a section, in a fixed order (aids in order, components LOC, GS,
    VOR, DME)."""
    channels = []
    for name, aid in section.items():
        if isinstance(aid, ILSDefinition) and aid.noise is not None:
            n = aid.noise
            for component, model, sigma, length in (
                (COMPONENT_LOC, n.localizer, n.localizer_sigma_ua, n.localizer_scale_length),
                (COMPONENT_GS, n.glideslope, n.glideslope_sigma_ua, n.glideslope_scale_length),
            ):
                if model == "agard":
                    f = agard_filter(sigma, length, n.speed)
                elif model == "nasa":
                    f = NASA_LOC if component == COMPONENT_LOC else NASA_GS
                else:
                    continue
                channels.append(NoiseChannel(name, component, f, n.sample_time))
        if aid.type in ("vor", "vordme") and aid.noise is not None:
            f = markov_filter(aid.noise.sigma_deg * DEG, aid.noise.time_constant, "rad")
            channels.append(NoiseChannel(name, COMPONENT_VOR, f, aid.noise.sample_time))
        if aid.type in ("dme", "vordme") and aid.dme_noise is not None:
            f = markov_filter(aid.dme_noise.sigma_m, aid.dme_noise.time_constant, "m")
            channels.append(NoiseChannel(name, COMPONENT_DME, f, aid.dme_noise.sample_time))
    return tuple(channels)


def _cos_sin(angle: float) -> tuple[float, float]:
    """cos and sin with the rounding residue at multiples of 90° removed (exact axes)."""
    c, s = math.cos(angle), math.sin(angle)
    return (0.0 if abs(c) < 1e-15 else c), (0.0 if abs(s) < 1e-15 else s)


def _placement(place: StationPlacement, x0: np.ndarray) -> tuple[float, float]:
    if place.at is not None:
        return float(place.at[0]), float(place.at[1])
    if place.relative is not None:
        return x0[9] + place.relative[0], x0[10] + place.relative[1]
    distance = place.ahead if place.ahead is not None else place.ahead_nm * NM
    c, s = _cos_sin(initial_track(x0))
    return x0[9] + distance * c - place.right * s, x0[10] + distance * s + place.right * c


def initial_track(x0: np.ndarray) -> float:
    """Ground track [rad] of the state x0 in still air: atan2(ẏe, ẋe); the heading ψ when the
    horizontal speed is zero (e.g. a state given by position and heading only)."""
    V, alpha, beta, psi, theta, phi = x0[0], x0[1], x0[2], x0[6], x0[7], x0[8]
    u = V * math.cos(alpha) * math.cos(beta)
    v = V * math.sin(beta)
    w = V * math.sin(alpha) * math.cos(beta)
    cps, sps, cth, sth = math.cos(psi), math.sin(psi), math.cos(theta), math.sin(theta)
    cph, sph = math.cos(phi), math.sin(phi)
    xdot = u * cth * cps + v * (sph * sth * cps - cph * sps) + w * (cph * sth * cps + sph * sps)
    ydot = u * cth * sps + v * (sph * sth * sps + cph * cps) + w * (cph * sth * sps - sph * cps)
    if math.hypot(xdot, ydot) < 1e-9:
        return float(psi)
    return math.atan2(ydot, xdot)


def runway_heading(aid: ILSDefinition, x0: np.ndarray) -> float:
    """ψRW [rad]: the given runway heading, or the aircraft's initial ground track."""
    if aid.runway_heading_deg is None:
        return initial_track(x0)
    return aid.runway_heading_deg * DEG


def _threshold(name: str, aid: ILSDefinition, x0: np.ndarray) -> tuple[float, float]:
    t = aid.threshold
    if t.at is not None:
        return float(t.at[0]), float(t.at[1])
    if t.relative is not None:
        return x0[9] + t.relative[0], x0[10] + t.relative[1]
    psi = runway_heading(aid, x0)
    c, s = _cos_sin(psi)
    offset = t.aircraft_offset
    if t.on_glide_path:
        height = x0[11] - aid.threshold_elevation
        gamma = abs(aid.glide_path_deg) * DEG
        R = height / math.tan(gamma) if height > 0 else -1.0
        lateral = offset - aid.glideslope_offset
        if abs(lateral) > R or math.sqrt(R * R - lateral * lateral) < aid.glideslope_distance:
            raise UsageError(
                f"navaids.{name}.threshold.on_glide_path: the aircraft's initial height "
                f"{height:.1f} m above the threshold is too low to start on the glide path ahead "
                "of the threshold"
            )
        distance = math.sqrt(R * R - lateral * lateral) - aid.glideslope_distance
    else:
        distance = t.ahead if t.ahead is not None else t.ahead_nm * NM
    # aircraft = threshold - distance·(c, s) + offset·(-s, c)
    return x0[9] + distance * c + offset * s, x0[10] + distance * s - offset * c


def encode_navaids(section: NavaidsSection, x0) -> EncodedNavaids:
    """Parameter vectors of every aid, positions resolved from the initial state x0 (12,)."""
    x0 = np.asarray(x0, dtype=np.float64).reshape(-1)
    if x0.shape != (12,):
        raise ValueError(f"x0 must be the 12-element initial state, got shape {x0.shape}")
    channels = noise_channels(section)
    channel_of = {(ch.aid, ch.component): k for k, ch in enumerate(channels)}
    names = list(section.root)
    params = np.zeros((len(names), N_PARAMS))
    antennas: dict[str, dict[str, tuple[float, float, float]]] = {}

    for k, name in enumerate(names):
        aid = section[name]
        p = params[k]
        p[P_TYPE] = TYPE_CODES[aid.type]
        p[[ILS_NOISE_LOC, ILS_NOISE_GS, VOR_NOISE, DME_NOISE]] = -1.0
        p[DME_RANGE] = math.inf
        if isinstance(aid, ILSDefinition):
            X, Y = _threshold(name, aid, x0)
            psi = runway_heading(aid, x0)
            c, s = _cos_sin(psi)
            gamma = aid.glide_path_deg * DEG
            x_loc, x_gs = aid.localizer_distance, aid.glideslope_distance
            y_gs = aid.glideslope_offset
            S_loc, S_gs = sensitivities(x_loc, gamma)
            p[[ILS_X, ILS_Y, ILS_H, ILS_PSI, ILS_COS, ILS_SIN]] = (
                X, Y, aid.threshold_elevation, psi, c, s,
            )  # fmt: skip
            p[[ILS_XLOC, ILS_XGS, ILS_YGS, ILS_GAMMA, ILS_SLOC, ILS_SGS]] = (
                x_loc, x_gs, y_gs, gamma, S_loc, S_gs,
            )  # fmt: skip
            p[[ILS_KLOC, ILS_DLOC, ILS_KGS, ILS_DGS]] = (1.0, 0.0, 1.0, 0.0)
            if aid.errors is not None:
                e = category_errors(
                    aid.errors.category, x_loc, gamma,
                    aid.errors.sensitivity_percent, aid.errors.misalignment_percent,
                )  # fmt: skip
                p[[ILS_KLOC, ILS_DLOC, ILS_KGS, ILS_DGS]] = (
                    e["K_loc"], e["D_loc"], e["K_gs"], e["D_gs"],
                )  # fmt: skip
            p[ILS_NOISE_LOC] = channel_of.get((name, COMPONENT_LOC), -1)
            p[ILS_NOISE_GS] = channel_of.get((name, COMPONENT_GS), -1)
            H = aid.threshold_elevation
            antennas[name] = {
                "glideslope": (X + x_gs * c - y_gs * s, Y + x_gs * s + y_gs * c, H),
                "localizer": (X + x_loc * c, Y + x_loc * s, H),
            }
        elif aid.type in ("vor", "vordme"):
            X, Y = _placement(aid.position, x0)
            H = aid.station_elevation
            p[[VOR_X, VOR_Y, VOR_H, VOR_COURSE]] = (X, Y, H, aid.course_deg * DEG)
            p[VOR_SCALE] = 1.0 + aid.scale_error_percent / 100.0
            p[VOR_BIAS] = aid.bias_deg * DEG
            p[VOR_CDI] = aid.cdi_limit_deg * DEG
            p[VOR_MODE] = MODES[aid.mode]
            p[VOR_CONE] = aid.cone_deg * DEG
            p[VOR_NOISE] = channel_of.get((name, COMPONENT_VOR), -1)
            antennas[name] = {"station": (X, Y, H)}
            if aid.type == "vordme":
                _encode_dme(p, aid, (X, Y, H), channel_of.get((name, COMPONENT_DME), -1))

    for k, name in enumerate(names):
        aid = section[name]
        if isinstance(aid, DMEDefinition):
            if aid.colocated_with is not None:
                where = antennas[aid.colocated_with]
                X, Y, H = where.get("station") or where[aid.ils_antenna]
            else:
                X, Y = _placement(aid.position, x0)
                H = 0.0
            elevation = aid.elevation if aid.elevation_ft is None else aid.elevation_ft * FT
            if elevation is not None:
                H = elevation
            _encode_dme(params[k], aid, (X, Y, H), channel_of.get((name, COMPONENT_DME), -1))
    return EncodedNavaids(tuple(names), tuple(section[n].type for n in names), params, channels)


def _encode_dme(p: np.ndarray, aid, position, channel: int) -> None:
    p[[DME_X, DME_Y, DME_H]] = position
    p[DME_BIAS] = aid.bias_nm * NM
    p[DME_RANGE] = math.inf if aid.max_range_nm is None else aid.max_range_nm * NM
    p[DME_NOISE] = channel


def noise_sequences(
    navaids: NavaidsSection | EncodedNavaids,
    seed: int,
    duration: float,
    sample_time: float | None = None,
) -> NoiseTable:
    """The noise of every channel over [0, duration] for a seed (same seed, same noise).

    sample_time: the default noise sample time [s] (the scenario's integration step) for aids
    that do not set their own; DEFAULT_SAMPLE_TIME when None."""
    channels = navaids.channels if isinstance(navaids, EncodedNavaids) else noise_channels(navaids)
    default = DEFAULT_SAMPLE_TIME if sample_time is None else float(sample_time)
    rows = []
    for ch in channels:
        dt = ch.sample_time or default
        values = noise_sequence(
            ch.filter,
            dt,
            samples_for(max(duration, 0.0), dt),
            stream_seed(seed, ch.aid, ch.component),
        )
        rows.append((values, dt))
    return NoiseTable.stack(rows)


def stack_navaids(navaids: Sequence, noise_tables: Sequence) -> tuple[np.ndarray, ...]:
    """The members' EncodedNavaids and noise tables (noise_sequences, one per member) stacked
    for the loop: params (N, n_aids, N_PARAMS), noise (N, n_channels, n_samples; zero-padded),
    sample times (N, n_channels) and sample counts (N, n_channels, int64)."""
    n = len(navaids)
    params = np.array([aids.params for aids in navaids]).reshape(n, -1, N_PARAMS)
    samples = max(t.values.shape[1] for t in noise_tables)
    channels = noise_tables[0].values.shape[0]
    noise = np.zeros((n, channels, samples))
    for i, table in enumerate(noise_tables):
        noise[i, :, : table.values.shape[1]] = table.values
    dt = np.array([t.dt for t in noise_tables], dtype=float).reshape(n, channels)
    count = np.array([t.count for t in noise_tables], dtype=np.int64).reshape(n, channels)
    return params, noise, dt, count


@kernel
def navaid_signals(t, xe, ye, H, psi, prm, noise_values, noise_dt, noise_count, out):
    """Signals of one aid (parameter row prm) at time t and position/heading; fills
    out[:len(SIGNALS_OF[kind])] in the order of layout.SIGNALS_OF."""
    kind = int(prm[P_TYPE])
    if kind == ILS:
        n_loc = noise_at(noise_values, noise_dt, noise_count, prm[ILS_NOISE_LOC], t)
        n_gs = noise_at(noise_values, noise_dt, noise_count, prm[ILS_NOISE_GS], t)
        ils_signals(xe, ye, H, prm, n_loc, n_gs, out)
    elif kind == VOR or kind == VORDME:  # noqa: SIM109 (compiled code)
        n_vor = noise_at(noise_values, noise_dt, noise_count, prm[VOR_NOISE], t)
        vor_signals(xe, ye, H, psi, prm, n_vor, out)
        if kind == VORDME:
            n_dme = noise_at(noise_values, noise_dt, noise_count, prm[DME_NOISE], t)
            dme_signals(xe, ye, H, prm, n_dme, out[N_VOR:])
    elif kind == DME:
        n_dme = noise_at(noise_values, noise_dt, noise_count, prm[DME_NOISE], t)
        dme_signals(xe, ye, H, prm, n_dme, out)


@kernel
def all_navaid_signals(t, x, params, noise_values, noise_dt, noise_count, out):
    """Signals of every aid at time t and state x (12,): out (n_aids, N_OUT)."""
    for k in range(params.shape[0]):
        navaid_signals(
            t, x[9], x[10], x[11], x[6], params[k], noise_values, noise_dt, noise_count, out[k]
        )


@kernel
def _evaluate_track(time, X, params, noise_values, noise_dt, noise_count, out):
    for j in range(time.shape[0]):
        all_navaid_signals(time[j], X[j], params, noise_values, noise_dt, noise_count, out[:, j])


def evaluate_track(
    encoded: EncodedNavaids,
    time,
    X,
    seed: int = 0,
    sample_time: float | None = None,
    noise: NoiseTable | None = None,
) -> np.ndarray:
    """Raw kernel outputs (n_aids, n, N_OUT) of one run's states X (n, 12) at times (n,)."""
    time = np.ascontiguousarray(time, dtype=np.float64).reshape(-1)
    X = np.ascontiguousarray(X, dtype=np.float64)
    if X.ndim != 2 or X.shape != (len(time), 12):
        raise ValueError(f"states must have shape ({len(time)}, 12), got {X.shape}")
    if noise is None:
        duration = float(time.max()) if len(time) and encoded.channels else 0.0
        noise = noise_sequences(encoded, seed, duration, sample_time)
    out = np.zeros((len(encoded), len(time), N_OUT))
    _evaluate_track(time, X, encoded.params, noise.values, noise.dt, noise.count, out)
    return out


def navigation_signals(
    encoded: EncodedNavaids | Sequence[EncodedNavaids],
    time,
    X,
    seed: int | Sequence[int] = 0,
    sample_time: float | None = None,
) -> dict[str, dict[str, np.ndarray]]:
    """Every aid's signals on recorded states: {aid: {signal: array}}.

    time (n,) [s]; X (n, 12) for one run, or (N, n, 12) for an ensemble, whose arrays are then
    (N, n). For an ensemble, `encoded` may be one encoding per member (positions relative to each
    member's initial state) and `seed` one seed per member; a single int seed is split like the
    engine's member seeds. Flags are booleans; units and descriptions: signal_info(encoded)."""
    X = np.asarray(X, dtype=np.float64)
    if X.ndim == 2:
        members = None
        X = X[None]
    elif X.ndim == 3:
        members = X.shape[0]
    else:
        raise ValueError(f"states must have shape (n, 12) or (N, n, 12), got {X.shape}")
    N = X.shape[0]
    encodings = [encoded] * N if isinstance(encoded, EncodedNavaids) else list(encoded)
    if len(encodings) != N:
        raise ValueError(f"{len(encodings)} encodings for {N} members")
    seeds = member_seeds(seed, N) if isinstance(seed, (int, np.integer)) else list(seed)
    if len(seeds) != N:
        raise ValueError(f"{len(seeds)} seeds for {N} members")
    blocks = [evaluate_track(e, time, X[m], seeds[m], sample_time) for m, e in enumerate(encodings)]
    first = encodings[0]
    result: dict[str, dict[str, np.ndarray]] = {}
    for a, (name, kind) in enumerate(zip(first.names, first.kinds)):
        signals = {}
        for k, sig in enumerate(SIGNALS_OF[kind]):
            values = np.stack([b[a, :, k] for b in blocks])
            if members is None:
                values = values[0]
            signals[sig.name] = values > 0.5 if sig.flag else values
        result[name] = signals
    return result


def signal_info(encoded: EncodedNavaids) -> dict[str, tuple[NavSignal, ...]]:
    """aid -> its signals (name, units, description, flag), e.g. for Results.add_group."""
    return {name: SIGNALS_OF[kind] for name, kind in zip(encoded.names, encoded.kinds)}


def units(encoded: EncodedNavaids) -> dict[str, dict[str, str]]:
    """aid -> signal -> units."""
    return {a: {s.name: s.units for s in sigs} for a, sigs in signal_info(encoded).items()}


def descriptions(encoded: EncodedNavaids) -> dict[str, dict[str, str]]:
    """aid -> signal -> one-line meaning."""
    return {a: {s.name: s.description for s in sigs} for a, sigs in signal_info(encoded).items()}
