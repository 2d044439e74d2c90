"""Encoding a control section into the arrays the compiled loop evaluates (all SI).

    encoded = encode_control(section, initial_signals, step, seed)

`initial_signals` holds every aircraft signal's value at the initial condition (the values
of `initial: trim NAME`); `step` is the integration step [s]. Blocks are laid out in their
order of evaluation (graph.evaluation_order); each gets a row (layout.BLOCK_ROW), its wires,
parameters, continuous states (in the member's state vector) or discrete states.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from ..errors import UsageError
from ..simulation.pilot_inputs import N_COLUMNS, encode_pieces
from . import layout as lay
from .blocks import FUNCTIONS
from .graph import evaluation_order, late_blocks, reads_navigation, wired
from .linear import LINEAR_TYPES, discretised, realisation
from .signals import (
    AIRCRAFT_SIGNALS,
    BUS_REFERENCES,
    bus_layout,
    input_place,
    navigation_signals,
    split_sign,
)

_KIND_OF = {"first_order": "linear", "lag": "linear", "low_pass": "linear"}
_KIND_OF.update({kind: "linear" for kind in LINEAR_TYPES})
#: blocks whose output has the units of their (first) input
_SAME_UNITS = ("sum", "saturation", "rate_limit", "dead_zone", "switch", "sample_hold",
               "quantizer", "noise", "transport_delay", "first_order", "lag", "low_pass",
               "second_order", "lead_lag", "washout")  # fmt: skip


@dataclass
class EncodedControl:
    """One member's controller as arrays, with the names of what they hold."""

    blocks: np.ndarray  # (n_blocks, BLOCK_ROW.size), in evaluation order
    wires: np.ndarray  # (n_wires, WIRE_ROW.size)
    params: np.ndarray  # (n_params,)
    ref_init: np.ndarray  # (n_references,) values at t = 0
    ref_pieces: np.ndarray  # (n_pieces, N_COLUMNS) pilot-input piece rows by reference
    ref_time: np.ndarray
    ref_value: np.ndarray
    actuators: np.ndarray  # (n_outputs, ACTUATOR.size)
    y0: np.ndarray  # initial continuous states (blocks, then actuators)
    disc: np.ndarray  # initial discrete states (layout.DISC_HEAD, held values, blocks)
    names: tuple[str, ...]  # block names in bus order
    references: tuple[str, ...]
    state_names: tuple[str, ...]  # the continuous states
    disc_names: tuple[str, ...]  # the blocks' discrete states
    outputs: tuple[str, ...]  # the aircraft inputs driven, in actuator-row order
    units: dict[str, str] = field(default_factory=dict)  # recorded signal -> units
    sample_period: float = 0.0  # 0: continuous
    sample_every: int = 0  # steps per sample (discrete)
    late: bool = False  # whether some block reads the aircraft model's outputs
    steady: bool = True  # start the filter states in equilibrium with their inputs
    aids: int = 0  # the scenario's navaids, when a block reads a navigation signal

    @property
    def held(self) -> int:
        """The references and block outputs (held between samples when discrete)."""
        return len(self.references) + len(self.names)

    @property
    def nav_bus(self) -> int:
        """The bus index of the first navigation signal."""
        return BUS_REFERENCES + self.held

    @property
    def bus_size(self) -> int:
        return bus_layout(len(self.references), len(self.names), self.aids).size

    def recorded(self) -> list[tuple[str, str]]:
        """(name, units) of the recorded signals, in the order of kernels.control_signals."""
        rows = [(n, self.units.get(n, "1")) for n in (*self.references, *self.names)]
        for name in self.outputs:
            unit = AIRCRAFT_SIGNALS[name][0].units
            rows += [(f"{name}_command", unit), (f"{name}_applied", unit)]
        rows += [(n, self.units.get(n, "1")) for n in (*self.state_names, *self.disc_names)]
        return rows


