"""Names of a stepped simulation: the signals it reads out and the commands it takes."""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping

import numpy as np

from ..errors import UsageError
from ..model.signals import INPUT_NAMES
from ..simulation.layout import N_AIRCRAFT, N_SIGNALS, RECORDED, SIG_STATES, group_columns
from ..simulation.run import PreparedRun


def signal_columns(run: PreparedRun) -> dict[str, int]:
    """Signal name -> column of the kernel's signal vector: every signal of the groups the
    run can compute (states, inputs, wind, turbulence, derivatives, outputs, the autopilot's,
    the control laws'), by its bare name (the first group's on a clash) and as group/name."""
    groups = [g for g in RECORDED if g != "autopilot" or run.has_autopilot]
    if run.linear:
        groups.remove("outputs")  # undefined for the linear model
    columns: dict[str, int] = {}
    for group in groups:
        for signal, column in group_columns(group, run.aircraft):
            columns.setdefault(signal.name, column)
            columns[f"{group}/{signal.name}"] = column
    if run.has_control:
        for k, signal in enumerate(run._control_signals()):
            columns.setdefault(signal.name, N_SIGNALS + k)
            columns[f"control/{signal.name}"] = N_SIGNALS + k
    return columns


class Signals(Mapping):
    """The named signals of every member at one instant: signals[name] is a (members,)
    array (a copy), in SI units and radians.

    The aircraft's states are read from the state vector; the first read of any other signal
    evaluates the whole signal vector (the model's outputs with it), so a controller that
    reads states only costs no evaluation. Read them before the simulation moves on: a read
    after a step or a reset is an error (the values would be of another instant); at the same
    instant, after set_state, set_commands or restart, they are read anew."""

    def __init__(self, owner, columns: dict[str, int], states: dict[str, int]):
        """owner: the Simulation (its _run and _signal_values()); columns: name -> column of
        the signal vector; states: name -> column of the state vector, for those signals
        that are states."""
        self._owner, self._run = owner, owner._run
        self._step = owner._run.steps_done
        self._columns, self._states = columns, states
        self.t = self._step * owner._run.h

    def _values(self) -> np.ndarray:
        self._check()
        return self._owner._signal_values()

    def _check(self) -> None:
        if self._owner._run is not self._run or self._run.steps_done != self._step:
            raise UsageError(
                f"signals of t = {self.t:g} s read after the simulation moved on (to t = "
                f"{self._owner.t:g} s): read them before stepping again"
            )

    def __getitem__(self, name: str) -> np.ndarray:
        j = self._states.get(name)
        if j is not None:
            self._check()
            return self._run.state[:, j].copy()
        try:
            column = self._columns[name]
        except KeyError:
            raise KeyError(f"no signal {name!r}; known: {', '.join(self._columns)}") from None
        return self._values()[:, column].copy()

    def table(self, names: list[str]) -> np.ndarray:
        """(members, len(names)): the signals named, one column each (a copy)."""
        unknown = [name for name in names if name not in self._columns]
        if unknown:
            raise KeyError(f"no signal {unknown[0]!r}; known: {', '.join(self._columns)}")
        if all(name in self._states for name in names):
            self._check()
            return self._run.state[:, [self._states[name] for name in names]]
        return self._values()[:, [self._columns[name] for name in names]]

    def __contains__(self, name) -> bool:
        return name in self._columns

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    def __repr__(self) -> str:
        members = self._run.state.shape[0]
        return f"<Signals at t = {self.t:g} s: {len(self)} names, {members} members>"


def state_columns(columns: dict[str, int]) -> dict[str, int]:
    """The signals of `columns` that are aircraft states: name -> column of the state vector
    (the signal vector holds the state vector's first N_AIRCRAFT at SIG_STATES)."""
    return {name: column - SIG_STATES for name, column in columns.items()
            if SIG_STATES <= column < SIG_STATES + N_AIRCRAFT}  # fmt: skip


def apply_commands(
    command: np.ndarray, commands: Mapping | None, inputs: tuple[str, ...] = INPUT_NAMES
) -> bool:
    """Write commands {input name: value or (members,) values [SI, rad]} into the command
    array (members, 6: the aircraft's `inputs` from the first place); returns whether any
    were given. UsageError for an unknown name or a value that is not finite or not one per
    member."""
    if not commands:
        return False
    if not isinstance(commands, Mapping):
        raise UsageError(
            "a controller returns a mapping of input names to values, "
            f"not {type(commands).__name__}"
        )
    members = command.shape[0]
    for name, value in commands.items():
        j = _place(inputs, name)
        if type(value) is float or type(value) is np.float64:  # the common cases first
            if not math.isfinite(value):
                raise UsageError(f"command {name}: values must be finite")
            if members == 1:
                command[0, j] = value  # (an element is written 4x faster than a column)
            else:
                command[:, j] = value
            continue
        if type(value) is np.ndarray and value.shape == (members,) and value.dtype == float:
            finite = math.isfinite(value[0]) if members == 1 else bool(np.isfinite(value).all())
        else:
            value = np.asarray(value, dtype=float)
            if value.shape not in ((), (1,), (members,)):
                raise UsageError(
                    f"command {name}: {value.shape} values for {members} members "
                    "(give one value, or one per member)"
                )
            finite = bool(np.isfinite(value).all())
        if not finite:
            raise UsageError(f"command {name}: values must be finite")
        command[:, j] = value
    return True


def _place(inputs: tuple[str, ...], name) -> int:
    """The place of input `name` in `inputs`; UsageError if it is not one."""
    try:
        return inputs.index(name)
    except ValueError:
        known = ", ".join(inputs)
        raise UsageError(f"command {name!r}: not an input; the inputs are {known}") from None
