"""The compiled evaluation of a controller inside the simulation loop.

    control_early(t, y, w, offset, c, i, bus, frame, u)
        before the aircraft model: the bus's time, states and wind, the references and the
        blocks that need no model output (continuous), the held values (discrete); adds the
        control outputs (directly, or the actuator positions) to the inputs u.
    control_late(y, ydot, out, offset, c, i, bus, frame, u)
        after it: the bus's inputs, derivatives and outputs, the remaining blocks, and the
        derivatives of the block and actuator states into ydot.
    control_update(t, y, offset, c, i, bus) -> changed
        at each step boundary: samples (sample-hold, noise, latches; a discrete controller's
        whole evaluation at its sample instants). Returns 1 when outputs may have changed.
    control_start(y, offset, c, i, bus)
        one pass of the steady start: filter states in equilibrium with their inputs.
    control_signals(y, offset, c, i, bus, sig)
        the recorded signals (references, blocks, commands, applied increments, states).

`c` is a ControlArrays (member i: c.blocks[i], ...; indexed in place, no views of a member),
`bus` the signal bus. Rows and columns: layout.py. With navigation signals read,
control_early puts them on the bus first. control_early and control_late are inlined into
the derivative, and the blocks' kernels are passed the few arrays they read. For a controller
compiled as code of its own (generated.py), that code does both phases but the navigation
signals; control_early fills its call frame `frame` (layout.FRAME).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..model._jit import (
    address,
    address_number,
    call_block_code,
    inline_kernel,
    kernel,
    managed_kernel,
)
from ..navigation.layout import N_OUT as N_NAV_OUT
from ..navigation.signals import navaid_signals
from ..simulation.pilot_inputs.kernel import pilot_inputs
from .block_kernels import (
    block_derivatives,
    block_input,
    block_outputs,
    clip,
    condition_holds,
    discrete_updates,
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
    B_N_WIRES,
    B_PARAM,
    B_STATE,
    D_HELD,
    D_NEXT_SAMPLE,
    DELAY_SAMPLES,
    DIRECT,
    F_ACTUATORS,
    F_AUX,
    F_BUS,
    F_DISC,
    F_OFFSET,
    F_PARAMS,
    F_PIECES,
    F_REFS,
    F_TABLE_TIME,
    F_TABLE_VALUE,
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
    BUS_ENGINE_DERIVATIVES,
    BUS_ENGINE_STATES,
    BUS_INPUTS,
    BUS_OUTPUTS,
    BUS_REFERENCES,
    BUS_STATES,
    BUS_T,
    BUS_WIND,
    N_ENGINE_STATES,
)

__all__ = ["PAD", "ControlArrays", "gaussian"]

#: zeros after each parameter vector: a block reads its first two parameters whatever its kind
PAD = 2


class ControlArrays(NamedTuple):
    """The controllers of an ensemble, stacked along the members (first axis, index i)."""

    blocks: np.ndarray  # (N, n_blocks, BLOCK_ROW.size)
    wires: np.ndarray  # (N, n_wires, WIRE_ROW.size)
    params: np.ndarray  # (N, n_params + PAD)
    ref_init: np.ndarray  # (N, n_references)
    ref_pieces: np.ndarray  # (N, n_pieces, N_COLUMNS)
    ref_time: np.ndarray  # reference table times (shared)
    ref_value: np.ndarray
    actuators: np.ndarray  # (N, n_outputs, ACTUATOR.size)
    disc: np.ndarray  # (N, n_disc) discrete states, updated in place by the loop
    nav_prm: np.ndarray  # (N, n_aids, N_PARAMS) the navaids blocks read (none: n_aids 0)
    nav_noise: np.ndarray  # (N, n_channels, n_samples) their noise
    nav_dt: np.ndarray  # (N, n_channels)
    nav_count: np.ndarray  # (N, n_channels) int64
    period: float  # sample period [s] of a discrete controller; 0: continuous
    n_states: int  # continuous states (blocks, then actuators)
    late: int  # 1: some block reads the aircraft model's outputs
    steady: int  # 1: start the filter states in equilibrium (control_start)
    held: int  # references and block outputs (the bus from BUS_REFERENCES; held if discrete)
    nav_bus: int  # the bus index of the first navigation signal
    n_early: int  # blocks computed before the aircraft model (continuous)
    n_late: int  # blocks computed after it (continuous)
    n_filters: int  # blocks with continuous states
    sampled: int  # 1: some block samples at step boundaries (sample-hold, noise, latch)
    early_blocks: int = 0  # the addresses of the compiled functions of the blocks before
    late_blocks: int = 0  # and after the aircraft model (generated.py); 0: interpreted

    @property
    def compiled(self) -> int:
        """1 when the controller runs as code of its own (generated.py), 0: interpreted."""
        return int(self.early_blocks != 0)


@kernel
def _boundary_samples(blocks, params, wires, disc, i, b, bus, t):
    """Sample-holds, noise samples and latches due at t; returns 1 if one was taken."""
    kind = int(blocks[i, b, B_KIND])
    p0 = int(blocks[i, b, B_PARAM])
    d0 = int(blocks[i, b, B_DISC])
    taken = 0
    if kind == SAMPLE_HOLD and t >= disc[i, d0 + 1] - 1e-9:
        disc[i, d0] = block_input(blocks, wires, i, b, bus, 0)
        disc[i, d0 + 1] += params[i, p0]
        taken = 1
    elif kind == NOISE and t >= disc[i, d0 + 1] - 1e-9:
        disc[i, d0] = gaussian(params[i, p0 + 2], round(t / params[i, p0 + 1]))
        disc[i, d0 + 1] += params[i, p0 + 1]
        taken = 1
    elif kind == SWITCH and params[i, p0 + 2] > 0.5 and disc[i, d0] < 0.5:
        value = block_input(blocks, wires, i, b, bus, 0)
        if condition_holds(params[i, p0], params[i, p0 + 1], value):
            disc[i, d0] = 1.0
            taken = 1
    return taken


@kernel
def _references(t, c, i, bus):
    """The references at t onto the bus: their initial values plus their pieces."""
    n = c.ref_init.shape[1]
    for j in range(n):
        bus[BUS_REFERENCES + j] = c.ref_init[i, j]
    if c.ref_pieces.shape[1] > 0:
        _reference_pieces(t, c.ref_pieces, c.ref_time, c.ref_value, i, bus, n)


@kernel
def _reference_pieces(t, pieces, table_time, table_value, i, bus, n):
    pilot_inputs(t, pieces[i], table_time, table_value, bus[BUS_REFERENCES : BUS_REFERENCES + n])


@kernel
def _navigation(t, y, c, i, bus):
    """The signals of the navaids the blocks read at (t, y), onto the bus."""
    for k in range(c.nav_prm.shape[1]):
        out = bus[c.nav_bus + k * N_NAV_OUT : c.nav_bus + (k + 1) * N_NAV_OUT]
        navaid_signals(t, y[9], y[10], y[11], y[6], c.nav_prm[i, k], c.nav_noise[i],
                       c.nav_dt[i], c.nav_count[i], out)  # fmt: skip


@inline_kernel
def control_early(t, y, w, offset, c, i, bus, frame, u):
    """Before the aircraft model (module docstring); frame: the compiled blocks' call frame
    (layout.FRAME), filled here for this evaluation."""
    bus[BUS_T] = t
    if c.nav_prm.shape[1] > 0:
        _navigation(t, y, c, i, bus)
    if c.early_blocks != 0:  # the compiled blocks (generated.py) do the rest
        _fill_frame(frame, w, offset, c, i, bus)
        yp = address(y)  # (no derivatives yet: y stands for ydot)
        call_block_code(c.early_blocks, address(frame), yp, yp, address(u), t)
        return
    engine = offset + c.n_states  # an engine's own states follow the control laws'
    for j in range(N_ENGINE_STATES):
        bus[BUS_ENGINE_STATES + j] = y[engine + j] if engine + j < y.shape[0] else np.nan
    for j in range(12):
        bus[BUS_STATES + j] = y[j]
    for j in range(6):
        bus[BUS_WIND + j] = w[j]
    if c.period > 0.0:  # the values held since the last sample
        for j in range(c.held):
            bus[BUS_REFERENCES + j] = c.disc[i, D_HELD + j]
    else:  # (calls only when there is something to do: each costs reference counts)
        n = c.ref_init.shape[1]  # the references, as _references (without its call)
        for j in range(n):
            bus[BUS_REFERENCES + j] = c.ref_init[i, j]
        if c.ref_pieces.shape[1] > 0:
            _reference_pieces(t, c.ref_pieces, c.ref_time, c.ref_value, i, bus, n)
        if c.n_early > 0:
            block_outputs(c.blocks, c.params, c.wires, c.disc, i, bus, y, offset, np.bool_(False),
                          np.int64(0), c.blocks.shape[1], np.int64(0), t, 0.0)  # fmt: skip
    for a in range(c.actuators.shape[1]):
        k = int(c.actuators[i, a, A_INPUT])
        if int(c.actuators[i, a, A_TYPE]) == DIRECT:
            u[k] += c.actuators[i, a, A_FACTOR] * bus[int(c.actuators[i, a, A_BUS])]
        else:
            x = y[offset + int(c.actuators[i, a, A_STATE])]
            u[k] += clip(x, c.actuators[i, a, A_LOW], c.actuators[i, a, A_HIGH])


@inline_kernel
def _fill_frame(frame, w, offset, c, i, bus):
    """The call frame of member i's compiled blocks (layout.FRAME), the wind as aux."""
    frame[F_BUS] = address_number(bus)
    frame[F_PARAMS] = address_number(c.params[i])
    frame[F_DISC] = address_number(c.disc[i])
    frame[F_REFS] = address_number(c.ref_init[i])
    frame[F_PIECES] = address_number(c.ref_pieces[i])
    frame[F_TABLE_TIME] = address_number(c.ref_time)
    frame[F_TABLE_VALUE] = address_number(c.ref_value)
    frame[F_ACTUATORS] = address_number(c.actuators[i])
    frame[F_AUX] = address_number(w)
    frame[F_OFFSET] = offset


