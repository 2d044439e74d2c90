"""The compiled evaluation of the control blocks: their outputs, the derivatives of their
continuous states, and the update of their discrete states at a sample (rows and parameters:
layout.py).

The arrays are the ensemble's (kernels.ControlArrays, member i first): `blocks[i, b]` is
block b's row, `params[i]` the parameter vector, `wires[i]` the wire table, `disc[i]` the
discrete states; `bus` is the signal bus. `xs[xo:]` holds a block's states (the member's
state vector for a continuous controller, its discrete states for a discrete one).

Written for speed: one loop over the blocks per kernel with the kind dispatch in its body,
helpers that take scalars or named tuples, arrays indexed in place (`params[i, k]`). The
kernels count no references to the arrays they are given (model/_jit.py); the two that
allocate (`discrete_updates`, the steady start's solve) run at sample instants only.
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import inline_kernel, kernel, managed_kernel
from .layout import (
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
def wire_value(wires, i, w, bus):
    """Value of wire row w of member i: its factor times the bus value."""
    return wires[i, w, W_FACTOR] * bus[int(wires[i, w, W_BUS])]


@inline_kernel
def block_input(blocks, wires, i, b, bus, k):
    """Value of input k of member i's block b."""
    return wire_value(wires, i, int(blocks[i, b, B_WIRE]) + k, bus)


@kernel
def _interval(params, i, start, n, x):
    """(index j, fraction f) with p[start + j] <= x <= p[start + j + 1] among the n (≥ 2)
    breakpoints p = params[i] from `start`, x clamped to the ends."""
    x = clip(x, params[i, start], params[i, start + n - 1])
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if params[i, start + mid] <= x:
            lo = mid
        else:
            hi = mid
    x0 = params[i, start + lo]
    return lo, (x - x0) / (params[i, start + lo + 1] - x0)


@kernel
def table_value(params, i, p0, x1, x2):
    """Linear (1-D) or bilinear (2-D) interpolation in a table [dims, n1, n2, bp1, bp2,
    values] from params[i, p0]; the end values outside. A 1-D table is the 2-D formula
    with one column (n2 = 1)."""
    dims, n1 = int(params[i, p0]), int(params[i, p0 + 1])
    n2 = int(params[i, p0 + 2]) if dims == 2 else 1
    j, f = _interval(params, i, p0 + 3, n1, x1)
    k, g = 0, 0.0
    if dims == 2:
        k, g = _interval(params, i, p0 + 3 + n1, n2, x2)
    v = p0 + 3 + n1 + (dims - 1) * n2
    lo = v + j * n2 + k
    hi = v + (j + 1) * n2 + k
    right = min(1, n2 - 1)  # the next column (none in a 1-D table)
    a = params[i, lo] + g * (params[i, lo + right] - params[i, lo])
    b = params[i, hi] + g * (params[i, hi + right] - params[i, hi])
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


@inline_kernel
def condition_holds(threshold, above, value):
    return value > threshold if above > 0.5 else value < threshold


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
def one_input_output(kind, u, a, b):
    """The output of a block of one input u and parameters a, b (gain, saturation, dead
    zone, quantizer, function)."""
    if kind == GAIN:
        return a * u
    if kind == SATURATION:
        return clip(u, a, b)
    if kind == DEAD_ZONE:
        return u - a if u > a else (u + a if u < -a else 0.0)
    if kind == QUANTIZER:
        return a * math.floor(u / a + 0.5)
    return unary(int(a), u)


@inline_kernel
def pid_unlimited(kp, kd, tau, e, integral, filtered):
    """The PID's output before its limits (derivative (e - filtered)/tau when τ > 0)."""
    derivative = (e - filtered) / tau if tau > 0.0 else 0.0
    return kp * e + integral + kd * derivative


@inline_kernel
def pid_integral_rate(kp, ki, kd, tau, low, high, mode, tracking, e, integral, filtered):
    """dI/dt of the PID with its anti-windup (I: the integral term, output units)."""
    unlimited = pid_unlimited(kp, kd, tau, e, integral, filtered)
    limited = clip(unlimited, low, high)
    rate = ki * e
    if mode == AW_CLAMPING and limited != unlimited and rate * (unlimited - limited) > 0.0:
        rate = 0.0
    elif mode == AW_BACK_CALCULATION:
        rate += (limited - unlimited) / tracking
    return rate


@kernel
def _combined(blocks, wires, i, b, bus, kind, bias):
    """The sum (plus the bias) or the product of all inputs of a block."""
    acc = bias if kind == SUM else 1.0
    w0 = int(blocks[i, b, B_WIRE])
    for k in range(int(blocks[i, b, B_N_WIRES])):
        u = wire_value(wires, i, w0 + k, bus)
        acc = acc + u if kind == SUM else acc * u
    return acc


