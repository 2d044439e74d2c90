"""The signals control blocks read: the controller's signal bus.

The bus is one float vector per evaluation, laid out by `bus_layout`:

    t | states (12) | wind (6) | inputs (6) | derivatives (12) | outputs | references | blocks
      | navigation (N_OUT per aid, when a block reads one)

`t`, the states and the body-axis wind are known before the aircraft model is evaluated
(the *early* signals); the inputs, derivatives and outputs only after it (*late*: they depend
on the inputs the controller drives). A name that is both a derivative and an output (Hdot)
is the derivative's. The navigation signals `<aid>.<signal>` (docs/navigation.md) depend on
the time and the states only: early.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..layout import Layout
from ..model.signals import DERIVATIVES, INPUTS, OUTPUTS, STATES, WIND, Signal
from ..navigation.layout import N_OUT, SIGNALS_OF, NavSignal

TIME = (Signal("t", "s", "simulation time"),)
#: the aircraft's part of the bus: group -> signals, in bus order
AIRCRAFT_GROUPS = {
    "time": TIME,
    "states": STATES,
    "wind": WIND,
    "inputs": INPUTS,
    "derivatives": DERIVATIVES,
    "outputs": OUTPUTS,
}
LATE_GROUPS = ("inputs", "derivatives", "outputs")
FIXED = Layout(*((group, len(signals)) for group, signals in AIRCRAFT_GROUPS.items()))
BUS_T = FIXED.offset("time")
BUS_STATES = FIXED.offset("states")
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
