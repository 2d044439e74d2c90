"""The members' encoded controllers stacked into the ControlArrays the loop receives."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..navigation.layout import N_PARAMS
from ..navigation.signals import stack_navaids
from .encode import EncodedControl
from .kernels import PAD, ControlArrays
from .layout import B_DISC, B_KIND, B_N_STATES, B_PHASE, BLOCK_ROW, D_HELD, D_NEXT_SAMPLE, KINDS

#: the kinds that sample at step boundaries (kernels._boundary_samples)
SAMPLED = ("sample_hold", "noise", "switch")
#: the kinds whose discrete states are (value, next sample time [s]) from their B_DISC
TIMED = ("sample_hold", "noise")


def stack_controls(
    encoded: Sequence[EncodedControl], navaids: Sequence = (), noise_tables: Sequence = ()
) -> ControlArrays:
    """Stack the members' controllers (same structure; parameters may differ), with the
    EncodedNavaids and their noise tables (navigation.signals.noise_sequences) of each
    member when the blocks read navigation signals. The discrete states are copies: the
    loop's updates leave `encoded` as it was. The blocks are left to the interpreter
    (generated.with_compiled_blocks compiles them; simulation/compilation.prepare does)."""
    first = encoded[0]
    n = len(encoded)
    blocks = first.blocks.reshape(-1, BLOCK_ROW.size)
    continuous = first.sample_period == 0.0

    def stacked(name: str) -> np.ndarray:
        return np.ascontiguousarray(np.array([getattr(e, name) for e in encoded], dtype=float))

    if first.aids:
        nav_prm, nav_noise, nav_dt, nav_count = stack_navaids(navaids, noise_tables)
    else:
        nav_prm, nav_noise = np.zeros((n, 0, N_PARAMS)), np.zeros((n, 0, 0))
        nav_dt, nav_count = np.zeros((n, 0)), np.zeros((n, 0), dtype=np.int64)
    member_blocks, wires, params = stacked("blocks"), stacked("wires"), stacked("params")
    params = np.concatenate([params, np.zeros((n, PAD))], axis=1)
    return ControlArrays(
        blocks=member_blocks,
        wires=wires,
        params=params,
        ref_init=stacked("ref_init"),
        ref_pieces=stacked("ref_pieces"),
        ref_time=first.ref_time,
        ref_value=first.ref_value,
        actuators=stacked("actuators"),
        disc=stacked("disc"),
        nav_prm=nav_prm,
        nav_noise=nav_noise,
        nav_dt=nav_dt,
        nav_count=nav_count,
        period=float(first.sample_period),
        n_states=len(first.y0),
        late=int(first.late),
        steady=int(first.steady),
        held=first.held,
        nav_bus=first.nav_bus,
        n_early=int(np.sum(blocks[:, B_PHASE] == 0.0)) if continuous else 0,
        n_late=int(np.sum(blocks[:, B_PHASE] == 1.0)) if continuous else 0,
        n_filters=int(np.sum(blocks[:, B_N_STATES] > 0.0)),
        sampled=int(any(KINDS[int(k)] in SAMPLED for k in blocks[:, B_KIND])),
    )


def clock_columns(arrays: ControlArrays) -> list[int]:
    """The columns of the discrete-state vector `disc` that the scenario's clock drives: the
    next sample of a discrete computer (D_NEXT_SAMPLE) and its held references (their pieces
    are functions of time), each sample-hold's and noise block's next sample time, and each
    noise block's sample (drawn for its instant). The other columns hold what the member's
    own flight made: held outputs, discrete filter states, latches."""
    references = arrays.ref_init.shape[1]  # held first, then the blocks' held outputs
    columns = [D_NEXT_SAMPLE, *range(D_HELD, D_HELD + references)]
    for row in arrays.blocks[0]:
        kind = KINDS[int(row[B_KIND])]
        if kind in TIMED:
            columns.append(int(row[B_DISC]) + 1)
        if kind == "noise":
            columns.append(int(row[B_DISC]))
    return columns
