"""The aircraft file's envelope and control-limit sections (schema; docs/aircraft-file.md)."""

from __future__ import annotations

from pydantic import ConfigDict, Field, model_validator

from ..fields import Number, Positive, Strict
from ..model.constants import TROPOPAUSE
from ..units import DEG

Range = tuple[Number, Number]


class _Strict(Strict):
    model_config = ConfigDict(frozen=True)


def _ordered(limits: tuple[float, float], what: str) -> tuple[float, float]:
    if limits[0] >= limits[1]:
        raise ValueError(f"{what}: the lower limit must be below the upper limit")
    return limits


class EnvelopeSpec(_Strict):
    airspeed_valid: Range = Field(
        (35.0, 55.0), description="airspeed band of the aerodynamic model [m/s]; warn outside"
    )
    airspeed_guard: Range = Field(
        (15.0, 90.0), description="a simulation stops outside this airspeed band [m/s]"
    )
    alpha_guard_deg: Range = Field(
        (-15.0, 30.0), description="a simulation stops outside this angle-of-attack band [deg]"
    )
    beta_guard_deg: Range = Field(
        (-30.0, 30.0), description="a simulation stops outside this sideslip band [deg]"
    )
    altitude_max: Positive = Field(
        TROPOPAUSE,
        description="upper altitude [m]; at most 11 000 m in the fdc-troposphere atmosphere, "
        "15 240 m (50 000 ft) in the stevens-lewis one",
    )

    @model_validator(mode="after")
    def _check(self):
        _ordered(self.airspeed_valid, "airspeed_valid")
        _ordered(self.airspeed_guard, "airspeed_guard")
        for name in ("alpha_guard_deg", "beta_guard_deg"):
            low, high = _ordered(getattr(self, name), name)
            if low < -90.0 or high > 90.0:
                raise ValueError(f"{name}: the band must lie within ±90°")
        if self.airspeed_guard[0] <= 0:
            raise ValueError("airspeed_guard: the lower limit must be positive")
        valid, guard = self.airspeed_valid, self.airspeed_guard
        if not (guard[0] <= valid[0] and valid[1] <= guard[1]):
            raise ValueError(
                "airspeed_valid must lie inside airspeed_guard (simulations would stop inside "
                "the valid band)"
            )
        return self


class Limits(_Strict):
    """Control limits [low, high]: trims that need more fail. Every aircraft states its own."""

    deltae_deg: Range = Field(description="elevator [deg]")
    deltaa_deg: Range = Field(description="ailerons [deg]")
    deltar_deg: Range = Field(description="rudder [deg]")
    deltaf_deg: Range | None = Field(None, description="flaps [deg] (none: no flaps, held at 0)")
    n_rpm: Range | None = Field(None, description="engine speed [rpm] (piston-dpt)")
    pz_inHg: Range | None = Field(None, description="manifold pressure [inch Hg] (piston-dpt)")
    throttle: Range | None = Field(None, description="throttle setting, 0..1 (jet-power-lag)")

    @model_validator(mode="after")
    def _check(self):
        for name in type(self).model_fields:
            if getattr(self, name) is None:
                continue
            low, high = _ordered(getattr(self, name), name)
            if name.endswith("_deg") and (low < -90.0 or high > 90.0):
                raise ValueError(f"{name}: deflections must lie within ±90°")
            if name == "throttle" and (low < 0.0 or high > 1.0):
                raise ValueError("throttle: the limits must lie within 0 … 1")
            if name in ("n_rpm", "pz_inHg") and low <= 0:
                raise ValueError(f"{name}: the lower limit must be positive")
        return self

    def si(self) -> dict[str, tuple[float, float]]:
        """Limits by input name in the model's units (rad, rpm, inHg); no flaps: (0, 0)."""
        result = {"deltaf": (0.0, 0.0)}
        for name in type(self).model_fields:
            if getattr(self, name) is None:
                continue
            low, high = getattr(self, name)
            signal, _, unit = name.rpartition("_") if "_" in name else (name, "", "")
            scale = DEG if unit == "deg" else 1.0
            result[signal] = (low * scale, high * scale)
        return result
