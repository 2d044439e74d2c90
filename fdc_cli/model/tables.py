"""Gridded tables: 1-D, 2-D and 3-D tables on rectilinear grids, interpolated multilinearly.

A tabulated coefficient term is value x T(v1, v2, v3) x powers of model variables: the table's
value enters the term product as one more factor (aerodynamics.py), held in a slot of the
variables vector after the constant 1.0. Outside its grid a table either holds the value at
the grid's edge (`clamp`) or extends the end cell's linear function (`extrapolate`, as the
F-16 model of Stevens & Lewis does). An axis may be declared even or odd in its variable: the
table is then given on |v| and T(v) = T(|v|), or sign(v) T(|v|).

Every table of an aircraft is one row of an integer index (INDEX_COLUMNS) and a stretch of one
float array (the points of each axis, then the values, last axis fastest). An aircraft without
tables has an index of shape (0, N_INDEX) and an empty float array: the same numba types.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._jit import inline_kernel

MAX_AXES = 3
OUTSIDE = ("clamp", "extrapolate")
SYMMETRY = ("none", "even", "odd")
#: the index row of one table: its number of axes, where its values start, the outside rule,
#: then for each axis its variable (an index into the vector the table reads), where its points
#: start, how many there are, and its symmetry code
INDEX_COLUMNS = (
    "ndim", "values", "outside",
    *(f"{field}{axis}" for axis in range(MAX_AXES) for field in ("var", "points", "n", "sym")),
)  # fmt: skip
N_INDEX = len(INDEX_COLUMNS)
T_NDIM, T_VALUES, T_OUTSIDE = 0, 1, 2
T_AXIS = 3  # the first axis column; each axis has 4
EXTRAPOLATE = OUTSIDE.index("extrapolate")
EVEN, ODD = SYMMETRY.index("even"), SYMMETRY.index("odd")


@dataclass(frozen=True)
class Table:
    """A gridded table: axes as (variable index, points), values of shape (len(points), ...).

    Points in the variable's model units (rad), strictly increasing; symmetry per axis
    ("none", "even", "odd": then the points are of |v| and start at 0 or above).
    """

    axes: tuple[tuple[int, tuple[float, ...]], ...]
    values: np.ndarray
    outside: str = "extrapolate"
    symmetry: tuple[str, ...] = ()

    def __post_init__(self):
        problem = table_problem(
            [points for _, points in self.axes], self.values, self.outside, self.symmetry
        )
        if problem:
            raise ValueError(problem)


def table_problem(axes, values, outside="extrapolate", symmetry=()) -> str | None:
    """What is wrong with a table (its axes' points, values, outside rule, symmetry), or None."""
    if not 1 <= len(axes) <= MAX_AXES:
        return f"a table has 1 to {MAX_AXES} axes (got {len(axes)})"
    if outside not in OUTSIDE:
        return f"outside must be one of {', '.join(OUTSIDE)} (got {outside!r})"
    for k, points in enumerate(axes):
        p = np.asarray(points, dtype=float)
        if p.ndim != 1 or p.size < 2:
            return f"axis {k + 1}: at least two points"
        if not np.all(np.isfinite(p)):
            return f"axis {k + 1}: points must be finite numbers"
        if not np.all(np.diff(p) > 0):
            return f"axis {k + 1}: points must be strictly increasing"
        sym = symmetry[k] if k < len(symmetry) else "none"
        if sym not in SYMMETRY:
            return f"axis {k + 1}: symmetry must be one of {', '.join(SYMMETRY)} (got {sym!r})"
        if sym != "none" and p[0] < 0:
            return f"axis {k + 1}: an {sym} axis is tabulated on |v|: points from 0 up"
    v = np.asarray(values, dtype=float)
    shape = tuple(len(points) for points in axes)
    if v.shape != shape:
        return f"values of shape {v.shape} do not match the axes ({'×'.join(map(str, shape))})"
    if not np.all(np.isfinite(v)):
        return "values must be finite numbers (no NaN or infinity)"
    return None


def encode_tables(tables: list[Table]) -> tuple[np.ndarray, np.ndarray]:
    """The kernel arrays of some tables: index (n, N_INDEX) int64 and the float data (m,)."""
    index = np.zeros((len(tables), N_INDEX), dtype=np.int64)
    data: list[float] = []
    for row, table in enumerate(tables):
        index[row, T_NDIM] = len(table.axes)
        index[row, T_OUTSIDE] = OUTSIDE.index(table.outside)
        for k, (variable, points) in enumerate(table.axes):
            column = T_AXIS + 4 * k
            sym = table.symmetry[k] if k < len(table.symmetry) else "none"
            code = SYMMETRY.index(sym)
            index[row, column : column + 4] = (variable, len(data), len(points), code)
            data.extend(float(p) for p in points)
        index[row, T_VALUES] = len(data)
        data.extend(np.asarray(table.values, dtype=float).ravel().tolist())
    return index, np.array(data, dtype=float)


@inline_kernel
def _cell(x, data, start, n, extrapolate):
    """The cell (its lower point's number) of x on the points data[start:start + n] and the
    fraction t of the way through it; t outside [0, 1] only when extrapolating."""
    lo, hi = 0, n - 2
    while lo < hi:  # the last cell whose lower point is at or below x (the first cell below)
        mid = (lo + hi + 1) // 2
        if data[start + mid] <= x:
            lo = mid
        else:
            hi = mid - 1
    x0, x1 = data[start + lo], data[start + lo + 1]
    t = (x - x0) / (x1 - x0)
    if not extrapolate:
        t = min(max(t, 0.0), 1.0)
    return lo, t


@inline_kernel
def interpolate(row, data, a0, a1, a2):
    """The value of the table of index row `row` at the axis values (a0, a1, a2) (those
    beyond its axes are ignored): multilinear inside the grid, clamped or extrapolated from
    the end cells outside, with the axes' symmetry."""
    ndim = row[T_NDIM]
    extrapolate = row[T_OUTSIDE] == EXTRAPOLATE
    sign = 1.0
    c0, c1, c2, t0, t1, t2 = 0, 0, 0, 0.0, 0.0, 0.0
    s0, s1, s2 = 0, 0, 0
    stride = 1
    for k in range(ndim - 1, -1, -1):  # the last axis varies fastest in the values
        column = T_AXIS + 4 * k
        x = a0 if k == 0 else (a1 if k == 1 else a2)
        sym = row[column + 3]
        if sym != 0:
            if sym == ODD and x < 0.0:
                sign = -sign
            x = abs(x)
        n = row[column + 2]
        cell, t = _cell(x, data, row[column + 1], n, extrapolate)
        if k == 0:
            c0, t0, s0 = cell, t, stride
        elif k == 1:
            c1, t1, s1 = cell, t, stride
        else:
            c2, t2, s2 = cell, t, stride
        stride *= n
    fractions, strides = (t0, t1, t2), (s0, s1, s2)
    base = row[T_VALUES] + c0 * s0 + c1 * s1 + c2 * s2
    total = 0.0
    for corner in range(1 << ndim):
        weight = 1.0
        offset = base
        for k in range(ndim):
            t = fractions[k]
            if (corner >> k) & 1:
                weight *= t
                offset += strides[k]
            else:
                weight *= 1.0 - t
        total += weight * data[offset]
    return sign * total


@inline_kernel
def table_values(variables, first, index, data, count):
    """Fill variables[first + k] with the value of table k < count at the variables it reads."""
    for k in range(count):
        row = index[k]
        a0 = variables[row[T_AXIS]]
        a1 = variables[row[T_AXIS + 4]] if row[T_NDIM] > 1 else 0.0
        a2 = variables[row[T_AXIS + 8]] if row[T_NDIM] > 2 else 0.0
        variables[first + k] = interpolate(row, data, a0, a1, a2)
