"""The scenario section `navaids:`: named ILS, VOR, DME and VOR/DME stations.

A mapping of aid name -> definition, each with `type: ils | vor | dme | vordme`:

    navaids:
      RWY27:
        type: ils
        threshold: {on_glide_path: true}        # or {at: [xe, ye]}, {relative: [dn, de]},
        runway_heading_deg: 270                  #    {ahead: D}, {ahead_nm: D}
        errors: {category: II}                   # ICAO tolerances at 100 % (default: none)
        noise: {localizer: agard, glideslope: agard}
      SPY:
        type: vordme
        position: {ahead: 8000}
        course_deg: 90

Positions are in Earth axes [m] (X north, Y east), or relative to the aircraft's initial position,
or ahead of it; they are resolved from the initial state when the section is encoded
(fdc_cli.navigation.signals.encode_navaids). SI units and degrees only where a field name says
so (`_deg`, `_nm`, `_ft`, `_ua`). Reference: docs/navigation.md.
"""

from __future__ import annotations

import re
from typing import Annotated, Any, Literal

from pydantic import (
    BeforeValidator,
    Discriminator,
    Field,
    RootModel,
    Tag,
    model_validator,
)

from ..fields import NonNegative, Number, Positive, Strict
from ..units import FT

Percent = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=-100, le=100)]
Pair = tuple[Number, Number]

NAME_PATTERN = re.compile(r"^[A-Za-z0-9_-]+$")
NAVAID_TYPES = ("ils", "vor", "dme", "vordme")


def _given(model, names: tuple[str, ...]) -> list[str]:
    return [n for n in names if getattr(model, n) not in (None, False)]


def _exactly_one(model, names: tuple[str, ...], what: str) -> str:
    given = _given(model, names)
    if len(given) != 1:
        got = f" (got {', '.join(given)})" if given else ""
        raise ValueError(f"give exactly one of {', '.join(names)} for {what}{got}")
    return given[0]


class StationPlacement(Strict):
    """Where a VOR or DME station is."""

    at: Pair | None = Field(None, description="[xe, ye] in Earth axes [m] (north, east)")
    relative: Pair | None = Field(
        None, description="[north, east] offset [m] from the aircraft's initial position"
    )
    ahead: NonNegative | None = Field(
        None,
        description="distance [m] ahead of the aircraft's initial position along its initial "
        "ground track in still air (the heading when the state has no speed): the aircraft "
        "overflies the station",
    )
    ahead_nm: NonNegative | None = Field(None, description="as `ahead`, in nautical miles")
    right: Number = Field(
        0.0,
        description="with ahead/ahead_nm: the station's distance [m] right (+) or left (-) of "
        "the aircraft's initial track line",
    )

    @model_validator(mode="after")
    def _check(self):
        kind = _exactly_one(self, ("at", "relative", "ahead", "ahead_nm"), "the position")
        if self.right != 0.0 and kind not in ("ahead", "ahead_nm"):
            raise ValueError("`right` goes with ahead or ahead_nm")
        return self


class ThresholdPlacement(Strict):
    """Where the runway threshold is."""

    at: Pair | None = Field(None, description="[xe, ye] of the threshold in Earth axes [m]")
    relative: Pair | None = Field(
        None,
        description="[north, east] offset [m] of the threshold from the aircraft's initial "
        "position",
    )
    ahead: NonNegative | None = Field(
        None,
        description="the threshold this distance [m] ahead of the aircraft's initial position "
        "along the runway heading: the aircraft starts on the extended centreline (or "
        "aircraft_offset beside it)",
    )
    ahead_nm: NonNegative | None = Field(None, description="as `ahead`, in nautical miles")
    on_glide_path: bool | None = Field(
        None,
        strict=True,
        description="true: place the threshold ahead on the extended centreline at the distance "
        "that puts the aircraft's initial position on the glide path (eps_gs = 0)",
    )
    aircraft_offset: Number = Field(
        0.0,
        description="with ahead/ahead_nm/on_glide_path: the aircraft's initial distance [m] "
        "right (+) or left (-) of the extended centreline, looking in the landing direction",
    )

    @model_validator(mode="after")
    def _check(self):
        if self.on_glide_path is False:
            raise ValueError("on_glide_path: leave it out rather than setting it false")
        kind = _exactly_one(
            self, ("at", "relative", "ahead", "ahead_nm", "on_glide_path"), "the threshold"
        )
        if self.aircraft_offset != 0.0 and kind in ("at", "relative"):
            raise ValueError("`aircraft_offset` goes with ahead, ahead_nm or on_glide_path")
        return self