def encode_control(
    section,
    initial_signals: dict[str, float],
    step: float,
    seed: int = 0,
    aids: Mapping[str, str] | None = None,
):
    """The EncodedControl of a validated ControlSection (UsageError on what only the run can
    tell: a sample rate that is no whole number of steps); `aids`: the scenario's navaids
    {name: type}, in their order, whose signals the blocks may read."""
    discrete = section.sample_rate_hz is not None
    period, every = 0.0, 0
    if discrete:
        period = 1.0 / section.sample_rate_hz
        every = round(period / step)
        if every < 1 or abs(every * step - period) > 1e-9 * period:
            raise UsageError(
                f"control.sample_rate_hz: {section.sample_rate_hz:g} Hz is no whole number of "
                f"steps of {step:g} s (allowed: 1/(k·step), e.g. {1.0 / step:g}, "
                f"{0.5 / step:g}, {0.25 / step:g} Hz)"
            )
    references = tuple(section.references)
    names = tuple(section.blocks)
    bus = {name: BUS_REFERENCES + k for k, name in enumerate(references)}
    bus.update({name: BUS_REFERENCES + len(references) + k for k, name in enumerate(names)})
    bus.update({name: index for name, (_, index, _) in AIRCRAFT_SIGNALS.items()})
    navigation = navigation_signals(aids or {}) if reads_navigation(section) else {}
    nav_bus = BUS_REFERENCES + len(references) + len(names)
    bus.update({name: nav_bus + index for name, (_, index) in navigation.items()})
    builder = _Builder(section, bus, discrete, period, seed, step)
    builder.held = len(references) + len(names)
    for name in evaluation_order(section):
        builder.add(name)
    refs = encode_pieces([(r, section.references[r].pieces) for r in references], None,
                         "control.references")  # fmt: skip
    ref_init = np.array([_initial(section.references[r], initial_signals) for r in references])
    actuators, act_states = builder.actuators()
    disc = np.zeros(lay.D_HELD + builder.held + builder.n_disc)
    disc[lay.D_HELD : lay.D_HELD + len(references)] = ref_init
    disc[lay.D_HELD + builder.held :] = builder.disc0
    y0 = np.concatenate([builder.y0, np.zeros(len(act_states))])
    return EncodedControl(
        blocks=np.array(builder.rows, float).reshape(len(names), lay.BLOCK_ROW.size),
        wires=np.array(builder.wires, float).reshape(-1, lay.WIRE_ROW.size),
        params=np.array(builder.params, float),
        ref_init=ref_init.reshape(len(references)),
        ref_pieces=refs.pieces.reshape(-1, N_COLUMNS),
        ref_time=refs.table_time,
        ref_value=refs.table_value,
        actuators=actuators,
        y0=y0,
        disc=disc,
        names=names,
        references=references,
        state_names=tuple(builder.state_names + act_states),
        disc_names=tuple(builder.disc_names),
        outputs=tuple(section.outputs),
        units=_units(section, {n: s.units for n, (s, _) in navigation.items()}),
        sample_period=period,
        sample_every=every,
        steady=section.start == "steady",
        aids=len(aids or {}) if navigation else 0,
        late=any(
            AIRCRAFT_SIGNALS.get(split_sign(s)[0], (0, 0, False))[2]
            for b in section.blocks.values()
            for _, s in wired(b)
        ),
    )


def _initial(reference, initial_signals) -> float:
    if reference.initial_deg is not None:
        return math.radians(reference.initial_deg)
    if reference.trim_signal is not None:
        return float(initial_signals[reference.trim_signal])
    return float(reference.initial)


