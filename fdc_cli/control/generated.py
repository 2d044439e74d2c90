"""A continuous controller as code of its own, compiled once per block diagram.

The block interpreter (block_kernels.block_outputs, block_derivatives) reads at every
evaluation what each block is and where its inputs are, and dispatches on its kind: about
25 ns per block, as much as the aircraft model for a ten-block controller. This module
writes the same arithmetic out as straight-line Python for one controller structure (its
block rows and wires: what feeds what, in which order; the kinds of its reference pieces;
the outputs and their actuators) and compiles it as two C-callable functions the loop calls
through a pointer (their addresses: kernels.control_early, control_late):

    early(frame, y, ydot, inputs, t)
        the aircraft signals the controller reads (states, engine state, wind) onto the
        bus, the references at t (their initial values and pieces, as pilot_inputs
        computes them), the blocks computed before the aircraft model, and the outputs
        (directly, or the actuator positions) added to the aircraft's inputs (ydot is y:
        unused)
    late(frame, y, ydot, inputs, t)
        the inputs, derivatives and outputs read, the blocks after the model, then the
        derivatives of the block and actuator states into ydot

`frame` (layout.FRAME, filled by kernels.control_early) holds the addresses of the member's
arrays: the bus, its parameter vector p, its discrete states, its references' initial
values and piece rows (and their tables), its actuators' rows, and aux (the wind, early; the
aircraft model's outputs, late); and the controller's first state. So gains, filters,
tables, actuator constants and reference amplitudes still come from the arrays: one compiled
function serves every member of an ensemble and every value a campaign gives them. The
frame keeps every argument in a register: no argument is passed on the stack. The loop
itself is compiled once for all controllers. Each function does what the interpreter does,
operation for operation, so the results are the same to the bit
(tests/control/test_generated.py); only the bus places nothing reads are no longer filled.
The source is kept in the kernel cache, named by its digest (model/_jit.generated_module):
a block diagram compiles once, in about a second.

stack_controls leaves the controller to the interpreter; `with_compiled_blocks` compiles
it (simulation/compilation.prepare does, before a run). Discrete controllers, and ensembles
whose members differ in structure, keep the interpreter (their addresses 0); so
does fdc with FDC_DISABLE_JIT.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..model import _jit
from ..simulation.pilot_inputs.encoding import COL_CHANNEL, COL_TYPE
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
    ACTUATOR,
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
    DIRECT,
    FRAME,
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
from .reference_code import reference_lines
from .signals import FIXED

#: the kinds written out (the others, discrete only, keep the interpreter)
HANDLED = (GAIN, SUM, PRODUCT, INTEGRATOR, PID, LINEAR, SATURATION, RATE_LIMIT, DEAD_ZONE,
           SWITCH, LOOKUP, SCHEDULE, SAMPLE_HOLD, QUANTIZER, NOISE, POLYNOMIAL,
           FUNCTION)  # fmt: skip

_HEADER = '''"""The compiled blocks of one controller structure, written by
fdc_cli/control/generated.py (its digest names the file). Do not edit."""

import math

from numba import carray

from fdc_cli.control.block_kernels import (
    _interval, _polynomial, clip, condition_holds, pid_integral_rate, pid_unlimited, unary,
)
from fdc_cli.control.generated import SIGNATURE
from fdc_cli.model._jit import compiled_function, frame_pointer
from fdc_cli.simulation.pilot_inputs.kernel import (
    _chirp_phase, _sweep_taper, _table_lookup, sweep_phase,
)

'''


def signature():
    """The functions' numba signature: the frame (an int64 pointer), the y, ydot and u
    pointers, t."""
    from numba.core import types

    pointer = types.CPointer(types.float64)
    return types.void(types.CPointer(types.int64), pointer, pointer, pointer, types.float64)


SIGNATURE = signature() if _jit.JIT_ENABLED else None


def with_compiled_blocks(control, announce: Callable[[], None] | None = None):
    """`control` (kernels.ControlArrays) with its blocks compiled (their addresses), or as it is
    when the interpreter evaluates them; `announce` is called before a block diagram is
    compiled for the first time here (about a second; then cached)."""
    if not _jit.JIT_ENABLED or control.period > 0.0 or control.compiled:
        return control
    source = module_source(control)
    if source is None:
        return control
    if announce is not None and not _jit.generated_before(source):
        announce()
    module = _jit.generated_module(source)
    early, late = module.early.address, module.late.address
    return control._replace(early_blocks=early, late_blocks=late)


def module_source(control) -> str | None:
    """The generated module of the stacked controllers (kernels.ControlArrays), or None:
    members that differ in structure (block rows, wires, the outputs' sources, signs, inputs
    and actuator types, the kinds and channels of the reference pieces, the sizes of the
    linear blocks and tables)."""
    blocks, wires, params = control.blocks, control.wires, control.params
    kinds = control.ref_pieces[:, :, [COL_TYPE, COL_CHANNEL]]
    outputs = control.actuators[:, :, [A_INPUT, A_BUS, A_FACTOR, A_TYPE, A_STATE]]
    if blocks.shape[0] == 0 or not all(np.all(a == a[0]) for a in (blocks, wires, kinds, outputs)):
        return None
    rows, wire_rows = blocks[0], wires[0]
    if any(int(row[B_KIND]) not in HANDLED for row in rows):
        return None
    shapes = {}
    for b, row in enumerate(rows):
        kind, p0 = int(row[B_KIND]), int(row[B_PARAM])
        sizes = {LINEAR: 2, LOOKUP: 3, SCHEDULE: 3}.get(kind, 0)  # (n, m); (dims, n1, n2)
        if sizes:
            shape = params[:, p0 : p0 + sizes]
            if not np.all(shape == shape[0]):
                return None
            shapes[b] = tuple(int(s) for s in shape[0])
    read = {int(k) for k in wire_rows[:, W_BUS]} | {int(k) for k in control.actuators[0, :, A_BUS]}
    writer = _Writer(rows, wire_rows, shapes, params.shape[1])
    phases = rows[:, B_PHASE]
    engine = f"offset + {control.n_states} + "  # an engine's states follow the controller's
    early = _copies(read, "states", "y") + _copies(read, "engine_states", "y", engine)
    early += _copies(read, "wind", "aux")
    early += reference_lines(control.ref_init.shape[1], kinds[0], control.ref_time.shape[0])
    early += writer.statements(list(np.flatnonzero(phases == 0.0)), False)
    early += _applied_outputs(outputs[0])
    late = _copies(read, "inputs", "inputs") + _copies(read, "derivatives", "ydot")
    late += _copies(read, "engine_derivatives", "ydot", engine)
    late += _copies(read, "outputs", "aux")
    late += writer.statements(list(np.flatnonzero(phases == 1.0)), True)
    late += _actuator_rates(outputs[0])
    return (
        _HEADER
        + _function("early", early, params.shape[1])
        + "\n\n"
        + _function("late", late, params.shape[1])
    )


#: the names the functions give the frame's array entries (layout.FRAME; the loads of unused
#: ones compile away)
_FRAME_NAMES = {"bus": "bus", "p": "params", "disc": "disc", "refs": "refs",
                "pieces": "pieces", "rt": "table_time", "rv": "table_value",
                "act": "actuators", "aux": "aux"}  # fmt: skip


def _function(name: str, body: list[str], n_params: int) -> str:
    head = [
        "@compiled_function(SIGNATURE)",
        f"def {name}(frame, y, ydot, inputs, t):",
        *(
            f"    {variable} = frame_pointer(frame, {FRAME.offset(entry)})"
            for variable, entry in _FRAME_NAMES.items()
        ),
        f"    offset = frame[{FRAME.offset('offset')}]",
    ]
    if any("P, 0," in line for line in body):  # a table, a polynomial: the parameters' array
        head.append(f"    P = carray(p, (1, {n_params}))")
    return "\n".join(head + ["    " + line for line in body] + ["    return", ""])


def _copies(read: set[int], group: str, vector: str, start: str = "") -> list[str]:
    """The bus places of an aircraft signal group (signals.FIXED) that something reads, from
    its vector (from index `start` on)."""
    places = FIXED[group]
    first = places.offset
    return [f"bus[{k}] = {vector}[{start}{k - first}]"
            for k in range(first, places.stop) if k in read]  # fmt: skip


def _applied_outputs(outputs: np.ndarray) -> list[str]:
    """The outputs added to the aircraft's inputs, as kernels.control_early adds them: a bus
    value directly, or an actuator's position within its limits. outputs: rows (input, bus,
    factor, type, state) of the ACTUATOR columns."""
    lines = []
    for a, (k, source, factor, kind, state) in enumerate(outputs):
        row = a * ACTUATOR.size
        if int(kind) == DIRECT:
            lines.append(f"inputs[{int(k)}] += {float(factor)!r} * bus[{int(source)}]")
        else:
            lines.append(f"inputs[{int(k)}] += clip(y[offset + {int(state)}], act[{row + A_LOW}], "
                         f"act[{row + A_HIGH}])")  # fmt: skip
    return lines


def _actuator_rates(outputs: np.ndarray) -> list[str]:
    """The derivatives of the actuators' states, as kernels._actuator_rates computes them."""
    lines = []
    for a, (_, source, factor, kind, state) in enumerate(outputs):
        if int(kind) == DIRECT:
            continue
        row = a * ACTUATOR.size
        lines += [
            f"# actuator {a}: rates",
            f"k = offset + {int(state)}",
            f"command = {float(factor)!r} * bus[{int(source)}]",
            f"x, rate = y[k], act[{row + A_RATE}]",
        ]
        if int(kind) == SECOND_ORDER:
            lines += [
                "v = y[k + 1]",
                f"omega = act[{row + A_OMEGA}]",
                "xdot = clip(v, -rate, rate)",
                f"ydot[k + 1] = omega * omega * (command - x) - 2.0 * act[{row + A_ZETA}] * omega "
                "* v",
            ]
        else:
            lines.append(f"xdot = clip((command - x) / act[{row + A_TAU}], -rate, rate)")
        lines += [
            f"high, low = act[{row + A_HIGH}], act[{row + A_LOW}]",
            "ydot[k] = 0.0 if (x >= high and xdot > 0.0) or (x <= low and xdot < 0.0) else xdot",
        ]
    return lines


