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

import math
from typing import NamedTuple

import numpy as np

from ..model._jit import inline_kernel, kernel
from ..simulation.pilot_inputs.kernel import pilot_inputs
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
    AW_BACK_CALCULATION,
    AW_CLAMPING,
    B_DISC,
    B_KIND,
    B_N_STATES,
    B_N_WIRES,
    B_OUT,
    B_PARAM,
    B_PHASE,
    B_STATE,
    B_WIRE,
    D_HELD,
    D_NEXT_SAMPLE,
    DEAD_ZONE,
    DELAY_SAMPLES,
    DIRECT,
    FUNCTION,
    GAIN,
    INTEGRATOR,
    LINEAR,
    LOOKUP,
    NOISE,
    PID,
    POLYNOMIAL,
    PRODUCT,
    QUANTIZER,
    RATE_LIMIT,
    SAMPLE_HOLD,
    SATURATION,
    SCHEDULE,
    SECOND_ORDER,
    SUM,
    SWITCH,
    W_BUS,
    W_FACTOR,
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


@inline_kernel
def _clip(x, low, high):
    return min(max(x, low), high)


@inline_kernel
def _in(c, i, bus, row, k):
    """Value of input k of a block row (factor times the bus value)."""
    w = int(row[B_WIRE]) + k
    return c.wires[i, w, W_FACTOR] * bus[int(c.wires[i, w, W_BUS])]


@kernel
def _interval(points, x):
    """(index j, fraction f) with points[j] <= x <= points[j + 1], clamped to the ends."""
    n = points.shape[0]
    if x <= points[0]:
        return 0, 0.0
    if x >= points[n - 1]:
        return n - 2, 1.0
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if points[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - points[lo]) / (points[lo + 1] - points[lo])


@kernel
def table_value(p, x1, x2):
    """Linear (1-D) or bilinear (2-D) interpolation in a table [dims, n1, n2, bp1, bp2,
    values]; the end values outside."""
    dims, n1, n2 = int(p[0]), int(p[1]), int(p[2])
    bp1 = p[3 : 3 + n1]
    j, f = _interval(bp1, x1)
    if dims == 1:
        v = p[3 + n1 :]
        return v[j] + f * (v[j + 1] - v[j])
    bp2 = p[3 + n1 : 3 + n1 + n2]
    v = p[3 + n1 + n2 :]
    k, g = _interval(bp2, x2)
    a = v[j * n2 + k] + g * (v[j * n2 + k + 1] - v[j * n2 + k])
    b = v[(j + 1) * n2 + k] + g * (v[(j + 1) * n2 + k + 1] - v[(j + 1) * n2 + k])
    return a + f * (b - a)


@kernel
def gaussian(stream, index):
    """A standard normal sample, a function of (stream, index) only (splitmix64 hashing and
    the Box-Muller transform): the same in every run, thread and member order."""
    z = np.uint64(stream) * np.uint64(0x100000001B3) + np.uint64(index)
    a = _mix(z)
    b = _mix(a)
    u1 = (float(a >> np.uint64(11)) + 1.0) / 9007199254740993.0
    u2 = float(b >> np.uint64(11)) / 9007199254740992.0
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


@kernel
def _mix(z):
    z = z + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@kernel
def _condition(p, value):
    return value > p[0] if p[1] > 0.5 else value < p[0]