class _Builder:
    """Collects the rows, wires, parameters and states block by block."""

    def __init__(self, section, bus, discrete, period, seed, step):
        self.section, self.bus, self.discrete, self.period = section, bus, discrete, period
        self.seed, self.step = seed, step
        self.late = set() if discrete else late_blocks(section)
        self.rows: list[list[float]] = []
        self.wires: list[tuple[float, float]] = []
        self.params: list[float] = []
        self.y0: list[float] = []
        self.state_names: list[str] = []
        self.disc_names: list[str] = []
        self.disc0: list[float] = []
        self.n_disc = 0
        self.held = 0
        self.current = ""

    def add(self, name: str) -> None:
        block = self.section.blocks[name]
        self.current = name
        kind = _KIND_OF.get(block.type, block.type)
        row = np.zeros(lay.BLOCK_ROW.size)
        row[lay.B_OUT] = self.bus[name]
        row[lay.B_PHASE] = 1.0 if name in self.late else 0.0
        row[lay.B_WIRE], row[lay.B_N_WIRES] = len(self.wires), len(wired(block))
        for _, signal in wired(block):
            base, sign = split_sign(signal)
            self.wires.append((self.bus[base], sign))
        params, states, disc = _parameters(block, self)
        if kind == "linear" and self.discrete and block.type == "transport_delay":
            kind = "delay_samples"
        row[lay.B_KIND] = lay.KINDS.index(kind)
        row[lay.B_PARAM], row[lay.B_N_PARAMS] = len(self.params), len(params)
        self.params += list(params)
        if self.discrete:
            disc = [*states, *disc]
            states = []
        row[lay.B_STATE], row[lay.B_N_STATES] = len(self.y0), len(states)
        self.y0 += [value for _, value in states]
        self.state_names += [f"{name}.{s}" for s, _ in states]
        row[lay.B_DISC], row[lay.B_N_DISC] = lay.D_HELD + self.held + self.n_disc, len(disc)
        self.disc0 += [value for _, value in disc]
        self.disc_names += [f"{name}.{s}" for s, _ in disc]
        self.n_disc += len(disc)
        self.rows.append(list(row))

    def actuators(self) -> tuple[np.ndarray, list[str]]:
        rows, names = [], []
        first = len(self.y0)
        for input_name, source in self.section.outputs.items():
            base, sign = split_sign(source)
            row = np.zeros(lay.ACTUATOR.size)
            row[lay.A_INPUT], row[lay.A_BUS], row[lay.A_FACTOR] = input_place(input_name), \
                self.bus[base], sign  # fmt: skip
            row[lay.A_LOW], row[lay.A_HIGH], row[lay.A_RATE] = -math.inf, math.inf, math.inf
            spec = self.section.actuators.get(input_name)
            if spec is not None:
                row[lay.A_TYPE] = lay.ACTUATOR_TYPES[spec.type]
                row[lay.A_TAU] = spec.time_constant or 0.0
                row[lay.A_OMEGA] = 2.0 * math.pi * (spec.natural_frequency_hz or 0.0)
                row[lay.A_ZETA] = spec.damping or 0.0
                row[lay.A_RATE] = spec.rate_si or math.inf
                if spec.bounds is not None:
                    row[lay.A_LOW], row[lay.A_HIGH] = spec.bounds
                row[lay.A_STATE] = first + len(names)
                names += [f"actuator_{input_name}.{s}"
                          for s in lay.ACTUATOR_STATES[int(row[lay.A_TYPE])]]  # fmt: skip
            rows.append(row)
        return np.array(rows, float).reshape(len(rows), lay.ACTUATOR.size), names


def _parameters(block, builder) -> tuple[list[float], list[tuple[str, float]], list]:
    """(parameters, continuous states (name, initial), discrete-only states) of a block."""
    kind = block.type
    inf = math.inf
    if kind == "gain":
        return [block.gain], [], []
    if kind == "sum":
        return [block.bias], [], []
    if kind == "product":
        return [], [], []
    if kind == "polynomial":
        return [float(len(block.coefficients)), *block.coefficients], [], []
    if kind == "function":
        return [float(FUNCTIONS.index(block.function))], [], []
    if kind == "integrator":
        low, high = block.bounds or (-inf, inf)
        return [block.gain, low, high, block.initial], [("x", block.initial)], []
    if kind == "pid":
        tau = 1.0 / (2.0 * math.pi * block.derivative_filter_hz) if block.derivative_filter_hz \
            else 0.0  # fmt: skip
        low, high = block.bounds or (-inf, inf)
        params = [block.kp, block.ki, block.kd, tau, low, high, lay.ANTI_WINDUP[block.anti_windup],
                  block.tracking]  # fmt: skip
        states = [("integral", 0.0)] + ([("derivative_filter", 0.0)] if tau > 0.0 else [])
        return params, states, []
    if kind == "saturation":
        return list(block.bounds), [], []
    if kind == "rate_limit":
        return [block.value_si, block.time_constant or builder.step], [("x", 0.0)], []
    if kind == "dead_zone":
        return [block.value_si], [], []
    if kind == "switch":
        threshold, above = block.condition.threshold
        return [threshold, float(above), float(block.latch)], [], [("latched", 0.0)]
    if kind in ("lookup", "gain_schedule"):
        return _table(block), [], []
    if kind == "sample_hold":
        return [block.period], [], [("held", 0.0), ("next", 0.0)]
    if kind == "quantizer":
        return [block.value_si], [], []
    if kind == "noise":
        stream = float(zlib.crc32(f"{builder.seed}:{builder.current}".encode()))
        return [block.value_si, block.sample_time or builder.step, stream], [], [("sample", 0.0),
                                                                     ("next", 0.0)]  # fmt: skip
    if kind == "transport_delay" and builder.discrete:
        samples = max(1, round(block.delay / builder.period))
        return [float(samples)], [], [(f"sample{k}", 0.0) for k in range(samples)]
    real = realisation(block)
    if builder.discrete:
        real = discretised(real, builder.period, builder.section.discretisation)
    A, B, C, D = real
    n, m = B.shape
    params = [float(n), float(m), *A.ravel(), *B.ravel(), *C.ravel(), *D.ravel()]
    return params, [(f"x{k}", 0.0) for k in range(n)], []


