"""Scenario sections `wind:` and `turbulence:`, and their encoding for the kernel.

Wind is given in Earth axes as meteorologists do (the direction it blows FROM, speeds in m/s,
heights above the ground = H); turbulence by model, intensity and scale (spec 04).
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from ..fields import NonNegative, Number, Positive, Strict
from ..units import FT, KT
from . import turbulence as turb
from . import wind as w


class _Scheduled(Strict):
    switch_on: NonNegative = Field(0.0, description="time the component is switched on [s]")
    ramp: NonNegative = Field(0.0, description="time to ramp it in linearly after switch_on [s]")


class ConstantWind(_Scheduled):
    """A constant, uniform wind."""

    type: Literal["constant"] = Field("constant", description="component type")
    speed: NonNegative = Field(description="horizontal wind speed [m/s]")
    from_deg: Number = Field(
        description="direction the wind blows FROM [deg], clockwise from north (270 = westerly)"
    )
    vertical: Number | None = Field(None, description="vertical wind [m/s], positive UP")
    vertical_angle_deg: Number | None = Field(
        None, description="or: angle of the wind above the horizontal [deg], positive UP"
    )

    @model_validator(mode="after")
    def _check(self):
        if self.vertical is not None and self.vertical_angle_deg is not None:
            raise ValueError("give vertical or vertical_angle_deg, not both")
        if self.vertical_angle_deg is not None and abs(self.vertical_angle_deg) >= 90.0:
            raise ValueError("vertical_angle_deg must lie within ±90°")
        return self

    @property
    def vertical_speed(self) -> float:
        if self.vertical_angle_deg is not None:
            return self.speed * math.tan(math.radians(self.vertical_angle_deg))
        return self.vertical or 0.0


class BoundaryLayerWind(_Scheduled):
    """FDC's boundary-layer profile: (H^0.2545 - 0.4097)/1.3470 m/s up to 300 m, then 2.87 m/s."""

    type: Literal["boundary_layer"] = Field(description="component type")
    from_deg: Number = Field(description="direction the wind blows FROM [deg]")
    scale: Positive = Field(1.0, description="factor on FDC's profile")


class LogarithmicWind(_Scheduled):
    """MIL-F-8785C logarithmic shear W(H) = W20 ln(H/z0)/ln(20 ft/z0), zero below z0."""

    type: Literal["logarithmic"] = Field(description="component type")
    speed_20ft: NonNegative = Field(description="wind speed W20 at 20 ft (6.096 m) [m/s]")
    from_deg: Number = Field(description="direction the wind blows FROM [deg]")
    roughness: Positive = Field(0.15, description="roughness length z0 [m] (0.15: open field)")

    @model_validator(mode="after")
    def _check(self):
        if self.roughness >= 20 * FT:
            raise ValueError("roughness must be below 20 ft (6.096 m)")
        return self


class PowerLawWind(_Scheduled):
    """Power-law shear W(H) = speed_ref (H/height_ref)^exponent."""

    type: Literal["power_law"] = Field(description="component type")
    speed_ref: NonNegative = Field(description="wind speed at height_ref [m/s]")
    height_ref: Positive = Field(10.0, description="reference height [m]")
    exponent: Positive = Field(1.0 / 7.0, description="shear exponent (1/7 over open ground)")
    from_deg: Number = Field(description="direction the wind blows FROM [deg]")


GUST_AXES = {
    "north": (1.0, 0.0, 0.0, False), "east": (0.0, 1.0, 0.0, False),
    "down": (0.0, 0.0, 1.0, False), "up": (0.0, 0.0, -1.0, False),
    "u": (1.0, 0.0, 0.0, True), "v": (0.0, 1.0, 0.0, True), "w": (0.0, 0.0, 1.0, True),
}  # fmt: skip


class Gust(_Scheduled):
    """A discrete 1-cosine gust (MIL-F-8785C), frozen in the air mass."""

    type: Literal["gust"] = Field(description="component type")
    shape: Literal["ramp_hold", "pulse"] = Field(
        "ramp_hold",
        description="ramp_hold: (1 - cos) rise over `length`, then held; "
        "pulse: the full 1 - cos over 2 length, back to zero",
    )
    amplitude: Number = Field(description="gust velocity Vm [m/s] (the air's velocity)")
    length: Positive = Field(description="gust length dm [m], distance flown to the peak")
    axis: Literal["north", "east", "down", "up", "u", "v", "w"] = Field(
        description="direction: Earth axes (north, east, down, up) or body axes (u, v, w; "
        "w positive down through the aircraft, so an up-gust on the wings is negative w)"
    )
    start_time: NonNegative = Field(0.0, description="the gust starts at this time [s] ...")
    start_distance: NonNegative = Field(
        0.0, description="... and once the aircraft has flown this ground distance [m]"
    )