@kernel
def block_output(c, i, row, bus, xs, xo, disc, t, period):
    """The output of one block. xs[xo:] holds its states (the member's state vector for a
    continuous controller, its discrete states for a discrete one: period > 0)."""
    kind = int(row[B_KIND])
    p = c.params[i, int(row[B_PARAM]) :]
    d0 = int(row[B_DISC])
    if kind == GAIN:
        return p[0] * _in(c, i, bus, row, 0)
    if kind == SUM:
        acc = p[0]
        for k in range(int(row[B_N_WIRES])):
            acc += _in(c, i, bus, row, k)
        return acc
    if kind == PRODUCT:
        acc = 1.0
        for k in range(int(row[B_N_WIRES])):
            acc *= _in(c, i, bus, row, k)
        return acc
    if kind == INTEGRATOR:
        return _clip(xs[xo], p[1], p[2])
    if kind == PID:
        e = _in(c, i, bus, row, 0)
        return _clip(_pid_unlimited(p, e, xs[xo], xs[xo + 1]), p[4], p[5])
    if kind == LINEAR:
        n, m = int(p[0]), int(p[1])
        C, D = p[2 + n * n + n * m :], p[2 + n * n + n * m + n :]
        acc = 0.0
        for j in range(n):
            acc += C[j] * xs[xo + j]
        for k in range(m):
            acc += D[k] * _in(c, i, bus, row, k)
        return acc
    if kind == SATURATION:
        return _clip(_in(c, i, bus, row, 0), p[0], p[1])
    if kind == RATE_LIMIT:
        if period > 0.0:
            step = p[0] * period
            return xs[xo] + _clip(_in(c, i, bus, row, 0) - xs[xo], -step, step)
        return xs[xo]
    if kind == DEAD_ZONE:
        u = _in(c, i, bus, row, 0)
        return u - p[0] if u > p[0] else (u + p[0] if u < -p[0] else 0.0)
    if kind == SWITCH:
        on = _condition(p, _in(c, i, bus, row, 0)) or (p[2] > 0.5 and disc[d0] > 0.5)
        return _in(c, i, bus, row, 1) if on else _in(c, i, bus, row, 2)
    if kind == LOOKUP:
        second = _in(c, i, bus, row, 1) if int(row[B_N_WIRES]) > 1 else 0.0
        return table_value(p, _in(c, i, bus, row, 0), second)
    if kind == SCHEDULE:
        second = _in(c, i, bus, row, 2) if int(row[B_N_WIRES]) > 2 else 0.0
        return _in(c, i, bus, row, 0) * table_value(p, _in(c, i, bus, row, 1), second)
    if kind == DELAY_SAMPLES:
        return xs[xo + int(p[0]) - 1]
    if kind == SAMPLE_HOLD:
        if period > 0.0 and t >= disc[d0 + 1] - 1e-9 * period:
            return _in(c, i, bus, row, 0)  # a sample instant of the hold
        return disc[d0]
    if kind == QUANTIZER:
        return p[0] * math.floor(_in(c, i, bus, row, 0) / p[0] + 0.5)
    if kind == NOISE:
        return _in(c, i, bus, row, 0) + p[0] * disc[d0]
    if kind == POLYNOMIAL:
        u = _in(c, i, bus, row, 0)
        n = int(p[0])
        acc = p[n]
        for k in range(n - 1, 0, -1):
            acc = acc * u + p[k]
        return acc
    if kind == FUNCTION:
        return unary(int(p[0]), _in(c, i, bus, row, 0))
    return math.nan


@kernel
def unary(code, u):
    """The function of schema.FUNCTIONS[code] at u (NaN outside its domain)."""
    if code == 0:
        return math.sin(u)
    if code == 1:
        return math.cos(u)
    if code == 2:
        return math.tan(u)
    if code in (3, 4) and abs(u) > 1.0:
        return math.nan
    if code == 3:
        return math.asin(u)
    if code == 4:
        return math.acos(u)
    if code == 5:
        return math.atan(u)
    if code == 6:
        return math.sinh(u)
    if code == 7:
        return math.cosh(u)
    if code == 8:
        return math.tanh(u)
    if code == 9:
        return math.exp(u)
    if code in (10, 11) and u < 0.0:
        return math.nan
    if code == 10:
        return math.log(u) if u > 0.0 else -math.inf
    if code == 11:
        return math.sqrt(u)
    if code == 12:
        return abs(u)
    if code == 13:
        return 0.0 if u == 0.0 else math.copysign(1.0, u)
    if code == 14:
        return u * u
    return 1.0 / u if u != 0.0 else math.copysign(math.inf, u)


@inline_kernel
def _pid_unlimited(p, e, integral, filtered):
    derivative = (e - filtered) / p[3] if p[3] > 0.0 else 0.0
    return p[0] * e + integral + p[2] * derivative


