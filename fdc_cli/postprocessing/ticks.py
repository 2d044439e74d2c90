"""Readable value axes: plain tick labels (no offset such as '+2.999999e2') and a sensible
minimum span, so that a flat signal is drawn as flat rather than as noise on 1e-4 ticks."""

from __future__ import annotations

import math

from matplotlib.ticker import MaxNLocator, ScalarFormatter

# the smallest span shown for a signal in these units (a flat signal is centred in it)
UNIT_SPAN = {
    "m": 1.0,
    "ft": 3.0,
    "m/s": 0.2,
    "deg": 0.2,
    "deg/s": 0.2,
    "deg/s^2": 0.2,
    "rad": 0.004,
    "rad/s": 0.004,
    "rad/s^2": 0.004,
    "rpm": 10.0,
    "inHg": 0.1,
    "s": 0.1,
    "N": 1.0,
    "Pa": 1.0,
    "kg/m^3": 0.001,
}
RELATIVE_SPAN = 0.01  # other units (coefficients, codes): 1 % of the signal's magnitude
ABSOLUTE_SPAN = 1e-6  # and at least this, about zero


def minimum_span(center: float, units: str) -> float:
    """The smallest span [units] a value axis around `center` shows: a fixed span for
    physical units (1 m of altitude, 0.2 m/s, 0.2 deg), else 1 % of the magnitude."""
    if units in UNIT_SPAN:
        return UNIT_SPAN[units]
    return max(RELATIVE_SPAN * abs(center), ABSOLUTE_SPAN)


def padded_limits(low: float, high: float, units: str) -> tuple[float, float] | None:
    """(low, high) widened about their middle to the minimum span, or None when the data
    span is already wide enough (or not finite)."""
    if not (math.isfinite(low) and math.isfinite(high)):
        return None
    center = 0.5 * (low + high)
    span = minimum_span(center, units)
    if high - low >= span:
        return None
    return center - 0.5 * span, center + 0.5 * span


def plain_formatter() -> ScalarFormatter:
    """Tick labels as plain numbers: no offset, scientific notation only beyond 1e-4…1e6."""
    formatter = ScalarFormatter(useOffset=False)
    formatter.set_powerlimits((-4, 6))
    return formatter


def format_value_axis(ax, units: str, data_range: tuple[float, float] | None = None) -> None:
    """Plain tick labels on the y axis, and the minimum span for the data (low, high) drawn."""
    ax.yaxis.set_major_formatter(plain_formatter())
    if data_range is not None:
        limits = padded_limits(*data_range, units)
        if limits is not None:
            ax.set_ylim(*limits)


def integer_ticks(axis) -> None:
    """Ticks at whole numbers only (counts of runs)."""
    axis.set_major_locator(MaxNLocator(integer=True))
    axis.set_major_formatter(plain_formatter())