WindComponent = Annotated[
    ConstantWind | BoundaryLayerWind | LogarithmicWind | PowerLawWind | Gust,
    Field(discriminator="type"),
]
COMPONENT_TYPES = ("constant", "boundary_layer", "logarithmic", "power_law", "gust")


class WindSection(Strict):
    """Deterministic wind, in Earth axes; the components are summed."""

    constant: ConstantWind | None = Field(None, description="a constant, uniform wind")
    components: list[WindComponent] = Field(
        default_factory=list, description="further wind components, summed"
    )

    def all_components(self) -> list:
        return ([self.constant] if self.constant else []) + list(self.components)


def encode_wind(section: WindSection) -> tuple[np.ndarray, int]:
    """Kernel table (n, COMPONENT_WIDTH) of the wind components and the number of gusts."""
    rows, gusts = [], 0
    for c in section.all_components():
        row = np.zeros(w.COMPONENT_WIDTH)
        row[w.COL_ON], row[w.COL_RAMP] = c.switch_on, c.ramp
        if isinstance(c, ConstantWind):
            row[w.COL_TYPE] = w.CONSTANT
            row[w.CONSTANT_ROW.slice("vector")] = w.constant_wind_vector(
                c.speed, c.from_deg, c.vertical_speed
            )
        elif isinstance(c, Gust):
            _encode_gust(c, gusts, row)
            gusts += 1
        else:
            row[w.P_NORTH], row[w.P_EAST] = w.from_direction(c.from_deg)
            if isinstance(c, BoundaryLayerWind):
                row[w.COL_TYPE], row[w.BL_SCALE] = w.BOUNDARY_LAYER, c.scale
            elif isinstance(c, LogarithmicWind):
                row[w.COL_TYPE] = w.LOGARITHMIC
                row[w.LOG_W20], row[w.LOG_Z0] = c.speed_20ft, c.roughness
            else:
                row[w.COL_TYPE] = w.POWER_LAW
                row[w.PL_WREF], row[w.PL_HREF] = c.speed_ref, c.height_ref
                row[w.PL_EXPONENT] = c.exponent
        rows.append(row)
    return np.array(rows).reshape(-1, w.COMPONENT_WIDTH), gusts


def _encode_gust(gust: Gust, index: int, row: np.ndarray) -> None:
    """The parameters of gust number `index` into its component row (wind.GUST_ROW)."""
    axis = GUST_AXES[gust.axis]
    row[w.COL_TYPE] = w.GUST
    row[w.GUST_ROW.slice("axis")] = axis[:3]
    row[w.G_BODY] = float(axis[3])
    row[w.G_AMPLITUDE], row[w.G_LENGTH] = gust.amplitude, gust.length
    row[w.G_INDEX] = index
    row[w.G_PULSE] = 1.0 if gust.shape == "pulse" else 0.0
    row[w.G_START_TIME], row[w.G_START_DISTANCE] = gust.start_time, gust.start_distance


Triple = Positive | tuple[Positive, Positive, Positive]


