"""The scenario section `autopilot:` (spec 07 §7.7): modes, events, references, hardware.

    autopilot:
      modes: [PAH, RAH]                       # engaged at t = 0
      references:
        pitch_deg: {steps: [{at: 1, size: 3}]}
        altitude: {value: 900}                # absolute [m]; or steps/ramps from the value at
        climb_rate: {value: 2.5}              #   engagement (the trim value at t = 0)
      events:
        - {at: 20, engage: [ALS]}
        - {when: {signal: H, below: 300}, engage: [GA]}
        - {when: {captured: LOC}, engage: [GS]}
        - {when: {signal: RWY.Hf, below: 60}, engage: [GA]}
      actuators: auto                         # 35, 45, 55 or auto (nearest the trim speed)
      sensors: {delays: true, altitude: averaged}
      fcc: {type: discrete, sample_rate: 50}

Validation messages name the field and say what is allowed. Checks that need the scenario's
navigation aids (NAV needs a VOR, LOC/GS need an ILS) run when the section is validated with
`context={"navaids": {name: type}}` (pydantic validation context) or by
`check_navaids(section, navaids)`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Annotated, Literal

from pydantic import Field, ValidationInfo, model_validator

from ..fields import NonNegative, Number, Positive, Strict
from ..units import DEG
from .layout import ASYM_MODES, FLAG_NAMES, MAX_EVENTS, MEAS_NAMES, SYM_MODES
from .mode_table import ASYMMETRIC, SYMMETRIC, engageable, needing

MODE_NAMES = (*SYM_MODES, *ASYM_MODES)
#: reference field name -> (channel, unit of the field, factor to SI, |limit| of a total change)
REFERENCE_FIELDS = {
    "pitch_deg": ("theta", "deg", DEG),
    "altitude": ("H", "m", 1.0),
    "climb_rate": ("Hdot", "m/s", 1.0),
    "roll_deg": ("phi", "deg", DEG),
    "heading_deg": ("psi", "deg", DEG),
    "course_deg": ("course", "deg", DEG),
}
PITCH_RANGE_DEG = (-8.0, 18.0)  # the inner loop's Δθ_r limits (07 §7.4)
ROLL_LIMIT_DEG = 30.0  # the inner loop's Δφ_r limit (07 §7.5)
CLIMB_LIMIT = 10.0  # m/s
ALTITUDE_RANGE = (-500.0, 11000.0)  # the atmosphere model's troposphere


class Step(Strict):
    """A step change of a reference."""

    at: NonNegative = Field(0.0, description="time of the step [s]")
    size: Number = Field(description="size of the step, in the unit of the reference field")


class Ramp(Strict):
    """A ramp of a reference: `rate` per second for `duration` seconds from `at`."""

    at: NonNegative = Field(0.0, description="start of the ramp [s]")
    rate: Number = Field(description="rate of change, reference unit per second")
    duration: Positive = Field(description="duration of the ramp [s]")


class Reference(Strict):
    """One reference signal: an optional absolute value plus steps and ramps."""

    value: Number | None = Field(
        None,
        description="absolute value (unit of the field). Without it the reference starts from "
        "the measured value when a mode using it is engaged (the trim value at t = 0)",
    )
    steps: list[Step] = Field(default_factory=list, description="step changes")
    ramps: list[Ramp] = Field(default_factory=list, description="ramps")

    def total_change(self) -> tuple[float, float]:
        """(lowest, highest) sum of the changes over time (for range checks)."""
        events = [(s.at, s.size, 0.0) for s in self.steps]
        events += [(r.at, r.rate * r.duration, r.duration) for r in self.ramps]
        lo = hi = acc = 0.0
        for _, size, _ in sorted(events):
            acc += size
            lo, hi = min(lo, acc), max(hi, acc)
        return lo, hi


class References(Strict):
    """Reference signals of the modes (SI units, degrees where the field name says so)."""

    pitch_deg: Reference | None = Field(None, description="pitch attitude θ_ref (PAH) [deg]")
    altitude: Reference | None = Field(None, description="altitude H_ref (ALH, ALS target) [m]")
    climb_rate: Reference | None = Field(None, description="climb rate Ḣ_ref (ALS) [m/s]")
    roll_deg: Reference | None = Field(None, description="roll attitude φ_ref (RAH) [deg]")
    heading_deg: Reference | None = Field(None, description="heading ψ_ref (HH/HS) [deg]")
    course_deg: Reference | None = Field(
        None, description="selected VOR course (NAV) [deg]; default the VOR's course_deg"
    )

    @model_validator(mode="after")
    def _ranges(self):
        problems = []
        for name, ref in self.items():
            lo, hi = ref.total_change()
            if name == "pitch_deg":
                if ref.value is not None and not -30.0 <= ref.value <= 30.0:
                    problems.append(f"pitch_deg.value {ref.value:g} outside -30..30 deg")
                low, high = PITCH_RANGE_DEG
                if lo < low or hi > high:
                    problems.append(
                        f"pitch_deg changes reach {lo:g}..{hi:g} deg; the pitch attitude hold "
                        f"limits its command to {low:g}..{high:g} deg"
                    )
            elif name == "roll_deg":
                top = max(abs(lo), abs(hi)) + abs(ref.value or 0.0)
                if top > ROLL_LIMIT_DEG:
                    problems.append(
                        f"roll_deg reaches {top:g} deg; the roll attitude hold limits its "
                        f"command to ±{ROLL_LIMIT_DEG:g} deg"
                    )
            elif name == "climb_rate":
                top = max(abs(lo), abs(hi)) + abs(ref.value or 0.0)
                if top > CLIMB_LIMIT:
                    problems.append(
                        f"climb_rate reaches {top:g} m/s; allowed at most {CLIMB_LIMIT:g} m/s"
                    )
            elif name == "altitude" and ref.value is not None:
                low, high = ALTITUDE_RANGE
                if (not low <= ref.value + lo and ref.value + hi <= high) or not (
                    low <= ref.value + lo and ref.value + hi <= high
                ):
                    problems.append(
                        f"altitude reaches {ref.value + lo:g}..{ref.value + hi:g} m; allowed "
                        f"{low:g}..{high:g} m"
                    )
            elif name == "course_deg" and ref.value is not None and not 0 <= ref.value <= 360:
                problems.append(f"course_deg.value {ref.value:g} outside 0..360 deg")
        if problems:
            raise ValueError("references out of range: " + "; ".join(problems))
        return self

    def items(self):
        for name in REFERENCE_FIELDS:
            ref = getattr(self, name)
            if ref is not None:
                yield name, ref


class Condition(Strict):
    """A condition on a signal, or a capture."""

    signal: str | None = Field(
        None,
        description="measured signal: " + ", ".join(MEAS_NAMES) + " (SI, rad), or a navigation "
        "signal <aid>.<name> (e.g. RWY.Hf, see docs/navigation.md)",
    )
    below: Number | None = Field(None, description="fire when the signal falls below")
    above: Number | None = Field(None, description="fire when the signal rises above")
    captured: Literal[tuple(FLAG_NAMES)] | None = Field(
        None, description="fire when this capture has happened (ALT: ALS captured its altitude)"
    )
    not_before: NonNegative = Field(0.0, description="earliest time the condition counts [s]")

    @model_validator(mode="after")
    def _check(self):
        if self.captured is not None:
            if self.signal is not None or self.below is not None or self.above is not None:
                raise ValueError("give either captured, or signal with below/above")
            return self
        if self.signal is None:
            raise ValueError("a condition needs `signal` with `below` or `above`, or `captured`")
        if (self.below is None) == (self.above is None):
            raise ValueError(f"condition on {self.signal}: give exactly one of below, above")
        if "." not in self.signal and self.signal not in MEAS_NAMES:
            raise ValueError(
                f"unknown signal {self.signal!r} (allowed: {', '.join(MEAS_NAMES)}, or "
                "<navaid>.<signal>)"
            )
        return self


def _check_modes(modes: list[str], where: str) -> None:
    unknown = [m for m in modes if m not in MODE_NAMES]
    if unknown:
        raise ValueError(
            f"{where}: unknown mode(s) {', '.join(map(repr, unknown))} (allowed: "
            f"{', '.join(MODE_NAMES)}; switch an axis off with `disengage`)"
        )
    sym = [m for m in modes if m in SYM_MODES]
    asym = [m for m in modes if m in ASYM_MODES]
    if len(sym) > 1 or len(asym) > 1:
        raise ValueError(
            f"{where}: at most one symmetric ({', '.join(SYM_MODES)}) and one asymmetric "
            f"({', '.join(ASYM_MODES)}) mode at a time, got {', '.join(modes)}"
        )


class Event(Strict):
    """Modes engaged at a time or when a condition is met (fires once)."""

    at: NonNegative | None = Field(None, description="time [s]")
    when: Condition | None = Field(None, description="condition")
    engage: list[str] = Field(
        default_factory=list,
        description="modes to engage (at most one per axis); GA also sets the lateral axis "
        "unless an asymmetric mode is named",
    )
    disengage: list[Literal["symmetric", "asymmetric"]] = Field(
        default_factory=list, description="axes switched off"
    )

    @model_validator(mode="after")
    def _check(self):
        if (self.at is None) == (self.when is None):
            raise ValueError("an event needs exactly one of `at` (a time) and `when` (a condition)")
        if not self.engage and not self.disengage:
            raise ValueError("an event must engage or disengage something")
        _check_modes(self.engage, "engage")
        for axis, table in (("symmetric", SYM_MODES), ("asymmetric", ASYM_MODES)):
            if axis in self.disengage and any(m in table for m in self.engage):
                raise ValueError(f"event engages and disengages the {axis} axis")
        return self


class Sensors(Strict):
    """APILOT3's sensor models (07 §7.6); ideal sensors by default."""

    delays: bool = Field(False, description="transport delays on V (0.4 s), H (0.4 s), Ḣ (0.8 s)")
    altitude: Literal["continuous", "quantised", "averaged"] = Field(
        "continuous",
        description="altitude after the delay: continuous, a 4 ft quantiser, or the quantiser "
        "and a 10-sample moving average at 0.033 s",
    )
    pade_order: Annotated[int, Field(strict=True, ge=1, le=4)] = Field(
        2, description="order of the Padé approximations of the sensor delays"
    )


