"""The layouts of the compiled loop: the recorded signal vector and a member's state vector.

Both are described once here, by name; the kernel's offsets, the recorded HDF5 groups and
the state names of the closed-loop analysis are all derived from these descriptions.

Signal vector (fixed): the blocks of RECORDED, in order. Recorded group -> blocks:
  states (12), inputs (6), wind (body axes 6, then Earth axes 3), turbulence (6),
  derivatives (12), outputs, autopilot (fdc_cli.autopilot.kernels.SIGNALS).
The scenario's `record` list names these groups (and `navigation`, recorded apart).
State vector of a member (per run, see `state_layout`): the aircraft's states, the ground
distance flown [m], the distance flown through each gust [m], the turbulence filter states,
the autopilot's continuous states.
"""

from __future__ import annotations

from ..autopilot.kernels import SIGNALS as AUTOPILOT_SIGNAL_ROWS
from ..errors import UsageError
from ..layout import Layout
from ..model.signals import (
    DERIVATIVES,
    INPUT_NAMES,
    INPUTS,
    OUTPUTS,
    STATE_NAMES,
    STATES,
    WIND,
    Signal,
)

EARTH_WIND = (
    Signal("WN", "m/s", "wind velocity toward the north (Earth axes, deterministic wind)"),
    Signal("WE", "m/s", "wind velocity toward the east (Earth axes, deterministic wind)"),
    Signal("WD", "m/s", "wind velocity downward (Earth axes, deterministic wind)"),
)
TURBULENCE = (
    Signal("ug", "m/s", "turbulence velocity along the X body axis"),
    Signal("vg", "m/s", "turbulence velocity along the Y body axis"),
    Signal("wg", "m/s", "turbulence velocity along the Z body axis"),
    Signal("ugdot", "m/s^2", "time derivative of ug"),
    Signal("vgdot", "m/s^2", "time derivative of vg"),
    Signal("wgdot", "m/s^2", "time derivative of wg"),
)
AUTOPILOT = tuple(Signal(*row) for row in AUTOPILOT_SIGNAL_ROWS)

#: recorded group -> the blocks of the signal vector it records: (block, signals); in the
#: order of the groups in a results file
RECORDED: dict[str, tuple[tuple[str, tuple[Signal, ...]], ...]] = {
    "states": (("states", STATES),),
    "inputs": (("inputs", INPUTS),),
    "wind": (("wind", WIND), ("earth_wind", EARTH_WIND)),
    "turbulence": (("turbulence", TURBULENCE),),
    "derivatives": (("derivatives", DERIVATIVES),),
    "outputs": (("outputs", OUTPUTS),),
    "autopilot": (("autopilot", AUTOPILOT),),
}
#: the signal vector the kernel fills at every recorded sample
SIGNALS = Layout(
    *((block, len(signals)) for blocks in RECORDED.values() for block, signals in blocks)
)
SIG_STATES = SIGNALS.offset("states")
SIG_INPUTS = SIGNALS.offset("inputs")
SIG_WIND = SIGNALS.offset("wind")
SIG_EARTH_WIND = SIGNALS.offset("earth_wind")
SIG_DERIVATIVES = SIGNALS.offset("derivatives")
SIG_OUTPUTS = SIGNALS.offset("outputs")
SIG_TURBULENCE = SIGNALS.offset("turbulence")
SIG_AUTOPILOT = SIGNALS.offset("autopilot")
N_SIGNALS = SIGNALS.size


def group_columns(group: str) -> list[tuple[Signal, int]]:
    """(signal, column of the signal vector) of every signal a recorded group holds."""
    return [
        (signal, SIGNALS.offset(block) + j)
        for block, signals in RECORDED[group]
        for j, signal in enumerate(signals)
    ]


#: the states that lead every member's state vector: the aircraft's, then the ground distance
AIRCRAFT = Layout(("aircraft", len(STATE_NAMES)), "ground")
N_AIRCRAFT = AIRCRAFT["aircraft"].size
GROUND = AIRCRAFT.offset("ground")  # ground distance flown [m]
FIRST_GUST = AIRCRAFT.stop  # the gust distances follow


def state_layout(gusts: int, turbulence: int, autopilot: int, control: int = 0) -> Layout:
    """The state vector of a member: aircraft, ground, gust distances, turbulence filters,
    autopilot states, control-law states (block sizes: the numbers given)."""
    return Layout(
        *((b.name, b.size) for b in AIRCRAFT),
        ("gusts", gusts),
        ("turbulence", turbulence),
        ("autopilot", autopilot),
        ("control", control),
    )


def state_names(
    layout: Layout, autopilot_states: tuple[str, ...] = (), control_states: tuple[str, ...] = ()
) -> tuple[str, ...]:
    """A name for every element of a member's state vector (closed-loop analysis)."""
    names = [*STATE_NAMES, "ground"]
    names += [f"gust{k}" for k in range(layout["gusts"].size)]
    names += [f"turbulence{k}" for k in range(layout["turbulence"].size)]
    names += [f"ap_{s}" for s in autopilot_states]
    names += [f"control_{s}" for s in control_states]
    names += [f"state{k}" for k in range(len(names), layout.size)]
    return tuple(names)


def check_aircraft(aircraft) -> None:
    """The compiled loop lays out the rigid body's twelve states and the Beaver's six inputs
    (the control surfaces and the piston engine's); UsageError for an aircraft with others."""
    if aircraft.state_names != STATE_NAMES or aircraft.input_names != INPUT_NAMES:
        raise UsageError(
            f"{aircraft.name}: the simulation flies aircraft with the states "
            f"{', '.join(STATE_NAMES)} and the inputs {', '.join(INPUT_NAMES)} (this one has "
            f"{', '.join(aircraft.state_names)} and {', '.join(aircraft.input_names)})"
        )