def _category(value: Any) -> Any:
    """Accept I/II/III, 1/2/3, 'CAT II' (any case)."""
    roman = {1: "I", 2: "II", 3: "III"}
    if isinstance(value, int) and not isinstance(value, bool) and value in roman:
        return roman[value]
    if isinstance(value, str):
        text = value.strip().upper().removeprefix("CAT").strip()
        if text in roman.values():
            return text
        if text.isdigit() and int(text) in roman:
            return roman[int(text)]
    raise ValueError(f"unknown ILS category {value!r} (allowed: I, II, III)")


Category = Annotated[Literal["I", "II", "III"], BeforeValidator(_category)]


class ILSErrors(Strict):
    """ICAO steady-state errors (spec 05 §5.2): i = K_S·(i + D)."""

    category: Category = Field(description="ICAO facility performance category: I, II or III")
    sensitivity_percent: Percent = Field(
        100.0,
        description="sensitivity error K_S as a percentage of the category's maximum allowed "
        "(-100…100; negative: less sensitive)",
    )
    misalignment_percent: Percent = Field(
        100.0,
        description="misalignment D as a percentage of the category's maximum allowed "
        "(-100…100; negative reverses FDC's signs: GS indicated low, LOC right)",
    )


class ILSNoise(Strict):
    """Receiver noise on the deviation currents (spec 05 §5.3)."""

    localizer: Literal["none", "agard", "nasa"] = Field(
        "none", description="localizer noise model: none, agard (AGARD R-632), nasa (NASA CR-2022)"
    )
    glideslope: Literal["none", "agard", "nasa"] = Field(
        "none", description="glideslope noise model: none, agard, nasa"
    )
    sample_time: Positive | None = Field(
        None, description="noise sample time [s] (default: the integration step)"
    )
    speed: Positive = Field(40.0, description="AGARD models: the speed V [m/s] in τ = L/V")
    localizer_sigma_ua: Positive = Field(
        15.0, description="AGARD localizer noise standard deviation [µA]"
    )
    localizer_scale_length: Positive = Field(
        130.0, description="AGARD localizer noise scale length L [m]"
    )
    glideslope_sigma_ua: Positive = Field(
        15.0, description="AGARD glideslope noise standard deviation [µA]"
    )
    glideslope_scale_length: Positive = Field(
        85.0, description="AGARD glideslope noise scale length L [m]"
    )


def _elevation(model) -> float | None:
    if model.elevation is not None and model.elevation_ft is not None:
        raise ValueError("give at most one of elevation, elevation_ft")
    if model.elevation_ft is not None:
        return model.elevation_ft * FT
    return model.elevation


