"""The compiled simulation loop: fixed-step integration of an ensemble, with recording.

The state vector of a member is laid out by simulation/layout.py (aircraft states, ground
distance, gust distances, turbulence filters, autopilot states). For each member the loop
integrates steps k0..k1 with the chosen method, checks the stop conditions after every step,
runs the autopilot's discrete logic at every step boundary (discrete_logic; at t = 0 in
start_kernel.start_members) and then records the signal vector (layout.SIGNALS) every `record_every`
steps. integrators.py calls it in chunks (progress and Ctrl-C between them).

Arguments are named tuples (attribute access compiles to plain loads; see model/_jit.py):
  config     LoopConfig: the run's switches and offsets
  model      fdc_cli.model.aircraft.ModelArrays: the aircraft (equations_of_motion)
  ensemble   EnsembleArrays: per-member arrays stacked along a first axis (tables shared);
             member_arrays(ensemble, i) is member i's MemberArrays
  autopilot  None without an autopilot, else fdc_cli.autopilot.AutopilotArrays stacked along
             the members (index i); numba compiles the kernels separately for None, without
             the autopilot's code (`is None` on an argument is resolved at compile time)
  stops      float64 (n, STOP_WIDTH) rows: state index, kind (STOP_*), limit, reason code
  status     int64 (N, STATUS_WIDTH): reason code of the stop (0: running), step of the stop,
             derivatives in the Adams-Bashforth history
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..autopilot.kernels import (
    autopilot_deflections,
    autopilot_derivative,
    autopilot_signals,
    autopilot_update,
)
from ..autopilot.kernels import new_work as new_autopilot_work
from ..autopilot.layout import CHANGED_DERIVATIVE, CHANGED_MODE, N_MEAS
from ..autopilot.sensors import build_measurements
from ..control.kernels import (
    control_early,
    control_late,
    control_signals,
    control_update,
)
from ..control.layout import FRAME
from ..layout import Layout
from ..model._jit import inline_kernel, kernel, managed_kernel, parallel_kernel, prange
from ..model.equations_of_motion import N_OUTPUTS, evaluate, work_size
from ..model.signals import INPUT_NAMES, WIND_NAMES
from ..model.thrust_equations import evaluate_at as evaluate_jet_at
from ..navigation.layout import N_OUT as N_NAV_OUT
from ..navigation.signals import all_navaid_signals
from .fixed_step import AB2, rk4_step, take_step
from .layout import (
    FIRST_GUST,
    GROUND,
    N_AIRCRAFT,
    N_ENGINE_STATES,
    N_SIGNALS,
    SIG_AUTOPILOT,
    SIG_DERIVATIVES,
    SIG_EARTH_WIND,
    SIG_ENGINE_DERIVATIVES,
    SIG_ENGINE_STATES,
    SIG_INPUTS,
    SIG_OUTPUTS,
    SIG_STATES,
    SIG_TURBULENCE,
    SIG_WIND,
)
from .pilot_inputs import pilot_inputs
from .turbulence import turbulence
from .wind import E_WIND, EARTH_SIZE, body_wind, earth_wind, gust_rates

#: the aircraft model: the Beaver's equations (piston engine), the linear model about the
#: trim, the thrust equations of a jet engine with its own states (thrust_equations.py)
MODEL_NONLINEAR, MODEL_LINEAR, MODEL_JET = 0, 1, 2
STOP_BELOW, STOP_ABOVE, STOP_ABS_ABOVE = 0, 1, 2
NOT_FINITE = 1  # reason code of a non-finite state; stop table rows have codes from 2

STOP_ROW = Layout("state", "kind", "limit", "code")
STOP_STATE, STOP_KIND, STOP_LIMIT, STOP_CODE = STOP_ROW.offsets()
STATUS = Layout("reason", "step", "history")
ST_REASON, ST_STEP, ST_HISTORY = STATUS.offsets()
N_INPUTS = len(INPUT_NAMES)
N_WIND = len(WIND_NAMES)  # the body-axis wind and its rates
N_AP_DEFLECTIONS = 3  # the autopilot moves deltae, deltaa, deltar
#: the linear model about (x0, u0): one row per aircraft state, [xdot0 | A | B_u | B_wind]
LINEAR_ROW = Layout("xdot0", ("A", N_AIRCRAFT), ("B_inputs", N_INPUTS), ("B_wind", N_WIND))
_, LIN_A, LIN_B, LIN_W = LINEAR_ROW.offsets()


class LoopConfig(NamedTuple):
    """The run's switches and state offsets (fixed for the whole run)."""

    model: int  # MODEL_NONLINEAR, MODEL_LINEAR or MODEL_JET
    method: int  # EULER, RK4, AB2, AB3
    record_every: int  # steps between recorded samples
    wind: int  # 1: deterministic wind components
    gusts: int  # number of gusts (distance states from FIRST_GUST)
    turbulence: int  # 1: turbulence filters
    turbulence_offset: int  # state index of the first turbulence filter state
    noise_every: int  # steps per white-noise sample
    autopilot_offset: int  # state index of the first autopilot state
    navaids: int  # navigation aids the autopilot reads
    control_offset: int = 0  # state index of the first control-law state
    control_bus: int = 0  # length of the controller's signal bus (control/signals.py)
    control_signals: int = 0  # recorded control signals, after the SIGNALS vector
    engine_offset: int = 0  # state index of the first of an engine's own states
    engine_states: int = 0  # the number of those (MODEL_JET: the power level)
    equations: int = 0  # MODEL_JET: the address of its equations (compiled_equations)


