"""The compiled simulation loop: fixed-step integration of an ensemble, with recording.

The combined state of a member is the aircraft state (12) — later components append their own
states. For each member the loop integrates steps k0..k1 with the chosen method, checks the
stop conditions after every step, and records the signal vector (states, inputs, wind,
derivatives, outputs) every `record_every` steps. The Python driver (engine.py) calls it in
chunks so that progress can be shown and Ctrl-C honoured between chunks.

Configuration arrays (built by engine.py):
  cfg     int64 [model (0 nonlinear, 1 linear), method (METHODS), record_every, wind (0/1)]
  stops   float64 (n, 4): [state index, kind (STOP_*), limit, reason code]
  status  int64 (N, 3): [stopped reason code or 0, step at the stop, history count]
"""

from __future__ import annotations

import numpy as np

from ..model._jit import inline_kernel, kernel, parallel_kernel, prange
from ..model.equations_of_motion import N_OUTPUTS, evaluate
from .pilot_inputs import pilot_inputs
from .wind import body_wind, earth_wind

METHODS = {"euler": 0, "rk4": 1, "ab2": 2, "ab3": 3}
STOP_BELOW, STOP_ABOVE, STOP_ABS_ABOVE = 0, 1, 2
NOT_FINITE = 1  # reason code of a non-finite state
N_SIGNALS = 12 + 6 + 6 + 12 + N_OUTPUTS  # the full signal vector, in RECORD order

MODEL_NONLINEAR, MODEL_LINEAR = 0, 1


@inline_kernel
def inputs_and_wind(t, y, cfg, u0, pieces, table_t, table_v, wprm, u, w, E):
    """Control inputs u (6,) and body-axis wind w (6,) of a member at time t.

    E (6,) is work space for the Earth-axis wind; without wind (cfg[3] == 0) w is left as the
    caller set it (zero).
    """
    for j in range(6):
        u[j] = 0.0
    pilot_inputs(t, pieces, table_t, table_v, u)
    for j in range(6):
        u[j] += u0[j]
    if cfg[3] != 0:
        earth_wind(t, y, wprm, E)
        body_wind(y, E, w)


@inline_kernel
def derivative(
    t, y, ydot, cfg, prm, table, x0, u0, pieces, table_t, table_v, wprm, lin, u, w, E, out
):
    """Combined state derivative ydot of one member at time t; u, w, E: work arrays (6,)
    that return the inputs and the wind; with `out` non-empty also the model outputs."""
    inputs_and_wind(t, y, cfg, u0, pieces, table_t, table_v, wprm, u, w, E)
    if cfg[0] == MODEL_NONLINEAR:
        evaluate(y, u, w, prm, table, ydot, out)
    else:
        # linear model about (x0, u0): xdot = xdot0 + A dx + B [du, w]  (lin: 12 x 25)
        for r in range(12):
            acc = lin[r, 0]
            for c in range(12):
                acc += lin[r, 1 + c] * (y[c] - x0[c])
            for c in range(6):
                acc += lin[r, 13 + c] * (u[c] - u0[c])
            for c in range(6):
                acc += lin[r, 19 + c] * w[c]
            ydot[r] = acc


@kernel
def signal_vector(t, y, cfg, prm, table, x0, u0, pieces, table_t, table_v, wprm, lin, sig):
    """Fill sig (N_SIGNALS,) with states, inputs, wind, derivatives and outputs at t."""
    ydot = np.empty(y.shape[0])
    out = np.full(N_OUTPUTS, np.nan)  # the linear model leaves the outputs undefined
    u, w, E = np.empty(6), np.zeros(6), np.empty(6)
    derivative(
        t, y, ydot, cfg, prm, table, x0, u0, pieces, table_t, table_v, wprm, lin, u, w, E, out
    )
    for j in range(12):
        sig[j] = y[j]
        sig[24 + j] = ydot[j]
    for j in range(6):
        sig[12 + j] = u[j]
        sig[18 + j] = w[j]
    for j in range(N_OUTPUTS):
        sig[36 + j] = out[j]


@kernel
def _stopped(y, stops):
    """Reason code of the first stop condition met by state y, or 0."""
    for j in range(y.shape[0]):
        if not np.isfinite(y[j]):
            return NOT_FINITE
    for s in range(stops.shape[0]):
        value = y[int(stops[s, 0])]
        kind = int(stops[s, 1])
        limit = stops[s, 2]
        if (
            (kind == STOP_BELOW and value < limit)
            or (kind == STOP_ABOVE and value > limit)
            or (kind == STOP_ABS_ABOVE and abs(value) > limit)
        ):
            return int(stops[s, 3])
    return 0