class ILSDefinition(Strict):
    """An ILS: localizer and glideslope of one runway."""

    type: Literal["ils"] = Field(description="ils")
    description: str = Field("", description="free text")
    threshold: ThresholdPlacement = Field(description="where the runway threshold is")
    runway_heading_deg: Number | None = Field(
        None,
        description="runway heading psiRW [deg]: the landing direction, clockwise from north "
        "(default: the aircraft's initial ground track in still air, so that an approach set "
        "up with threshold.ahead/on_glide_path starts exactly on the centreline track)",
    )
    elevation: Number | None = Field(None, description="threshold elevation HRW [m] (default 0)")
    elevation_ft: Number | None = Field(None, description="threshold elevation HRW [ft]")
    localizer_distance: Number = Field(
        2200.0,
        description="distance x_loc [m] of the localizer antenna beyond the threshold, along "
        "the landing direction (beyond the far end of the runway; FDC 2200)",
    )
    glideslope_distance: Number = Field(
        300.0,
        description="distance x_gs [m] of the glideslope antenna beyond the threshold, along "
        "the runway (FDC 300)",
    )
    glideslope_offset: Number = Field(
        -100.0,
        description="lateral position y_gs [m] of the glideslope antenna, positive right of "
        "the centreline (FDC: 100 m left, -100)",
    )
    glide_path_deg: Number = Field(
        -3.0, description="glide path angle gamma_gs [deg], negative: a descending path (-3)"
    )
    errors: ILSErrors | None = Field(
        None,
        description="ICAO category errors (default none: an ideal ILS; FDC used category II "
        "at 100 %)",
    )
    noise: ILSNoise | None = Field(None, description="receiver noise (default none)")

    @model_validator(mode="after")
    def _check(self):
        _elevation(self)
        if self.glide_path_deg >= 0:
            raise ValueError(
                f"glide_path_deg must be negative (a descending path, e.g. -3 for a 3° glide "
                f"path); got {self.glide_path_deg:g}"
            )
        if self.glide_path_deg < -15:
            raise ValueError(
                f"glide_path_deg {self.glide_path_deg:g} is steeper than -15°: not a glide path"
            )
        if self.localizer_distance <= 0:
            raise ValueError(
                f"localizer_distance must be positive: the localizer antenna lies beyond the "
                f"threshold in the landing direction (got {self.localizer_distance:g} m)"
            )
        if not 0 <= self.glideslope_distance < self.localizer_distance:
            raise ValueError(
                f"glideslope_distance must put the glideslope antenna beyond the threshold and "
                f"before the localizer antenna (0 <= x_gs < {self.localizer_distance:g} m); got "
                f"{self.glideslope_distance:g} m"
            )
        return self

    @property
    def threshold_elevation(self) -> float:
        value = _elevation(self)
        return 0.0 if value is None else value


class MarkovNoise(Strict):
    """First-order Gauss-Markov noise: σ·√(2τ)/(τs + 1) driven by unit white noise."""

    time_constant: Positive = Field(1.0, description="correlation time τ [s]")
    sample_time: Positive | None = Field(
        None, description="noise sample time [s] (default: the integration step)"
    )


class BearingNoise(MarkovNoise):
    sigma_deg: Positive = Field(description="standard deviation of the bearing noise [deg]")


class RangeNoise(MarkovNoise):
    sigma_m: Positive = Field(description="standard deviation of the range noise [m]")


class _VORFields(Strict):
    description: str = Field("", description="free text")
    position: StationPlacement = Field(description="where the station is")
    elevation: Number | None = Field(None, description="station elevation [m] (default 0)")
    elevation_ft: Number | None = Field(None, description="station elevation [ft]")
    course_deg: Number = Field(
        description="selected course (course datum CD, the OBS setting) [deg]"
    )
    mode: Literal["radial", "course"] = Field(
        "radial",
        description="radial: deviation CD - QDR and TO/FROM from the heading (spec 05 §5.4, "
        "FDC); course: an OBS receiver, deviation from the course line and TO/FROM from the "
        "course",
    )
    scale_error_percent: Number = Field(
        0.0, description="deviation scale error e [%] (FDC's VORERR; FDC used 5)"
    )
    bias_deg: Number = Field(
        0.0, description="bearing bias [deg] added to the radial (ICAO: within about ±2°)"
    )
    cdi_limit_deg: Positive = Field(10.0, description="CDI full-scale deviation [deg]")
    cone_deg: Positive = Field(
        40.0, description="cone of silence: elevation angle [deg] above which it begins"
    )
    noise: BearingNoise | None = Field(None, description="bearing noise (default none)")

    @model_validator(mode="after")
    def _check(self):
        _elevation(self)
        if self.cone_deg >= 90:
            raise ValueError("cone_deg must be below 90°")
        return self

    @property
    def station_elevation(self) -> float:
        value = _elevation(self)
        return 0.0 if value is None else value


class VORDefinition(_VORFields):
    """A VOR station."""

    type: Literal["vor"] = Field(description="vor")


class _DMEFields(Strict):
    bias_nm: Number = Field(0.0, description="range bias [NM] added to the slant range")
    max_range_nm: Positive | None = Field(
        None, description="range [NM] beyond which the range flag is set (default none)"
    )
    dme_noise: RangeNoise | None = Field(None, description="range noise (default none)")