class FCC(Strict):
    """The flight-control computer (07 §7.1, §7.7)."""

    type: Literal["continuous", "discrete"] = Field(
        "continuous",
        description="continuous: FDC's filters integrated with the aircraft plus a Padé delay; "
        "discrete: sampled laws with zero-order hold",
    )
    sample_rate: Annotated[float, Field(strict=True, gt=0, le=1000)] = Field(
        30.0, description="sample rate of the discrete FCC [Hz]"
    )
    delay: Annotated[float, Field(strict=True, ge=0, le=0.5)] = Field(
        0.03, description="computational delay [s]"
    )
    pade_order: Annotated[int, Field(strict=True, ge=1, le=4)] = Field(
        2, description="order of the Padé approximation of the delay (continuous FCC)"
    )


class AutopilotSection(Strict):
    """The Beaver autopilot (07): modes at t = 0, events, references, hardware options."""

    modes: list[str] = Field(
        default_factory=list,
        description=f"modes engaged at t = 0: at most one symmetric ({engageable(SYMMETRIC)}) "
        f"and one asymmetric ({engageable(ASYMMETRIC)})",
    )
    events: list[Event] = Field(default_factory=list, description="later engagements")
    references: References = Field(default_factory=References, description="reference signals")
    ils: str | None = Field(None, description="navaid name of the ILS (default: the only ILS)")
    vor: str | None = Field(
        None, description="navaid name of the VOR (default: the only VOR or VOR/DME)"
    )
    actuators: Literal["auto", 35, 45, 55] = Field(
        "auto", description="actuator-and-cable set [m/s]; auto: nearest the trim airspeed"
    )
    sensors: Sensors = Field(default_factory=Sensors, description="sensor models")
    fcc: FCC = Field(default_factory=FCC, description="flight-control computer")
    go_around_pitch_deg: Annotated[float, Field(strict=True, ge=0, le=18)] = Field(
        8.0, description="GA pitch attitude above the trim attitude [deg]"
    )
    go_around_lateral: Literal["wings_level", "heading"] = Field(
        "wings_level", description="GA lateral part: wings level, or hold the heading at GA"
    )
    als_capture_time: Annotated[float, Field(strict=True, gt=0, le=60)] = Field(
        5.0,
        description="ALS altitude capture: within |Ḣ_ref|·this time of the selected altitude "
        "the climb rate tapers to (H_sel − H)/this time [s]",
    )
    als_capture_band: Annotated[float, Field(strict=True, gt=0, le=100)] = Field(
        2.0, description="ALS engages ALH when |H_sel − H| < this band [m]"
    )
    limit_volts: Annotated[float, Field(strict=True, gt=0, le=90)] = Field(
        10.0, description="command limiters ±V (1 V = 1 deg)"
    )

    @model_validator(mode="after")
    def _check(self, info: ValidationInfo):
        _check_modes(self.modes, "modes")
        if len(self.events) > MAX_EVENTS:
            raise ValueError(f"at most {MAX_EVENTS} events, got {len(self.events)}")
        navaids = (info.context or {}).get("navaids") if info is not None else None
        if navaids is not None:
            check_navaids(self, navaids)
        return self

    def all_modes(self) -> set[str]:
        used = set(self.modes)
        for e in self.events:
            used.update(e.engage)
        return used


