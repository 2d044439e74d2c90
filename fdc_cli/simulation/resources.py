"""What a scenario's files hold, already read: the engine's only source of outside data.

The simulation layer opens no files. fdc_cli.formats.resources reads what a scenario names
(the aircraft data file, trim files, input tables) into a Resources object; the engine takes
it with the validated Scenario.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from ..errors import UsageError


@dataclass(frozen=True)
class InitialPoint:
    """A trimmed flight condition read from a trim file."""

    x: np.ndarray  # (12,) state, SI and rad
    u: np.ndarray  # (6,) inputs, rad, rpm, inHg
    info: dict  # JSON-able: state, inputs, condition, file (recorded as the results' trim)
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class Resources:
    """The data a scenario refers to by file name, keyed by the name as the scenario writes it.

    aircraft: the model (fdc_cli.model.Aircraft); trim_points: `initial.trim_file` ->
    InitialPoint; input_tables: a table piece's `file` -> (time [s], value) arrays.
    """

    aircraft: object
    trim_points: Mapping[str, InitialPoint] = field(default_factory=dict)
    input_tables: Mapping[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)

    def trim_point(self, name: str) -> InitialPoint:
        try:
            return self.trim_points[name]
        except KeyError:
            raise UsageError(
                f"initial.trim_file: {name!r} was not read (resources hold: "
                f"{', '.join(self.trim_points) or 'no trim files'})"
            ) from None
