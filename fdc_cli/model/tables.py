"""Gridded tables: 1-D, 2-D and 3-D tables on rectilinear grids, interpolated multilinearly.

A tabulated coefficient term is value x T(v1, v2, v3) x powers of model variables: the table's
value enters the term product as one more factor (aerodynamics.py), held in a slot of the
variables vector after the constant 1.0. Outside its grid a table either holds the value at
the grid's edge (`clamp`) or extends the end cell's linear function (`extrapolate`, as the
F-16 model of Stevens & Lewis does). An axis may be declared even or odd in its variable: the
table is then given on |v| and T(v) = T(|v|), or sign(v) T(|v|).

An aircraft's tables are packed into one float vector (`pack_tables`), appended to its
parameter vector after the term values: [n_tables, an index row of N_INDEX numbers per table
(INDEX_COLUMNS), then each table's axis points and values, the last axis fastest]; offsets
count from the start of the packed vector. An aircraft without tables appends nothing: its
kernels take exactly the arrays they took before (numba counts references to every array
argument, so two more arrays per call would cost the Beaver's derivative some 10 %).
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


def pack_tables(tables: list[Table]) -> np.ndarray:
    """The packed float vector of some tables (module docstring); empty for none."""
    if not tables:
        return np.zeros(0)
    index = np.zeros((len(tables), N_INDEX))
    data: list[float] = []
    start = 1 + len(tables) * N_INDEX  # where the points and values begin
    for row, table in enumerate(tables):
        index[row, T_NDIM] = len(table.axes)
        index[row, T_OUTSIDE] = OUTSIDE.index(table.outside)
        for k, (variable, points) in enumerate(table.axes):
            column = T_AXIS + 4 * k
            sym = table.symmetry[k] if k < len(table.symmetry) else "none"
            code = SYMMETRY.index(sym)
            index[row, column : column + 4] = (variable, start + len(data), len(points), code)
            data.extend(float(p) for p in points)
        index[row, T_VALUES] = start + len(data)
        data.extend(np.asarray(table.values, dtype=float).ravel().tolist())
    return np.concatenate([[len(tables)], index.ravel(), data])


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
def _axis(p, base, row, k, x, extrapolate):
    """Axis k of the table whose index row is p[row:]: its cell at x, the fraction through
    it and the symmetry's sign; base: where the packed tables start in p."""
    column = row + T_AXIS + 4 * k
    sign = 1.0
    sym = p[column + 3]
    if sym != 0.0:
        if sym == ODD and x < 0.0:
            sign = -1.0
        x = abs(x)
    cell, t = _cell(x, p, base + int(p[column + 1]), int(p[column + 2]), extrapolate)
    return cell, t, sign


@inline_kernel
def interpolate(p, base, k, a0, a1, a2):
    """The value of table k of the tables packed at p[base:] at the axis values (a0, a1, a2)
    (those beyond its axes are ignored): multilinear inside the grid, clamped or extrapolated
    from the end cells outside, with the axes' symmetry. Each axis is interpolated as
    v0 + t (v1 - v0), the last first."""
    row = base + 1 + k * N_INDEX
    ndim = int(p[row + T_NDIM])
    extrapolate = p[row + T_OUTSIDE] == EXTRAPOLATE
    c0, t0, s0 = _axis(p, base, row, 0, a0, extrapolate)
    v = base + int(p[row + T_VALUES])
    if ndim == 1:
        v += c0
        return s0 * (p[v] + t0 * (p[v + 1] - p[v]))
    c1, t1, s1 = _axis(p, base, row, 1, a1, extrapolate)
    n1 = int(p[row + T_AXIS + 6])
    if ndim == 2:
        return s0 * s1 * _bilinear(p, v + c0 * n1 + c1, n1, t0, t1)
    c2, t2, s2 = _axis(p, base, row, 2, a2, extrapolate)
    n2 = int(p[row + T_AXIS + 10])
    v += (c0 * n1 + c1) * n2 + c2
    near = _bilinear(p, v, n2, t1, t2)
    far = _bilinear(p, v + n1 * n2, n2, t1, t2)  # the next point of axis 0
    return s0 * s1 * s2 * (near + t0 * (far - near))


@inline_kernel
def _bilinear(data, v, n, ta, tb):
    """The bilinear value in the cell whose first value is data[v], in rows of n values: ta
    the fraction across the rows, tb along them."""
    lo = data[v] + tb * (data[v + 1] - data[v])
    hi = data[v + n] + tb * (data[v + n + 1] - data[v + n])
    return lo + ta * (hi - lo)


@inline_kernel
def table_count(p, base):
    """How many tables are packed at p[base:] (0 when p ends there: no tables)."""
    return int(p[base]) if base < p.shape[0] else 0


@inline_kernel
def table_values(variables, first, p, base, count):
    """Fill variables[first + k] with the value of table k < count (packed at p[base:]) at the
    variables it reads."""
    for k in range(count):
        row = base + 1 + k * N_INDEX + T_AXIS
        ndim = int(p[row - T_AXIS + T_NDIM])
        a0 = variables[int(p[row])]
        a1 = variables[int(p[row + 4])] if ndim > 1 else 0.0
        a2 = variables[int(p[row + 8])] if ndim > 2 else 0.0
        variables[first + k] = interpolate(p, base, k, a0, a1, a2)