class TurbulenceSection(Strict):
    """Dryden or von Kármán turbulence on the linear velocities (spec 04 §4.2-4.3)."""

    model: Literal["dryden", "von_karman"] = Field("dryden", description="spectrum")
    sigma: Triple | None = Field(
        None,
        description="intensity [m/s], one value or [u, v, w] (default 1, FDC's; or from "
        "`intensity`)",
    )
    scale_length: Triple | None = Field(
        None,
        description="scale length L [m], one value or [u, v, w] (default 150 m, FDC's; "
        "or from `intensity`)",
    )
    convention: Literal["mil-f-8785c", "mil-hdbk-1797"] = Field(
        "mil-f-8785c",
        description="scale-length convention of scale_length: MIL-F-8785C and "
        "FDC use L in the lateral and vertical forms, MIL-HDBK-1797 writes 2L (half the length)",
    )
    intensity: Literal["light", "moderate", "severe"] | None = Field(
        None,
        description="MIL-F-8785C low-altitude schedule with W20 = 15, 30 or 45 kt, at "
        "the initial altitude",
    )
    speed_20ft: Positive | None = Field(
        None, description="or: the wind speed W20 at 20 ft [m/s] for that schedule"
    )
    fixed_airspeed: Positive | None = Field(
        None,
        description="constant-coefficient filters at this airspeed [m/s] (default: the "
        "filters follow the airspeed, FDC's UDRYD2/VDRYD2/WDRYD2)",
    )
    noise_sample_time: Positive | None = Field(
        None,
        description="white-noise sample time [s], a whole multiple of the step (default: the step)",
    )
    fdc_noise: bool = Field(
        False,
        strict=True,
        description="FDC-compatible noise: variance 1 per sample (the "
        "turbulence then depends on the sample time); default variance 1/dt",
    )
    stationary_start: bool = Field(
        True,
        strict=True,
        description="start the filters in their stationary distribution "
        "(else from zero, with a transient of a few L/V)",
    )

    @model_validator(mode="after")
    def _check(self):
        if self.intensity is not None and self.speed_20ft is not None:
            raise ValueError("give intensity or speed_20ft, not both")
        if (self.intensity or self.speed_20ft) and self.scale_length is not None:
            raise ValueError("the MIL-F-8785C schedule sets the scale lengths; drop scale_length")
        return self

    def intensities_and_lengths(self, altitude: float) -> tuple[np.ndarray, np.ndarray]:
        """σ [m/s] and L [m] per axis (u, v, w), MIL-F-8785C convention."""
        W20 = self.speed_20ft
        if self.intensity is not None:
            W20 = {"light": 15.0, "moderate": 30.0, "severe": 45.0}[self.intensity] * KT
        if W20 is not None:
            return mil_schedule(W20, altitude, self.sigma)
        sigma = np.broadcast_to(np.asarray(self.sigma or 1.0, dtype=float), (3,)).copy()
        length = np.broadcast_to(np.asarray(self.scale_length or 150.0, dtype=float), (3,)).copy()
        if self.convention == "mil-hdbk-1797":
            length[1:] *= 2.0  # 2L of the handbook is L of MIL-F-8785C
        return sigma, length


def mil_schedule(W20: float, altitude: float, sigma_high=None) -> tuple[np.ndarray, np.ndarray]:
    """MIL-F-8785C / MIL-HDBK-1797 intensity and scale lengths at `altitude` [m] (04 §4.3).

    Below 1000 ft the low-altitude model; above 2000 ft L = 1750 ft and the isotropic sigma
    given (default: the low-altitude sigma_w at 1000 ft); linear in between.
    """

    def low(h_ft):
        h = max(h_ft, 10.0)  # the formulas hold from 10 ft up
        factor = 0.177 + 0.000823 * h
        sw = 0.1 * W20
        su = sw / factor**0.4
        Lu = h / factor**1.2 * FT
        return np.array([su, su, sw]), np.array([Lu, Lu, h * FT])

    h_ft = altitude / FT
    if h_ft <= 1000.0:
        return low(h_ft)
    s1000, L1000 = low(1000.0)
    high_sigma = np.broadcast_to(
        np.asarray(sigma_high if sigma_high is not None else s1000[2], dtype=float), (3,)
    )
    high_length = np.full(3, 1750.0 * FT)
    if h_ft >= 2000.0:
        return high_sigma.copy(), high_length
    f = (h_ft - 1000.0) / 1000.0
    return s1000 + f * (high_sigma - s1000), L1000 + f * (high_length - L1000)


def encode_turbulence(section: TurbulenceSection | None, altitude: float) -> np.ndarray:
    """Kernel rows (3, AXIS_WIDTH) of the u, v, w filters (zero rows: no turbulence)."""
    rows = np.zeros((3, turb.AXIS_WIDTH))
    if section is None:
        return rows
    sigma, length = section.intensities_and_lengths(altitude)
    for k, axis in enumerate("uvw"):
        rows[k] = turb.encode_axis(
            section.model, axis, sigma[k], length[k], section.fixed_airspeed or 0.0
        )
    return rows