@inline_kernel
def control_late(y, ydot, out, offset, c, i, bus, frame, u):
    """After the aircraft model (module docstring); out: the model outputs, or empty;
    frame: as control_early of this evaluation filled it."""
    if c.early_blocks != 0:  # the compiled blocks (generated.py)
        frame[F_AUX] = address_number(out)  # (read only when a block reads an output)
        call_block_code(c.late_blocks, address(frame), address(y), address(ydot), address(u),
                        bus[BUS_T])  # fmt: skip
        return
    for j in range(6):
        bus[BUS_INPUTS + j] = u[j]
    for j in range(12):
        bus[BUS_DERIVATIVES + j] = ydot[j]
    engine = offset + c.n_states
    for j in range(N_ENGINE_STATES):
        bus[BUS_ENGINE_DERIVATIVES + j] = ydot[engine + j] if engine + j < y.shape[0] else np.nan
    for j in range(out.shape[0]):
        bus[BUS_OUTPUTS + j] = out[j]
    if c.period == 0.0:
        t = bus[BUS_T]
        if c.n_late > 0:
            block_outputs(c.blocks, c.params, c.wires, c.disc, i, bus, y, offset, np.bool_(False),
                          np.int64(0), c.blocks.shape[1], np.int64(1), t, 0.0)  # fmt: skip
        if c.n_filters > 0:
            block_derivatives(c.blocks, c.params, c.wires, i, bus, y, offset, ydot)
    for a in range(c.actuators.shape[1]):
        if int(c.actuators[i, a, A_TYPE]) != DIRECT:
            _actuator_rates(y, ydot, offset, c, i, a, bus)


