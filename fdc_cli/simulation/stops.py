"""The stop table: the model-validity guards of the aircraft and a scenario's stop conditions.

Each row names the state it watches; the kernel's table (kernel.STOP_ROW columns) is derived
from these rows. A guard stop marks the run incomplete (exit 4); a scenario's own stop
condition ends it normally.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model.signals import STATE_NAMES
from ..units import DEG
from . import kernel
from .scenario import StopSection

THETA_GUARD = 85.0 * DEG  # Euler-angle singularity at 90°
BELOW, ABOVE, ABS_ABOVE = kernel.STOP_BELOW, kernel.STOP_ABOVE, kernel.STOP_ABS_ABOVE
FIRST_CODE = kernel.NOT_FINITE + 1  # the reason code of the table's first row


@dataclass(frozen=True)
class StopCondition:
    """One row of the stop table: a state leaving a bound."""

    state: str  # canonical state name
    kind: int  # BELOW, ABOVE or ABS_ABOVE
    limit: float  # SI, rad
    message: str  # e.g. "airspeed V below 15 m/s"
    guard: bool  # a model-validity guard (run incomplete) or a user's stop condition

    def value_past_limit(self, value: float) -> float:
        """How far `value` is inside the bound (negative once past it): solve_ivp's event."""
        if self.kind == ABS_ABOVE:
            return self.limit - abs(value)
        return value - self.limit if self.kind == BELOW else self.limit - value


def _bounds(state: str, bounds, what: str, guard: bool, fmt, note: str = "") -> list:
    """Two rows: `state` below bounds[0], above bounds[1] (`note` added to the upper one)."""
    low, high = bounds
    return [
        StopCondition(state, BELOW, low, f"{what} below {fmt(low)}", guard),
        StopCondition(state, ABOVE, high, f"{what} above {fmt(high)}{note}", guard),
    ]


def _metres_per_second(value: float) -> str:
    return f"{value:g} m/s"


def _degrees(value: float) -> str:
    return f"{math.degrees(value):.3g}°"


def guard_conditions(envelope) -> list[StopCondition]:
    """The model-validity guards of an aircraft envelope (fdc_cli.model.aircraft.Envelope)."""
    rows = _bounds("V", envelope.airspeed_guard, "airspeed V", True, _metres_per_second)
    rows += _bounds(
        "alpha", envelope.alpha_guard, "angle of attack", True, _degrees, " (no stall model)"
    )
    rows += _bounds("beta", envelope.beta_guard, "sideslip", True, _degrees)
    rows.append(
        StopCondition(
            "theta",
            ABS_ABOVE,
            THETA_GUARD,
            "|theta| above 85° (Euler-angle singularity at 90°)",
            True,
        )
    )
    altitude = envelope.altitude_max
    rows.append(
        StopCondition(
            "H", ABOVE, altitude, f"altitude above {altitude:g} m (troposphere model)", True
        )
    )
    return rows


def scenario_conditions(stop: StopSection) -> list[StopCondition]:
    """The stop conditions of a scenario's `stop:` section."""
    rows = []
    if stop.altitude_below is not None:
        limit = stop.altitude_below
        rows.append(StopCondition("H", BELOW, limit, f"altitude H below {limit:g} m", False))
    if stop.altitude_above is not None:
        limit = stop.altitude_above
        rows.append(StopCondition("H", ABOVE, limit, f"altitude H above {limit:g} m", False))
    if stop.airspeed_outside is not None:
        rows += _bounds("V", stop.airspeed_outside, "airspeed V", False, _metres_per_second)
    for state, limit_deg in (("theta", stop.theta_abs_above_deg), ("phi", stop.phi_abs_above_deg)):
        if limit_deg is not None:
            rows.append(
                StopCondition(
                    state, ABS_ABOVE, limit_deg * DEG, f"|{state}| above {limit_deg:g}°", False
                )
            )
    return rows


def ground_condition(stop: StopSection) -> list[StopCondition]:
    """The ground stop (a model-validity guard: there is no ground-contact model)."""
    if stop.ground is None:
        return []
    message = f"altitude H below the ground at {stop.ground:g} m (no ground-contact model)"
    return [StopCondition("H", BELOW, stop.ground, message, True)]


def stop_conditions(stop: StopSection, envelope) -> list[StopCondition]:
    """Model-validity guards of the aircraft and the ground, then the scenario's own stop
    conditions."""
    return guard_conditions(envelope) + ground_condition(stop) + scenario_conditions(stop)


def stop_table(conditions: list[StopCondition]) -> np.ndarray:
    """The kernel's table (n, kernel.STOP_ROW.size); row j has reason code j + FIRST_CODE."""
    table = np.zeros((len(conditions), kernel.STOP_ROW.size))
    for j, c in enumerate(conditions):
        table[j, kernel.STOP_STATE] = STATE_NAMES.index(c.state)
        table[j, kernel.STOP_KIND] = c.kind
        table[j, kernel.STOP_LIMIT] = c.limit
        table[j, kernel.STOP_CODE] = j + FIRST_CODE
    return table
