"""The compiled evaluation of one control block: its output, the derivatives of its continuous
states, and the update of its discrete states at a sample (rows and parameters: layout.py).

`c` is a kernels.ControlArrays (member i), `row` the block's row, `bus` the signal bus;
`xs[xo:]` holds the block's states (the member's state vector for a continuous controller,
the discrete states for a discrete one).
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import inline_kernel, kernel
from .layout import (
    AW_BACK_CALCULATION,
    AW_CLAMPING,
    B_DISC,
    B_KIND,
    B_N_WIRES,
    B_PARAM,
    B_WIRE,
    DEAD_ZONE,
    DELAY_SAMPLES,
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
    SUM,
    SWITCH,
    W_BUS,
    W_FACTOR,
)  # fmt: skip


@inline_kernel
def clip(x, low, high):
    return min(max(x, low), high)


@inline_kernel
def block_input(blocks, b, wires, bus, k):
    """Value of input k of block b (factor times the bus value)."""
    w = int(blocks[b, B_WIRE]) + k
    return wires[w, W_FACTOR] * bus[int(wires[w, W_BUS])]


@inline_kernel
def _interval(values, start, n, x):
    """(index j, fraction f) with values[start + j] <= x <= values[start + j + 1] among the n
    breakpoints from `start`, clamped to the ends."""
    if x <= values[start]:
        return 0, 0.0
    if x >= values[start + n - 1]:
        return n - 2, 1.0
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if values[start + mid] <= x:
            lo = mid
        else:
            hi = mid
    x0 = values[start + lo]
    return lo, (x - x0) / (values[start + lo + 1] - x0)


@inline_kernel
def table_value(params, p0, x1, x2):
    """Linear (1-D) or bilinear (2-D) interpolation in a table [dims, n1, n2, bp1, bp2,
    values] from params[p0]; the end values outside."""
    dims, n1, n2 = int(params[p0]), int(params[p0 + 1]), int(params[p0 + 2])
    j, f = _interval(params, p0 + 3, n1, x1)
    if dims == 1:
        v = p0 + 3 + n1
        return params[v + j] + f * (params[v + j + 1] - params[v + j])
    k, g = _interval(params, p0 + 3 + n1, n2, x2)
    v = p0 + 3 + n1 + n2
    lo = v + j * n2 + k
    hi = v + (j + 1) * n2 + k
    a = params[lo] + g * (params[lo + 1] - params[lo])
    c = params[hi] + g * (params[hi + 1] - params[hi])
    return a + f * (c - a)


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


@inline_kernel
def condition_holds(params, p0, value):
    return value > params[p0] if params[p0 + 1] > 0.5 else value < params[p0]


@inline_kernel
def block_output(blocks, b, params, wires, bus, xs, xo, disc, t, period):
    """The output of one block. xs[xo:] holds its states (the member's state vector for a
    continuous controller, its discrete states for a discrete one: period > 0)."""
    kind = int(blocks[b, B_KIND])
    p0 = int(blocks[b, B_PARAM])
    d0 = int(blocks[b, B_DISC])
    if kind == INTEGRATOR:
        return clip(xs[xo], params[p0 + 1], params[p0 + 2])
    if kind == PID:
        e = block_input(blocks, b, wires, bus, 0)
        return clip(
            _pid_unlimited(params, p0, e, xs[xo], _filtered(params, p0, xs, xo)),
            params[p0 + 4],
            params[p0 + 5],
        )
    if kind == LINEAR:
        n, m = int(params[p0]), int(params[p0 + 1])
        C = p0 + 2 + n * n + n * m
        D = C + n
        acc = 0.0
        for j in range(n):
            acc += params[C + j] * xs[xo + j]
        for k in range(m):
            acc += params[D + k] * block_input(blocks, b, wires, bus, k)
        return acc
    if kind == RATE_LIMIT:
        if period > 0.0:
            step = params[p0] * period
            return xs[xo] + clip(block_input(blocks, b, wires, bus, 0) - xs[xo], -step, step)
        return xs[xo]
    if kind == DELAY_SAMPLES:
        return xs[xo + int(params[p0]) - 1]
    if kind == SAMPLE_HOLD:
        if period > 0.0 and t >= disc[d0 + 1] - 1e-9 * period:
            return block_input(blocks, b, wires, bus, 0)  # a sample instant of the hold
        return disc[d0]
    return static_output(blocks, b, params, wires, bus, disc, kind, p0)


@inline_kernel
def static_output(blocks, b, params, wires, bus, disc, kind, p0):
    """The output of a block without states of its own (a latch or a noise sample aside)."""
    if kind == GAIN:
        return params[p0] * block_input(blocks, b, wires, bus, 0)
    if kind == SUM:
        acc = params[p0]
        for k in range(int(blocks[b, B_N_WIRES])):
            acc += block_input(blocks, b, wires, bus, k)
        return acc
    if kind == PRODUCT:
        acc = 1.0
        for k in range(int(blocks[b, B_N_WIRES])):
            acc *= block_input(blocks, b, wires, bus, k)
        return acc
    if kind == SATURATION:
        return clip(block_input(blocks, b, wires, bus, 0), params[p0], params[p0 + 1])
    if kind == DEAD_ZONE:
        u = block_input(blocks, b, wires, bus, 0)
        return u - params[p0] if u > params[p0] else (u + params[p0] if u < -params[p0] else 0.0)
    if kind == SWITCH:
        latched = params[p0 + 2] > 0.5 and disc[int(blocks[b, B_DISC])] > 0.5
        on = condition_holds(params, p0, block_input(blocks, b, wires, bus, 0)) or latched
        return (
            block_input(blocks, b, wires, bus, 1) if on else block_input(blocks, b, wires, bus, 2)
        )
    if kind == LOOKUP:
        second = block_input(blocks, b, wires, bus, 1) if int(blocks[b, B_N_WIRES]) > 1 else 0.0
        return table_value(params, p0, block_input(blocks, b, wires, bus, 0), second)
    if kind == SCHEDULE:
        second = block_input(blocks, b, wires, bus, 2) if int(blocks[b, B_N_WIRES]) > 2 else 0.0
        gain = table_value(params, p0, block_input(blocks, b, wires, bus, 1), second)
        return block_input(blocks, b, wires, bus, 0) * gain
    if kind == QUANTIZER:
        return params[p0] * math.floor(block_input(blocks, b, wires, bus, 0) / params[p0] + 0.5)
    if kind == NOISE:
        return block_input(blocks, b, wires, bus, 0) + params[p0] * disc[int(blocks[b, B_DISC])]
    if kind == POLYNOMIAL:
        u = block_input(blocks, b, wires, bus, 0)
        n = int(params[p0])
        acc = params[p0 + n]
        for k in range(n - 1, 0, -1):
            acc = acc * u + params[p0 + k]
        return acc
    if kind == FUNCTION:
        return unary(int(params[p0]), block_input(blocks, b, wires, bus, 0))
    return math.nan


@inline_kernel
def unary(code, u):
    """The function of blocks.FUNCTIONS[code] at u (NaN outside its domain)."""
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
def _pid_unlimited(params, p0, e, integral, filtered):
    derivative = (e - filtered) / params[p0 + 3] if params[p0 + 3] > 0.0 else 0.0
    return params[p0] * e + integral + params[p0 + 2] * derivative


@inline_kernel
def _filtered(params, p0, xs, xo):
    """The PID's derivative-filter state (it has one only with a derivative: τ > 0)."""
    return xs[xo + 1] if params[p0 + 3] > 0.0 else 0.0