@kernel
def _pid_integral_rate(p, e, integral, filtered):
    """dI/dt of the PID with its anti-windup (I: the integral term, output units)."""
    unlimited = _pid_unlimited(p, e, integral, filtered)
    limited = _clip(unlimited, p[4], p[5])
    rate = p[1] * e
    mode = int(p[6])
    if mode == AW_CLAMPING and limited != unlimited and rate * (unlimited - limited) > 0.0:
        rate = 0.0
    elif mode == AW_BACK_CALCULATION:
        rate += (limited - unlimited) / p[7]
    return rate


@kernel
def block_derivative(c, i, row, bus, y, xo, ydot):
    """The derivatives of a continuous block's states into ydot[xo:]."""
    kind = int(row[B_KIND])
    p = c.params[i, int(row[B_PARAM]) :]
    if kind == INTEGRATOR:
        v = p[0] * _in(c, i, bus, row, 0)
        x = y[xo]
        ydot[xo] = 0.0 if (x >= p[2] and v > 0.0) or (x <= p[1] and v < 0.0) else v
    elif kind == PID:
        e = _in(c, i, bus, row, 0)
        ydot[xo] = _pid_integral_rate(p, e, y[xo], y[xo + 1])
        ydot[xo + 1] = (e - y[xo + 1]) / p[3] if p[3] > 0.0 else 0.0
    elif kind == LINEAR:
        n, m = int(p[0]), int(p[1])
        A, B = p[2:], p[2 + n * n :]
        for r in range(n):
            acc = 0.0
            for j in range(n):
                acc += A[r * n + j] * y[xo + j]
            for k in range(m):
                acc += B[r * m + k] * _in(c, i, bus, row, k)
            ydot[xo + r] = acc
    elif kind == RATE_LIMIT:
        ydot[xo] = _clip((_in(c, i, bus, row, 0) - y[xo]) / p[1], -p[0], p[0])


@kernel
def _discrete_update(c, i, row, bus, disc, xo, output, period):
    """A discrete controller's block states after the sample (x[k] -> x[k+1])."""
    kind = int(row[B_KIND])
    p = c.params[i, int(row[B_PARAM]) :]
    if kind == INTEGRATOR:
        disc[xo] = _clip(disc[xo] + period * p[0] * _in(c, i, bus, row, 0), p[1], p[2])
    elif kind == PID:
        e = _in(c, i, bus, row, 0)
        rate = _pid_integral_rate(p, e, disc[xo], disc[xo + 1])
        if p[3] > 0.0:
            disc[xo + 1] += (1.0 - math.exp(-period / p[3])) * (e - disc[xo + 1])
        disc[xo] += period * rate
    elif kind == LINEAR:
        n, m = int(p[0]), int(p[1])
        A, B = p[2:], p[2 + n * n :]
        x = disc[xo : xo + n].copy()
        for r in range(n):
            acc = 0.0
            for j in range(n):
                acc += A[r * n + j] * x[j]
            for k in range(m):
                acc += B[r * m + k] * _in(c, i, bus, row, k)
            disc[xo + r] = acc
    elif kind == RATE_LIMIT:
        disc[xo] = output
    elif kind == DELAY_SAMPLES:
        n = int(p[0])
        for j in range(n - 1, 0, -1):
            disc[xo + j] = disc[xo + j - 1]
        disc[xo] = _in(c, i, bus, row, 0)


@kernel
def _boundary_samples(c, i, row, bus, disc, t):
    """Sample-holds, noise samples and latches due at t; returns 1 if one was taken."""
    kind = int(row[B_KIND])
    p = c.params[i, int(row[B_PARAM]) :]
    d0 = int(row[B_DISC])
    if kind == SAMPLE_HOLD and t >= disc[d0 + 1] - 1e-9:
        disc[d0] = _in(c, i, bus, row, 0)
        disc[d0 + 1] += p[0]
        return 1
    if kind == NOISE and t >= disc[d0 + 1] - 1e-9:
        disc[d0] = gaussian(p[2], round(t / p[1]))
        disc[d0 + 1] += p[1]
        return 1
    if kind == SWITCH and p[2] > 0.5 and disc[d0] < 0.5 and _condition(p, _in(c, i, bus, row, 0)):
        disc[d0] = 1.0
        return 1
    return 0


