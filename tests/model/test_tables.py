"""Gridded tables (model/tables.py): multilinear interpolation, clamping, extrapolation from
the end cells and symmetry, against hand calculations and exactly multilinear functions."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdc_cli.model.tables import Table, interpolate, pack_tables


def value(table: Table, *at: float) -> float:
    """The table's value at `at`, packed behind some other numbers (as in a parameter vector)."""
    packed = np.concatenate([[7.0, 8.0], pack_tables([one_d("clamp"), table])])
    a = [*at, 0.0, 0.0, 0.0]
    return interpolate(packed, 2, 1, a[0], a[1], a[2])


def one_d(outside):
    # points 0, 1, 3 with values 1, 3, 2: slopes 2 and -0.5
    return Table(((0, (0.0, 1.0, 3.0)),), np.array([1.0, 3.0, 2.0]), outside)


@pytest.mark.parametrize(
    ("x", "clamped", "extrapolated"),
    [
        (0.5, 2.0, 2.0),  # inside: 1 + 2 * 0.5
        (2.0, 2.5, 2.5),  # 3 - 0.5 * 1
        (1.0, 3.0, 3.0),  # on a point
        (-1.0, 1.0, -1.0),  # below: the first cell's line 1 + 2 x
        (5.0, 2.0, 1.0),  # above: the last cell's line 3 - 0.5 (x - 1)
    ],
)
def test_one_axis_by_hand(x, clamped, extrapolated):
    assert value(one_d("clamp"), x) == pytest.approx(clamped, abs=1e-15)
    assert value(one_d("extrapolate"), x) == pytest.approx(extrapolated, abs=1e-15)


def test_two_axes_by_hand():
    # T(x, y) on x in {0, 2}, y in {0, 1, 2}: values[i][j] at (x_i, y_j)
    values = np.array([[0.0, 1.0, 4.0], [2.0, 5.0, 6.0]])
    table = Table(((0, (0.0, 2.0)), (1, (0.0, 1.0, 2.0))), values, "extrapolate")
    # the centre of the cell [0, 2] x [1, 2]: the mean of its corners
    assert value(table, 1.0, 1.5) == pytest.approx((1.0 + 4.0 + 5.0 + 6.0) / 4)
    # x = 3 (half a cell beyond), y = 0.5: along x the line through the x = 0 and 2 values
    # at y = 0.5 (0.5 and 3.5) gives 0.5 + 1.5 * 3 = 5.0
    assert value(table, 3.0, 0.5) == pytest.approx(5.0)
    clamped = Table(table.axes, values, "clamp")
    assert value(clamped, 3.0, 0.5) == pytest.approx(3.5)  # held at x = 2
    assert value(clamped, -1.0, 9.0) == pytest.approx(4.0)  # the corner (0, 2)


def test_three_axes_by_hand():
    values = np.arange(8.0).reshape(2, 2, 2)  # T = 4 i + 2 j + k on the unit cube
    table = Table(((0, (0.0, 1.0)), (1, (0.0, 1.0)), (2, (0.0, 1.0))), values, "extrapolate")
    assert value(table, 0.25, 0.5, 0.75) == pytest.approx(4 * 0.25 + 2 * 0.5 + 0.75)
    assert value(table, 2.0, -1.0, 0.5) == pytest.approx(8.0 - 2.0 + 0.5)


@pytest.mark.parametrize(("symmetry", "sign"), [("odd", -1.0), ("even", 1.0)])
def test_symmetry_on_the_absolute_value(symmetry, sign):
    table = Table(((1, (0.0, 0.5)),), np.array([0.0, 2.0]), "extrapolate", (symmetry,))
    assert value(table, 0.25) == pytest.approx(1.0)
    assert value(table, -0.25) == pytest.approx(sign * 1.0)
    assert value(table, -1.0) == pytest.approx(sign * 4.0)  # extrapolated on |v|


@st.composite
def grids(draw):
    ndim = draw(st.integers(1, 3))
    axes = []
    for _ in range(ndim):
        n = draw(st.integers(2, 5))
        steps = draw(st.lists(st.floats(0.1, 3.0), min_size=n - 1, max_size=n - 1))
        start = draw(st.floats(-5.0, 5.0))
        axes.append(tuple(np.concatenate([[start], start + np.cumsum(steps)])))
    coefficients = draw(st.lists(st.floats(-3.0, 3.0), min_size=2**ndim, max_size=2**ndim))
    points = draw(st.lists(st.floats(-10.0, 10.0), min_size=ndim, max_size=ndim))
    return axes, coefficients, points


def multilinear(coefficients, x):
    """sum over subsets S of the axes of c_S prod_{i in S} x_i: linear in each x_i."""
    total = 0.0
    for k, subset in enumerate(itertools.product((0, 1), repeat=len(x))):
        total += coefficients[k] * np.prod([x[i] for i in range(len(x)) if subset[i]])
    return total


@settings(max_examples=200, deadline=None)
@given(grids())
def test_multilinear_functions_are_reproduced_inside_and_outside(case):
    """A multilinear function is its own multilinear interpolant in every cell, and its end
    cells' functions are it too: interpolation and extrapolation are exact."""
    axes, coefficients, point = case
    grid = np.meshgrid(*axes, indexing="ij")
    values = np.vectorize(lambda *x: multilinear(coefficients, x))(*grid)
    table = Table(tuple((k, a) for k, a in enumerate(axes)), values, "extrapolate")
    expected = multilinear(coefficients, point)
    assert value(table, *point) == pytest.approx(expected, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize(
    ("axes", "values", "outside", "message"),
    [
        (((0, (0.0, 0.0, 1.0)),), [1.0, 2.0, 3.0], "clamp", "strictly increasing"),
        (((0, (0.0, 1.0)),), [1.0, 2.0, 3.0], "clamp", "do not match the axes"),
        (((0, (0.0, 1.0)),), [1.0, float("nan")], "clamp", "finite"),
        (((0, (0.0,)),), [1.0], "clamp", "at least two points"),
        (((0, (0.0, 1.0)),), [1.0, 2.0], "hold", "outside must be one of"),
    ],
)
def test_bad_tables_are_refused(axes, values, outside, message):
    with pytest.raises(ValueError, match=message):
        Table(axes, np.array(values), outside)


def test_a_symmetric_axis_starts_at_zero_or_above():
    with pytest.raises(ValueError, match=r"\|v\|"):
        Table(((1, (-1.0, 1.0)),), np.array([0.0, 1.0]), "clamp", ("odd",))
