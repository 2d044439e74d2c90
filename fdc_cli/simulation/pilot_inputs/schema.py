"""The `inputs:` section of a scenario: the pilot-input pieces of each control channel.

Each control channel (deltae, deltaa, deltar, deltaf [rad]; the piston engine's n [rpm] and
pz [inHg]; a jet engine's throttle [0..1]) has a list of signal pieces whose values are
ADDED to the trim value. Amplitudes are SI (rad for the control surfaces, rpm for n, inHg for
pz, the fraction of full throttle) or, on the control-surface channels only, degrees in the
`_deg` fields. An aircraft flies the channels of its own inputs (the Beaver's six, the
F-16's surfaces and throttle).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import AfterValidator, BaseModel, BeforeValidator, Field, model_validator

from ...fields import NonNegative, Number, Positive, Strict
from ...units import DEG

#: the Beaver's input vector (the surfaces, then the piston engine's inputs)
CHANNELS = ("deltae", "deltaa", "deltar", "deltaf", "n", "pz")
SURFACE_CHANNELS = CHANNELS[:4]
#: every channel of the section: the Beaver's and the jet engine's throttle
ALL_CHANNELS = (*CHANNELS, "throttle")
CHANNEL_UNITS = {
    "deltae": "rad",
    "deltaa": "rad",
    "deltar": "rad",
    "deltaf": "rad",
    "n": "rpm",
    "pz": "inHg",
    "throttle": "1",
}

_SI_HINT = "rad for deltae/deltaa/deltar/deltaf, rpm for n, inHg for pz, 0..1 for throttle"


def _one_of(piece: BaseModel, si: str, deg: str) -> None:
    """Exactly one of the SI field and its degree twin must be given."""
    given = [name for name in (si, deg) if getattr(piece, name) is not None]
    if len(given) == 2:
        raise ValueError(f"give {si} or {deg}, not both")
    if not given:
        raise ValueError(f"give {si} ({_SI_HINT}) or {deg} (degrees, control surfaces only)")


class _Timed(Strict):
    start: NonNegative = Field(0.0, description="time at which the piece begins [s]")


class _WithAmplitude(_Timed):
    amplitude: Number | None = Field(
        None,
        description=f"amplitude added to the trim value, SI ({_SI_HINT}); "
        "give this or amplitude_deg",
    )
    amplitude_deg: Number | None = Field(
        None, description="amplitude [deg]; control-surface channels only; give this or amplitude"
    )

    @model_validator(mode="after")
    def _check_amplitude(self):
        _one_of(self, "amplitude", "amplitude_deg")
        return self

    @property
    def amplitude_si(self) -> float:
        """The amplitude in SI units (rad, rpm or inHg)."""
        return self.amplitude if self.amplitude is not None else self.amplitude_deg * DEG


class StepInput(_WithAmplitude):
    """A step: the amplitude from `start` on."""

    type: Literal["step"] = Field(description="piece type")


class BlockInput(_WithAmplitude):
    """A block (pulse): the amplitude from `start` for `duration`, zero before and after."""

    type: Literal["block", "pulse"] = Field(description="piece type ('pulse' is an alias)")
    duration: Positive = Field(description="length of the block [s]")


class DoubletInput(_WithAmplitude):
    """A doublet: +amplitude for `half_duration`, then -amplitude for `half_duration`."""

    type: Literal["doublet"] = Field(description="piece type")
    half_duration: Positive = Field(description="duration of EACH half [s] (total: twice this)")


class Input3211(_WithAmplitude):
    """A 3-2-1-1: +A for 3 Δt, -A for 2 Δt, +A for Δt, -A for Δt (Δt = `unit_duration`)."""

    type: Literal["3211", "3-2-1-1"] = Field(description="piece type")
    unit_duration: Positive = Field(description="the unit duration Δt [s] (total: 7 Δt)")


class RampInput(_WithAmplitude):
    """A ramp: linear from 0 at `start` to the amplitude after `duration`, then held."""

    type: Literal["ramp"] = Field(description="piece type")
    duration: Positive = Field(description="rise time from 0 to the amplitude [s]")


class SineInput(_WithAmplitude):
    """A sine A sin(2π f (t - start) + phase) from `start`, for `duration` (or to the end)."""

    type: Literal["sine"] = Field(description="piece type")
    duration: Positive | None = Field(None, description="length [s]; omitted: to the end")
    frequency_hz: Positive = Field(description="frequency [Hz]")
    phase_deg: Number = Field(0.0, description="phase at start [deg]")


class ChirpInput(_WithAmplitude):
    """A frequency sweep A sin(φ(t - start)) from f0_hz to f1_hz over `duration`, zero outside."""

    type: Literal["chirp"] = Field(description="piece type")
    duration: Positive = Field(description="length of the sweep [s]")
    f0_hz: Positive = Field(description="frequency at the start of the sweep [Hz]")
    f1_hz: Positive = Field(description="frequency at the end of the sweep [Hz]")
    sweep: Literal["linear", "logarithmic"] = Field(
        "linear", description="linear: frequency linear in time; logarithmic: exponential in time"
    )


class RateLimitedStepInput(_WithAmplitude):
    """A step through a rate limiter (FDC's OLOOP1 flap, rpm and pz inputs): a ramp at ±rate."""

    type: Literal["rate_limited_step"] = Field(description="piece type")
    rate: Positive | None = Field(
        None,
        description="rate limit, SI per second (rad/s, rpm/s, inHg/s); give this or rate_deg_s",
    )
    rate_deg_s: Positive | None = Field(
        None, description="rate limit [deg/s]; control-surface channels only"
    )

    @model_validator(mode="after")
    def _check_rate(self):
        _one_of(self, "rate", "rate_deg_s")
        return self


class TableInput(Strict):
    """A table of time and value, interpolated; constant before the first and after the last."""

    type: Literal["table"] = Field(description="piece type")
    time: list[Number] | None = Field(None, description="times [s], strictly increasing")
    value: list[Number] | None = Field(None, description=f"values, SI ({_SI_HINT})")
    value_deg: list[Number] | None = Field(
        None, description="values [deg]; control-surface channels only"
    )
    file: str | None = Field(
        None,
        description="CSV file with two columns time [s], value (header row allowed), "
        "relative to the scenario file; instead of time and value",
    )
    file_value_deg: bool = Field(
        False,
        strict=True,
        description="the file's values are in degrees (control-surface channels only)",
    )
    interpolation: Literal["linear", "hold"] = Field(
        "linear", description="linear, or hold (zero-order hold: the last value until the next)"
    )

    @model_validator(mode="after")
    def _check_table(self):
        values = [name for name in ("value", "value_deg") if getattr(self, name) is not None]
        inline = self.time is not None or bool(values)
        if self.file is not None and inline:
            raise ValueError("give either time with value (or value_deg), or file, not both")
        if self.file is None:
            if self.file_value_deg:
                raise ValueError("file_value_deg applies only with file")
            if not inline:
                raise ValueError(
                    "give time with value (or value_deg), or file "
                    "(a CSV file with columns time,value)"
                )
            if len(values) == 2:
                raise ValueError("give value or value_deg, not both")
            if self.time is None or not values:
                raise ValueError("time and value (or value_deg) go together")
            series = getattr(self, values[0])
            if len(series) != len(self.time):
                raise ValueError(
                    f"time has {len(self.time)} entries but {values[0]} has {len(series)}"
                )
            if not self.time:
                raise ValueError("the table needs at least one point")
            message = _increasing_problem(self.time)
            if message:
                raise ValueError(f"time {message}")
        return self


def _increasing_problem(times) -> str | None:
    for i in range(1, len(times)):
        if not times[i] > times[i - 1]:
            return (
                f"must be strictly increasing: entry {i} ({times[i]:g}) is not after "
                f"entry {i - 1} ({times[i - 1]:g})"
            )
    return None


class SineSweepInput(_WithAmplitude):
    """An exponential frequency sweep for frequency-response flight tests (Tischler & Remple,
    Aircraft and Rotorcraft System Identification, 2nd ed. 2012, ch. 5), zero outside
    [start, start + duration]: A g(τ) sin θ(τ), τ = t - start, T = duration, with the
    frequency ω(τ) = ω_min + K (ω_max - ω_min), K = C2 (exp(C1 τ/T) - 1), C1 = 4.0,
    C2 = 0.0187, θ = ∫ ω dτ from 0, and g a linear taper from 0 to 1 over `fade_in` and from 1
    to 0 over `fade_out` (1 without fades). Unlike a logarithmic `chirp` (f0 (f1/f0)^(τ/T)),
    the frequency rises by an exponentially growing fraction of the range, so the sweep spends
    most of its time at low frequency; it ends at ω_min + C2 (e^4 - 1)(ω_max - ω_min), 0.23 %
    of the range above ω_max."""

    type: Literal["sine_sweep"] = Field(description="piece type")
    duration: Positive = Field(description="length T of the sweep [s]")
    f_min_hz: Positive = Field(description="frequency at the start of the sweep [Hz]")
    f_max_hz: Positive = Field(description="frequency at the end of the sweep [Hz]")
    fade_in: NonNegative = Field(
        0.0, description="time over which the amplitude rises linearly from 0 [s]"
    )
    fade_out: NonNegative = Field(
        0.0, description="time over which the amplitude falls linearly to 0 at the end [s]"
    )

    @model_validator(mode="after")
    def _check_sweep(self):
        if not self.f_max_hz > self.f_min_hz:
            raise ValueError(
                f"f_max_hz ({self.f_max_hz:g}) must be greater than f_min_hz ({self.f_min_hz:g})"
            )
        if self.fade_in + self.fade_out > self.duration:
            raise ValueError(
                f"fade_in + fade_out ({self.fade_in:g} s + {self.fade_out:g} s) must fit within "
                f"the duration ({self.duration:g} s)"
            )
        return self


#: every piece model; a piece type's number in the compiled rows is its place here
PIECE_MODELS = (
    StepInput,
    BlockInput,
    DoubletInput,
    Input3211,
    RampInput,
    SineInput,
    ChirpInput,
    RateLimitedStepInput,
    TableInput,
    SineSweepInput,
)


def _type_names(model: type[BaseModel]) -> tuple[str, ...]:
    """The `type` values a piece model accepts (its name, then any aliases)."""
    return model.model_fields["type"].annotation.__args__


#: piece model of every accepted `type` value (aliases included)
MODEL_OF = {name: model for model in PIECE_MODELS for name in _type_names(model)}
#: the piece type of every accepted `type` value: `pulse` is a `block`, `3-2-1-1` a `3211`
KIND_OF = {name: _type_names(model)[0] for name, model in MODEL_OF.items()}
PIECE_KINDS = tuple(_type_names(model)[0] for model in PIECE_MODELS)
PIECE_TYPES = tuple(MODEL_OF)  # every accepted `type` value (aliases included)


def _normalise_type(value: Any) -> Any:
    """Accept `type: 3211` (YAML reads it as a number); reject unknown types clearly."""
    if not isinstance(value, dict):
        return value
    kind = value.get("type")
    if isinstance(kind, int) and not isinstance(kind, bool):
        kind = str(kind)
        value = {**value, "type": kind}
    allowed = ", ".join(PIECE_TYPES)
    if kind is None:
        raise ValueError(f"the input piece has no type (allowed: {allowed})")
    if not isinstance(kind, str) or kind not in MODEL_OF:
        raise ValueError(f"unknown input type {kind!r} (allowed: {allowed})")
    return value


InputPiece = Annotated[
    Union[PIECE_MODELS],  # noqa: UP007 (a union of the tuple's members)
    Field(discriminator="type"),
    BeforeValidator(_normalise_type),
]

_DEGREE_FIELDS = {
    "amplitude_deg": "amplitude",
    "rate_deg_s": "rate",
    "value_deg": "value",
    "file_value_deg": "file",
}


def validate_channel_inputs(channel: str, pieces) -> list[tuple[int, str, str]]:
    """Problems of a channel's pieces as (index, field, message); empty when all is well.

    Degree fields are allowed on the control-surface channels only.
    """
    if channel not in ALL_CHANNELS:
        raise ValueError(f"unknown channel {channel!r} (allowed: {', '.join(ALL_CHANNELS)})")
    if channel in SURFACE_CHANNELS:
        return []
    unit = CHANNEL_UNITS[channel]
    unit = "fractions of full throttle" if unit == "1" else unit
    problems = []
    for index, piece in enumerate(pieces):
        for field, si in _DEGREE_FIELDS.items():
            given = getattr(piece, field, None)
            if given is None or given is False:
                continue
            if field == "file_value_deg":
                hint = f"the file's values must be in {unit}"
            else:
                hint = f"give {si} in {unit}" + ("/s" if si == "rate" else "")
            problems.append(
                (
                    index,
                    field,
                    "degrees apply only to control-surface channels "
                    f"({', '.join(SURFACE_CHANNELS)}); {hint}",
                )
            )
    return problems


def _no_degrees(channel: str) -> AfterValidator:
    def check(piece):
        problems = validate_channel_inputs(channel, [piece])
        if problems:
            raise ValueError("; ".join(f"{field}: {message}" for _, field, message in problems))
        return piece

    return AfterValidator(check)


_EnginePieces_n = list[Annotated[InputPiece, _no_degrees("n")]]
_EnginePieces_pz = list[Annotated[InputPiece, _no_degrees("pz")]]
_EnginePieces_throttle = list[Annotated[InputPiece, _no_degrees("throttle")]]


class InputsSection(Strict):
    """Pilot inputs per control channel: lists of pieces added to the trim value."""

    deltae: list[InputPiece] = Field(
        default_factory=list, description="elevator deflection pieces [rad, or deg in _deg fields]"
    )
    deltaa: list[InputPiece] = Field(
        default_factory=list, description="aileron deflection pieces [rad, or deg in _deg fields]"
    )
    deltar: list[InputPiece] = Field(
        default_factory=list, description="rudder deflection pieces [rad, or deg in _deg fields]"
    )
    deltaf: list[InputPiece] = Field(
        default_factory=list, description="flap deflection pieces [rad, or deg in _deg fields]"
    )
    n: _EnginePieces_n = Field(default_factory=list, description="engine speed pieces [rpm]")
    pz: _EnginePieces_pz = Field(
        default_factory=list, description="manifold pressure pieces [inHg]"
    )
    throttle: _EnginePieces_throttle = Field(
        default_factory=list,
        description="throttle pieces [fraction of full throttle] (jet-power-lag aircraft)",
    )
