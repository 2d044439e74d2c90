"""Reference signals of the autopilot as steps and ramps (spec 07 §7.2, §7.7).

Each channel (layout.R_*: pitch attitude, altitude, climb rate, roll attitude, heading,
selected course; absolute values, SI and rad) is

    r(t) = base + Σ steps (size after their start time) + Σ ramps (rate·clip(t − start, 0, T))

The base is the channel's absolute `value` when the scenario gives one; otherwise the measured
value when a mode that uses the channel is engaged (at t = 0 the trim value, FDC's convention
θ_ref = θ0 + Δθ_ref), so that a mode engaged later holds the value at its engagement plus
the steps and ramps (their times are absolute; pieces that started before the engagement
are included). The bases live in the discrete state (disc[D_BASE + channel]).
"""

from __future__ import annotations

import numpy as np

from ..model._jit import kernel
from .layout import (
    B_PIECES,
    D_BASE,
    P_N_PIECES,
    PC_CHANNEL,
    PC_DURATION,
    PC_KIND,
    PC_SIZE,
    PC_START,
    PIECE_RAMP,
    PIECE_WIDTH,
)


@kernel
def piece_sum(t, prm, channel):
    """Σ of the steps and ramps of a channel at time t."""
    n = int(prm[P_N_PIECES])
    start = int(prm[B_PIECES])
    acc = 0.0
    for j in range(n):
        row = start + j * PIECE_WIDTH
        if int(prm[row + PC_CHANNEL]) != channel:
            continue
        t0 = prm[row + PC_START]
        if t < t0:
            continue
        if int(prm[row + PC_KIND]) == PIECE_RAMP:
            dt = t - t0
            if dt > prm[row + PC_DURATION]:
                dt = prm[row + PC_DURATION]
            acc += prm[row + PC_SIZE] * dt
        else:
            acc += prm[row + PC_SIZE]
    return acc


@kernel
def reference(t, prm, disc, channel):
    """The reference r(t) of a channel (absolute)."""
    return disc[D_BASE + channel] + piece_sum(t, prm, np.int64(channel))


@kernel
def sync_base(disc, channel, current, fixed):
    """Set the channel's base to the current value, unless the channel is fixed (absolute)."""
    if fixed:
        return
    disc[D_BASE + channel] = current