@inline_kernel
def _actuator_rates(y, ydot, offset, c, i, a, bus):
    """The derivatives of actuator a's states (position; and rate, second order)."""
    k = offset + int(c.actuators[i, a, A_STATE])
    command = c.actuators[i, a, A_FACTOR] * bus[int(c.actuators[i, a, A_BUS])]
    x, rate = y[k], c.actuators[i, a, A_RATE]
    if int(c.actuators[i, a, A_TYPE]) == SECOND_ORDER:
        v = y[k + 1]
        omega = c.actuators[i, a, A_OMEGA]
        xdot = clip(v, -rate, rate)
        ydot[k + 1] = omega * omega * (command - x) - 2.0 * c.actuators[i, a, A_ZETA] * omega * v
    else:
        xdot = clip((command - x) / c.actuators[i, a, A_TAU], -rate, rate)
    high, low = c.actuators[i, a, A_HIGH], c.actuators[i, a, A_LOW]
    ydot[k] = 0.0 if (x >= high and xdot > 0.0) or (x <= low and xdot < 0.0) else xdot


@kernel
def control_update(t, y, offset, c, i, bus):
    """At a step boundary, with the bus of the derivative at (t, y) (module docstring)."""
    n_blocks = c.blocks.shape[1]
    if c.period == 0.0:
        changed = 0
        for b in range(n_blocks):
            if int(c.blocks[i, b, B_KIND]) in (SAMPLE_HOLD, NOISE, SWITCH):
                changed |= _boundary_samples(c.blocks, c.params, c.wires, c.disc, i, b, bus, t)
        return changed
    if t < c.disc[i, D_NEXT_SAMPLE] - 1e-9:
        return 0
    c.disc[i, D_NEXT_SAMPLE] += c.period
    for b in range(n_blocks):  # noise samples of this instant
        if int(c.blocks[i, b, B_KIND]) == NOISE:
            _boundary_samples(c.blocks, c.params, c.wires, c.disc, i, b, bus, t)
    _references(t, c, i, bus)
    xs = c.disc[i]
    block_outputs(c.blocks, c.params, c.wires, c.disc, i, bus, xs, np.int64(0), np.bool_(True),
                  np.int64(0), n_blocks, np.int64(-1), t, c.period)  # fmt: skip
    for b in range(n_blocks):
        if int(c.blocks[i, b, B_KIND]) != NOISE:
            _boundary_samples(c.blocks, c.params, c.wires, c.disc, i, b, bus, t)
    discrete_updates(c.blocks, c.params, c.wires, i, bus, xs, c.period)
    for j in range(c.held):
        c.disc[i, D_HELD + j] = bus[BUS_REFERENCES + j]
    return 1