@kernel
def _linear_output(blocks, params, wires, i, b, bus, xs, xo):
    """y = C x + D u of a linear block (params: n, m, A, B, C, D) with states xs[xo:]."""
    p0 = int(blocks[i, b, B_PARAM])
    n, m = int(params[i, p0]), int(params[i, p0 + 1])
    C = p0 + 2 + n * n + n * m
    D = C + n
    w0 = int(blocks[i, b, B_WIRE])
    acc = 0.0
    for j in range(n):
        acc += params[i, C + j] * xs[xo + j]
    for k in range(m):
        acc += params[i, D + k] * wire_value(wires, i, w0 + k, bus)
    return acc


@kernel
def _linear_state_update(blocks, params, wires, i, b, bus, xs, xo, out, oo):
    """out[oo:] = A x + B u of a linear block with states xs[xo:] (their derivatives, or
    their next discrete values)."""
    p0 = int(blocks[i, b, B_PARAM])
    n, m = int(params[i, p0]), int(params[i, p0 + 1])
    A = p0 + 2
    B = A + n * n
    w0 = int(blocks[i, b, B_WIRE])
    for r in range(n):
        acc = 0.0
        for j in range(n):
            acc += params[i, A + r * n + j] * xs[xo + j]
        for k in range(m):
            acc += params[i, B + r * m + k] * wire_value(wires, i, w0 + k, bus)
        out[oo + r] = acc


@kernel
def _polynomial(params, i, p0, u):
    """c0 + c1 u + … (params: n, c0 … c(n-1)), by Horner's rule."""
    n = int(params[i, p0])
    acc = params[i, p0 + n]
    for k in range(n - 1, 0, -1):
        acc = acc * u + params[i, p0 + k]
    return acc


@kernel
def block_outputs(blocks, params, wires, disc, i, bus, xs, offset, discrete, first, last,
                  phase, t, period):  # fmt: skip
    """The outputs of member i's blocks first … last-1 into the bus: those of `phase` (0:
    before the aircraft model, 1: after it, -1: all). Continuous: xs is the state vector,
    the blocks' states from `offset`; discrete: xs is disc[i]. `period` > 0 at the sample
    instants of a discrete controller (sampled rate limits and holds act then)."""
    for b in range(first, last):
        if phase >= 0 and blocks[i, b, B_PHASE] != phase:
            continue
        kind = int(blocks[i, b, B_KIND])
        p0, d0 = int(blocks[i, b, B_PARAM]), int(blocks[i, b, B_DISC])
        xo = d0 if discrete else offset + int(blocks[i, b, B_STATE])
        n_wires = int(blocks[i, b, B_N_WIRES])
        w0 = int(blocks[i, b, B_WIRE])
        u = wire_value(wires, i, w0, bus) if n_wires > 0 else 0.0
        a, a1 = params[i, p0], params[i, p0 + 1]  # (the vector is padded: kernels.PAD)
        if kind in (GAIN, SATURATION, DEAD_ZONE, QUANTIZER, FUNCTION):
            v = one_input_output(kind, u, a, a1)
        elif kind in (SUM, PRODUCT):
            v = _combined(blocks, wires, i, b, bus, kind, a)
        elif kind == INTEGRATOR:
            v = clip(xs[xo], a1, params[i, p0 + 2])
        elif kind == PID:
            tau = params[i, p0 + 3]
            filtered = xs[xo + 1] if tau > 0.0 else 0.0
            v = clip(pid_unlimited(a, params[i, p0 + 2], tau, u, xs[xo], filtered),
                     params[i, p0 + 4], params[i, p0 + 5])  # fmt: skip
        elif kind == LINEAR and a == 1.0 and a1 == 1.0:  # first order: y = C x + D u, inline
            v = params[i, p0 + 4] * xs[xo] + params[i, p0 + 5] * u
        elif kind == LINEAR:
            v = _linear_output(blocks, params, wires, i, b, bus, xs, xo)
        elif kind == RATE_LIMIT:
            step = a * period
            v = xs[xo] + clip(u - xs[xo], -step, step) if period > 0.0 else xs[xo]
        elif kind == DELAY_SAMPLES:
            v = xs[xo + int(a) - 1]
        elif kind == SAMPLE_HOLD:  # at a sample instant of a discrete hold: the input
            sampling = period > 0.0 and t >= disc[i, d0 + 1] - 1e-9 * period
            v = u if sampling else disc[i, d0]
        elif kind == SWITCH:
            latched = params[i, p0 + 2] > 0.5 and disc[i, d0] > 0.5
            on = condition_holds(a, a1, u) or latched
            v = wire_value(wires, i, w0 + (1 if on else 2), bus)
        elif kind == LOOKUP:
            second = wire_value(wires, i, w0 + 1, bus) if n_wires > 1 else 0.0
            v = table_value(params, i, p0, u, second)
        elif kind == SCHEDULE:
            second = wire_value(wires, i, w0 + 2, bus) if n_wires > 2 else 0.0
            v = u * table_value(params, i, p0, wire_value(wires, i, w0 + 1, bus), second)
        elif kind == NOISE:
            v = u + a * disc[i, d0]
        elif kind == POLYNOMIAL:
            v = _polynomial(params, i, p0, u)
        else:
            v = math.nan
        bus[int(blocks[i, b, B_OUT])] = v