@inline_kernel
def _references(t, c, i, bus):
    nr = c.ref_init.shape[1]
    refs = bus[BUS_REFERENCES : BUS_REFERENCES + nr]
    for j in range(nr):
        refs[j] = c.ref_init[i, j]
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
    n_blocks = c.blocks.shape[1]
    if c.period > 0.0:  # the values held since the last sample
        held = bus.shape[0] - BUS_REFERENCES
        for j in range(held):
            bus[BUS_REFERENCES + j] = disc[D_HELD + j]
    else:
        _references(t, c, i, bus)
        for b in range(n_blocks):
            row = c.blocks[i, b]
            if row[B_PHASE] == 0.0:
                bus[int(row[B_OUT])] = block_output(c, i, row, bus, y, offset + int(row[B_STATE]),
                                                    disc, t, 0.0)  # fmt: skip
    for a in range(c.actuators.shape[1]):
        act = c.actuators[i, a]
        if int(act[A_TYPE]) == DIRECT:
            u[int(act[A_INPUT])] += act[A_FACTOR] * bus[int(act[A_BUS])]
        else:
            u[int(act[A_INPUT])] += _clip(y[offset + int(act[A_STATE])], act[A_LOW], act[A_HIGH])


@kernel
def control_late(y, ydot, out, offset, c, i, bus, u):
    """After the aircraft model (module docstring); out: the model outputs, or empty."""
    for j in range(6):
        bus[BUS_INPUTS + j] = u[j]
    for j in range(12):
        bus[BUS_DERIVATIVES + j] = ydot[j]
    for j in range(out.shape[0]):
        bus[BUS_OUTPUTS + j] = out[j]
    disc = c.disc[i]
    if c.period == 0.0:
        t = bus[BUS_T]
        for b in range(c.blocks.shape[1]):
            row = c.blocks[i, b]
            if row[B_PHASE] == 1.0:
                bus[int(row[B_OUT])] = block_output(c, i, row, bus, y, offset + int(row[B_STATE]),
                                                    disc, t, 0.0)  # fmt: skip
        for b in range(c.blocks.shape[1]):
            row = c.blocks[i, b]
            if row[B_N_STATES] > 0:
                block_derivative(c, i, row, bus, y, offset + int(row[B_STATE]), ydot)
    for a in range(c.actuators.shape[1]):
        act = c.actuators[i, a]
        kind = int(act[A_TYPE])
        if kind == DIRECT:
            continue
        k = offset + int(act[A_STATE])
        command = act[A_FACTOR] * bus[int(act[A_BUS])]
        x, rate, low, high = y[k], act[A_RATE], act[A_LOW], act[A_HIGH]
        if kind == SECOND_ORDER:
            v = y[k + 1]
            w = act[A_OMEGA]
            xdot = _clip(v, -rate, rate)
            ydot[k + 1] = w * w * (command - x) - 2.0 * act[A_ZETA] * w * v
        else:
            xdot = _clip((command - x) / act[A_TAU], -rate, rate)
        if (x >= high and xdot > 0.0) or (x <= low and xdot < 0.0):
            xdot = 0.0
        ydot[k] = xdot