@inline_kernel
def _pid_integral_rate(params, p0, e, integral, filtered):
    """dI/dt of the PID with its anti-windup (I: the integral term, output units)."""
    unlimited = _pid_unlimited(params, p0, e, integral, filtered)
    limited = clip(unlimited, params[p0 + 4], params[p0 + 5])
    rate = params[p0 + 1] * e
    mode = int(params[p0 + 6])
    if mode == AW_CLAMPING and limited != unlimited and rate * (unlimited - limited) > 0.0:
        rate = 0.0
    elif mode == AW_BACK_CALCULATION:
        rate += (limited - unlimited) / params[p0 + 7]
    return rate


@inline_kernel
def block_derivative(blocks, b, params, wires, bus, y, xo, ydot):
    """The derivatives of a continuous block's states into ydot[xo:]."""
    kind = int(blocks[b, B_KIND])
    p0 = int(blocks[b, B_PARAM])
    if kind == INTEGRATOR:
        v = params[p0] * block_input(blocks, b, wires, bus, 0)
        x = y[xo]
        ydot[xo] = (
            0.0 if (x >= params[p0 + 2] and v > 0.0) or (x <= params[p0 + 1] and v < 0.0) else v
        )
    elif kind == PID:
        e = block_input(blocks, b, wires, bus, 0)
        ydot[xo] = _pid_integral_rate(params, p0, e, y[xo], _filtered(params, p0, y, xo))
        if params[p0 + 3] > 0.0:
            ydot[xo + 1] = (e - y[xo + 1]) / params[p0 + 3]
    elif kind == LINEAR:
        n, m = int(params[p0]), int(params[p0 + 1])
        A = p0 + 2
        B = A + n * n
        for r in range(n):
            acc = 0.0
            for j in range(n):
                acc += params[A + r * n + j] * y[xo + j]
            for k in range(m):
                acc += params[B + r * m + k] * block_input(blocks, b, wires, bus, k)
            ydot[xo + r] = acc
    elif kind == RATE_LIMIT:
        ydot[xo] = clip(
            (block_input(blocks, b, wires, bus, 0) - y[xo]) / params[p0 + 1],
            -params[p0],
            params[p0],
        )


@inline_kernel
def discrete_update(blocks, b, params, wires, bus, disc, xo, output, period):
    """A discrete controller's block states after the sample (x[k] -> x[k+1])."""
    kind = int(blocks[b, B_KIND])
    p0 = int(blocks[b, B_PARAM])
    if kind == INTEGRATOR:
        disc[xo] = clip(
            disc[xo] + period * params[p0] * block_input(blocks, b, wires, bus, 0),
            params[p0 + 1],
            params[p0 + 2],
        )
    elif kind == PID:
        e = block_input(blocks, b, wires, bus, 0)
        rate = _pid_integral_rate(params, p0, e, disc[xo], _filtered(params, p0, disc, xo))
        if params[p0 + 3] > 0.0:
            disc[xo + 1] += (1.0 - math.exp(-period / params[p0 + 3])) * (e - disc[xo + 1])
        disc[xo] += period * rate
    elif kind == LINEAR:
        n, m = int(params[p0]), int(params[p0 + 1])
        A = p0 + 2
        B = A + n * n
        x = disc[xo : xo + n].copy()
        for r in range(n):
            acc = 0.0
            for j in range(n):
                acc += params[A + r * n + j] * x[j]
            for k in range(m):
                acc += params[B + r * m + k] * block_input(blocks, b, wires, bus, k)
            disc[xo + r] = acc
    elif kind == RATE_LIMIT:
        disc[xo] = output
    elif kind == DELAY_SAMPLES:
        n = int(params[p0])
        for j in range(n - 1, 0, -1):
            disc[xo + j] = disc[xo + j - 1]
        disc[xo] = block_input(blocks, b, wires, bus, 0)