@parallel_kernel
def run_chunk(
    k0,
    k1,
    h,
    Y,
    cfg,
    prm,
    table,
    X0,
    U0,
    pieces,
    table_t,
    table_v,
    wprm,
    lin,
    stops,
    status,
    history,
    rec_cols,
    records,
):
    """Advance every running member from step k0 to step k1 (time k h), recording as it goes.

    Y (N, ny) states, updated in place; history (N, 3, ny) derivative history of the
    Adams-Bashforth methods; records (N, n_records, len(rec_cols)).
    """
    n_members, ny = Y.shape
    method, every = cfg[1], cfg[2]
    for i in prange(n_members):
        if status[i, 0] != 0:
            continue
        sig = np.empty(N_SIGNALS)
        no_out = np.empty(0)
        u, w, E = np.empty(6), np.zeros(6), np.empty(6)
        y = Y[i]
        x0, u0, pc, wp, ln = X0[i], U0[i], pieces[i], wprm[i], lin[i]
        k1v = np.empty(ny)
        k2v = np.empty(ny)
        k3v = np.empty(ny)
        k4v = np.empty(ny)
        tmp = np.empty(ny)
        hist = history[i]
        for k in range(k0, k1):
            t = k * h
            if method == 1 or (method >= 2 and status[i, 2] < method - 1):
                # RK4 (also starts the Adams-Bashforth methods)
                derivative(
                    t,
                    y,
                    k1v,
                    cfg,
                    prm,
                    table,
                    x0,
                    u0,
                    pc,
                    table_t,
                    table_v,
                    wp,
                    ln,
                    u,
                    w,
                    E,
                    no_out,
                )
                for j in range(ny):
                    tmp[j] = y[j] + 0.5 * h * k1v[j]
                derivative(
                    t + 0.5 * h,
                    tmp,
                    k2v,
                    cfg,
                    prm,
                    table,
                    x0,
                    u0,
                    pc,
                    table_t,
                    table_v,
                    wp,
                    ln,
                    u,
                    w,
                    E,
                    no_out,
                )
                for j in range(ny):
                    tmp[j] = y[j] + 0.5 * h * k2v[j]
                derivative(
                    t + 0.5 * h,
                    tmp,
                    k3v,
                    cfg,
                    prm,
                    table,
                    x0,
                    u0,
                    pc,
                    table_t,
                    table_v,
                    wp,
                    ln,
                    u,
                    w,
                    E,
                    no_out,
                )
                for j in range(ny):
                    tmp[j] = y[j] + h * k3v[j]
                derivative(
                    t + h,
                    tmp,
                    k4v,
                    cfg,
                    prm,
                    table,
                    x0,
                    u0,
                    pc,
                    table_t,
                    table_v,
                    wp,
                    ln,
                    u,
                    w,
                    E,
                    no_out,
                )
                if method >= 2:  # keep f(t_k) for the multistep methods
                    for j in range(ny):
                        hist[2, j] = hist[1, j]
                        hist[1, j] = hist[0, j]
                        hist[0, j] = k1v[j]
                    status[i, 2] += 1
                for j in range(ny):
                    y[j] += h / 6.0 * (k1v[j] + 2.0 * k2v[j] + 2.0 * k3v[j] + k4v[j])
            else:
                derivative(
                    t,
                    y,
                    k1v,
                    cfg,
                    prm,
                    table,
                    x0,
                    u0,
                    pc,
                    table_t,
                    table_v,
                    wp,
                    ln,
                    u,
                    w,
                    E,
                    no_out,
                )
                if method == 0:
                    for j in range(ny):
                        y[j] += h * k1v[j]
                else:
                    for j in range(ny):
                        hist[2, j] = hist[1, j]
                        hist[1, j] = hist[0, j]
                        hist[0, j] = k1v[j]
                    if method == 2:
                        for j in range(ny):
                            y[j] += h * (1.5 * hist[0, j] - 0.5 * hist[1, j])
                    else:
                        for j in range(ny):
                            y[j] += (
                                h
                                * (23.0 * hist[0, j] - 16.0 * hist[1, j] + 5.0 * hist[2, j])
                                / 12.0
                            )
                    status[i, 2] += 1
            reason = _stopped(y, stops)
            if reason == 0 and (k + 1) % every == 0:
                signal_vector(
                    (k + 1) * h, y, cfg, prm, table, x0, u0, pc, table_t, table_v, wp, ln, sig
                )
                row = (k + 1) // every
                for c in range(rec_cols.shape[0]):
                    records[i, row, c] = sig[rec_cols[c]]
            if reason != 0:
                status[i, 0] = reason
                status[i, 1] = k + 1
                break


@kernel
def record_initial(
    Y, cfg, prm, table, X0, U0, pieces, table_t, table_v, wprm, lin, rec_cols, records
):
    """Record sample 0 (t = 0) of every member."""
    sig = np.empty(N_SIGNALS)
    for i in range(Y.shape[0]):
        signal_vector(
            0.0,
            Y[i],
            cfg,
            prm,
            table,
            X0[i],
            U0[i],
            pieces[i],
            table_t,
            table_v,
            wprm[i],
            lin[i],
            sig,
        )
        for c in range(rec_cols.shape[0]):
            records[i, 0, c] = sig[rec_cols[c]]


@kernel
def derivative_one(t, y, cfg, prm, table, x0, u0, pieces, table_t, table_v, wprm, lin):
    """Combined state derivative of one member (for scipy's adaptive integrators)."""
    ydot = np.empty(y.shape[0])
    derivative(
        t,
        y,
        ydot,
        cfg,
        prm,
        table,
        x0,
        u0,
        pieces,
        table_t,
        table_v,
        wprm,
        lin,
        np.empty(6),
        np.zeros(6),
        np.empty(6),
        np.empty(0),
    )
    return ydot
