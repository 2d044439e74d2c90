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
def block_input(c, i, bus, row, k):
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
def condition_holds(p, value):
    return value > p[0] if p[1] > 0.5 else value < p[0]


@kernel
def block_output(c, i, row, bus, xs, xo, disc, t, period):
    """The output of one block. xs[xo:] holds its states (the member's state vector for a
    continuous controller, its discrete states for a discrete one: period > 0)."""
    kind = int(row[B_KIND])
    p = c.params[i, int(row[B_PARAM]) :]
    d0 = int(row[B_DISC])
    if kind == INTEGRATOR:
        return clip(xs[xo], p[1], p[2])
    if kind == PID:
        e = block_input(c, i, bus, row, 0)
        return clip(_pid_unlimited(p, e, xs[xo], _filtered(p, xs, xo)), p[4], p[5])
    if kind == LINEAR:
        n, m = int(p[0]), int(p[1])
        C, D = p[2 + n * n + n * m :], p[2 + n * n + n * m + n :]
        acc = 0.0
        for j in range(n):
            acc += C[j] * xs[xo + j]
        for k in range(m):
            acc += D[k] * block_input(c, i, bus, row, k)
        return acc
    if kind == RATE_LIMIT:
        if period > 0.0:
            step = p[0] * period
            return xs[xo] + clip(block_input(c, i, bus, row, 0) - xs[xo], -step, step)
        return xs[xo]
    if kind == DELAY_SAMPLES:
        return xs[xo + int(p[0]) - 1]
    if kind == SAMPLE_HOLD:
        if period > 0.0 and t >= disc[d0 + 1] - 1e-9 * period:
            return block_input(c, i, bus, row, 0)  # a sample instant of the hold
        return disc[d0]
    return static_output(c, i, row, bus, disc, kind, p)


@kernel
def static_output(c, i, row, bus, disc, kind, p):
    """The output of a block without states of its own (a latch or a noise sample aside)."""
    if kind == GAIN:
        return p[0] * block_input(c, i, bus, row, 0)
    if kind == SUM:
        acc = p[0]
        for k in range(int(row[B_N_WIRES])):
            acc += block_input(c, i, bus, row, k)
        return acc
    if kind == PRODUCT:
        acc = 1.0
        for k in range(int(row[B_N_WIRES])):
            acc *= block_input(c, i, bus, row, k)
        return acc
    if kind == SATURATION:
        return clip(block_input(c, i, bus, row, 0), p[0], p[1])
    if kind == DEAD_ZONE:
        u = block_input(c, i, bus, row, 0)
        return u - p[0] if u > p[0] else (u + p[0] if u < -p[0] else 0.0)
    if kind == SWITCH:
        latched = p[2] > 0.5 and disc[int(row[B_DISC])] > 0.5
        on = condition_holds(p, block_input(c, i, bus, row, 0)) or latched
        return block_input(c, i, bus, row, 1) if on else block_input(c, i, bus, row, 2)
    if kind == LOOKUP:
        second = block_input(c, i, bus, row, 1) if int(row[B_N_WIRES]) > 1 else 0.0
        return table_value(p, block_input(c, i, bus, row, 0), second)
    if kind == SCHEDULE:
        second = block_input(c, i, bus, row, 2) if int(row[B_N_WIRES]) > 2 else 0.0
        gain = table_value(p, block_input(c, i, bus, row, 1), second)
        return block_input(c, i, bus, row, 0) * gain
    if kind == QUANTIZER:
        return p[0] * math.floor(block_input(c, i, bus, row, 0) / p[0] + 0.5)
    if kind == NOISE:
        return block_input(c, i, bus, row, 0) + p[0] * disc[int(row[B_DISC])]
    if kind == POLYNOMIAL:
        u = block_input(c, i, bus, row, 0)
        n = int(p[0])
        acc = p[n]
        for k in range(n - 1, 0, -1):
            acc = acc * u + p[k]
        return acc
    if kind == FUNCTION:
        return unary(int(p[0]), block_input(c, i, bus, row, 0))
    return math.nan


@kernel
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
def _pid_unlimited(p, e, integral, filtered):
    derivative = (e - filtered) / p[3] if p[3] > 0.0 else 0.0
    return p[0] * e + integral + p[2] * derivative


@inline_kernel
def _filtered(p, xs, xo):
    """The PID's derivative-filter state (it has one only with a derivative: τ > 0)."""
    return xs[xo + 1] if p[3] > 0.0 else 0.0


@kernel
def _pid_integral_rate(p, e, integral, filtered):
    """dI/dt of the PID with its anti-windup (I: the integral term, output units)."""
    unlimited = _pid_unlimited(p, e, integral, filtered)
    limited = clip(unlimited, p[4], p[5])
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
        v = p[0] * block_input(c, i, bus, row, 0)
        x = y[xo]
        ydot[xo] = 0.0 if (x >= p[2] and v > 0.0) or (x <= p[1] and v < 0.0) else v
    elif kind == PID:
        e = block_input(c, i, bus, row, 0)
        ydot[xo] = _pid_integral_rate(p, e, y[xo], _filtered(p, y, xo))
        if p[3] > 0.0:
            ydot[xo + 1] = (e - y[xo + 1]) / p[3]
    elif kind == LINEAR:
        n, m = int(p[0]), int(p[1])
        A, B = p[2:], p[2 + n * n :]
        for r in range(n):
            acc = 0.0
            for j in range(n):
                acc += A[r * n + j] * y[xo + j]
            for k in range(m):
                acc += B[r * m + k] * block_input(c, i, bus, row, k)
            ydot[xo + r] = acc
    elif kind == RATE_LIMIT:
        ydot[xo] = clip((block_input(c, i, bus, row, 0) - y[xo]) / p[1], -p[0], p[0])


@kernel
def discrete_update(c, i, row, bus, disc, xo, output, period):
    """A discrete controller's block states after the sample (x[k] -> x[k+1])."""
    kind = int(row[B_KIND])
    p = c.params[i, int(row[B_PARAM]) :]
    if kind == INTEGRATOR:
        disc[xo] = clip(disc[xo] + period * p[0] * block_input(c, i, bus, row, 0), p[1], p[2])
    elif kind == PID:
        e = block_input(c, i, bus, row, 0)
        rate = _pid_integral_rate(p, e, disc[xo], _filtered(p, disc, xo))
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
                acc += B[r * m + k] * block_input(c, i, bus, row, k)
            disc[xo + r] = acc
    elif kind == RATE_LIMIT:
        disc[xo] = output
    elif kind == DELAY_SAMPLES:
        n = int(p[0])
        for j in range(n - 1, 0, -1):
            disc[xo + j] = disc[xo + j - 1]
        disc[xo] = block_input(c, i, bus, row, 0)
