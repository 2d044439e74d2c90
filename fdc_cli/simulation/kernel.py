"""The compiled simulation loop: fixed-step integration of an ensemble, with recording.

The combined state of a member is y = [aircraft state (12), ground distance flown [m],
distance flown through each gust [m] (n_gusts), turbulence filter states, autopilot states
(from index cfg[CFG_AP_OFFSET], with an autopilot)]. For each member the loop integrates steps
k0..k1 with the chosen method, checks the stop conditions after every step, runs the
autopilot's discrete logic at every step boundary (step_boundary; at t = 0 in start_members)
and then records the signal vector every `record_every` steps. The Python driver (engine.py)
calls it in chunks so that progress can be shown and Ctrl-C honoured between chunks.

Arrays are passed grouped in tuples:
  model   (prm, table)                         the aircraft (equations_of_motion)
  member  (x0, u0, pieces, table_t, table_v, wind, turb, lin) of one member:
          trim state and inputs, pilot-input pieces and tables (pilot_inputs), wind
          components (wind.py), turbulence filter rows (turbulence.py), linear model
          [xdot0 | A | B] (12 x 25)
  autopilot  None without an autopilot, else fdc_cli.autopilot.AutopilotArrays (a named
          tuple: prm, disc, nav_prm, nav_noise, nav_dt, nav_count) stacked along the members
          (index i): the autopilot's parameters and discrete state (disc is updated in place),
          the navigation aids' parameter rows and noise table (fdc_cli.navigation.signals)
          that the autopilot reads. numba compiles the kernels separately for None, without the
          autopilot's code (`is None` on an argument is resolved at compile time).
  cfg     int64 configuration, indices CFG_*
  stops   float64 (n, 4): [state index, kind (STOP_*), limit, reason code]
  status  int64 (N, 3): [stopped reason code or 0, step at the stop, history count]
"""

from __future__ import annotations

import math

import numpy as np

from ..autopilot.kernels import N_SIGNALS as N_AUTOPILOT_SIGNALS
from ..autopilot.kernels import (
    autopilot_deflections,
    autopilot_derivative,
    autopilot_signals,
    autopilot_update,
)
from ..autopilot.kernels import new_work as new_autopilot_work
from ..autopilot.layout import CHANGED_DERIVATIVE, CHANGED_MODE, N_MEAS
from ..autopilot.sensors import build_measurements
from ..model._jit import inline_kernel, kernel, parallel_kernel, prange
from ..model.equations_of_motion import N_OUTPUTS, evaluate
from ..navigation.layout import N_OUT as N_NAV_OUT
from ..navigation.signals import all_navaid_signals
from .pilot_inputs import pilot_inputs
from .turbulence import turbulence
from .wind import body_wind, earth_wind, gust_rates

METHODS = {"euler": 0, "rk4": 1, "ab2": 2, "ab3": 3}
STOP_BELOW, STOP_ABOVE, STOP_ABS_ABOVE = 0, 1, 2
NOT_FINITE = 1  # reason code of a non-finite state
MODEL_NONLINEAR, MODEL_LINEAR = 0, 1

# (whether there is an autopilot is not configuration: the autopilot argument is None or not)
(CFG_MODEL, CFG_METHOD, CFG_EVERY, CFG_WIND, CFG_GUSTS, CFG_TURBULENCE, CFG_NOISE_EVERY,
 CFG_AP_OFFSET, CFG_NAVAIDS) = range(9)  # fmt: skip
CFG_SIZE = 9
GROUND = 12  # state index of the ground distance flown
FIRST_GUST = 13  # gust distances follow; then the turbulence filter states

#: The full signal vector, in this order (engine.py names the groups).
SIG_STATES, SIG_INPUTS, SIG_WIND, SIG_DERIVATIVES, SIG_OUTPUTS = 0, 12, 18, 24, 36
SIG_EARTH_WIND = SIG_OUTPUTS + N_OUTPUTS  # W north, east, down
SIG_TURBULENCE = SIG_EARTH_WIND + 3  # ug, vg, wg, ugdot, vgdot, wgdot
SIG_AUTOPILOT = SIG_TURBULENCE + 6  # fdc_cli.autopilot.kernels.SIGNALS
N_SIGNALS = SIG_AUTOPILOT + N_AUTOPILOT_SIGNALS


