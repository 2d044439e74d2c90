"""The layouts of the compiled loop: the recorded signal vector and a member's state vector.

Both are described once here, by name; the kernel's offsets, the recorded HDF5 groups and
the state names of the closed-loop analysis are all derived from these descriptions.

Signal vector (fixed): the blocks of RECORDED, in order. Recorded group -> blocks:
  states (the rigid body's 12, then an engine's own), inputs (6 places: the aircraft's input
  vector from the first), wind (body axes 6, then Earth axes 3), turbulence (6), derivatives
  (as the states), outputs, autopilot (fdc_cli.autopilot.kernels.SIGNALS).
The scenario's `record` list names these groups (and `navigation`, recorded apart); which
signals of a group an aircraft records is `group_columns(group, aircraft)`.
State vector of a member (per run, see `state_layout`): the rigid body's twelve states, the
ground distance flown [m], the distance flown through each gust [m], the turbulence filter
states, the autopilot's continuous states, the control laws' states, the engine's own
states (the jet engine's power level).
"""

from __future__ import annotations

from ..autopilot.kernels import SIGNALS as AUTOPILOT_SIGNAL_ROWS
from ..errors import UsageError
from ..layout import Layout
from ..model.signals import (
    DERIVATIVES,
    INPUTS,
    JET_ENGINE_STATES,
    OUTPUT_NAMES,
    OUTPUTS,
    STATE_NAMES,
    STATES,
    WIND,
    Signal,
    derivative_signal,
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
#: the places of an engine's own states (the most any propulsion model has) and their rates
ENGINE_STATES = JET_ENGINE_STATES
ENGINE_DERIVATIVES = tuple(derivative_signal(s) for s in ENGINE_STATES)

#: recorded group -> the blocks of the signal vector it records: (block, signals); in the
#: order of the groups in a results file
RECORDED: dict[str, tuple[tuple[str, tuple[Signal, ...]], ...]] = {
    "states": (("states", STATES), ("engine_states", ENGINE_STATES)),
    "inputs": (("inputs", INPUTS),),
    "wind": (("wind", WIND), ("earth_wind", EARTH_WIND)),
    "turbulence": (("turbulence", TURBULENCE),),
    "derivatives": (("derivatives", DERIVATIVES), ("engine_derivatives", ENGINE_DERIVATIVES)),
    "outputs": (("outputs", OUTPUTS),),
    "autopilot": (("autopilot", AUTOPILOT),),
}
#: the signal vector the kernel fills at every recorded sample
SIGNALS = Layout(
    *((block, len(signals)) for blocks in RECORDED.values() for block, signals in blocks)
)
SIG_STATES = SIGNALS.offset("states")
SIG_ENGINE_STATES = SIGNALS.offset("engine_states")
SIG_ENGINE_DERIVATIVES = SIGNALS.offset("engine_derivatives")
N_ENGINE_STATES = len(ENGINE_STATES)
SIG_INPUTS = SIGNALS.offset("inputs")
SIG_WIND = SIGNALS.offset("wind")
SIG_EARTH_WIND = SIGNALS.offset("earth_wind")
SIG_DERIVATIVES = SIGNALS.offset("derivatives")
SIG_OUTPUTS = SIGNALS.offset("outputs")
SIG_TURBULENCE = SIGNALS.offset("turbulence")
SIG_AUTOPILOT = SIGNALS.offset("autopilot")
N_SIGNALS = SIGNALS.size


def group_columns(group: str, aircraft=None) -> list[tuple[Signal, int]]:
    """(signal, column of the signal vector) of every signal a recorded group holds for the
    aircraft (a model.Aircraft; None: the Beaver's signals): its states, then its engine's
    own in their places; its inputs from the first input place; the outputs its model
    defines."""
    if aircraft is None:
        states, inputs, outputs = STATES, INPUTS, OUTPUT_NAMES
    else:
        states, inputs, outputs = aircraft.states, aircraft.inputs, aircraft.output_names
    engine = states[len(STATES) :]
    if group in ("states", "derivatives"):
        own = engine if group == "states" else tuple(derivative_signal(s) for s in engine)
        block, engine_block = RECORDED[group]
        return [
            *((s, SIGNALS.offset(block[0]) + j) for j, s in enumerate(block[1])),
            *((s, SIGNALS.offset(engine_block[0]) + j) for j, s in enumerate(own)),
        ]
    if group == "inputs":
        return [(s, SIG_INPUTS + j) for j, s in enumerate(inputs)]
    columns = [
        (signal, SIGNALS.offset(block) + j)
        for block, signals in RECORDED[group]
        for j, signal in enumerate(signals)
    ]
    if group == "outputs":
        return [(s, c) for s, c in columns if s.name in outputs]
    return columns


#: the states that lead every member's state vector: the aircraft's, then the ground distance
AIRCRAFT = Layout(("aircraft", len(STATE_NAMES)), "ground")
N_AIRCRAFT = AIRCRAFT["aircraft"].size
GROUND = AIRCRAFT.offset("ground")  # ground distance flown [m]
FIRST_GUST = AIRCRAFT.stop  # the gust distances follow


def state_layout(
    gusts: int, turbulence: int, autopilot: int, control: int = 0, engine: int = 0
) -> Layout:
    """The state vector of a member: the rigid body, ground, gust distances, turbulence
    filters, autopilot states, control-law states, the engine's own states (block sizes: the
    numbers given)."""
    return Layout(
        *((b.name, b.size) for b in AIRCRAFT),
        ("gusts", gusts),
        ("turbulence", turbulence),
        ("autopilot", autopilot),
        ("control", control),
        ("engine", engine),
    )


def state_names(
    layout: Layout,
    autopilot_states: tuple[str, ...] = (),
    control_states: tuple[str, ...] = (),
    engine_states: tuple[str, ...] = (),
) -> tuple[str, ...]:
    """A name for every element of a member's state vector (closed-loop analysis)."""
    names = [*STATE_NAMES, "ground"]
    names += [f"gust{k}" for k in range(layout["gusts"].size)]
    names += [f"turbulence{k}" for k in range(layout["turbulence"].size)]
    names += [f"ap_{s}" for s in autopilot_states]
    names += [f"control_{s}" for s in control_states]
    names += list(engine_states)
    names += [f"state{k}" for k in range(len(names), layout.size)]
    return tuple(names)


def check_aircraft(aircraft) -> None:
    """The compiled loop lays out the rigid body's twelve states first, at most six inputs
    and at most N_ENGINE_STATES states of an engine's own; UsageError for an aircraft with
    others."""
    rigid = aircraft.state_names[: len(STATE_NAMES)]
    engine = len(aircraft.state_names) - len(STATE_NAMES)
    if (
        rigid != STATE_NAMES
        or len(aircraft.input_names) > len(INPUTS)
        or engine > len(ENGINE_STATES)
    ):
        raise UsageError(
            f"{aircraft.name}: the simulation flies aircraft whose states are "
            f"{', '.join(STATE_NAMES)} and at most {len(ENGINE_STATES)} of an engine's own, "
            f"with at most {len(INPUTS)} inputs (this one has {', '.join(aircraft.state_names)}"
            f" and {', '.join(aircraft.input_names)})"
        )
