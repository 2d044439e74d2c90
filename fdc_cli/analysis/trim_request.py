"""A trim request as users write it: `initial.trim` of a scenario, `condition` of a trim file,
the options of `fdc trim` and `fdc linearize`.

Angles and rates in degrees (`_deg`, `_deg_s` names), speeds in m/s, pz in inch Hg, rpm in rpm.
`condition_from_user` is the one conversion to the library's SI TrimCondition and
`user_from_condition` the way back; `TrimRequest` is the validated schema of the same fields.
A speed or rpm left out (None) is the aircraft's nominal value (`Aircraft.nominal`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Literal

from pydantic import AliasChoices, Field, model_validator

from ..fields import Number, Positive, Strict, one_of
from ..units import DEG
from .trim_condition import TrimCondition

#: user-facing field -> (TrimCondition field, True when the user's value is in degrees)
FIELDS = {
    "speed": ("speed", False),
    "speed_type": ("speed_type", False),
    "altitude": ("altitude", False),
    "heading_deg": ("heading", True),
    "flaps_deg": ("flaps", True),
    "rpm": ("rpm", False),
    "gamma_deg": ("gamma", True),
    "climb_rate": ("climb_rate", False),
    "pz": ("pz", False),
    "turn_rate_deg_s": ("turn_rate", True),
    "radius": ("radius", False),
    "bank_deg": ("bank", True),
    "pitch_rate_deg_s": ("pitch_rate", True),
    "roll_rate_deg_s": ("roll_rate", True),
    "roll_axis": ("roll_axis", False),
}
#: other spellings still read: alias -> user-facing field
ALIASES = {"pull_up_deg_s": "pitch_rate_deg_s"}


def condition_from_user(values: Mapping[str, object]) -> TrimCondition:
    """The TrimCondition (SI, rad) of user-facing values; None or missing: the default.

    Raises UsageError (fdc_cli.errors) for a condition that is not one.
    """
    kwargs = {}
    for name, value in values.items():
        if value is None:
            continue
        user = ALIASES.get(name, name)
        kwargs[FIELDS[user][0]] = to_si(user, value)
    return TrimCondition(**kwargs)


def user_from_condition(condition: TrimCondition) -> dict[str, object]:
    """The user-facing values of a TrimCondition (degrees), unset (None) fields left out."""
    values = {}
    for name, (field, _) in FIELDS.items():
        value = getattr(condition, field)
        if value is not None:
            values[name] = to_user_unit(name, value) if isinstance(value, (int, float)) else value
    return values


def to_user_unit(name: str, value: float) -> float:
    """A TrimCondition value in the unit of the user-facing field `name`.

    Degrees as value / DEG, so that a condition written to a file and read back through
    `to_si` is the one written (value * RAD_TO_DEG * DEG is off by one bit for some values).
    """
    return value / DEG if FIELDS[name][1] else float(value)


def to_si(name: str, value: float) -> float:
    """A value of the user-facing field `name` in the TrimCondition's unit (SI, rad)."""
    return value * DEG if FIELDS[name][1] else value


class TrimRequest(Strict):
    """A steady flight condition to trim for: a scenario's `initial.trim`, a trim file's
    `condition`, the options of `fdc trim`. Unset speed and rpm: the aircraft's nominal values."""

    speed: Positive | None = Field(
        None,
        description="airspeed [m/s] of type speed_type (default: the aircraft's nominal "
        "airspeed, a true airspeed)",
    )
    speed_type: Literal["true", "indicated", "calibrated", "equivalent"] = Field(
        "true", description="which airspeed `speed` is"
    )
    altitude: Number = Field(0.0, description="altitude H [m]")
    heading_deg: Number = Field(0.0, description="heading psi [deg]")
    flaps_deg: Number = Field(0.0, description="flap deflection [deg]")
    rpm: Positive | None = Field(
        None, description="engine speed n [rpm] (default: the aircraft's nominal n)"
    )
    gamma_deg: Number | None = Field(None, description="flight-path angle [deg] (pz solved)")
    climb_rate: Number | None = Field(None, description="rate of climb [m/s] (pz solved)")
    pz: Positive | None = Field(None, description="manifold pressure [inHg] (gamma solved)")
    turn_rate_deg_s: Number | None = Field(None, description="coordinated turn rate [deg/s]")
    radius: Number | None = Field(None, description="coordinated turn radius [m]")
    bank_deg: Number | None = Field(None, description="bank angle [deg]")
    pitch_rate_deg_s: Number = Field(
        0.0,
        validation_alias=AliasChoices("pitch_rate_deg_s", "pull_up_deg_s"),
        description="pull-up pitch rate [deg/s] (also read as pull_up_deg_s)",
    )
    roll_rate_deg_s: Number = Field(0.0, description="steady roll rate [deg/s]")
    roll_axis: Literal["stability", "body"] = Field("stability", description="roll axis")

    @model_validator(mode="after")
    def _check(self):
        one_of(self, ("gamma_deg", "climb_rate", "pz"), "the vertical condition")
        one_of(self, ("turn_rate_deg_s", "radius"), "the turn")
        if self.speed is None and self.speed_type != "true":
            raise ValueError(
                f"speed_type {self.speed_type!r} needs a speed (the aircraft's nominal "
                "airspeed is a true airspeed)"
            )
        return self

    def condition(self) -> TrimCondition:
        """The trim library's TrimCondition (SI, rad)."""
        return condition_from_user({name: getattr(self, name) for name in FIELDS})


__all__ = [
    "ALIASES",
    "FIELDS",
    "TrimRequest",
    "condition_from_user",
    "to_si",
    "to_user_unit",
    "user_from_condition",
]
