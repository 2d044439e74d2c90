"""The wiring of a control section: names, the order of evaluation, and its checks.

A block's output depends *directly* on an input when there is no state in between
(`feedthrough`); those dependencies must form no loop (an algebraic loop), and give the order
in which the outputs are computed. Continuous controllers evaluate the blocks that depend
directly on an input-dependent signal (`LATE_GROUPS`) only after the aircraft model, so what
they drive must reach the aircraft through a state (an actuator, a filter) or a sampled
(discrete) controller.
"""

from __future__ import annotations

import difflib
import re

import numpy as np

from ..fields import FieldProblems
from ..model.signals import ANY_INPUT_NAMES
from .signals import (
    AIRCRAFT_SIGNALS,
    NAVIGATION_NAMES,
    aircraft_signal_names,
    is_navigation,
    navigation_signals,
    split_sign,
)

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def wired(block) -> list[tuple[tuple, str]]:
    """(field location within the block, signal name as written) of every input it reads."""
    found: list[tuple[tuple, str]] = []
    for field in ("input", "inputs", "condition", "when_true", "when_false", "schedule"):
        if field not in type(block).model_fields:
            continue
        value = getattr(block, field)
        if field == "condition":
            found.append((("condition", "signal"), value.signal))
        elif isinstance(value, list):
            found += [((field, k), name) for k, name in enumerate(value)]
        else:
            found.append(((field,), value))
    return found


def feedthrough(block, discrete: bool = False) -> bool:
    """Whether the block's output depends on its inputs at the same instant."""
    kind = block.type
    if kind == "pid":
        return block.kp != 0.0 or block.kd != 0.0
    if kind == "transfer_function":
        num, den = np.trim_zeros(block.num, "f"), np.trim_zeros(block.den, "f")
        return len(num) >= len(den)
    if kind == "state_space":
        return block.D is not None and any(d != 0.0 for d in block.D)
    if kind == "lead_lag":
        return block.lead_time_constant > 0.0
    if kind in ("first_order", "lag", "low_pass", "second_order"):
        return False
    if kind == "transport_delay":
        return not discrete
    if kind in ("rate_limit", "sample_hold"):
        # sampled, the output moves towards (takes) the input of the same sample instant
        return discrete
    return type(block).feedthrough


def direct_inputs(section, name: str, discrete: bool) -> list[str]:
    """The signal names block `name` depends on directly (without signs)."""
    block = section.blocks[name]
    if not feedthrough(block, discrete):
        return []
    return [split_sign(signal)[0] for _, signal in wired(block)]


def evaluation_order(section) -> list[str]:
    """The block names in an order that computes every direct input first (ValueError on an
    algebraic loop)."""
    discrete = section.sample_rate_hz is not None
    order: list[str] = []
    state: dict[str, int] = {}  # 1: on the path, 2: done

    def visit(name: str, path: list[str]) -> None:
        if state.get(name) == 2:
            return
        if state.get(name) == 1:
            loop = [*path[path.index(name) :], name]
            raise ValueError(f"algebraic loop: {' -> '.join(loop)} (put a state in it)")
        state[name] = 1
        for signal in direct_inputs(section, name, discrete):
            if signal in section.blocks:
                visit(signal, [*path, name])
        state[name] = 2
        order.append(name)

    for name in section.blocks:
        visit(name, [])
    return order


def late_blocks(section) -> set[str]:
    """The blocks a continuous controller computes after the aircraft model: those that
    depend directly on an input-dependent aircraft signal, or on such a block."""
    discrete = section.sample_rate_hz is not None
    late: set[str] = set()
    for name in evaluation_order(section):  # direct inputs come first
        for signal in direct_inputs(section, name, discrete):
            if signal in late or (signal in AIRCRAFT_SIGNALS and AIRCRAFT_SIGNALS[signal][2]):
                late.add(name)
                break
    return late


def late_chain(section, name: str) -> list[str] | None:
    """For a continuous controller: the chain from `name` (a block or reference) to an
    input-dependent aircraft signal it depends on directly, or None."""
    discrete = section.sample_rate_hz is not None
    if name in AIRCRAFT_SIGNALS:
        return [name] if AIRCRAFT_SIGNALS[name][2] else None
    if name not in section.blocks:
        return None
    for signal in direct_inputs(section, name, discrete):
        chain = late_chain(section, signal)
        if chain is not None:
            return [name, *chain]
    return None


def check_control(section) -> None:
    """Every problem of the wiring as FieldProblems (locations within the section)."""
    problems: list[tuple[tuple, str]] = []
    known = set(AIRCRAFT_SIGNALS) | set(section.references) | set(section.blocks)
    for group in ("references", "blocks"):
        for name in getattr(section, group):
            if not _NAME.match(name):
                problems.append(((group, name), "a name of letters, digits and _ (not first)"))
            elif name in AIRCRAFT_SIGNALS:
                problems.append(((group, name), f"{name!r} is an aircraft signal; rename it"))
    for name in set(section.references) & set(section.blocks):
        problems.append((("blocks", name), f"{name!r} names a reference too"))
    for name, reference in section.references.items():
        trim = reference.trim_signal
        if trim is not None and trim not in AIRCRAFT_SIGNALS:
            problems.append((("references", name, "initial"), _unknown(trim, AIRCRAFT_SIGNALS)))
    for name, block in section.blocks.items():
        for loc, signal in wired(block):
            base, _ = split_sign(signal)
            if is_navigation(base):  # the aid is checked with the scenario's navaids
                nav = base.split(".", 1)[1]
                if nav not in NAVIGATION_NAMES:
                    message = _unknown(nav, NAVIGATION_NAMES, "navigation signal")
                    problems.append((("blocks", name, *loc), f"{base}: {message}"))
            elif base not in known:
                problems.append((("blocks", name, *loc), _unknown(base, known)))
        problems += [(("blocks", name, *loc), m) for loc, m in _block_problems(block)]
    problems += _output_problems(section, known)
    if not problems:
        try:
            evaluation_order(section)
        except ValueError as exc:
            problems.append((("blocks",), str(exc)))
        else:
            problems += _aircraft_loops(section)
    if problems:
        raise FieldProblems(problems)


