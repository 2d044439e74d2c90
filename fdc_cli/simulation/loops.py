"""Loop analysis of the control laws of a scenario's `control:` section: broken loops and
their margins.

    model = broken_loop(scenario, resources, "deltae")            # L(s) at t = 0
    model = broken_loop(scenario, resources, "pitch_pid", time=20.0)
    margins = loop_margins(model)     # gain, phase and delay margins (analysis/margins.py)

A loop is broken at an aircraft input driven by `control.outputs` (its actuator stays on the
plant side) or at the output of a control block. The control section is rewritten so that
the broken point reads a new reference (`break_in`) instead of its signal: the input is
driven by `break_in`, or every block and output that read the block reads `break_in` (signs
kept). The signal itself (the block that drove the input, or the block) is still computed.

The operating point is the closed loop's: the scenario as written is simulated to `time`
(or started at t = 0 of its trimmed start), its state and the discrete states are carried
over into the broken run by name, and `break_in` is set to the signal's value there. With
v = break_in and s the broken signal, central differences give

    ẋ = A x + B v,   s = C x + D v.

The loop closes with v = s (positive feedback); the model returned is the loop transfer
function of the negative-feedback convention, L(s) = −(C (sI − A)⁻¹ B + D): the loop
closes with v = −L v, and 1 + L(s) = 0 gives the closed-loop poles. The passive states
(xe, ye, the ground distance) are left out, as in closed_loop.py.

A sampled controller (`sample_rate_hz`) is analysed in its continuous design (the blocks as
written, without the sampling); the margins' notes say so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..analysis.linearize import LinearModel
from ..analysis.margins import LoopMargins, loop_margins
from ..control.graph import wired
from ..control.signals import AIRCRAFT_SIGNALS, split_sign
from ..errors import UsageError
from ..model._jit import kernel_array
from . import integrators, kernel, pointwise
from .closed_loop import _PASSIVE
from .resources import Resources
from .run import PreparedRun
from .scenario import Scenario

SIGN_CONVENTION = (
    "L(s) = -(signal/break_in): negative feedback, the loop closes with break_in = -L break_in"
)


def loop_choices(section) -> list[str]:
    """The places a loop of a control section can be broken: the aircraft inputs driven by
    a block (control.outputs), then the blocks."""
    inputs = [i for i, s in section.outputs.items() if split_sign(s)[0] in section.blocks]
    return [*inputs, *section.blocks]


def break_control(section, loop: str) -> tuple[dict, str, str, float]:
    """(the control section as a dict with the loop broken at `loop`, the name of the break
    reference, the broken signal (a block), its sign)."""
    choices = loop_choices(section)
    if loop not in choices:
        raise UsageError(
            f"unknown loop {loop!r}: break a loop at an aircraft input driven by a block or "
            f"at a block; the choices: {', '.join(choices) or '(none)'}"
        )
    data = section.model_dump(exclude_none=True)
    taken = {*section.references, *section.blocks, *AIRCRAFT_SIGNALS}
    name, k = "break_in", 1
    while name in taken:
        k += 1
        name = f"break_in_{k}"
    data["references"][name] = {"initial": 0.0}
    if loop in section.outputs:
        source, sign = split_sign(section.outputs[loop])
        data["outputs"][loop] = name
        return data, name, source, sign
    found = 0
    for block_name, block in section.blocks.items():
        for location, signal in wired(block):
            base, sign = split_sign(signal)
            if base == loop:
                _set(data["blocks"][block_name], location, name if sign > 0 else f"-{name}")
                found += 1
    for input_name, signal in section.outputs.items():
        base, sign = split_sign(signal)
        if base == loop:
            data["outputs"][input_name] = name if sign > 0 else f"-{name}"
            found += 1
    if not found:
        raise UsageError(f"loop {loop!r}: no block or control output reads it (no loop)")
    return data, name, loop, 1.0


def _set(block: dict, location: tuple, value: str) -> None:
    target = block
    for key in location[:-1]:
        target = target[key]
    target[location[-1]] = value


@dataclass
class _Point:
    """A prepared run at one time, with its state, noise and the control columns."""

    run: PreparedRun
    t: float
    y: np.ndarray
    noise: np.ndarray

    def signals(self, y: np.ndarray) -> np.ndarray:
        run = self.run
        return pointwise.signals_one(self.t, kernel_array(y), run.config, run.model,
                                     run.member_arrays(0), run.autopilot, run.control, 0,
                                     self.noise)  # fmt: skip

    def column(self, name: str) -> int:
        return next(c.index for c in self.run.columns if c.group == "control" and
                    c.signal.name == name)  # fmt: skip

    def derivative(self, y: np.ndarray) -> np.ndarray:
        return self.run.derivative(0, self.t, y, self.noise)


def _prepare(scenario: Scenario, resources: Resources, control, time) -> tuple[PreparedRun, int]:
    dt = scenario.time.step
    steps = 0 if time is None else max(1, round(time / dt))
    data = scenario.model_dump(exclude_none=True, exclude={"ensemble"})
    data["control"] = control
    data["time"] = {"duration": max(1, steps) * dt, "step": dt}
    data["record"] = ["states", "control"]
    try:
        prepared = Scenario.model_validate(data)
    except ValueError as exc:  # pydantic's ValidationError is a ValueError
        raise UsageError(f"the control section with the loop broken is not valid: {exc}") from None
    return PreparedRun(prepared, resources), steps


def _closed_point(scenario, resources, control: dict, time) -> _Point:
    run, steps = _prepare(scenario, resources, control, time)
    integrators.start(run)
    if steps:
        integrators.advance(run, steps)
        if run.status[0, kernel.ST_REASON] != 0:
            raise UsageError(f"the run stopped before t = {time:g} s")
    return _Point(run, steps * run.h, run.state[0].copy(), run.noise_at_step(0, steps))


def _carry_over(closed: _Point, broken: PreparedRun) -> np.ndarray:
    """The closed loop's state in the broken run's layout; the discrete states copied."""
    source, target = closed.run.state_names, broken.state_names
    if sorted(source) != sorted(target):
        raise AssertionError(f"the broken run's states differ: {source} vs {target}")
    y = np.array([closed.y[source.index(n)] for n in target])
    if broken.autopilot is not None:
        broken.autopilot.disc[:] = closed.run.autopilot.disc
    a, b = closed.run.members[0].control, broken.members[0].control
    a0 = len(a.disc) - len(a.disc_names)
    b0 = len(b.disc) - len(b.disc_names)
    broken.control.disc[0, :1] = closed.run.control.disc[0, :1]  # the sample clock
    for k, name in enumerate(b.disc_names):
        broken.control.disc[0, b0 + k] = closed.run.control.disc[0, a0 + a.disc_names.index(name)]
    return y


def _continuous(section) -> tuple[dict, float | None]:
    """The control section as a dict, without its sampling; (dict, the sample rate or None)."""
    data = section.model_dump(exclude_none=True)
    rate = data.pop("sample_rate_hz", None)
    data.pop("discretisation", None)
    return data, rate


def broken_loops(
    scenario: Scenario,
    resources: Resources,
    loops,
    time: float | None = None,
    *,
    step: float = 1e-6,
) -> list[LinearModel]:
    """The loop transfer functions L(s) of the loops broken at each name of `loops` (aircraft
    inputs driven by control.outputs, or control blocks) at `time` [s] (None: t = 0 of the
    trimmed start); the closed loop is simulated once. Module docstring: the method and the
    sign convention."""
    section = scenario.control
    if section is None:
        raise UsageError("the scenario has no control section: no control loops to analyse")
    if time is not None and not 0.0 < time <= scenario.time.duration:
        raise UsageError(f"time {time:g} s: a time within the scenario's duration")
    closed_data, rate = _continuous(section)
    try:
        continuous = type(section).model_validate(closed_data) if rate else section
    except ValueError as exc:
        raise UsageError(
            f"control: the loops of a sampled controller are analysed in its continuous "
            f"design, which is not valid here: {exc}"
        ) from None
    closed = _closed_point(scenario, resources, closed_data, time)
    models = []
    for loop in loops:
        data, name, source, sign = break_control(continuous, loop)
        for key in ("sample_rate_hz", "discretisation"):
            data.pop(key, None)
        run, _ = _prepare(scenario, resources, data, time)
        broken = _Point(run, closed.t, _carry_over(closed, run), closed.noise)
        value = sign * closed.signals(closed.y)[closed.column(source)]
        j = run.members[0].control.references.index(name)
        run.control.ref_init[0, j] = value
        A, B, C, D = _jacobians(broken, j, broken.column(source), step)
        keep = [i for i, n in enumerate(run.state_names) if n not in _PASSIVE]
        states = tuple(run.state_names[i] for i in keep)
        info = {
            "broken_loop": loop,
            "break_input": name,
            "signal": ("-" if sign < 0 else "") + source,
            "sign_convention": SIGN_CONVENTION,
            "time": closed.t,
            "scheme": "central",
            "step": step,
        }
        if rate:
            info["sample_rate_hz"] = rate
        point = {n: float(broken.y[i]) for i, n in zip(keep, states)}
        point[name] = float(value)
        A, B, C = A[np.ix_(keep, keep)], B[keep], C[:, keep]
        loop_model = LinearModel(A, B, -sign * C, -sign * D, states, (name,), (loop,), point)
        loop_model.info = info
        models.append(loop_model)
    return models


def broken_loop(
    scenario: Scenario,
    resources: Resources,
    loop: str,
    time: float | None = None,
    *,
    step: float = 1e-6,
) -> LinearModel:
    """The loop transfer function L(s) of the loop broken at `loop` (an aircraft input driven
    by control.outputs, or a control block) as a LinearModel with one input (the break
    reference, e.g. "break_in") and one output (named `loop`), at `time` [s] (None: t = 0 of
    the trimmed start). Module docstring: the method and the sign convention."""
    return broken_loops(scenario, resources, [loop], time, step=step)[0]


def _jacobians(point: _Point, j: int, column: int, step: float):
    """(A, B, C, D) of the broken run about point.y and its break reference (index j) by
    central differences; the broken signal is the control column `column` (without sign)."""
    ref = point.run.control.ref_init
    v0 = float(ref[0, j])

    def evaluate(y, v):
        ref[0, j] = v
        try:
            return point.derivative(y), point.signals(y)[column]
        finally:
            ref[0, j] = v0

    y0 = point.y
    n = y0.size
    A, C = np.empty((n, n)), np.empty((1, n))
    for k in range(n):
        h = step * max(1.0, abs(y0[k]))
        plus, minus = y0.copy(), y0.copy()
        plus[k] += h
        minus[k] -= h
        (f1, s1), (f0, s0) = evaluate(plus, v0), evaluate(minus, v0)
        A[:, k] = (f1 - f0) / (2.0 * h)
        C[0, k] = (s1 - s0) / (2.0 * h)
    h = step * max(1.0, abs(v0))
    (f1, s1), (f0, s0) = evaluate(y0, v0 + h), evaluate(y0, v0 - h)
    B = ((f1 - f0) / (2.0 * h)).reshape(n, 1)
    D = np.array([[(s1 - s0) / (2.0 * h)]])
    return A, B, C, D


def margins(
    scenario: Scenario, resources: Resources, loops, time: float | None = None
) -> list[tuple[LinearModel, LoopMargins]]:
    """(L(s), its margins) of every loop named in `loops` (broken_loops, loop_margins)."""
    return [(m, loop_margins(m)) for m in broken_loops(scenario, resources, loops, time)]


__all__ = ["broken_loop", "broken_loops", "loop_choices", "loop_margins", "margins"]