def _pick(kind: str, wanted: str | None, navaids: Mapping[str, str], types: tuple[str, ...],
          mode: str) -> str:  # fmt: skip
    candidates = [n for n, t in navaids.items() if t in types]
    if wanted is not None:
        if wanted not in navaids:
            raise ValueError(f"autopilot.{kind}: no navaid named {wanted!r}")
        if navaids[wanted] not in types:
            raise ValueError(
                f"autopilot.{kind}: {wanted!r} is a {navaids[wanted]}, not a {'/'.join(types)}"
            )
        return wanted
    if not candidates:
        raise ValueError(
            f"mode {mode} needs a{'n' if kind == 'ils' else ''} {kind.upper()}: add one to "
            f"navaids: (type {' or '.join(types)})"
        )
    if len(candidates) > 1:
        raise ValueError(
            f"mode {mode}: several {'/'.join(types)} navaids ({', '.join(candidates)}); name one "
            f"with autopilot.{kind}"
        )
    return candidates[0]


def check_navaids(section: AutopilotSection, navaids: Mapping[str, str]) -> dict[str, str]:
    """Check the section against the scenario's navaids {name: type}; returns the chosen
    {"ils": name, "vor": name} (only those needed). Raises ValueError with a clear message."""
    used = section.all_modes()
    chosen = {}
    for mode in needing("ils"):
        if mode in used:
            chosen["ils"] = _pick("ils", section.ils, navaids, ("ils",), mode)
    for mode in needing("vor"):
        if mode in used:
            chosen["vor"] = _pick("vor", section.vor, navaids, ("vor", "vordme"), mode)
    for e in section.events:
        sig = e.when.signal if e.when is not None else None
        if sig and "." in sig:
            aid = sig.split(".", 1)[0]
            if aid not in navaids:
                raise ValueError(f"event condition on {sig!r}: no navaid named {aid!r}")
    return chosen