@inline_kernel
def derivative(t, y, ydot, cfg, model, member, autopilot, i, noise, work, out):
    """Combined state derivative ydot of one member at time t.

    noise (3,): white-noise samples of this step; work (new_work) holds scratch arrays that
    return the inputs (6), body-axis wind (6), Earth wind (12, see wind.earth_wind) and
    turbulence (6), and scratch space S (6); with `out` non-empty also the model outputs.
    With the autopilot (the stacked autopilot arrays, member index i), work also returns its
    deflections uc (3), the measurements (N_MEAS) and the navigation signals (n_aids, N_OUT)
    at (t, y), which autopilot_update and autopilot_signals read.
    """
    prm, table = model
    x0, u0, pieces, table_t, table_v, wind, turb, lin = member
    u, w, E, G, S, uc, meas, nav, ap_work = work
    for j in range(6):
        u[j] = u0[j]
    pilot_inputs(t, pieces, table_t, table_v, u)
    if autopilot is not None:  # the actuator deflections add to trim and pilot inputs
        autopilot_deflections(y, cfg[CFG_AP_OFFSET], autopilot.prm[i], uc)
        for j in range(3):
            u[j] += uc[j]
    n_gusts = cfg[CFG_GUSTS]
    if cfg[CFG_WIND] != 0:
        earth_wind(t, y, y[FIRST_GUST : FIRST_GUST + n_gusts], wind, E)
        body_wind(y, E, w)
    elif cfg[CFG_TURBULENCE] != 0:
        for j in range(6):
            w[j] = 0.0
    if cfg[CFG_TURBULENCE] != 0:
        turbulence(y, FIRST_GUST + n_gusts, turb, noise, ydot, G, S)
        for j in range(6):
            w[j] += G[j]
    if cfg[CFG_MODEL] == MODEL_NONLINEAR:
        evaluate(y, u, w, prm, table, ydot, out)
    else:
        # linear model about (x0, u0): xdot = xdot0 + A dx + B [du, w]
        for r in range(12):
            acc = lin[r, 0]
            for c in range(12):
                acc += lin[r, 1 + c] * (y[c] - x0[c])
            for c in range(6):
                acc += lin[r, 13 + c] * (u[c] - u0[c])
            for c in range(6):
                acc += lin[r, 19 + c] * w[c]
            ydot[r] = acc
    ydot[GROUND] = math.hypot(ydot[9], ydot[10])
    if n_gusts:
        gust_rates(t, y, y[GROUND], wind, ydot[FIRST_GUST : FIRST_GUST + n_gusts])
    if autopilot is not None:
        build_measurements(y, ydot, meas)
        if cfg[CFG_NAVAIDS] > 0:
            all_navaid_signals(t, y, autopilot.nav_prm[i], autopilot.nav_noise[i],
                               autopilot.nav_dt[i], autopilot.nav_count[i], nav)  # fmt: skip
        autopilot_derivative(t, y, cfg[CFG_AP_OFFSET], autopilot.prm[i], autopilot.disc[i], meas,
                             nav, uc, ydot, ap_work)  # fmt: skip


@kernel
def new_work(cfg):
    """Scratch arrays (u, w, E, G, S, uc, meas, nav, ap_work) of `derivative`; w, E and G
    start at zero. The autopilot's arrays are sized by cfg."""
    return (
        np.empty(6), np.zeros(6), np.zeros(12), np.zeros(6), np.empty(6),
        np.zeros(3), np.zeros(N_MEAS), np.zeros((cfg[CFG_NAVAIDS], N_NAV_OUT)),
        new_autopilot_work(),
    )  # fmt: skip


