"""The compiled evaluation of a controller inside the simulation loop.

    control_early(t, y, w, offset, c, i, bus, u)
        before the aircraft model: the bus's time, states and wind, the references and the
        blocks that need no model output (continuous), the held values (discrete); adds the
        control outputs (directly, or the actuator positions) to the inputs u.
    control_late(y, ydot, out, offset, c, i, bus, u)
        after it: the bus's inputs, derivatives and outputs, the remaining blocks, and the
        derivatives of the block and actuator states into ydot.
    control_update(t, y, offset, c, i, bus) -> changed
        at each step boundary: samples (sample-hold, noise, latches; a discrete controller's
        whole evaluation at its sample instants). Returns 1 when outputs may have changed.
    control_start(y, offset, c, i, bus)
        one pass of the steady start: filter states in equilibrium with their inputs.
    control_signals(y, offset, c, i, bus, sig)
        the recorded signals (references, blocks, commands, applied increments, states).

`c` is a ControlArrays (member i: c.blocks[i], ...). Rows and columns: layout.py.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..model._jit import inline_kernel, kernel
from ..simulation.pilot_inputs.kernel import pilot_inputs
from .block_kernels import (
    block_derivative,
    block_input,
    block_output,
    clip,
    condition_holds,
    discrete_update,
    gaussian,
)
from .layout import (
    A_BUS,
    A_FACTOR,
    A_HIGH,
    A_INPUT,
    A_LOW,
    A_OMEGA,
    A_RATE,
    A_STATE,
    A_TAU,
    A_TYPE,
    A_ZETA,
    B_DISC,
    B_KIND,
    B_N_STATES,
    B_N_WIRES,
    B_OUT,
    B_PARAM,
    B_PHASE,
    B_STATE,
    D_HELD,
    D_NEXT_SAMPLE,
    DELAY_SAMPLES,
    DIRECT,
    LINEAR,
    NOISE,
    PID,
    RATE_LIMIT,
    SAMPLE_HOLD,
    SECOND_ORDER,
    SWITCH,
)  # fmt: skip
from .signals import (
    BUS_DERIVATIVES,
    BUS_INPUTS,
    BUS_OUTPUTS,
    BUS_REFERENCES,
    BUS_STATES,
    BUS_T,
    BUS_WIND,
)


class ControlArrays(NamedTuple):
    """The controllers of an ensemble, stacked along the members (first axis, index i)."""

    blocks: np.ndarray  # (N, n_blocks, BLOCK_ROW.size)
    wires: np.ndarray  # (N, n_wires, WIRE_ROW.size)
    params: np.ndarray  # (N, n_params)
    ref_init: np.ndarray  # (N, n_references)
    ref_pieces: np.ndarray  # (N, n_pieces, N_COLUMNS)
    ref_time: np.ndarray  # reference table times (shared)
    ref_value: np.ndarray
    actuators: np.ndarray  # (N, n_outputs, ACTUATOR.size)
    disc: np.ndarray  # (N, n_disc) discrete states, updated in place by the loop
    period: float  # sample period [s] of a discrete controller; 0: continuous
    n_states: int  # continuous states (blocks, then actuators)
    late: int  # 1: some block reads the aircraft model's outputs
    steady: int  # 1: start the filter states in equilibrium (control_start)


@kernel
def _boundary_samples(blocks, b, params, wires, bus, disc, t):
    """Sample-holds, noise samples and latches due at t; returns 1 if one was taken."""
    kind = int(blocks[b, B_KIND])
    p0 = int(blocks[b, B_PARAM])
    d0 = int(blocks[b, B_DISC])
    if kind == SAMPLE_HOLD and t >= disc[d0 + 1] - 1e-9:
        disc[d0] = block_input(blocks, b, wires, bus, 0)
        disc[d0 + 1] += params[p0]
        return 1
    if kind == NOISE and t >= disc[d0 + 1] - 1e-9:
        disc[d0] = gaussian(params[p0 + 2], round(t / params[p0 + 1]))
        disc[d0 + 1] += params[p0 + 1]
        return 1
    latch = kind == SWITCH and params[p0 + 2] > 0.5 and disc[d0] < 0.5
    if latch and condition_holds(params, p0, block_input(blocks, b, wires, bus, 0)):
        disc[d0] = 1.0
        return 1
    return 0


@inline_kernel
def _references(t, c, i, bus):
    nr = c.ref_init.shape[1]
    refs = bus[BUS_REFERENCES : BUS_REFERENCES + nr]
    for j in range(nr):
        refs[j] = c.ref_init[i, j]
    if c.ref_pieces.shape[1] > 0:
        pilot_inputs(t, c.ref_pieces[i], c.ref_time, c.ref_value, refs)


@kernel
def control_early(t, y, w, offset, c, i, bus, u):
    """Before the aircraft model (module docstring)."""
    bus[BUS_T] = t
    for j in range(12):
        bus[BUS_STATES + j] = y[j]
    for j in range(6):
        bus[BUS_WIND + j] = w[j]
    disc = c.disc[i]
    if c.period > 0.0:  # the values held since the last sample
        for j in range(bus.shape[0] - BUS_REFERENCES):
            bus[BUS_REFERENCES + j] = disc[D_HELD + j]
    else:
        _references(t, c, i, bus)
        blocks, params, wires = c.blocks[i], c.params[i], c.wires[i]
        for b in range(blocks.shape[0]):
            if blocks[b, B_PHASE] == 0.0:
                xo = offset + int(blocks[b, B_STATE])
                bus[int(blocks[b, B_OUT])] = block_output(blocks, b, params, wires, bus, y, xo,
                                                          disc, t, 0.0)  # fmt: skip
    acts = c.actuators[i]
    for a in range(acts.shape[0]):
        if int(acts[a, A_TYPE]) == DIRECT:
            u[int(acts[a, A_INPUT])] += acts[a, A_FACTOR] * bus[int(acts[a, A_BUS])]
        else:
            x = y[offset + int(acts[a, A_STATE])]
            u[int(acts[a, A_INPUT])] += clip(x, acts[a, A_LOW], acts[a, A_HIGH])


@kernel
def control_late(y, ydot, out, offset, c, i, bus, u):
    """After the aircraft model (module docstring); out: the model outputs, or empty."""
    for j in range(6):
        bus[BUS_INPUTS + j] = u[j]
    for j in range(12):
        bus[BUS_DERIVATIVES + j] = ydot[j]
    for j in range(out.shape[0]):
        bus[BUS_OUTPUTS + j] = out[j]
    if c.period == 0.0:
        disc = c.disc[i]
        blocks, params, wires = c.blocks[i], c.params[i], c.wires[i]
        t = bus[BUS_T]
        for b in range(blocks.shape[0]):
            if blocks[b, B_PHASE] == 1.0:
                xo = offset + int(blocks[b, B_STATE])
                bus[int(blocks[b, B_OUT])] = block_output(blocks, b, params, wires, bus, y, xo,
                                                          disc, t, 0.0)  # fmt: skip
        for b in range(blocks.shape[0]):
            if blocks[b, B_N_STATES] > 0:
                xo = offset + int(blocks[b, B_STATE])
                block_derivative(blocks, b, params, wires, bus, y, xo, ydot)
    acts = c.actuators[i]
    for a in range(acts.shape[0]):
        kind = int(acts[a, A_TYPE])
        if kind == DIRECT:
            continue
        k = offset + int(acts[a, A_STATE])
        command = acts[a, A_FACTOR] * bus[int(acts[a, A_BUS])]
        x, rate = y[k], acts[a, A_RATE]
        if kind == SECOND_ORDER:
            v = y[k + 1]
            omega = acts[a, A_OMEGA]
            xdot = clip(v, -rate, rate)
            ydot[k + 1] = omega * omega * (command - x) - 2.0 * acts[a, A_ZETA] * omega * v
        else:
            xdot = clip((command - x) / acts[a, A_TAU], -rate, rate)
        if (x >= acts[a, A_HIGH] and xdot > 0.0) or (x <= acts[a, A_LOW] and xdot < 0.0):
            xdot = 0.0
        ydot[k] = xdot


@kernel
def control_update(t, y, offset, c, i, bus):
    """At a step boundary, with the bus of the derivative at (t, y) (module docstring)."""
    disc = c.disc[i]
    blocks, params, wires = c.blocks[i], c.params[i], c.wires[i]
    n_blocks = blocks.shape[0]
    if c.period == 0.0:
        changed = 0
        for b in range(n_blocks):
            changed |= _boundary_samples(blocks, b, params, wires, bus, disc, t)
        return changed
    if t < disc[D_NEXT_SAMPLE] - 1e-9:
        return 0
    disc[D_NEXT_SAMPLE] += c.period
    for b in range(n_blocks):  # noise samples of this instant
        if int(blocks[b, B_KIND]) == NOISE:
            _boundary_samples(blocks, b, params, wires, bus, disc, t)
    _references(t, c, i, bus)
    for b in range(n_blocks):
        xo = int(blocks[b, B_DISC])
        bus[int(blocks[b, B_OUT])] = block_output(blocks, b, params, wires, bus, disc, xo, disc,
                                                  t, c.period)  # fmt: skip
    for b in range(n_blocks):
        if int(blocks[b, B_KIND]) != NOISE:
            _boundary_samples(blocks, b, params, wires, bus, disc, t)
        discrete_update(blocks, b, params, wires, bus, disc, int(blocks[b, B_DISC]),
                        bus[int(blocks[b, B_OUT])], c.period)  # fmt: skip
    for j in range(bus.shape[0] - BUS_REFERENCES):
        disc[D_HELD + j] = bus[BUS_REFERENCES + j]
    return 1


@kernel
def control_start(y, offset, c, i, bus):
    """One pass of the steady start: each block's states in equilibrium with its inputs as
    the bus holds them (integrators and the PID's integral keep theirs), the actuators at
    their commands."""
    disc = c.disc[i]
    blocks, params, wires = c.blocks[i], c.params[i], c.wires[i]
    discrete = c.period > 0.0
    xs = disc if discrete else y
    for b in range(blocks.shape[0]):
        kind = int(blocks[b, B_KIND])
        xo = int(blocks[b, B_DISC]) if discrete else offset + int(blocks[b, B_STATE])
        p0 = int(blocks[b, B_PARAM])
        u = block_input(blocks, b, wires, bus, 0) if blocks[b, B_N_WIRES] > 0 else 0.0
        if kind == LINEAR:
            _steady_linear(blocks, b, params, wires, bus, xs, xo, discrete)
        elif kind == PID and params[p0 + 3] > 0.0:
            xs[xo + 1] = u
        elif kind == RATE_LIMIT:
            xs[xo] = u
        elif kind == DELAY_SAMPLES:
            for j in range(int(params[p0])):
                xs[xo + j] = u
        elif kind == SAMPLE_HOLD:
            disc[int(blocks[b, B_DISC])] = u
        bus[int(blocks[b, B_OUT])] = block_output(blocks, b, params, wires, bus, xs, xo, disc,
                                                  bus[BUS_T], 0.0)  # fmt: skip
    if discrete:
        for j in range(bus.shape[0] - BUS_REFERENCES):
            disc[D_HELD + j] = bus[BUS_REFERENCES + j]
    acts = c.actuators[i]
    for a in range(acts.shape[0]):
        if int(acts[a, A_TYPE]) != DIRECT:
            k = offset + int(acts[a, A_STATE])
            command = acts[a, A_FACTOR] * bus[int(acts[a, A_BUS])]
            y[k] = clip(command, acts[a, A_LOW], acts[a, A_HIGH])
            if int(acts[a, A_TYPE]) == SECOND_ORDER:
                y[k + 1] = 0.0


@kernel
def _steady_linear(blocks, b, params, wires, bus, xs, xo, discrete):
    """x with A x + B u = 0 (continuous) or x = Ad x + Bd u (discrete), when it is unique."""
    p0 = int(blocks[b, B_PARAM])
    n, m = int(params[p0]), int(params[p0 + 1])
    if n == 0:
        return
    A = params[p0 + 2 : p0 + 2 + n * n].copy().reshape(n, n)
    B = params[p0 + 2 + n * n : p0 + 2 + n * n + n * m].copy().reshape(n, m)
    A = np.eye(n) - A if discrete else -A
    rhs = np.zeros(n)
    for k in range(m):
        uk = block_input(blocks, b, wires, bus, k)
        for r in range(n):
            rhs[r] += B[r, k] * uk
    if abs(np.linalg.det(A)) < 1e-12:
        return  # an integrating block: it keeps its states
    x = np.linalg.solve(A, rhs)
    for r in range(n):
        xs[xo + r] = x[r]


@kernel
def control_signals(y, offset, c, i, bus, sig):
    """The recorded signals: references and block outputs (bus order), then per output its
    command and applied increment, the continuous states, the blocks' discrete states."""
    held = bus.shape[0] - BUS_REFERENCES
    k = 0
    for j in range(held):
        sig[k] = bus[BUS_REFERENCES + j]
        k += 1
    acts = c.actuators[i]
    for a in range(acts.shape[0]):
        command = acts[a, A_FACTOR] * bus[int(acts[a, A_BUS])]
        sig[k] = command
        if int(acts[a, A_TYPE]) == DIRECT:
            sig[k + 1] = command
        else:
            x = y[offset + int(acts[a, A_STATE])]
            sig[k + 1] = clip(x, acts[a, A_LOW], acts[a, A_HIGH])
        k += 2
    for j in range(c.n_states):
        sig[k] = y[offset + j]
        k += 1
    disc = c.disc[i]
    for j in range(D_HELD + held, disc.shape[0]):
        sig[k] = disc[j]
        k += 1