class VORDMEDefinition(_VORFields, _DMEFields):
    """A VOR with a co-located DME."""

    type: Literal["vordme"] = Field(description="vordme")


class DMEDefinition(_DMEFields):
    """A DME station, on its own or co-located with an ILS or VOR of the section."""

    type: Literal["dme"] = Field(description="dme")
    description: str = Field("", description="free text")
    position: StationPlacement | None = Field(None, description="where the station is")
    colocated_with: str | None = Field(
        None,
        description="name of an ILS, VOR or VOR/DME in this section whose antenna the DME "
        "shares (instead of position)",
    )
    ils_antenna: Literal["glideslope", "localizer"] = Field(
        "glideslope", description="with an ILS: the antenna the DME is co-located with"
    )
    elevation: Number | None = Field(
        None, description="station elevation [m] (default 0, or the co-located aid's)"
    )
    elevation_ft: Number | None = Field(None, description="station elevation [ft]")

    @model_validator(mode="after")
    def _check(self):
        _elevation(self)
        _exactly_one(self, ("position", "colocated_with"), "the DME")
        return self


def _navaid_tag(value: Any) -> str | None:
    kind = value.get("type") if isinstance(value, dict) else getattr(value, "type", None)
    return f"[{kind}]" if kind in NAVAID_TYPES else None


# The tags carry brackets so that the error locations of scenario files leave them out
# (fdc_cli.formats.documents drops internal location parts): navaids.RWY27.glide_path_deg.
Navaid = Annotated[
    Annotated[ILSDefinition, Tag("[ils]")]
    | Annotated[VORDefinition, Tag("[vor]")]
    | Annotated[DMEDefinition, Tag("[dme]")]
    | Annotated[VORDMEDefinition, Tag("[vordme]")],
    Discriminator(
        _navaid_tag,
        custom_error_type="navaid_type",
        custom_error_message="a navaid needs `type: ils`, `vor`, `dme` or `vordme`",
    ),
]


class NavaidsSection(RootModel[dict[str, Navaid]]):
    """Named radio navigation aids: name -> ILS, VOR, DME or VOR/DME definition."""

    root: dict[str, Navaid] = Field(
        default_factory=dict,
        description="navigation aids by name (letters, digits, _ and -); each is recorded "
        "under navigation/<name>",
    )

    def types(self) -> dict[str, str]:
        """{aid name: type} in the section's order ('ils', 'vor', 'dme', 'vordme')."""
        return {name: aid.type for name, aid in self.root.items()}

    @model_validator(mode="before")
    @classmethod
    def _check_entries(cls, data: Any) -> Any:
        if data is None:
            return {}
        if not isinstance(data, dict):
            raise ValueError("navaids must be a mapping of aid name -> definition")
        problems = []
        for name, value in data.items():
            if not isinstance(name, str) or not NAME_PATTERN.match(name):
                problems.append(
                    f"navaid name {name!r}: use letters, digits, '_' and '-' only (it names the "
                    "results group navigation/<name>)"
                )
            elif isinstance(value, dict) and "type" in value and value["type"] not in NAVAID_TYPES:
                problems.append(
                    f"navaid {name}: unknown type {value['type']!r} (allowed: "
                    f"{', '.join(NAVAID_TYPES)})"
                )
        if problems:
            raise ValueError("; ".join(problems))
        return data

    @model_validator(mode="after")
    def _check_references(self):
        for name, aid in self.root.items():
            if isinstance(aid, DMEDefinition) and aid.colocated_with is not None:
                other = self.root.get(aid.colocated_with)
                if other is None:
                    known = ", ".join(n for n in self.root if n != name) or "none"
                    raise ValueError(
                        f"navaid {name}: colocated_with {aid.colocated_with!r} is not a navaid "
                        f"of this section (defined: {known})"
                    )
                if isinstance(other, DMEDefinition):
                    raise ValueError(
                        f"navaid {name}: colocated_with must name an ILS, VOR or VOR/DME, "
                        f"not the DME {aid.colocated_with!r}"
                    )
        return self

    def items(self):
        return self.root.items()

    def __len__(self) -> int:
        return len(self.root)

    def __getitem__(self, name: str):
        return self.root[name]

    def names(self) -> list[str]:
        return list(self.root)
