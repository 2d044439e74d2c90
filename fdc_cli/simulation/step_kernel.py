"""The compiled entry of a stepped simulation (fdc_cli.stepping): a few steps of every
member, serially, with the signals at the end.

    step_members(k0, k1, h, Y, config, model, ensemble, autopilot, control, noise, stops,
                 status, history, rec_cols, records, sig, flags)

flags: RERECORD records sample k0 again first (the inputs changed at t_k0: external
commands, a state set), then the members advance from step k0 to k1 as kernel.run_chunk
advances them; SIGNALS fills sig (N, n_signals) with every member's signal vector at t_k1
(kernel.signal_vector). Serial: with one or a few members the thread pool of run_chunk
would cost more than the steps.
"""

from __future__ import annotations

from ..model._jit import kernel
from .kernel import ST_REASON, advance_member, member_arrays, noise_row, signal_vector

RERECORD, SIGNALS = 1, 2


@kernel
def step_members(k0, k1, h, Y, config, model, ensemble, autopilot, control, noise, stops,
                 status, history, rec_cols, records, sig, flags):  # fmt: skip
    """Advance every running member from step k0 to k1 (module docstring)."""
    every, noise_every = config.record_every, config.noise_every
    for i in range(Y.shape[0]):
        if status[i, ST_REASON] != 0:
            continue
        if flags & RERECORD and k0 % every == 0:
            row = sig[i]
            signal_vector(k0 * h, Y[i], config, model, member_arrays(ensemble, i), autopilot,
                          control, i, noise_row(noise, i, k0, noise_every), row)  # fmt: skip
            for c in range(rec_cols.shape[0]):
                records[i, k0 // every, c] = row[rec_cols[c]]
        if k1 > k0:
            advance_member(i, k0, k1, h, Y, config, model, ensemble, autopilot, control, noise,
                           stops, status, history, rec_cols, records)  # fmt: skip
    if flags & SIGNALS:
        for i in range(Y.shape[0]):
            signal_vector(k1 * h, Y[i], config, model, member_arrays(ensemble, i), autopilot,
                          control, i, noise_row(noise, i, k1, noise_every), sig[i])  # fmt: skip