def aircraft_problems(section, aircraft) -> list[tuple[tuple, str]]:
    """The aircraft signals the section reads or drives that `aircraft` (a model.Aircraft)
    lacks (the Beaver's n on the F-16, the F-16's throttle on the Beaver), located in the
    section."""
    has = aircraft_signal_names(aircraft)

    def lacks(name) -> bool:
        return name in AIRCRAFT_SIGNALS and name not in has

    what = f"{aircraft.name} has no signal"
    problems = []
    for name, reference in section.references.items():
        if lacks(reference.trim_signal):
            problems.append((("references", name, "initial"), f"{what} {reference.trim_signal}"))
    for name, block in section.blocks.items():
        for loc, signal in wired(block):
            base, _ = split_sign(signal)
            if lacks(base):
                problems.append((("blocks", name, *loc), f"{what} {base}"))
    inputs = ", ".join(aircraft.input_names)
    for input_name in section.outputs:
        if input_name not in aircraft.input_names:
            message = f"{aircraft.name} has no input {input_name} (its inputs: {inputs})"
            problems.append((("outputs", input_name), message))
    return problems


def reads_navigation(section) -> bool:
    """Whether a block reads a navigation signal."""
    blocks = section.blocks.values()
    return any(is_navigation(split_sign(s)[0]) for block in blocks for _, s in wired(block))


def navigation_problems(section, aids) -> list[tuple[tuple, str]]:
    """Problems of the navigation signals the blocks read, against the scenario's navaids
    {name: type}: (location within the section, message)."""
    names = navigation_signals(aids)
    problems = []
    for name, block in section.blocks.items():
        for loc, signal in wired(block):
            base, _ = split_sign(signal)
            if not is_navigation(base) or base in names:
                continue
            aid = base.split(".", 1)[0]
            if aid not in aids:
                have = ", ".join(aids) or "none"
                message = f"no navaid named {aid!r} (the scenario's navaids: {have})"
            else:
                choices = [n for n in names if n.startswith(f"{aid}.")]
                message = _unknown(base, choices, f"{aids[aid]} signal")
            problems.append((("blocks", name, *loc), message))
    return problems


def _output_problems(section, known) -> list[tuple[tuple, str]]:
    problems = []
    sources = set(section.references) | set(section.blocks)
    for input_name, source in section.outputs.items():
        if input_name not in ANY_INPUT_NAMES:
            problems.append(
                (("outputs", input_name), _unknown(input_name, ANY_INPUT_NAMES, "input"))
            )
        base, _ = split_sign(source)
        if base not in sources:
            what = "an aircraft signal" if base in known else _unknown(base, sources, "block")
            problems.append(
                (("outputs", input_name), f"{what}: outputs name a block or a reference")
            )
    for input_name in section.actuators:
        if input_name not in section.outputs:
            problems.append((("actuators", input_name), f"no control output drives {input_name!r}"))
    return problems


def _aircraft_loops(section) -> list[tuple[tuple, str]]:
    if section.sample_rate_hz is not None:
        return []
    problems = []
    for input_name, source in section.outputs.items():
        if input_name in section.actuators:
            continue
        chain = late_chain(section, split_sign(source)[0])
        if chain is not None:
            path = " <- ".join([input_name, *chain])
            problems.append(
                (
                    ("outputs", input_name),
                    f"algebraic loop through the aircraft: {path} (computed from the inputs); "
                    f"give {input_name} an actuator, put a filter in the chain, or run the "
                    "controller discretely (sample_rate_hz)",
                )
            )
    return problems


def _unknown(name: str, choices, what: str = "signal") -> str:
    close = difflib.get_close_matches(name, list(choices), n=3, cutoff=0.6)
    hint = f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""
    if what == "input":
        hint += f"; the aircraft inputs: {', '.join(ANY_INPUT_NAMES)}"
    elif not close and what == "signal":
        hint = " (see `fdc signals` for the aircraft's signal names)"
    elif not close and what.endswith("signal"):
        hint = " (see docs/navigation.md for the signals of each navaid type)"
    return f"unknown {what} {name!r}{hint}"


def _block_problems(block) -> list[tuple[tuple, str]]:
    """Problems of one block's parameters: (location within the block, message)."""
    from .linear import linear_problems

    problems = linear_problems(block)
    if block.type in ("lookup", "gain_schedule"):
        problems += _table_problems(block)
    return problems


def _table_problems(block) -> list[tuple[tuple, str]]:
    table = np.asarray(block.values if block.type == "lookup" else block.gains, dtype=float)
    variables = block.inputs if block.type == "lookup" else block.schedule
    field = "values" if block.type == "lookup" else "gains"
    if len(block.breakpoints) != len(variables):
        return [(("breakpoints",), f"one list per signal ({len(variables)})")]
    problems = []
    for k, points in enumerate(block.breakpoints):
        if len(points) < 2 or np.any(np.diff(points) <= 0):
            problems.append((("breakpoints", k), "at least two strictly increasing values"))
    shape = tuple(len(p) for p in block.breakpoints)
    if table.shape != shape:
        problems.append(((field,), f"shape {table.shape} does not match the breakpoints {shape}"))
    return problems
