"""The compiled evaluation of pilot-input pieces inside the simulation loop.

`pilot_inputs` adds the value of every encoded piece (rows laid out as in encoding.py) at a
time t to the input increments; `piece_value` evaluates one row. The column and type-code
constants below are derived from the row layout; numba reads them as compile-time constants.
"""

from __future__ import annotations

import math

import numpy as np

from ...model._jit import inline_kernel, kernel
from .encoding import (
    COL_AMPLITUDE,
    COL_CHANNEL,
    COL_DURATION,
    COL_START,
    COL_TYPE,
    KIND_CODES,
    PARAMETER_COLUMNS,
    EncodedInputs,
)
from .schema import CHANNELS

STEP = KIND_CODES["step"]
BLOCK = KIND_CODES["block"]
DOUBLET = KIND_CODES["doublet"]
S3211 = KIND_CODES["3211"]
RAMP = KIND_CODES["ramp"]
SINE = KIND_CODES["sine"]
CHIRP = KIND_CODES["chirp"]
RATE_LIMITED_STEP = KIND_CODES["rate_limited_step"]
TABLE = KIND_CODES["table"]
SINE_SWEEP = KIND_CODES["sine_sweep"]

SINE_FREQUENCY, SINE_PHASE = PARAMETER_COLUMNS["sine"].offsets()
CHIRP_F0, CHIRP_F1, CHIRP_LOGARITHMIC = PARAMETER_COLUMNS["chirp"].offsets()
(RATE,) = PARAMETER_COLUMNS["rate_limited_step"].offsets()
TABLE_OFFSET, TABLE_LENGTH, TABLE_HOLD = PARAMETER_COLUMNS["table"].offsets()
SWEEP_F_MIN, SWEEP_F_MAX, SWEEP_FADE_IN, SWEEP_FADE_OUT = PARAMETER_COLUMNS["sine_sweep"].offsets()

# The exponential sweep's constants (Tischler & Remple, Aircraft and Rotorcraft System
# Identification, 2nd ed. 2012, ch. 5): K = C2 (exp(C1 t/T) - 1).
SWEEP_C1 = 4.0
SWEEP_C2 = 0.0187


@kernel
def _table_lookup(tau, offset, length, hold, table_time, table_value):
    """Interpolated table value at tau [s]; the end values outside the table."""
    first = offset
    last = offset + length - 1
    if tau <= table_time[first]:
        return table_value[first]
    if tau >= table_time[last]:
        return table_value[last]
    lo, hi = first, last  # table_time[lo] < tau < table_time[hi]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if table_time[mid] <= tau:
            lo = mid
        else:
            hi = mid
    if hold:
        return table_value[lo]
    fraction = (tau - table_time[lo]) / (table_time[hi] - table_time[lo])
    return table_value[lo] + fraction * (table_value[hi] - table_value[lo])


@kernel
def piece_value(t, pieces, i, table_time, table_value):
    """Value of encoded piece i (row i of pieces) at time t [s], in SI units."""
    kind = int(pieces[i, COL_TYPE])
    tau = t - pieces[i, COL_START]
    A = pieces[i, COL_AMPLITUDE]
    d = pieces[i, COL_DURATION]
    if kind == TABLE:
        return A * _table_lookup(
            tau,
            int(pieces[i, TABLE_OFFSET]),
            int(pieces[i, TABLE_LENGTH]),
            pieces[i, TABLE_HOLD] != 0.0,
            table_time,
            table_value,
        )
    if tau < 0.0:
        return 0.0
    if kind == STEP:
        return A
    if kind == BLOCK:
        return A if tau < d else 0.0
    if kind == DOUBLET:
        if tau < d:
            return A
        return -A if tau < 2.0 * d else 0.0
    if kind == S3211:
        if tau < 3.0 * d:
            return A
        if tau < 5.0 * d:
            return -A
        if tau < 6.0 * d:
            return A
        return -A if tau < 7.0 * d else 0.0
    if kind == RAMP:
        return A if tau >= d else A * tau / d
    if kind == SINE:
        if tau >= d:
            return 0.0
        return A * math.sin(2.0 * math.pi * pieces[i, SINE_FREQUENCY] * tau + pieces[i, SINE_PHASE])
    if kind == CHIRP:
        if tau >= d:
            return 0.0
        return A * math.sin(
            _chirp_phase(
                tau, d, pieces[i, CHIRP_F0], pieces[i, CHIRP_F1], pieces[i, CHIRP_LOGARITHMIC]
            )
        )
    if kind == RATE_LIMITED_STEP:
        reached = pieces[i, RATE] * tau
        return A if reached >= abs(A) else math.copysign(reached, A)
    if kind == SINE_SWEEP:
        if tau >= d:
            return 0.0
        taper = _sweep_taper(tau, d, pieces[i, SWEEP_FADE_IN], pieces[i, SWEEP_FADE_OUT])
        return (
            A
            * taper
            * math.sin(sweep_phase(tau, d, pieces[i, SWEEP_F_MIN], pieces[i, SWEEP_F_MAX]))
        )
    return 0.0


@kernel
def _chirp_phase(tau, d, f0, f1, logarithmic):
    """Phase [rad] of a sweep from f0 to f1 [Hz] over d [s], at tau [s] after its start."""
    if logarithmic == 0.0:
        return 2.0 * math.pi * (f0 * tau + 0.5 * (f1 - f0) * tau * tau / d)
    k = f1 / f0
    if abs(k - 1.0) < 1e-12:
        return 2.0 * math.pi * f0 * tau
    return 2.0 * math.pi * f0 * d * (k ** (tau / d) - 1.0) / math.log(k)


@kernel
def sweep_phase(tau, d, f_min, f_max):
    """Phase [rad] of the exponential sweep over d [s] from f_min to f_max [Hz], at tau [s]:
    the integral from 0 of ω = ω_min + C2 (exp(C1 τ/d) - 1)(ω_max - ω_min)."""
    growth = d / SWEEP_C1 * math.expm1(SWEEP_C1 * tau / d) - tau  # ∫ (exp(C1 τ/d) - 1) dτ
    return 2.0 * math.pi * (f_min * tau + SWEEP_C2 * (f_max - f_min) * growth)


@kernel
def _sweep_taper(tau, d, fade_in, fade_out):
    """Amplitude factor of the sweep at tau [s]: linear from 0 over fade_in [s], linear to 0
    over the last fade_out [s], 1 between."""
    taper = 1.0
    if fade_in > 0.0 and tau < fade_in:
        taper = tau / fade_in
    if fade_out > 0.0 and d - tau < fade_out:
        taper = min(taper, (d - tau) / fade_out)
    return taper


@inline_kernel
def pilot_inputs(t, pieces, table_time, table_value, du):
    """Add the value of every piece at time t [s] to du (6,), by channel (du zeroed by caller).

    Inlined into the derivative (a compiled call with array arguments cost about 50 ns while
    the kernels counted references, as much as evaluating a piece)."""
    for i in range(pieces.shape[0]):
        du[int(pieces[i, COL_CHANNEL])] += piece_value(t, pieces, i, table_time, table_value)


def inputs_at(encoded: EncodedInputs, t: float) -> np.ndarray:
    """Input increments (6,) at time t [s], through the kernel."""
    du = np.zeros(len(CHANNELS))
    pilot_inputs(float(t), encoded.pieces, encoded.table_time, encoded.table_value, du)
    return du
