"""The numpy twin of the pilot-input kernel: all pieces at many times at once.

An independent, vectorised implementation of kernel.piece_value, for tests (the two must
agree) and for plotting inputs without running a simulation.
"""

from __future__ import annotations

import numpy as np

from .encoding import COL_AMPLITUDE, COL_CHANNEL, COL_DURATION, COL_START, COL_TYPE, EncodedInputs
from .kernel import (
    BLOCK,
    CHIRP,
    CHIRP_F0,
    CHIRP_F1,
    CHIRP_LOGARITHMIC,
    DOUBLET,
    RAMP,
    RATE,
    RATE_LIMITED_STEP,
    S3211,
    SINE,
    SINE_FREQUENCY,
    SINE_PHASE,
    SINE_SWEEP,
    STEP,
    SWEEP_C1,
    SWEEP_C2,
    SWEEP_F_MAX,
    SWEEP_F_MIN,
    SWEEP_FADE_IN,
    SWEEP_FADE_OUT,
    TABLE,
    TABLE_HOLD,
    TABLE_LENGTH,
    TABLE_OFFSET,
)
from .schema import CHANNELS


def evaluate_inputs(encoded: EncodedInputs, times: np.ndarray) -> np.ndarray:
    """Input increments (len(times), 6) [rad, rpm, inHg], vectorised with numpy."""
    times = np.asarray(times, dtype=np.float64)
    result = np.zeros((times.size, len(CHANNELS)))
    for row in encoded.pieces:
        result[:, int(row[COL_CHANNEL])] += _piece_values(row, times, encoded)
    return result


def _piece_values(row: np.ndarray, times: np.ndarray, encoded: EncodedInputs) -> np.ndarray:
    kind = int(row[COL_TYPE])
    tau = times - row[COL_START]
    A, d = row[COL_AMPLITUDE], row[COL_DURATION]
    on = tau >= 0.0
    if kind == TABLE:
        return A * _table_values(row, tau, encoded)
    if kind == STEP:
        return np.where(on, A, 0.0)
    if kind == BLOCK:
        return np.where(on & (tau < d), A, 0.0)
    if kind in (DOUBLET, S3211):
        edges = [0.0, 1.0, 2.0] if kind == DOUBLET else [0.0, 3.0, 5.0, 6.0, 7.0]
        out = np.zeros_like(tau)
        for j in range(len(edges) - 1):
            inside = (tau >= edges[j] * d) & (tau < edges[j + 1] * d)
            out[inside] = A if j % 2 == 0 else -A
        return out
    if kind == RAMP:
        return np.where(on, A * np.clip(tau / d, 0.0, 1.0), 0.0)
    if kind == SINE:
        phase = 2.0 * np.pi * row[SINE_FREQUENCY] * tau + row[SINE_PHASE]
        return np.where(on & (tau < d), A * np.sin(phase), 0.0)
    if kind == CHIRP:
        return np.where(on & (tau < d), A * np.sin(_chirp_phases(row, np.clip(tau, 0.0, d))), 0.0)
    if kind == RATE_LIMITED_STEP:
        reached = np.maximum(row[RATE] * tau, 0.0)
        return np.where(reached >= abs(A), A, np.copysign(reached, A))
    if kind == SINE_SWEEP:
        s = np.clip(tau, 0.0, d)
        values = (
            A
            * _sweep_tapers(row, s)
            * np.sin(sweep_phases(s, d, row[SWEEP_F_MIN], row[SWEEP_F_MAX]))
        )
        return np.where(on & (tau < d), values, 0.0)
    raise ValueError(f"unknown piece type code {kind}")


def _table_values(row: np.ndarray, tau: np.ndarray, encoded: EncodedInputs) -> np.ndarray:
    offset, length = int(row[TABLE_OFFSET]), int(row[TABLE_LENGTH])
    tt = encoded.table_time[offset : offset + length]
    tv = encoded.table_value[offset : offset + length]
    if row[TABLE_HOLD] == 0.0:
        return np.interp(tau, tt, tv)
    index = np.clip(np.searchsorted(tt, tau, side="right") - 1, 0, length - 1)
    return tv[index]


def _chirp_phases(row: np.ndarray, s: np.ndarray) -> np.ndarray:
    d, f0, f1 = row[COL_DURATION], row[CHIRP_F0], row[CHIRP_F1]
    if row[CHIRP_LOGARITHMIC] == 0.0:
        return 2.0 * np.pi * (f0 * s + 0.5 * (f1 - f0) * s**2 / d)
    if abs(f1 / f0 - 1.0) < 1e-12:
        return 2.0 * np.pi * f0 * s
    k = f1 / f0
    return 2.0 * np.pi * f0 * d * (k ** (s / d) - 1.0) / np.log(k)


def sweep_phases(s: np.ndarray, d: float, f_min: float, f_max: float) -> np.ndarray:
    """Phase [rad] of the exponential sweep (kernel.sweep_phase) at s [s] after its start."""
    growth = d / SWEEP_C1 * np.expm1(SWEEP_C1 * s / d) - s
    return 2.0 * np.pi * (f_min * s + SWEEP_C2 * (f_max - f_min) * growth)


def _sweep_tapers(row: np.ndarray, s: np.ndarray) -> np.ndarray:
    d, fade_in, fade_out = row[COL_DURATION], row[SWEEP_FADE_IN], row[SWEEP_FADE_OUT]
    rise = np.clip(s / fade_in, 0.0, 1.0) if fade_in > 0.0 else np.ones_like(s)
    fall = np.clip((d - s) / fade_out, 0.0, 1.0) if fade_out > 0.0 else np.ones_like(s)
    return np.minimum(rise, fall)