class EnsembleArrays(NamedTuple):
    """Per-member arrays stacked along a first axis N (the input tables are shared)."""

    x0: np.ndarray  # (N, n_x) trim state (the aircraft's states)
    u0: np.ndarray  # (N, 6) trim inputs (the aircraft's, then zero)
    pieces: np.ndarray  # (N, n_pieces, width) pilot-input pieces (pilot_inputs)
    table_time: np.ndarray  # pilot-input table times, all tables end to end
    table_value: np.ndarray  # pilot-input table values
    wind: np.ndarray  # (N, n_components, width) wind components (wind.py)
    turbulence: np.ndarray  # (N, 3, width) turbulence filter rows (turbulence.py)
    linear: np.ndarray  # (N, 12, LINEAR_ROW.size) linear model (linear runs)
    command: np.ndarray  # (N, 6) external commands added to the inputs (zero: none)


class MemberArrays(NamedTuple):
    """The arrays of one member (the fields of EnsembleArrays without the first axis)."""

    x0: np.ndarray
    u0: np.ndarray
    pieces: np.ndarray
    table_time: np.ndarray
    table_value: np.ndarray
    wind: np.ndarray
    turbulence: np.ndarray
    linear: np.ndarray
    command: np.ndarray


N_FRAME = FRAME.size


class Work(NamedTuple):
    """Scratch arrays of `derivative`, which also return what it computed on the way."""

    u: np.ndarray  # inputs (6)
    w: np.ndarray  # body-axis wind and its rates (N_WIND)
    earth: np.ndarray  # Earth wind and body-axis gusts (wind.EARTH)
    gust: np.ndarray  # turbulence velocities and rates (6)
    scratch: np.ndarray  # turbulence scratch (6)
    deflections: np.ndarray  # autopilot actuator deflections (3)
    meas: np.ndarray  # autopilot measurements (N_MEAS)
    nav: np.ndarray  # navigation signals (n_aids, N_NAV_OUT)
    autopilot: np.ndarray  # the autopilot's own scratch
    bus: np.ndarray  # the controller's signal bus (control/signals.py)
    frame: np.ndarray  # the call frame of its compiled blocks (control/layout.FRAME), int64
    model_out: np.ndarray  # the model outputs a controller reads (N_OUTPUTS)
    model: np.ndarray  # the aircraft model's scratch (equations_of_motion.work_size)


@inline_kernel
def member_arrays(ensemble, i):
    """Member i's MemberArrays."""
    e = ensemble
    return MemberArrays(
        e.x0[i],
        e.u0[i],
        e.pieces[i],
        e.table_time,
        e.table_value,
        e.wind[i],
        e.turbulence[i],
        e.linear[i],
        e.command[i],
    )


@managed_kernel
def new_work(config, model):
    """Scratch arrays of `derivative`; w, earth and gust start at zero. The autopilot's arrays
    are sized by config, the aircraft model's by its arrays (ModelArrays)."""
    return Work(
        np.empty(N_INPUTS),
        np.zeros(N_WIND),
        np.zeros(EARTH_SIZE),
        np.zeros(6),
        np.empty(6),
        np.zeros(N_AP_DEFLECTIONS),
        np.zeros(N_MEAS),
        np.zeros((config.navaids, N_NAV_OUT)),
        new_autopilot_work(),
        np.zeros(config.control_bus),
        np.zeros(N_FRAME, np.int64),
        np.zeros(N_OUTPUTS),
        np.empty(work_size(model.parameters, model.terms)),
    )