@kernel
def control_start(y, offset, c, i, bus):
    """One pass of the steady start: each block's states in equilibrium with its inputs as
    the bus holds them (integrators and the PID's integral keep theirs), the actuators at
    their commands."""
    discrete = c.period > 0.0
    xs = c.disc[i] if discrete else y
    for b in range(c.blocks.shape[1]):
        kind = int(c.blocks[i, b, B_KIND])
        xo = int(c.blocks[i, b, B_DISC]) if discrete else offset + int(c.blocks[i, b, B_STATE])
        p0 = int(c.blocks[i, b, B_PARAM])
        u = block_input(c.blocks, c.wires, i, b, bus, 0) if c.blocks[i, b, B_N_WIRES] > 0 else 0.0
        if kind == LINEAR:
            _steady_linear(c, i, b, bus, xs, xo, discrete)
        elif kind == PID and c.params[i, p0 + 3] > 0.0:
            xs[xo + 1] = u
        elif kind == RATE_LIMIT:
            xs[xo] = u
        elif kind == DELAY_SAMPLES:
            for j in range(int(c.params[i, p0])):
                xs[xo + j] = u
        elif kind == SAMPLE_HOLD:
            c.disc[i, int(c.blocks[i, b, B_DISC])] = u
        block_outputs(c.blocks, c.params, c.wires, c.disc, i, bus, xs, offset, discrete, b,
                      b + 1, np.int64(-1), bus[BUS_T], 0.0)  # fmt: skip
    if discrete:
        for j in range(c.held):
            c.disc[i, D_HELD + j] = bus[BUS_REFERENCES + j]
    for a in range(c.actuators.shape[1]):
        kind = int(c.actuators[i, a, A_TYPE])
        if kind != DIRECT:
            k = offset + int(c.actuators[i, a, A_STATE])
            command = c.actuators[i, a, A_FACTOR] * bus[int(c.actuators[i, a, A_BUS])]
            y[k] = clip(command, c.actuators[i, a, A_LOW], c.actuators[i, a, A_HIGH])
            if kind == SECOND_ORDER:
                y[k + 1] = 0.0


@managed_kernel
def _steady_linear(c, i, b, bus, xs, xo, discrete):
    """x with A x + B u = 0 (continuous) or x = Ad x + Bd u (discrete), when it is unique."""
    p0 = int(c.blocks[i, b, B_PARAM])
    n, m = int(c.params[i, p0]), int(c.params[i, p0 + 1])
    if n == 0:
        return
    A = c.params[i, p0 + 2 : p0 + 2 + n * n].copy().reshape(n, n)
    B = c.params[i, p0 + 2 + n * n : p0 + 2 + n * n + n * m].copy().reshape(n, m)
    A = np.eye(n) - A if discrete else -A
    rhs = np.zeros(n)
    for k in range(m):
        uk = block_input(c.blocks, c.wires, i, b, bus, k)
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
    k = 0
    for j in range(c.held):
        sig[k] = bus[BUS_REFERENCES + j]
        k += 1
    for a in range(c.actuators.shape[1]):
        command = c.actuators[i, a, A_FACTOR] * bus[int(c.actuators[i, a, A_BUS])]
        sig[k] = command
        if int(c.actuators[i, a, A_TYPE]) == DIRECT:
            sig[k + 1] = command
        else:
            x = y[offset + int(c.actuators[i, a, A_STATE])]
            sig[k + 1] = clip(x, c.actuators[i, a, A_LOW], c.actuators[i, a, A_HIGH])
        k += 2
    for j in range(c.n_states):
        sig[k] = y[offset + j]
        k += 1
    for j in range(D_HELD + c.held, c.disc.shape[1]):
        sig[k] = c.disc[i, j]
        k += 1
