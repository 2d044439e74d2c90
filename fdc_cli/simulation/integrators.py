"""Integrating a prepared run: the compiled fixed-step loop in chunks, or scipy's adaptive
methods member by member (reference accuracy).

    start(run)              the discrete logic at t = 0 and the first recorded sample
    advance(run, k_end)     fixed-step integration of all running members up to step k_end
    integrate_fixed(run)    start, then advance in chunks to the end (progress, Ctrl-C)
    integrate_adaptive(run)
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from ..model._jit import kernel_array
from . import kernel, pointwise, step_kernel
from .recording import RecordSink
from .run import PreparedRun
from .start_kernel import start_members
from .stops import FIRST_CODE

#: member-steps per compiled call: progress and Ctrl-C are honoured between chunks
CHUNK_MEMBER_STEPS = 200_000


def start(run: PreparedRun) -> None:
    """Run the discrete logic at t = 0 and record sample 0 of every member."""
    start_members(*run.start_arguments())


def advance(run: PreparedRun, k_end: int) -> None:
    """Integrate every running member from run.steps_done to step k_end (fixed step)."""
    k_end = min(k_end, run.n_steps)
    function, arguments = chunk_call(run, k_end)
    function(*arguments)
    run.steps_done = k_end


def chunk_call(run: PreparedRun, k_end: int, serial: bool | None = None) -> tuple:
    """(kernel, arguments) that advance the run to step k_end. On all cores (kernel.run_chunk)
    unless `serial` (default: one member, or numba on one thread, as in a batch's workers):
    then on this thread, by the stepping kernel's loop. That loop is the same (the members
    advance as in run_chunk, to the bit), and a process can load it before it forks (the warm
    server does), where run_chunk's thread pool makes forking unsafe."""
    if serial is None:
        serial = len(run.members) == 1 or _threads() == 1
    arguments = (run.steps_done, k_end, run.h, run.state, *run.loop_arrays, run.stop_table,
                 run.status, run.history, run.rec_cols, run.records)  # fmt: skip
    if serial:
        return step_kernel.step_members, (*arguments, np.empty((len(run.members), 0)), 0)
    return kernel.run_chunk, arguments


def _threads() -> int:
    import numba

    return numba.get_num_threads()


def all_stopped(run: PreparedRun) -> bool:
    return bool(np.all(run.status[:, kernel.ST_REASON] != 0))


def integrate_fixed(
    run: PreparedRun,
    progress: Callable[[float], None] | None = None,
    sink: RecordSink | None = None,
) -> None:
    """The whole run with the scenario's fixed-step method; `progress(fraction)` between
    chunks, and the samples each chunk finished to `sink`. Stops early once every member
    has stopped."""
    start(run)
    chunk = max(1, min(run.n_steps, CHUNK_MEMBER_STEPS // max(1, len(run.members))))
    written = 0
    while run.steps_done < run.n_steps:
        advance(run, run.steps_done + chunk)
        if sink is not None:
            written = _hand_over(run, sink, written)
        if progress is not None:
            progress(run.steps_done / run.n_steps)
        if all_stopped(run):
            break


def _hand_over(run: PreparedRun, sink: RecordSink, written: int) -> int:
    """Give `sink` the samples finished since the first `written`; the samples now written.
    The time it takes is added to run.sink_time (not integration)."""
    done = run.samples_done()
    if done > written:
        started = time.perf_counter()
        try:
            sink.append(run.sample_times(written, done), run.records[:, written:done])
        finally:
            run.sink_time += time.perf_counter() - started
    return max(done, written)


def integrate_adaptive(run: PreparedRun, progress: Callable[[float], None] | None = None) -> None:
    """The whole run with scipy's adaptive method, member by member, recording on the
    output grid; the stop table becomes terminal events."""
    from scipy.integrate import solve_ivp

    times = np.arange(run.n_records) * run.every * run.h
    noise_dt = run.noise_every * run.h
    section = run.scenario.integrator
    for i in range(len(run.members)):
        member = run.member_arrays(i)

        def rhs(t, y, i=i, member=member):
            return pointwise.derivative_one(t, kernel_array(y), run.config, run.model,
                                            member, None, None, 0, run.noise_at(i, t))  # fmt: skip

        solution = solve_ivp(
            rhs,
            (0.0, times[-1]),
            run.state[i].copy(),
            t_eval=times,
            method="LSODA" if section.method == "lsoda" else section.method.upper(),
            rtol=section.rtol,
            atol=section.atol,
            events=[_event(run, s) for s in run.stops],
            # held noise: the solver must not step over a sample
            max_step=noise_dt if run.scenario.turbulence else np.inf,
        )
        for row, t in enumerate(solution.t):
            sig = pointwise.signals_one(
                t,
                kernel_array(solution.y[:, row]),
                run.config,
                run.model,
                member,
                None,
                None,
                0,
                run.noise_at(i, t),
            )
            run.records[i, row] = sig[run.rec_cols]
        run.state[i] = solution.y[:, -1]
        _record_status(run, i, solution)
        if progress is not None:
            progress((i + 1) / len(run.members))
    run.steps_done = run.n_steps


def _record_status(run: PreparedRun, i: int, solution) -> None:
    stopped = [j for j, ev in enumerate(solution.t_events) if len(ev)]
    if stopped:
        j = stopped[0]
        run.status[i, kernel.ST_REASON] = j + FIRST_CODE
        run.status[i, kernel.ST_STEP] = round(solution.t_events[j][0] / run.h)
    elif solution.status != 0 or not np.all(np.isfinite(solution.y)):
        run.status[i, kernel.ST_REASON] = kernel.NOT_FINITE
        run.status[i, kernel.ST_STEP] = round(solution.t[-1] / run.h)


def _event(run: PreparedRun, stop):
    """A terminal solve_ivp event for a stop condition (zero crossing of the bound)."""
    index = run.state_names.index(stop.state)

    def crossing(t, y):
        return stop.value_past_limit(y[index])

    crossing.terminal = True
    crossing.direction = -1
    return crossing