@inline_kernel
def _linear_derivative(y, u, w, member, ydot):
    """The linear model about (x0, u0): xdot = xdot0 + A dx + B [du, w]."""
    lin, x0, u0 = member.linear, member.x0, member.u0
    for r in range(N_AIRCRAFT):
        acc = lin[r, 0]
        for c in range(N_AIRCRAFT):
            acc += lin[r, LIN_A + c] * (y[c] - x0[c])
        for c in range(N_INPUTS):
            acc += lin[r, LIN_B + c] * (u[c] - u0[c])
        for c in range(N_WIND):
            acc += lin[r, LIN_W + c] * w[c]
        ydot[r] = acc


@inline_kernel
def derivative(t, y, ydot, config, model, member, autopilot, control, i, noise, work, out):
    """State derivative ydot of one member at time t.

    noise (3,): white-noise samples of this step; work (Work) returns the inputs, the wind
    and turbulence on the way; with `out` non-empty also the model outputs. With the
    autopilot (member index i), work also returns its deflections, the measurements and the
    navigation signals at (t, y), which autopilot_update and autopilot_signals read.
    """
    u, w = work.u, work.w
    for j in range(N_INPUTS):  # external commands (stepping) add as the control laws' do
        u[j] = member.u0[j] + member.command[j]
    pilot_inputs(t, member.pieces, member.table_time, member.table_value, u)
    if autopilot is not None:  # the actuator deflections add to trim and pilot inputs
        autopilot_deflections(y, config.autopilot_offset, autopilot.prm[i], work.deflections)
        for j in range(N_AP_DEFLECTIONS):
            u[j] += work.deflections[j]
    n_gusts = config.gusts
    gusts = y[FIRST_GUST : FIRST_GUST + n_gusts]
    if config.wind != 0:
        earth_wind(t, y, gusts, member.wind, work.earth)
        body_wind(y, work.earth, w)
    elif config.turbulence != 0:
        for j in range(N_WIND):
            w[j] = 0.0
    if config.turbulence != 0:
        turbulence(
            y, config.turbulence_offset, member.turbulence, noise, ydot, work.gust, work.scratch
        )
        for j in range(N_WIND):  # the turbulence adds to the wind, component by component
            w[j] += work.gust[j]
    model_out = out
    if control is not None:  # the control laws add to the inputs
        control_early(t, y, w, config.control_offset, control, i, work.bus, work.frame, u)
        if control.late != 0 and out.shape[0] == 0:
            model_out = work.model_out
    if config.model == MODEL_NONLINEAR:
        evaluate(y, u, w, model.parameters, model.terms, model.code, ydot, model_out, work.model)
    elif config.model == MODEL_JET:
        evaluate_jet_at(config.equations, y, u, w, model.parameters, model.terms, model.code,
                        ydot, config.engine_offset, model_out, work.model)  # fmt: skip
    else:
        _linear_derivative(y, u, w, member, ydot)
    ydot[GROUND] = math.hypot(ydot[9], ydot[10])
    if n_gusts:
        gust_rates(t, y, y[GROUND], member.wind, ydot[FIRST_GUST : FIRST_GUST + n_gusts])
    if autopilot is not None:
        build_measurements(y, ydot, work.meas)
        if config.navaids > 0:
            a = autopilot
            all_navaid_signals(t, y, a.nav_prm[i], a.nav_noise[i], a.nav_dt[i], a.nav_count[i],
                               work.nav)  # fmt: skip
        ap, offset = autopilot, config.autopilot_offset
        autopilot_derivative(t, y, offset, ap.prm[i], ap.disc[i], work.meas, work.nav,
                             work.deflections, ydot, work.autopilot)  # fmt: skip
    if control is not None:
        control_late(y, ydot, model_out, config.control_offset, control, i, work.bus,
                     work.frame, u)  # fmt: skip


@inline_kernel
def discrete_logic(t, y, config, autopilot, control, i, work):
    """The discrete logic at the step boundary t, after the derivative at (t, y) filled
    `work`: the autopilot's events, captures and samples, the control laws' samples.
    Returns (the autopilot's CHANGED_* bits, 0 without an autopilot; whether they changed
    the derivative, which is then to be evaluated again)."""
    changed = 0
    again = False
    if autopilot is not None:
        ap, offset = autopilot, config.autopilot_offset
        changed = autopilot_update(t, y, offset, ap.prm[i], ap.disc[i], work.meas, work.nav,
                                   work.autopilot)  # fmt: skip
        again = (changed & CHANGED_DERIVATIVE) != 0
    if control is not None and (control.period > 0.0 or control.sampled != 0):
        again = control_update(t, y, config.control_offset, control, i, work.bus) != 0 or again
    return changed, again