#: the most breakpoints searched by comparisons written out (more: block_kernels' bisection)
SCAN_LIMIT = 12


def _interval(index: str, fraction: str, start: int, n: int, x: str) -> list[str]:
    """The interval (index, fraction) of x among the n breakpoints p[start], … (strictly
    increasing), as block_kernels._interval finds it: x clamped to the ends, the last
    breakpoint at or below it (not the last one)."""
    lines = [f"x = clip({x}, p[{start}], p[{start + n - 1}])"]
    if n > SCAN_LIMIT:
        return [*lines, f"{index}, {fraction} = _interval(P, 0, {start}, {n}, x)"]
    lines.append(f"{index} = 0")
    lines += [f"{index} = {k} if p[{start + k}] <= x else {index}" for k in range(1, n - 1)]
    return [
        *lines,
        f"x0 = p[{start} + {index}]",
        f"{fraction} = (x - x0) / (p[{start + 1} + {index}] - x0)",
    ]


class _Writer:
    """Writes the blocks of one structure as Python statements, as block_kernels computes
    them (continuous controller: no sample period)."""

    def __init__(self, rows, wires, shapes, n_params):
        self.rows, self.wires, self.shapes, self.n_params = rows, wires, shapes, n_params

    def statements(self, outputs: list[int], derivatives: bool) -> list[str]:
        """The outputs of these blocks, then (derivatives) the block states' derivatives."""
        body: list[str] = []
        for b in outputs:
            body += self._output(b)
        if derivatives:
            for b in range(len(self.rows)):
                if self.rows[b, B_N_STATES] != 0.0:
                    body += self._derivative(b)
        return body

    # --- what a block reads -----------------------------------------------------------------

    def _wire(self, w: int) -> str:
        return f"({float(self.wires[w, W_FACTOR])!r} * bus[{int(self.wires[w, W_BUS])}])"

    def _input(self, b: int, k: int = 0) -> str:
        return self._wire(int(self.rows[b, B_WIRE]) + k)

    def _where(self, b: int):
        row = self.rows[b]
        return int(row[B_KIND]), int(row[B_PARAM]), int(row[B_DISC]), int(row[B_N_WIRES])

    def _state(self, b: int, j: int = 0, vector: str = "y") -> str:
        return f"{vector}[offset + {int(self.rows[b, B_STATE]) + j}]"

    # --- outputs (block_kernels.block_outputs) -------------------------------------------------

    def _output(self, b: int) -> list[str]:
        kind, p0, d0, n_wires = self._where(b)
        u = self._input(b) if n_wires > 0 else "0.0"
        lines = [f"# block {b}", f"u = {u}", f"a = p[{p0}]", f"a1 = p[{p0 + 1}]"]
        x = self._state(b)
        if kind == GAIN:
            lines.append("v = a * u")
        elif kind == SATURATION:
            lines.append("v = clip(u, a, a1)")
        elif kind == DEAD_ZONE:
            lines.append("v = u - a if u > a else (u + a if u < -a else 0.0)")
        elif kind == QUANTIZER:
            lines.append("v = a * math.floor(u / a + 0.5)")
        elif kind == FUNCTION:
            lines.append("v = unary(int(a), u)")
        elif kind in (SUM, PRODUCT):
            lines.append("v = a" if kind == SUM else "v = 1.0")
            operator = "+" if kind == SUM else "*"
            lines += [f"v = v {operator} {self._input(b, k)}" for k in range(n_wires)]
        elif kind == INTEGRATOR:
            lines.append(f"v = clip({x}, a1, p[{p0 + 2}])")
        elif kind == PID:
            lines += [
                f"tau = p[{p0 + 3}]",
                f"filtered = {self._state(b, 1)} if tau > 0.0 else 0.0",
                f"v = clip(pid_unlimited(a, p[{p0 + 2}], tau, u, {x}, filtered), p[{p0 + 4}], "
                f"p[{p0 + 5}])",
            ]
        elif kind == LINEAR and self.shapes[b] == (1, 1):
            lines.append(f"v = p[{p0 + 4}] * {x} + p[{p0 + 5}] * u")
        elif kind == LINEAR:
            n, m = self.shapes[b]
            C = p0 + 2 + n * n + n * m
            D = C + n
            lines.append("v = 0.0")
            lines += [f"v += p[{C + j}] * {self._state(b, j)}" for j in range(n)]
            lines += [f"v += p[{D + k}] * {self._input(b, k)}" for k in range(m)]
        elif kind == RATE_LIMIT:  # continuous: the state
            lines.append(f"v = {x}")
        elif kind == SAMPLE_HOLD:  # continuous: the value held at the last sample
            lines.append(f"v = disc[{d0}]")
        elif kind == SWITCH:
            lines += [
                f"latched = p[{p0 + 2}] > 0.5 and disc[{d0}] > 0.5",
                "on = condition_holds(a, a1, u) or latched",
                f"v = {self._input(b, 1)} if on else {self._input(b, 2)}",
            ]
        elif kind == LOOKUP:
            second = self._input(b, 1) if n_wires > 1 else "0.0"
            lines += self._table(b, "u", second)
        elif kind == SCHEDULE:
            second = self._input(b, 2) if n_wires > 2 else "0.0"
            lines += [f"x1 = {self._input(b, 1)}", *self._table(b, "x1", second), "v = u * v"]
        elif kind == NOISE:
            lines.append(f"v = u + a * disc[{d0}]")
        elif kind == POLYNOMIAL:
            lines.append(f"v = _polynomial(P, 0, {p0}, u)")
        lines.append(f"bus[{int(self.rows[b, B_OUT])}] = v")
        return lines

    def _table(self, b: int, first: str, second: str) -> list[str]:
        """v: the value of block b's table at (first, second), as block_kernels.table_value
        computes it, with the table's size written in (a 1-D table: the 2-D formula with one
        column, n2 = 1)."""
        p0 = int(self.rows[b, B_PARAM])
        dims, n1, n2 = self.shapes[b]
        n2 = n2 if dims == 2 else 1
        lines = [*_interval("j", "f", p0 + 3, n1, first)]
        if dims == 2:
            lines += _interval("k", "g", p0 + 3 + n1, n2, second)
        else:
            lines += ["k = 0", "g = 0.0"]
        values = p0 + 3 + n1 + (dims - 1) * n2
        right = min(1, n2 - 1)
        return [
            *lines,
            f"lo = {values} + j * {n2} + k",
            f"hi = {values} + (j + 1) * {n2} + k",
            f"a = p[lo] + g * (p[lo + {right}] - p[lo])",
            f"b = p[hi] + g * (p[hi + {right}] - p[hi])",
            "v = a + f * (b - a)",
        ]

    # --- derivatives (block_kernels.block_derivatives) -----------------------------------------

    def _derivative(self, b: int) -> list[str]:
        kind, p0, _, n_wires = self._where(b)
        u = self._input(b) if n_wires > 0 else "0.0"
        lines = [f"# block {b}: derivatives", f"u = {u}", f"x = {self._state(b)}", f"a = p[{p0}]"]
        xdot = self._state(b, 0, "ydot")
        if kind == INTEGRATOR:
            lines += [
                "v = a * u",
                f"high = p[{p0 + 2}]",
                f"low = p[{p0 + 1}]",
                f"{xdot} = 0.0 if (x >= high and v > 0.0) or (x <= low and v < 0.0) else v",
            ]
        elif kind == PID:
            rate = ", ".join(f"p[{p0 + k}]" for k in range(6))
            lines += [
                f"tau = p[{p0 + 3}]",
                f"filtered = {self._state(b, 1)} if tau > 0.0 else 0.0",
                f"{xdot} = pid_integral_rate({rate}, int(p[{p0 + 6}]), p[{p0 + 7}], u, x, "
                "filtered)",
                "if tau > 0.0:",
                f"    {self._state(b, 1, 'ydot')} = (u - filtered) / tau",
            ]
        elif kind == LINEAR and self.shapes[b] == (1, 1):
            lines.append(f"{xdot} = p[{p0 + 2}] * x + p[{p0 + 3}] * u")
        elif kind == LINEAR:
            n, m = self.shapes[b]
            A, B = p0 + 2, p0 + 2 + n * n
            for r in range(n):
                lines.append("v = 0.0")
                lines += [f"v += p[{A + r * n + j}] * {self._state(b, j)}" for j in range(n)]
                lines += [f"v += p[{B + r * m + k}] * {self._input(b, k)}" for k in range(m)]
                lines.append(f"{self._state(b, r, 'ydot')} = v")
        elif kind == RATE_LIMIT:
            lines.append(f"{xdot} = clip((u - x) / p[{p0 + 1}], -a, a)")
        return lines
