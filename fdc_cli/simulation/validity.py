"""Warnings for a run that left the aircraft model's valid airspeed band or an input's limits.

The aircraft file's `envelope.airspeed_valid` band is where the aerodynamic model holds (the
guards, which stop a run, lie further out) and its `limits` are the control ranges; a run may
go past both, so it is warned about once per signal, with the time of the first exceedance.

    envelope_warnings(time, groups, units, aircraft.envelope)   # list of messages
"""

from __future__ import annotations

import math

import numpy as np


def _exceedance(time: np.ndarray, values: np.ndarray, low: float, high: float):
    """(time of the first sample outside [low, high], the farthest value) or None; for an
    ensemble ((N, n) values), the first sample of any member."""
    values = np.asarray(values, dtype=float)
    with np.errstate(invalid="ignore"):
        outside = (values < low) | (values > high)
    if not outside.any():
        return None
    first = int(np.argmax(outside.any(axis=0) if outside.ndim == 2 else outside))
    past = values[outside]
    farthest = past[np.argmax(np.maximum(low - past, past - high))]
    return float(time[first]), float(farthest)


def _in_units(value: float, units: str) -> str:
    return f"{math.degrees(value):.4g}°" if units == "rad" else f"{value:.4g} {units}".strip()


def envelope_warnings(time, groups: dict, units: dict, envelope) -> list[str]:
    """One message per signal that left its band: airspeed V (envelope.airspeed_valid) and
    each recorded input (envelope.input_limits)."""
    warnings = []
    airspeed = groups.get("states", {}).get("V")
    if airspeed is not None:
        low, high = envelope.airspeed_valid
        found = _exceedance(time, airspeed, low, high)
        if found:
            warnings.append(
                f"airspeed V left the model's valid band {low:g}–{high:g} m/s at "
                f"t = {found[0]:.6g} s (reached {found[1]:.4g} m/s)"
            )
    inputs = groups.get("inputs", {})
    for name, (low, high) in envelope.input_limits.items():
        if name not in inputs:
            continue
        found = _exceedance(time, inputs[name], low, high)
        if found:
            unit = units.get("inputs", {}).get(name, "")
            warnings.append(
                f"input {name} left its limits {_in_units(low, unit)} to {_in_units(high, unit)} "
                f"at t = {found[0]:.6g} s (reached {_in_units(found[1], unit)})"
            )
    return warnings
