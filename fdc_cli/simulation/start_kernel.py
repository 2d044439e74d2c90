"""The start of a run, compiled: the control laws' filters in equilibrium, the discrete
logic at t = 0 and sample 0 of every member (kernel.py's loop then advances them).

    start_members(Y, config, model, ensemble, autopilot, control, noise, rec_cols, records)

The derivative is called as a function of its own here (kernel.derivative_call): the start
runs once, and each inlined call would compile it once more.
"""

from __future__ import annotations

import numpy as np

from ..control.kernels import control_start
from ..model._jit import managed_kernel
from .kernel import (
    N_SIGNALS,
    derivative_call,
    discrete_logic,
    member_arrays,
    new_work,
    signal_vector,
)


@managed_kernel
def start_members(Y, config, model, ensemble, autopilot, control, noise, rec_cols, records):
    """Start the control laws' filters in equilibrium (when asked), run the discrete logic
    at t = 0 (modes engaged at the start, events at t = 0) and record sample 0 of every
    member."""
    sig = np.empty(N_SIGNALS + config.control_signals)
    f = np.empty(Y.shape[1])
    work = new_work(config, model)
    no_out = np.empty(0)
    for i in range(Y.shape[0]):
        member = member_arrays(ensemble, i)
        if control is not None and control.steady != 0:
            for _ in range(control.blocks.shape[1] + 2):  # through chains of blocks
                derivative_call(0.0, Y[i], f, config, model, member, autopilot, control, i,
                                noise[i, 0], work, no_out)  # fmt: skip
                control_start(Y[i], config.control_offset, control, i, work.bus)
        # the discrete logic at t = 0, as the loop runs it at every boundary
        derivative_call(0.0, Y[i], f, config, model, member, autopilot, control, i,
                        noise[i, 0], work, no_out)  # fmt: skip
        if discrete_logic(0.0, Y[i], config, autopilot, control, i, work)[1]:
            derivative_call(0.0, Y[i], f, config, model, member, autopilot, control, i,
                            noise[i, 0], work, no_out)  # fmt: skip
        signal_vector(0.0, Y[i], config, model, member, autopilot, control, i, noise[i, 0], sig)
        for c in range(rec_cols.shape[0]):
            records[i, 0, c] = sig[rec_cols[c]]
