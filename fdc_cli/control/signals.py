"""The signals control blocks read: the controller's signal bus.

The bus is one float vector per evaluation, laid out by `bus_layout`:

    t | states (12) | engine state | wind (6) | inputs (6) | derivatives (12) | engine rate
      | outputs | references | blocks | navigation (N_OUT per aid, when a block reads one)

The inputs are the aircraft's input vector from the first place (the Beaver's deltae … pz;
the F-16's throttle in the place of n), the engine state an engine's own (the F-16's `pow`;
NaN for the Beaver). Which of these names an aircraft has is `aircraft_signal_names`.

`t`, the states and the body-axis wind are known before the aircraft model is evaluated
(the *early* signals); the inputs, derivatives and outputs only after it (*late*: they depend
on the inputs the controller drives). A name that is both a derivative and an output (Hdot)
is the derivative's. The navigation signals `<aid>.<signal>` (docs/navigation.md) depend on
the time and the states only: early.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..layout import Layout
from ..model.signals import (
    DERIVATIVES,
    INPUTS,
    JET_ENGINE_INPUTS,
    JET_ENGINE_STATES,
    OUTPUTS,
    STATES,
    WIND,
    Signal,
    derivative_signal,
)
from ..navigation.layout import N_OUT, SIGNALS_OF, NavSignal

TIME = (Signal("t", "s", "simulation time"),)
#: the aircraft's part of the bus: group -> signals, in bus order
AIRCRAFT_GROUPS = {
    "time": TIME,
    "states": STATES,
    "engine_states": JET_ENGINE_STATES,
    "wind": WIND,
    "inputs": INPUTS,
    "derivatives": DERIVATIVES,
    "engine_derivatives": tuple(derivative_signal(s) for s in JET_ENGINE_STATES),
    "outputs": OUTPUTS,
}
LATE_GROUPS = ("inputs", "derivatives", "engine_derivatives", "outputs")
FIXED = Layout(*((group, len(signals)) for group, signals in AIRCRAFT_GROUPS.items()))
BUS_T = FIXED.offset("time")
BUS_STATES = FIXED.offset("states")
BUS_ENGINE_STATES = FIXED.offset("engine_states")
BUS_ENGINE_DERIVATIVES = FIXED.offset("engine_derivatives")
N_ENGINE_STATES = len(JET_ENGINE_STATES)
BUS_WIND = FIXED.offset("wind")
BUS_INPUTS = FIXED.offset("inputs")
BUS_DERIVATIVES = FIXED.offset("derivatives")
BUS_OUTPUTS = FIXED.offset("outputs")
BUS_REFERENCES = FIXED.stop  # the references follow, then the blocks

#: every aircraft signal a block may read: name -> (signal, bus index, late)
AIRCRAFT_SIGNALS: dict[str, tuple[Signal, int, bool]] = {}
for _group, _signals in AIRCRAFT_GROUPS.items():
    for _j, _signal in enumerate(_signals):
        AIRCRAFT_SIGNALS.setdefault(
            _signal.name, (_signal, FIXED.offset(_group) + _j, _group in LATE_GROUPS)
        )
# a jet engine's inputs take the places of the piston engine's (after the four surfaces)
for _j, _signal in enumerate(JET_ENGINE_INPUTS):
    AIRCRAFT_SIGNALS[_signal.name] = (_signal, BUS_INPUTS + 4 + _j, True)


def input_place(name: str) -> int:
    """The place of an input in the loop's input vector (its bus index from BUS_INPUTS)."""
    return AIRCRAFT_SIGNALS[name][1] - BUS_INPUTS


def aircraft_signal_names(aircraft) -> frozenset[str]:
    """The aircraft signals of the bus that `aircraft` (a model.Aircraft) has: time, its
    states and their derivatives, the wind, its inputs, the outputs its model defines."""
    return frozenset(
        ("t", *aircraft.state_names, *aircraft.derivative_names, *(s.name for s in WIND),
         *aircraft.input_names, *aircraft.output_names)
    )  # fmt: skip


#: every navigation signal name (the part after `<aid>.`)
NAVIGATION_NAMES = frozenset(s.name for signals in SIGNALS_OF.values() for s in signals)


def bus_layout(references: int, blocks: int, aids: int = 0) -> Layout:
    """The bus of a controller with these numbers of references, blocks and navaids read."""
    return Layout(*((b.name, b.size) for b in FIXED), ("references", references),
                  ("blocks", blocks), ("navigation", aids * N_OUT))  # fmt: skip


def navigation_signals(aids: Mapping[str, str]) -> dict[str, tuple[NavSignal, int]]:
    """'<aid>.<signal>' -> (signal, place in the bus's navigation part) of the navaids
    {name: type}, in their order (the kernel fills N_OUT places per aid)."""
    found = {}
    for k, (aid, kind) in enumerate(aids.items()):
        for j, signal in enumerate(SIGNALS_OF[kind]):
            found[f"{aid}.{signal.name}"] = (signal, k * N_OUT + j)
    return found


def is_navigation(name: str) -> bool:
    """Whether a signal name has the form of a navigation signal (`<aid>.<signal>`)."""
    return "." in name


def split_sign(name: str) -> tuple[str, float]:
    """'-theta' -> ('theta', -1.0); 'theta' -> ('theta', 1.0)."""
    name = name.strip()
    if name.startswith("-"):
        return name[1:].strip(), -1.0
    if name.startswith("+"):
        return name[1:].strip(), 1.0
    return name, 1.0