@kernel
def derivative_call(t, y, ydot, config, model, member, autopilot, control, i, noise, work, out):
    """`derivative` compiled once as a function of its own, for the callers off the
    integration's path (the start, the recorded signals, the pointwise kernels): each
    inlined call compiles it once more (seconds), and a call costs a little more."""
    derivative(t, y, ydot, config, model, member, autopilot, control, i, noise, work, out)


@managed_kernel
def signal_vector(t, y, config, model, member, autopilot, control, i, noise, sig):
    """Fill sig (layout.SIGNALS, then the control signals) with the recorded signals at t."""
    ydot = np.empty(y.shape[0])
    out = np.full(N_OUTPUTS, np.nan)  # the linear model leaves the outputs undefined
    work = new_work(config, model)
    derivative_call(t, y, ydot, config, model, member, autopilot, control, i, noise, work, out)
    for j in range(N_AIRCRAFT):
        sig[SIG_STATES + j] = y[j]
        sig[SIG_DERIVATIVES + j] = ydot[j]
    for j in range(N_ENGINE_STATES):
        engine = config.engine_offset + j
        own = j < config.engine_states
        sig[SIG_ENGINE_STATES + j] = y[engine] if own else np.nan
        sig[SIG_ENGINE_DERIVATIVES + j] = ydot[engine] if own else np.nan
    for j in range(N_INPUTS):
        sig[SIG_INPUTS + j] = work.u[j]
    for j in range(N_WIND):
        sig[SIG_WIND + j] = work.w[j]
        sig[SIG_TURBULENCE + j] = work.gust[j]
    for j in range(N_OUTPUTS):
        sig[SIG_OUTPUTS + j] = out[j]
    for j in range(3):
        sig[SIG_EARTH_WIND + j] = work.earth[E_WIND + j]
    ap_sig = sig[SIG_AUTOPILOT:N_SIGNALS]
    if autopilot is not None:
        ap, offset = autopilot, config.autopilot_offset
        autopilot_signals(t, y, offset, ap.prm[i], ap.disc[i], work.meas, work.nav, work.autopilot,
                          ap_sig)  # fmt: skip
    else:
        ap_sig[:] = np.nan
    if control is not None:
        control_signals(y, config.control_offset, control, i, work.bus, sig[N_SIGNALS:])


@kernel
def stop_reason(y, stops):
    """Reason code of the first stop condition met by state y, or 0."""
    for j in range(y.shape[0]):
        if not np.isfinite(y[j]):
            return NOT_FINITE
    for s in range(stops.shape[0]):
        value = y[int(stops[s, STOP_STATE])]
        kind = int(stops[s, STOP_KIND])
        limit = stops[s, STOP_LIMIT]
        if (
            (kind == STOP_BELOW and value < limit)
            or (kind == STOP_ABOVE and value > limit)
            or (kind == STOP_ABS_ABOVE and abs(value) > limit)
        ):
            return int(stops[s, STOP_CODE])
    return 0


