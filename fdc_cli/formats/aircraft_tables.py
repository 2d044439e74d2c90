"""The aircraft file's gridded tables and jet engine: schema and conversion to the model's.

Reference: docs/aircraft-file.md ("Tabulated terms", "Jet engine"). A table's axes are model
variables in the model's units, or in degrees where the axis name says so (`alpha_deg`); the
engine's thrust tables are in newtons and metres, or in pounds-force and feet where the field
names say so (`idle_lbf`, `altitude_ft`).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from ..fields import FieldProblems, Number, Positive, Strict
from ..model.aerodynamics import BETADOT, VARIABLE_NAMES
from ..model.jet_engine import JET_PARAMETERS, THRUST_TABLES
from ..model.tables import Table, table_problem
from ..units import DEG, FT, LBF

#: variables a table may have as an axis, and those whose axis may be given in degrees
TABLE_VARIABLES = tuple(name for name in VARIABLE_NAMES if name != VARIABLE_NAMES[BETADOT])
ANGLES = ("alpha", "beta", "deltae", "deltaa", "deltar", "deltaf")
Outside = Literal["clamp", "extrapolate"]


def axis_variable(name: str) -> tuple[str, float]:
    """The variable of an axis name and the factor of its points to the model's units."""
    if name.endswith("_deg") and name[:-4] in ANGLES:
        return name[:-4], DEG
    if name in TABLE_VARIABLES:
        return name, 1.0
    raise ValueError(
        f"unknown table axis {name!r}: a model variable ({', '.join(TABLE_VARIABLES)}), an "
        f"angle with _deg for points in degrees ({', '.join(a + '_deg' for a in ANGLES)})"
    )


def shape_problem(values, shape: tuple[int, ...], names: list[str]):
    """(location, message) of the first level of nested lists whose length is not that of
    its axis, or None; locations relative to `values`."""

    def walk(node, depth, where):
        if depth == len(shape):
            if isinstance(node, list):
                return where, f"a number expected here, not a list ({len(shape)} axes)"
            return None
        if not isinstance(node, list) or len(node) != shape[depth]:
            got = f"{len(node)} entries" if isinstance(node, list) else "a number"
            return where, (
                f"{shape[depth]} entries expected (the points of {names[depth]}), got {got}"
            )
        for k, child in enumerate(node):
            found = walk(child, depth + 1, (*where, k))
            if found:
                return found
        return None

    return walk(values, 0, ())


class TableSpec(Strict):
    """A gridded table of a coefficient term: its axes in order (the first outermost in
    `values`), the values, what it does outside the grid, and the symmetry of an axis."""

    axes: dict[str, list[Number]] = Field(
        min_length=1, max_length=3, description="axis name -> its points, strictly increasing"
    )
    values: list = Field(description="nested lists, one level per axis (the first outermost)")
    outside: Outside = Field(
        description="outside the grid: hold the edge value (clamp) or extend the end cell's "
        "linear function (extrapolate)"
    )
    symmetry: dict[str, Literal["even", "odd"]] = Field(
        default_factory=dict,
        description="variable -> even or odd: its axis is tabulated on |v| and the table's "
        "value is T(|v|) (even) or sign(v) T(|v|) (odd)",
    )

    @model_validator(mode="after")
    def _check(self):
        problems = []
        variables = []
        for name in self.axes:
            try:
                variables.append(axis_variable(name)[0])
            except ValueError as exc:
                problems.append((("axes", name), str(exc)))
        if len(set(variables)) != len(variables):
            problems.append((("axes",), "each variable may be an axis only once"))
        for variable in self.symmetry:
            if variable not in variables:
                problems.append(
                    (("symmetry", variable), f"{variable!r} is not an axis of this table")
                )
        if problems:
            raise FieldProblems(problems)
        shape = tuple(len(points) for points in self.axes.values())
        found = shape_problem(self.values, shape, list(self.axes))
        if found:
            raise FieldProblems([(("values", *found[0]), found[1])])
        values = np.array(self.values, dtype=float)
        symmetry = [self.symmetry.get(v, "none") for v in variables]
        problem = table_problem(list(self.axes.values()), values, self.outside, symmetry)
        if problem:
            field = "axes" if problem.startswith("axis") else "values"
            raise FieldProblems([((field,), problem)])
        return self

    def to_model(self) -> Table:
        axes = []
        for name, points in self.axes.items():
            variable, factor = axis_variable(name)
            axes.append((VARIABLE_NAMES.index(variable), tuple(p * factor for p in points)))
        symmetry = tuple(self.symmetry.get(axis_variable(n)[0], "none") for n in self.axes)
        return Table(tuple(axes), np.array(self.values, dtype=float), self.outside, symmetry)


class ThrustTables(Strict):
    """Thrust for idle, military and maximum power on a grid of altitude and Mach number:
    each table a list of rows, one per altitude, of the thrust at each Mach number."""

    altitude: list[Number] | None = Field(None, description="altitudes [m]")
    altitude_ft: list[Number] | None = Field(None, description="altitudes [ft]")
    mach: list[Number] = Field(description="Mach numbers")
    unit: Literal["N", "lbf"] = Field("N", description="the unit of the thrust values")
    outside: Outside = Field(description="outside the grid: clamp or extrapolate")
    idle: list[list[Number]]
    military: list[list[Number]]
    maximum: list[list[Number]]

    @model_validator(mode="after")
    def _check(self):
        if (self.altitude is None) == (self.altitude_ft is None):
            raise FieldProblems([(("altitude",), "give altitude [m] or altitude_ft, one of them")])
        problems = []
        shape = (len(self.points()[0]), len(self.mach))
        for name in THRUST_TABLES:
            found = shape_problem(getattr(self, name), shape, ["altitude", "mach"])
            if found:
                problems.append(((name, *found[0]), found[1]))
                continue
            problem = table_problem(self.points(), np.array(getattr(self, name), dtype=float))
            if problem:
                problems.append(((name,), problem))
        if problems:
            raise FieldProblems(problems)
        return self

    def points(self) -> list[list[float]]:
        """The altitudes [m] and the Mach numbers of the grid."""
        if self.altitude is not None:
            return [list(self.altitude), list(self.mach)]
        return [[h * FT for h in self.altitude_ft], list(self.mach)]

    def to_model(self) -> dict[str, Table]:
        """The three tables in the model's units (N over altitude [m] and Mach number)."""
        factor = LBF if self.unit == "lbf" else 1.0
        axes = tuple((k, tuple(points)) for k, points in enumerate(self.points()))
        return {
            name: Table(axes, np.array(getattr(self, name), dtype=float) * factor, self.outside)
            for name in THRUST_TABLES
        }


class JetEngine(Strict):
    """A jet engine with a first-order power lag (fdc_cli/model/jet_engine.py)."""

    type: Literal["jet-power-lag"]
    throttle_break: float = Field(gt=0.0, lt=1.0, description="throttle of the gearing's knee")
    gain_low_percent: Positive = Field(description="power per unit throttle below the knee [%]")
    gain_high_percent: Positive = Field(description="power per unit throttle above it [%]")
    offset_high_percent: Number = Field(description="the upper line's offset [%]")
    angular_momentum: Number = Field(description="engine angular momentum along body x [kg m²/s]")
    thrust: ThrustTables

    def parameters(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in JET_PARAMETERS}