@inline_kernel
def step_boundary(t, y, f1, cfg, model, member, autopilot, i, noise, work, no_out):
    """The autopilot's discrete logic at the step boundary t (events, captures, samples),
    then f1 = the derivative at (t, y) for the step that starts there. Returns the
    autopilot's CHANGED_* bits (0 without an autopilot)."""
    derivative(t, y, f1, cfg, model, member, autopilot, i, noise, work, no_out)
    changed = 0
    if autopilot is not None:
        _, _, _, _, _, _, meas, nav, ap_work = work
        changed = autopilot_update(t, y, cfg[CFG_AP_OFFSET], autopilot.prm[i],
                                   autopilot.disc[i], meas, nav, ap_work)  # fmt: skip
        if changed & CHANGED_DERIVATIVE:
            derivative(t, y, f1, cfg, model, member, autopilot, i, noise, work, no_out)
    return changed


@kernel
def signal_vector(t, y, cfg, model, member, autopilot, i, noise, sig):
    """Fill sig (N_SIGNALS,) with the recorded signals at time t."""
    ydot = np.empty(y.shape[0])
    out = np.full(N_OUTPUTS, np.nan)  # the linear model leaves the outputs undefined
    work = new_work(cfg)
    derivative(t, y, ydot, cfg, model, member, autopilot, i, noise, work, out)
    u, w, E, G, _, _, meas, nav, ap_work = work
    for j in range(12):
        sig[SIG_STATES + j] = y[j]
        sig[SIG_DERIVATIVES + j] = ydot[j]
    for j in range(6):
        sig[SIG_INPUTS + j] = u[j]
        sig[SIG_WIND + j] = w[j]
        sig[SIG_TURBULENCE + j] = G[j]
    for j in range(N_OUTPUTS):
        sig[SIG_OUTPUTS + j] = out[j]
    for j in range(3):
        sig[SIG_EARTH_WIND + j] = E[j]
    ap_sig = sig[SIG_AUTOPILOT : SIG_AUTOPILOT + N_AUTOPILOT_SIGNALS]
    if autopilot is not None:
        autopilot_signals(t, y, cfg[CFG_AP_OFFSET], autopilot.prm[i], autopilot.disc[i], meas,
                          nav, ap_work, ap_sig)  # fmt: skip
    else:
        ap_sig[:] = np.nan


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


@kernel
def _member(members, i):
    x0, u0, pieces, table_t, table_v, wind, turb, lin = members
    return x0[i], u0[i], pieces[i], table_t, table_v, wind[i], turb[i], lin[i]