@inline_kernel
def noise_row(noise, i, k, every):
    """White-noise samples (3,) of member i held over step k."""
    return noise[i, k // every]


@parallel_kernel
def run_chunk(k0, k1, h, Y, config, model, ensemble, autopilot, control, noise, stops, status,
              history, rec_cols, records):  # fmt: skip
    """Advance every running member from step k0 to step k1 (time k h), recording as it goes.

    Y (N, ny) states, updated in place; noise (N, n_samples, 3); history (N, 3, ny)
    derivative history of the Adams-Bashforth methods; records (N, n_records, len(rec_cols)).
    """
    for member in prange(Y.shape[0]):
        i = np.int64(member)  # (prange's index is unsigned: the serial loop's kernels take int64)
        if status[i, ST_REASON] == 0:
            advance_member(i, k0, k1, h, Y, config, model, ensemble, autopilot, control, noise,
                           stops, status, history, rec_cols, records)  # fmt: skip


@managed_kernel
def advance_member(i, k0, k1, h, Y, config, model, ensemble, autopilot, control, noise, stops,
                   status, history, rec_cols, records):  # fmt: skip
    """Advance running member i from step k0 to step k1 (run_chunk's arguments): allocate the
    scratch, run the uncounted loop (_advance). Shared by run_chunk and the stepping kernel, so
    the loop compiles once per kind of run (inlined into run_chunk, 1000-member ensembles ran
    10 % faster, but each kind of stepped run compiled it once more: minutes)."""
    sig = np.empty(N_SIGNALS + config.control_signals)
    stages = np.empty((5, Y.shape[1]))
    _advance(i, k0, k1, h, Y, config, model, ensemble, autopilot, control, noise, stops,
             status, history, rec_cols, records, sig, np.empty(0), new_work(config, model),
             stages)  # fmt: skip


@inline_kernel
def _record(t, y, config, model, member, autopilot, control, i, noise, sig, rec_cols, records,
            row, states_only):  # fmt: skip
    """Record the sample `row` of member i at t: the columns rec_cols of the signal vector
    (copied from y when they are aircraft states only, else from signal_vector)."""
    if not states_only:
        signal_vector(t, y, config, model, member, autopilot, control, i, noise, sig)
    for c in range(rec_cols.shape[0]):
        col = rec_cols[c]
        records[i, row, c] = y[col - SIG_STATES] if states_only else sig[col]


@kernel
def _advance(i, k0, k1, h, Y, config, model, ensemble, autopilot, control, noise, stops,
             status, history, rec_cols, records, sig, no_out, work, stages):  # fmt: skip
    """advance_member's loop, with its scratch (no reference counting: model/_jit.py). Each
    boundary t_k: the stop conditions, f1 and the discrete logic (discrete_logic), the
    sample; then the step from t_k. Every evaluation of the step goes through one call of
    the inlined derivative: each inlined call compiles all of it once more (seconds a call;
    a loop with two such calls compiled 1.5 times as long)."""
    ny = Y.shape[1]
    method, every, noise_every = config.method, config.record_every, config.noise_every
    member = member_arrays(ensemble, i)
    y = Y[i]
    tmp = stages[4]
    hist = history[i]
    states_only = True  # only aircraft states recorded: copied from y
    for c in range(rec_cols.shape[0]):
        states_only &= SIG_STATES <= rec_cols[c] < SIG_STATES + N_AIRCRAFT
    for k in range(k0, k1 + 1):
        t = k * h
        n_k = noise_row(noise, i, k, noise_every)  # the noise sample of the step from t_k
        after_step = k > k0  # (the discrete logic at t_k0 ran already: start_members, or
        reason = stop_reason(y, stops) if after_step else 0  # the end of the last chunk)
        if reason != 0:
            if reason != NOT_FINITE and k % every == 0:  # the sample where it was met
                _record(t, y, config, model, member, autopilot, control, i, n_k, sig,
                        rec_cols, records, k // every, states_only)  # fmt: skip
            status[i, ST_REASON] = reason
            status[i, ST_STEP] = k
            return
        # The evaluations from t_k, at one call of the inlined derivative: f1, again if the
        # discrete logic at t_k changed it (run before the sample is recorded, so that a
        # sample shows the modes in force from that instant on), then an RK4 step's f2..f4.
        logic = after_step
        rk = False
        stage = 0
        while True:
            if stage == 0:
                t_s, y_s = t, y
            else:
                c = h if stage == 3 else 0.5 * h
                previous = stages[stage - 1]
                for j in range(ny):
                    tmp[j] = y[j] + c * previous[j]
                t_s, y_s = t + c, tmp
            derivative(t_s, y_s, stages[stage], config, model, member, autopilot, control, i,
                       n_k, work, no_out)  # fmt: skip
            if stage == 0:
                if logic:
                    logic = False
                    changed, again = discrete_logic(t, y, config, autopilot, control, i, work)
                    if changed & CHANGED_MODE and method >= AB2:
                        status[i, ST_HISTORY] = 0  # states were reset: restart the history
                    if again:
                        continue  # f1 once more, after the logic
                if after_step and k % every == 0:
                    _record(t, y, config, model, member, autopilot, control, i, n_k, sig,
                            rec_cols, records, k // every, states_only)  # fmt: skip
                if k == k1:
                    return
                rk = rk4_step(method, status[i, ST_HISTORY])
            if not rk or stage == 3:
                break
            stage += 1
        status[i, ST_HISTORY] += take_step(y, stages, hist, method, h, rk)