@kernel
def block_derivatives(blocks, params, wires, i, bus, y, offset, ydot):
    """The derivatives of member i's continuous block states into ydot (from `offset`)."""
    for b in range(blocks.shape[1]):
        if blocks[i, b, B_N_STATES] == 0.0:
            continue
        kind = int(blocks[i, b, B_KIND])
        p0 = int(blocks[i, b, B_PARAM])
        xo = offset + int(blocks[i, b, B_STATE])
        u = block_input(blocks, wires, i, b, bus, 0) if blocks[i, b, B_N_WIRES] > 0 else 0.0
        x = y[xo]
        a = params[i, p0]
        if kind == INTEGRATOR:
            v = a * u
            high, low = params[i, p0 + 2], params[i, p0 + 1]
            ydot[xo] = 0.0 if (x >= high and v > 0.0) or (x <= low and v < 0.0) else v
        elif kind == PID:
            tau = params[i, p0 + 3]
            filtered = y[xo + 1] if tau > 0.0 else 0.0
            ydot[xo] = _pid_rate(params, i, p0, u, x, filtered)
            if tau > 0.0:
                ydot[xo + 1] = (u - filtered) / tau
        elif kind == LINEAR and a == 1.0 and params[i, p0 + 1] == 1.0:  # ẋ = A x + B u
            ydot[xo] = params[i, p0 + 2] * x + params[i, p0 + 3] * u
        elif kind == LINEAR:
            _linear_state_update(blocks, params, wires, i, b, bus, y, xo, ydot, xo)
        elif kind == RATE_LIMIT:
            ydot[xo] = clip((u - x) / params[i, p0 + 1], -a, a)


@inline_kernel
def _pid_rate(params, i, p0, e, integral, filtered):
    """dI/dt of member i's PID with parameters from params[i, p0]."""
    return pid_integral_rate(params[i, p0], params[i, p0 + 1], params[i, p0 + 2],
                             params[i, p0 + 3], params[i, p0 + 4], params[i, p0 + 5],
                             int(params[i, p0 + 6]), params[i, p0 + 7], e, integral,
                             filtered)  # fmt: skip


@managed_kernel
def discrete_updates(blocks, params, wires, i, bus, xs, period):
    """A discrete controller's block states after the sample (x[k] -> x[k+1]); xs is
    disc[i], the bus holds the outputs of this sample."""
    for b in range(blocks.shape[1]):
        kind = int(blocks[i, b, B_KIND])
        p0 = int(blocks[i, b, B_PARAM])
        xo = int(blocks[i, b, B_DISC])
        u = block_input(blocks, wires, i, b, bus, 0) if blocks[i, b, B_N_WIRES] > 0 else 0.0
        a = params[i, p0]
        if kind == INTEGRATOR:
            xs[xo] = clip(xs[xo] + period * a * u, params[i, p0 + 1], params[i, p0 + 2])
        elif kind == PID:
            tau = params[i, p0 + 3]
            filtered = xs[xo + 1] if tau > 0.0 else 0.0
            rate = _pid_rate(params, i, p0, u, xs[xo], filtered)
            if tau > 0.0:
                xs[xo + 1] += (1.0 - math.exp(-period / tau)) * (u - xs[xo + 1])
            xs[xo] += period * rate
        elif kind == LINEAR:
            x = xs[xo : xo + int(a)].copy()
            _linear_state_update(blocks, params, wires, i, b, bus, x, np.int64(0), xs, xo)
        elif kind == RATE_LIMIT:
            xs[xo] = bus[int(blocks[i, b, B_OUT])]
        elif kind == DELAY_SAMPLES:
            for j in range(int(a) - 1, 0, -1):
                xs[xo + j] = xs[xo + j - 1]
            xs[xo] = u