@kernel
def control_update(t, y, offset, c, i, bus):
    """At a step boundary, with the bus of the derivative at (t, y) (module docstring)."""
    disc = c.disc[i]
    changed = 0
    n_blocks = c.blocks.shape[1]
    if c.period > 0.0:
        if t < disc[D_NEXT_SAMPLE] - 1e-9:
            return 0
        disc[D_NEXT_SAMPLE] += c.period
        for b in range(n_blocks):  # noise samples of this instant
            row = c.blocks[i, b]
            if int(row[B_KIND]) == NOISE:
                _boundary_samples(c, i, row, bus, disc, t)
        _references(t, c, i, bus)
        for b in range(n_blocks):
            row = c.blocks[i, b]
            xo = int(row[B_DISC])
            bus[int(row[B_OUT])] = block_output(c, i, row, bus, disc, xo, disc, t, c.period)
        for b in range(n_blocks):
            row = c.blocks[i, b]
            kind = int(row[B_KIND])
            if kind != NOISE:
                _boundary_samples(c, i, row, bus, disc, t)
            _discrete_update(c, i, row, bus, disc, int(row[B_DISC]), bus[int(row[B_OUT])],
                             c.period)  # fmt: skip
        for j in range(bus.shape[0] - BUS_REFERENCES):
            disc[D_HELD + j] = bus[BUS_REFERENCES + j]
        return 1
    for b in range(n_blocks):
        changed |= _boundary_samples(c, i, c.blocks[i, b], bus, disc, t)
    return changed


@kernel
def control_start(y, offset, c, i, bus):
    """One pass of the steady start: each block's states in equilibrium with its inputs as
    the bus holds them (integrators and the PID's integral keep theirs), the actuators at
    their commands."""
    disc = c.disc[i]
    discrete = c.period > 0.0
    for b in range(c.blocks.shape[1]):
        row = c.blocks[i, b]
        kind = int(row[B_KIND])
        xs = disc if discrete else y
        xo = int(row[B_DISC]) if discrete else offset + int(row[B_STATE])
        p = c.params[i, int(row[B_PARAM]) :]
        if kind == LINEAR:
            _steady_linear(c, i, row, bus, xs, xo, p, discrete)
        elif kind == PID:
            xs[xo + 1] = _in(c, i, bus, row, 0)
        elif kind == RATE_LIMIT:
            xs[xo] = _in(c, i, bus, row, 0)
        elif kind == DELAY_SAMPLES:
            for j in range(int(p[0])):
                xs[xo + j] = _in(c, i, bus, row, 0)
        elif kind == SAMPLE_HOLD:
            disc[int(row[B_DISC])] = _in(c, i, bus, row, 0)
        bus[int(row[B_OUT])] = block_output(c, i, row, bus, xs, xo, disc, bus[BUS_T], 0.0)
    if discrete:
        for j in range(bus.shape[0] - BUS_REFERENCES):
            disc[D_HELD + j] = bus[BUS_REFERENCES + j]
    for a in range(c.actuators.shape[1]):
        act = c.actuators[i, a]
        if int(act[A_TYPE]) != DIRECT:
            k = offset + int(act[A_STATE])
            y[k] = _clip(act[A_FACTOR] * bus[int(act[A_BUS])], act[A_LOW], act[A_HIGH])
            if int(act[A_TYPE]) == SECOND_ORDER:
                y[k + 1] = 0.0


@kernel
def _steady_linear(c, i, row, bus, xs, xo, p, discrete):
    """x with A x + B u = 0 (continuous) or x = Ad x + Bd u (discrete), when it is unique."""
    n, m = int(p[0]), int(p[1])
    if n == 0:
        return
    A = p[2 : 2 + n * n].copy().reshape(n, n)
    B = p[2 + n * n : 2 + n * n + n * m].copy().reshape(n, m)
    A = np.eye(n) - A if discrete else -A
    rhs = np.zeros(n)
    for k in range(m):
        uk = _in(c, i, bus, row, k)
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
    for a in range(c.actuators.shape[1]):
        act = c.actuators[i, a]
        command = act[A_FACTOR] * bus[int(act[A_BUS])]
        sig[k] = command
        if int(act[A_TYPE]) == DIRECT:
            sig[k + 1] = command
        else:
            sig[k + 1] = _clip(y[offset + int(act[A_STATE])], act[A_LOW], act[A_HIGH])
        k += 2
    for j in range(c.n_states):
        sig[k] = y[offset + j]
        k += 1
    disc = c.disc[i]
    for j in range(D_HELD + held, disc.shape[0]):
        sig[k] = disc[j]
        k += 1