@kernel
def _noise_row(noise, i, k, every):
    """White-noise samples (3,) of member i held over step k."""
    return noise[i, k // every]


@inline_kernel
def _push(hist, f):
    """Shift the Adams-Bashforth history and store the newest derivative."""
    for j in range(f.shape[0]):
        hist[2, j] = hist[1, j]
        hist[1, j] = hist[0, j]
        hist[0, j] = f[j]


@parallel_kernel
def run_chunk(
    k0, k1, h, Y, cfg, model, members, autopilot, noise, stops, status, history, rec_cols, records
):
    """Advance every running member from step k0 to step k1 (time k h), recording as it goes.

    Y (N, ny) states, updated in place; members: the tuple of per-member arrays (stacked along
    a first axis N, tables shared); noise (N, n_samples, 3); history (N, 3, ny) derivative
    history of the Adams-Bashforth methods; records (N, n_records, len(rec_cols)).
    """
    n_members, ny = Y.shape
    method, every, noise_every = cfg[CFG_METHOD], cfg[CFG_EVERY], cfg[CFG_NOISE_EVERY]
    for i in prange(n_members):
        if status[i, 0] != 0:
            continue
        member = _member(members, i)
        sig = np.empty(N_SIGNALS)
        no_out = np.empty(0)
        work = new_work(cfg)
        y = Y[i]
        f1, f2, f3, f4 = np.empty(ny), np.empty(ny), np.empty(ny), np.empty(ny)
        tmp = np.empty(ny)
        hist = history[i]
        # the discrete logic at t_k0 ran already (start_members, or the end of step k0 - 1)
        derivative(k0 * h, y, f1, cfg, model, member, autopilot, i,
                   _noise_row(noise, i, k0, noise_every), work, no_out)  # fmt: skip
        for k in range(k0, k1):
            t = k * h
            n_k = _noise_row(noise, i, k, noise_every)
            if method == 1 or (method >= 2 and status[i, 2] < method - 1):
                # RK4 (also starts the Adams-Bashforth methods)
                for j in range(ny):
                    tmp[j] = y[j] + 0.5 * h * f1[j]
                derivative(
                    t + 0.5 * h, tmp, f2, cfg, model, member, autopilot, i, n_k, work, no_out
                )
                for j in range(ny):
                    tmp[j] = y[j] + 0.5 * h * f2[j]
                derivative(
                    t + 0.5 * h, tmp, f3, cfg, model, member, autopilot, i, n_k, work, no_out
                )
                for j in range(ny):
                    tmp[j] = y[j] + h * f3[j]
                derivative(t + h, tmp, f4, cfg, model, member, autopilot, i, n_k, work, no_out)
                if method >= 2:  # keep f(t_k) for the multistep methods
                    _push(hist, f1)
                    status[i, 2] += 1
                for j in range(ny):
                    y[j] += h / 6.0 * (f1[j] + 2.0 * f2[j] + 2.0 * f3[j] + f4[j])
            else:
                if method == 0:
                    for j in range(ny):
                        y[j] += h * f1[j]
                else:
                    _push(hist, f1)
                    status[i, 2] += 1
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
            reason = _stopped(y, stops)
            # with the noise sample of the step that starts here
            n_next = _noise_row(noise, i, k + 1, noise_every)
            if reason == 0:
                # the discrete logic at t_k+1 before the sample is recorded, so that a sample
                # shows the modes in force from that instant on; f1 of the next step
                changed = step_boundary((k + 1) * h, y, f1, cfg, model, member, autopilot, i,
                                        n_next, work, no_out)  # fmt: skip
                if changed & CHANGED_MODE and method >= 2:
                    status[i, 2] = 0  # states were reset: restart the multistep history
            if reason != NOT_FINITE and (k + 1) % every == 0:
                # also the sample where a stop condition was met
                signal_vector((k + 1) * h, y, cfg, model, member, autopilot, i, n_next, sig)
                row = (k + 1) // every
                for c in range(rec_cols.shape[0]):
                    records[i, row, c] = sig[rec_cols[c]]
            if reason != 0:
                status[i, 0] = reason
                status[i, 1] = k + 1
                break


@kernel
def start_members(Y, cfg, model, members, autopilot, noise, rec_cols, records):
    """Run the discrete logic at t = 0 (modes engaged at the start, events at t = 0) and
    record sample 0 of every member."""
    sig = np.empty(N_SIGNALS)
    f = np.empty(Y.shape[1])
    work = new_work(cfg)
    for i in range(Y.shape[0]):
        member = _member(members, i)
        step_boundary(0.0, Y[i], f, cfg, model, member, autopilot, i, noise[i, 0], work,
                      np.empty(0))  # fmt: skip
        signal_vector(0.0, Y[i], cfg, model, member, autopilot, i, noise[i, 0], sig)
        for c in range(rec_cols.shape[0]):
            records[i, 0, c] = sig[rec_cols[c]]


@kernel
def derivative_one(t, y, cfg, model, member, autopilot, i, noise):
    """Combined state derivative of member i (scipy's adaptive integrators, linearisation)."""
    ydot = np.empty(y.shape[0])
    derivative(t, y, ydot, cfg, model, member, autopilot, i, noise, new_work(cfg), np.empty(0))
    return ydot


@kernel
def signals_one(t, y, cfg, model, member, autopilot, i, noise):
    """The signal vector of member i (for scipy's adaptive integrators)."""
    sig = np.empty(N_SIGNALS)
    signal_vector(t, y, cfg, model, member, autopilot, i, noise, sig)
    return sig
