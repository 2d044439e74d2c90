"""The references of a controller written out as code (for generated.py): their initial
values plus their pilot-input pieces, as simulation/pilot_inputs/kernel.py computes them."""

from __future__ import annotations

import numpy as np

from ..simulation.pilot_inputs.encoding import COL_AMPLITUDE, COL_DURATION, COL_START, N_COLUMNS
from ..simulation.pilot_inputs.kernel import (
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
    SWEEP_F_MAX,
    SWEEP_F_MIN,
    SWEEP_FADE_IN,
    SWEEP_FADE_OUT,
    TABLE,
    TABLE_HOLD,
    TABLE_LENGTH,
    TABLE_OFFSET,
)  # fmt: skip
from .signals import BUS_REFERENCES


def reference_lines(n: int, kinds: np.ndarray, n_table: int) -> list[str]:
    """The references at t: their initial values plus their pieces (pilot_inputs)."""
    lines = [f"bus[{BUS_REFERENCES + j}] = refs[{j}]" for j in range(n)]
    if n_table and any(int(kind) == TABLE for kind, _ in kinds):
        lines += [f"RT = carray(rt, ({n_table},))", f"RV = carray(rv, ({n_table},))"]
    for k, (kind, channel) in enumerate(kinds):
        lines += [f"# reference piece {k}", *piece_value(int(kind), k * N_COLUMNS)]
        lines.append(f"bus[{BUS_REFERENCES + int(channel)}] += v")
    return lines


def piece_value(kind: int, row: int) -> list[str]:
    """The value v of a pilot-input piece at t, as pilot_inputs.kernel.piece_value gives it."""

    def col(c):
        return f"pieces[{row + c}]"

    lines = [f"tau = t - {col(COL_START)}", f"A = {col(COL_AMPLITUDE)}", f"d = {col(COL_DURATION)}"]
    if kind == TABLE:
        return [
            *lines,
            f"v = A * _table_lookup(tau, int({col(TABLE_OFFSET)}), "
            f"int({col(TABLE_LENGTH)}), {col(TABLE_HOLD)} != 0.0, RT, RV)",
        ]
    value = {
        STEP: "A",
        BLOCK: "A if tau < d else 0.0",
        DOUBLET: "A if tau < d else (-A if tau < 2.0 * d else 0.0)",
        S3211: "A if tau < 3.0 * d else (-A if tau < 5.0 * d else (A if tau < 6.0 * d else "
        "(-A if tau < 7.0 * d else 0.0)))",
        RAMP: "A if tau >= d else A * tau / d",
        SINE: f"0.0 if tau >= d else A * math.sin(2.0 * math.pi * {col(SINE_FREQUENCY)} * tau "
        f"+ {col(SINE_PHASE)})",
        CHIRP: f"0.0 if tau >= d else A * math.sin(_chirp_phase(tau, d, {col(CHIRP_F0)}, "
        f"{col(CHIRP_F1)}, {col(CHIRP_LOGARITHMIC)}))",
        RATE_LIMITED_STEP: f"A if {col(RATE)} * tau >= abs(A) else math.copysign({col(RATE)} "
        "* tau, A)",
        SINE_SWEEP: f"0.0 if tau >= d else A * _sweep_taper(tau, d, {col(SWEEP_FADE_IN)}, "
        f"{col(SWEEP_FADE_OUT)}) * math.sin(sweep_phase(tau, d, {col(SWEEP_F_MIN)}, "
        f"{col(SWEEP_F_MAX)}))",
    }.get(kind, "0.0")
    return [*lines, f"v = 0.0 if tau < 0.0 else ({value})"]
