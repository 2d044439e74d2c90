"""The flight condition a trim is asked for (SI, rad), and the airspeed conversion it needs.

`TrimCondition` is the library's form of a trim request; user-facing files and options (degrees,
`_deg` names) are converted to it once, in fdc_cli.analysis.trim_request.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from ..errors import UsageError
from ..model.atmosphere import atmosphere
from ..model.constants import AIRDATA_GAMMA_R, AIRDATA_SEVEN_P0_OVER_RHO0, AIRDATA_TWO_OVER_RHO0, P0

SPEED_TYPES = ("true", "indicated", "calibrated", "equivalent")
ROLL_AXES = ("stability", "body")

_RHO0 = 2.0 / AIRDATA_TWO_OVER_RHO0  # sea-level density implied by FDC's Ve formula [kg/m^3]


def true_airspeed(speed: float, speed_type: str, altitude: float) -> float:
    """True airspeed [m/s] from an indicated, calibrated, equivalent or true airspeed [m/s].

    Inverts the air-data model of 03 §3.2 exactly: equivalent Ve = V·√(ρ/ρ0); calibrated Vc
    from the impact pressure qc (compressible, subsonic). Indicated is taken as calibrated
    (the model has no position or instrument error).
    """
    if speed_type not in SPEED_TYPES:
        raise UsageError(f"airspeed type {speed_type!r}: expected one of {', '.join(SPEED_TYPES)}")
    if speed_type == "true":
        return float(speed)
    _, T, ps, rho, _ = atmosphere(float(altitude))
    if speed_type == "equivalent":
        return float(speed) * math.sqrt(_RHO0 / rho)
    qc = P0 * ((1.0 + speed * speed / AIRDATA_SEVEN_P0_OVER_RHO0) ** 3.5 - 1.0)
    mach = math.sqrt(5.0 * ((qc / ps + 1.0) ** (1.0 / 3.5) - 1.0))
    return mach * math.sqrt(AIRDATA_GAMMA_R * T)


@dataclass(frozen=True)
class TrimCondition:
    """A steady flight condition to trim for (SI, rad, rad/s; pz in inch Hg, rpm in rpm).

    speed: airspeed of type `speed_type` (true, indicated, calibrated or equivalent) [m/s];
    altitude H [m]; heading ψ [rad]; flaps δf [rad]; rpm engine speed n.
    speed None: the aircraft's nominal (true) airspeed; rpm None: its nominal engine speed
    (`resolved` fills both in; `trim` does so itself).
    Vertical: at most one of gamma (flight-path angle [rad]), climb_rate (Ḣ [m/s]) or pz
    (manifold pressure, then γ is solved). None of them: level flight, γ = 0, pz solved.
    Turn: turn_rate ψ̇ [rad/s] or radius [m] (positive = right turn) for a coordinated turn;
    bank alone [rad] for a coordinated turn at that bank (ψ̇ solved); bank together with
    turn_rate or radius for an uncoordinated turn. Pull-up: pitch_rate θ̇ [rad/s].
    Roll: roll_rate φ̇ [rad/s] about the `roll_axis` ("stability" or "body").
    """

    speed: float | None = None
    altitude: float = 0.0
    speed_type: str = "true"
    heading: float = 0.0
    flaps: float = 0.0
    rpm: float | None = None
    gamma: float | None = None
    climb_rate: float | None = None
    pz: float | None = None
    turn_rate: float | None = None
    radius: float | None = None
    bank: float | None = None
    pitch_rate: float = 0.0
    roll_rate: float = 0.0
    roll_axis: str = "stability"

    def __post_init__(self):
        problems = []
        given = [n for n in ("gamma", "climb_rate", "pz") if getattr(self, n) is not None]
        if len(given) > 1:
            problems.append(f"give at most one of gamma, climb rate and pz (got {given})")
        if self.turn_rate is not None and self.radius is not None:
            problems.append("give either a turn rate or a turn radius, not both")
        if self.radius is not None and not self.radius:
            problems.append("the turn radius must not be zero")
        kinds = [self.turning, self.pitch_rate != 0.0, self.roll_rate != 0.0]
        if sum(kinds) > 1:
            problems.append("a trim is a turn, a pull-up or a roll; combine none of them")
        if self.speed_type not in SPEED_TYPES:
            problems.append(f"airspeed type must be one of {', '.join(SPEED_TYPES)}")
        elif self.speed is None and self.speed_type != "true":
            problems.append(
                f"a {self.speed_type} airspeed needs a speed (the aircraft's nominal airspeed "
                "is a true airspeed)"
            )
        if self.roll_axis not in ROLL_AXES:
            problems.append(f"roll axis must be one of {', '.join(ROLL_AXES)}")
        if self.speed is not None and not self.speed > 0.0:
            problems.append(f"the airspeed must be positive (got {self.speed})")
        if self.bank is not None and abs(self.bank) >= math.radians(85.0):
            problems.append("the bank angle must be within ±85°")
        if problems:
            raise UsageError("; ".join(problems))

    def resolved(self, nominal) -> TrimCondition:
        """This condition with an unset speed and rpm taken from `nominal`, the aircraft's
        nominal point (fdc_cli.model.aircraft.Nominal: true airspeed [m/s], input n [rpm];
        an aircraft without an engine-speed input keeps rpm unset)."""
        rpm = self.rpm
        if rpm is None and "n" in nominal.names:
            rpm = nominal.input("n")
        return replace(self, speed=nominal.airspeed if self.speed is None else self.speed, rpm=rpm)

    @property
    def turning(self) -> bool:
        return bool(self.turn_rate) or self.radius is not None or bool(self.bank)

    @property
    def kind(self) -> str:
        """'wings-level', 'coordinated turn', 'uncoordinated turn', 'pull-up' or 'roll'."""
        if self.pitch_rate:
            return "pull-up"
        if self.roll_rate:
            return "roll"
        if self.bank and (self.turn_rate or self.radius is not None):
            return "uncoordinated turn"
        if self.turning:
            return "coordinated turn"
        return "wings-level"

    def true_airspeed(self) -> float:
        """True airspeed [m/s] (of a resolved condition: speed not None)."""
        return true_airspeed(self.speed, self.speed_type, self.altitude)

    def describe(self) -> str:
        """Plain words, e.g. 'level flight at 60 m/s, 3000 m'."""
        if self.speed is None:
            speed = "the nominal airspeed"
        else:
            speed = f"{self.speed:g} m/s" + (
                "" if self.speed_type == "true" else f" {self.speed_type} airspeed"
            )
        where = f"at {speed}, {self.altitude:g} m"
        if self.pz is not None:
            vertical = f"flight with pz = {self.pz:g} inch Hg"
        elif self.climb_rate:
            way = "climbing" if self.climb_rate > 0 else "descending"
            vertical = f"flight {way} at {abs(self.climb_rate):g} m/s"
        elif self.gamma:
            way = "climbing" if self.gamma > 0 else "descending"
            vertical = f"{way} flight (γ = {math.degrees(self.gamma):.3g}°)"
        else:
            vertical = "level flight"
        extra = {
            "wings-level": "",
            "pull-up": f" in a {math.degrees(self.pitch_rate):.3g}°/s pull-up",
            "roll": f" rolling at {math.degrees(self.roll_rate):.3g}°/s",
        }.get(self.kind, f" in a {self.kind}")
        return f"{vertical}{extra} {where}"

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


__all__ = ["ROLL_AXES", "SPEED_TYPES", "TrimCondition", "true_airspeed"]