def _table(block) -> list[float]:
    points = block.breakpoints
    values = np.asarray(block.values if block.type == "lookup" else block.gains, float)
    n2 = len(points[1]) if len(points) > 1 else 1
    return [float(len(points)), float(len(points[0])), float(n2),
            *[v for p in points for v in p], *values.ravel()]  # fmt: skip


def _units(section, navigation: Mapping[str, str]) -> dict[str, str]:
    """Units of the recorded references and block outputs (declared, or inferred from what
    they read: aircraft signals, or the navigation signals' {name: units})."""
    units: dict[str, str] = {}
    for name, reference in section.references.items():
        trim = reference.trim_signal
        default = AIRCRAFT_SIGNALS[trim][0].units if trim in AIRCRAFT_SIGNALS else "1"
        units[name] = reference.units or ("rad" if reference.initial_deg is not None else default)
    driven = {split_sign(s)[0]: AIRCRAFT_SIGNALS[i][0].units for i, s in section.outputs.items()}

    def of(name: str, seen: frozenset = frozenset()) -> str:
        if name in units:
            return units[name]
        if name in AIRCRAFT_SIGNALS:
            return AIRCRAFT_SIGNALS[name][0].units
        if name in navigation:
            return navigation[name]
        block = section.blocks.get(name)
        if block is None or name in seen:
            return "1"
        if block.units is not None:
            return block.units
        if name in driven:
            return driven[name]
        if block.type in _SAME_UNITS:
            first = wired(block)[1 if block.type == "switch" else 0][1]
            return of(split_sign(first)[0], seen | {name})
        return "1"

    for name in section.blocks:
        units[name] = of(name)
    for name in section.blocks:  # what feeds a same-units block has its units
        for reader, other in section.blocks.items():
            feeds = name in [split_sign(s)[0] for _, s in wired(other)]
            if feeds and other.type in _SAME_UNITS and units[name] == "1" and other.units is None:
                units[name] = units[reader]
    for name, block in section.blocks.items():  # the states that carry the output's units
        for state in ("integral", "x", "held"):
            units[f"{name}.{state}"] = units[name]
        if block.type == "pid":
            units[f"{name}.derivative_filter"] = of(split_sign(block.input)[0])
    for name in section.actuators:
        units[f"actuator_{name}.position"] = AIRCRAFT_SIGNALS[name][0].units
        units[f"actuator_{name}.rate"] = f"{AIRCRAFT_SIGNALS[name][0].units}/s"
    return units


def descriptions(section) -> dict[str, str]:
    """A description of every recorded control signal that has one."""
    found = {name: f"reference {name}" for name in section.references}
    for name, block in section.blocks.items():
        found[name] = block.description or f"output of the {block.type} block {name}"
    for name in section.outputs:
        found[f"{name}_command"] = f"control command to {name} (before the actuator)"
        found[f"{name}_applied"] = f"control increment added to {name} (after the actuator)"
    return found
