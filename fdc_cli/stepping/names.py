"""Names of a stepped simulation: the signals it reads out and the commands it takes."""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping

import numpy as np

from ..errors import UsageError
from ..model.signals import INPUT_NAMES
from ..simulation.layout import N_SIGNALS, RECORDED, group_columns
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
    array (a copy), in SI units and radians."""

    def __init__(self, values: np.ndarray, columns: dict[str, int], t: float):
        self._values, self._columns, self.t = values, columns, t

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._values[:, self._columns[name]].copy()
        except KeyError:
            raise KeyError(f"no signal {name!r}; known: {', '.join(self._columns)}") from None

    def table(self, names: list[str]) -> np.ndarray:
        """(members, len(names)): the signals named, one column each (a copy)."""
        try:
            return self._values[:, [self._columns[name] for name in names]]
        except KeyError as error:
            raise KeyError(
                f"no signal {error.args[0]!r}; known: {', '.join(self._columns)}"
            ) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    def __repr__(self) -> str:
        return f"<Signals at t = {self.t:g} s: {len(self)} names, {self._values.shape[0]} members>"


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
        if name not in inputs:
            known = ", ".join(inputs)
            raise UsageError(f"command {name!r}: not an input; the inputs are {known}")
        j = inputs.index(name)
        if type(value) is float:  # the common cases first: a number, an array per member
            finite = math.isfinite(value)
        elif type(value) is np.ndarray and value.shape == (members,) and value.dtype == float:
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
