"""Pilot input signals: the `inputs:` section of a scenario and its compiled evaluation.

Each control channel (deltae, deltaa, deltar, deltaf [rad]; n [rpm]; pz [inHg]) has a list of
signal pieces whose values are ADDED to the trim value. Amplitudes are SI (rad for the
control surfaces, rpm for n, inHg for pz) or, on the control-surface channels only, degrees
in the `_deg` fields.

The validated section is encoded once (`encode_inputs`) into a float64 array with one row per
piece; the kernel `pilot_inputs` evaluates all pieces at a time t inside the compiled
simulation loop. Row layout (columns COL_*):

    channel  type  start [s]  amplitude  duration [s]  p0  p1  p2

    type               amplitude        duration               p0          p1          p2
    step               A                -                      -           -           -
    block / pulse      A                length                 -           -           -
    doublet            A                each half              -           -           -
    3211               A                unit duration Δt       -           -           -
    ramp               A (final value)  rise time              -           -           -
    sine               A                length (inf: no end)   f [Hz]      phase [rad] -
    chirp              A                length                 f0 [Hz]     f1 [Hz]     0 lin, 1 log
    rate_limited_step  A (final value)  -                      rate [u/s]  -           -
    table              scale (1.0)      -                      offset      length      0 lin, 1 hold

Table points live in the flat arrays `table_time`, `table_value`; a table row holds the offset
and length of its points. A table's `start` column (0.0) shifts it in time and its amplitude
column scales it, so that ensembles can vary those like any other piece.

Ensembles: `EncodedInputs.for_members(N)` gives an (N, n_pieces, K) copy, and
`EncodedInputs.locate(channel, index, field)` the row, column and factor to SI of a scenario
field such as `inputs.deltae[0].amplitude_deg`; set `member_pieces[:, row, column] = values *
factor`.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from ..errors import InputFileError, Problem
from ..model._jit import inline_kernel, kernel

CHANNELS = ("deltae", "deltaa", "deltar", "deltaf", "n", "pz")
SURFACE_CHANNELS = CHANNELS[:4]
CHANNEL_UNITS = {
    "deltae": "rad",
    "deltaa": "rad",
    "deltar": "rad",
    "deltaf": "rad",
    "n": "rpm",
    "pz": "inHg",
}

# Piece type codes (column COL_TYPE).
STEP, BLOCK, DOUBLET, S3211, RAMP, SINE, CHIRP, RATE_LIMITED_STEP, TABLE = range(9)
TYPE_CODES = {
    "step": STEP,
    "block": BLOCK,
    "pulse": BLOCK,
    "doublet": DOUBLET,
    "3211": S3211,
    "3-2-1-1": S3211,
    "ramp": RAMP,
    "sine": SINE,
    "chirp": CHIRP,
    "rate_limited_step": RATE_LIMITED_STEP,
    "table": TABLE,
}
PIECE_TYPES = tuple(TYPE_CODES)  # every accepted `type` value (aliases included)

COL_CHANNEL, COL_TYPE, COL_START, COL_AMPLITUDE, COL_DURATION, COL_P0, COL_P1, COL_P2 = range(8)
N_COLUMNS = 8

DEG = math.pi / 180.0

Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Positive = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0)]
NonNegative = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)]

_SI_HINT = "rad for deltae/deltaa/deltar/deltaf, rpm for n, inHg for pz"


# ---------------------------------------------------------------------------------------------
# Schema
# ---------------------------------------------------------------------------------------------


class _Base(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _one_of(piece: BaseModel, si: str, deg: str) -> None:
    """Exactly one of the SI field and its degree twin must be given."""
    given = [name for name in (si, deg) if getattr(piece, name) is not None]
    if len(given) == 2:
        raise ValueError(f"give {si} or {deg}, not both")
    if not given:
        raise ValueError(f"give {si} ({_SI_HINT}) or {deg} (degrees, control surfaces only)")


class _Timed(_Base):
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

    def _amplitude_si(self) -> float:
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


class TableInput(_Base):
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
    if kind not in TYPE_CODES:
        raise ValueError(f"unknown input type {kind!r} (allowed: {allowed})")
    return value


InputPiece = Annotated[
    (
        StepInput
        | BlockInput
        | DoubletInput
        | Input3211
        | RampInput
        | SineInput
        | ChirpInput
        | RateLimitedStepInput
        | TableInput
    ),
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
    if channel not in CHANNELS:
        raise ValueError(f"unknown channel {channel!r} (allowed: {', '.join(CHANNELS)})")
    if channel in SURFACE_CHANNELS:
        return []
    unit = CHANNEL_UNITS[channel]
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


class InputsSection(_Base):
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


# ---------------------------------------------------------------------------------------------
# Encoding
# ---------------------------------------------------------------------------------------------

# Scenario fields that map to one column of a row: field -> (column, factor to SI).
_COLUMNS = {
    "start": (COL_START, 1.0),
    "amplitude": (COL_AMPLITUDE, 1.0),
    "amplitude_deg": (COL_AMPLITUDE, DEG),
    "duration": (COL_DURATION, 1.0),
    "half_duration": (COL_DURATION, 1.0),
    "unit_duration": (COL_DURATION, 1.0),
    "rate": (COL_P0, 1.0),
    "rate_deg_s": (COL_P0, DEG),
    "frequency_hz": (COL_P0, 1.0),
    "phase_deg": (COL_P1, DEG),
    "f0_hz": (COL_P0, 1.0),
    "f1_hz": (COL_P1, 1.0),
}


@dataclass
class EncodedInputs:
    """The compiled form of an InputsSection (all SI and radians).

    pieces       (n_pieces, N_COLUMNS) rows as in the module docstring
    table_time   flat table times [s]; table_value the matching values (SI)
    labels       (channel, index in that channel's list) of each row
    kinds        the piece type name of each row
    """

    pieces: np.ndarray
    table_time: np.ndarray
    table_value: np.ndarray
    labels: tuple[tuple[str, int], ...] = ()
    kinds: tuple[str, ...] = ()

    def row_of(self, channel: str, index: int) -> int:
        """Row of piece `index` of `channel`'s list."""
        try:
            return self.labels.index((channel, index))
        except ValueError:
            raise KeyError(f"no input piece inputs.{channel}[{index}]") from None

    def locate(self, channel: str, index: int, field: str) -> tuple[int, int, float]:
        """(row, column, factor to SI) of a numeric scenario field of one piece.

        e.g. locate("deltae", 0, "amplitude_deg") -> (row, COL_AMPLITUDE, π/180).
        """
        row = self.row_of(channel, index)
        allowed = [name for name in _COLUMNS if name in _FIELDS_OF[self.kinds[row]]]
        if channel not in SURFACE_CHANNELS:
            allowed = [
                name
                for name in allowed
                if not name.endswith(("_deg", "_deg_s")) or name == "phase_deg"
            ]
        if field not in allowed:
            raise KeyError(
                f"inputs.{channel}[{index}] ({self.kinds[row]}): {field!r} cannot "
                f"be varied (allowed: {', '.join(allowed) or 'none'})"
            )
        column, factor = _COLUMNS[field]
        return row, column, factor

    def with_value(self, row: int, column: int, value: float) -> EncodedInputs:
        """A copy with pieces[row, column] = value (SI)."""
        pieces = self.pieces.copy()
        pieces[row, column] = value
        return EncodedInputs(pieces, self.table_time, self.table_value, self.labels, self.kinds)

    def for_members(self, members: int) -> np.ndarray:
        """(members, n_pieces, N_COLUMNS) copy of the rows, one set per ensemble member."""
        return np.repeat(self.pieces[np.newaxis], members, axis=0)


_FIELDS_OF = {
    name: set(model.model_fields)
    for model in (
        StepInput,
        BlockInput,
        DoubletInput,
        Input3211,
        RampInput,
        SineInput,
        ChirpInput,
        RateLimitedStepInput,
        TableInput,
    )
    for name in model.model_fields["type"].annotation.__args__
}


def encode_inputs(section: InputsSection, tables) -> EncodedInputs:
    """Compile the inputs; table files are read relative to `base_dir`.

    `source` (the scenario file) is named in the message when a table file is missing;
    problems inside a CSV file name the CSV file and line. Raises InputFileError.
    """
    rows: list[np.ndarray] = []
    labels: list[tuple[str, int]] = []
    kinds: list[str] = []
    times: list[np.ndarray] = []
    values: list[np.ndarray] = []
    offset = 0
    for channel_index, channel in enumerate(CHANNELS):
        for index, piece in enumerate(getattr(section, channel)):
            row = np.zeros(N_COLUMNS)
            row[COL_CHANNEL] = channel_index
            row[COL_TYPE] = TYPE_CODES[piece.type]
            if isinstance(piece, TableInput):
                t, v = _table_points(piece, tables)
                row[COL_START], row[COL_AMPLITUDE] = 0.0, 1.0
                row[COL_P0], row[COL_P1] = offset, len(t)
                row[COL_P2] = 1.0 if piece.interpolation == "hold" else 0.0
                times.append(t)
                values.append(v)
                offset += len(t)
            else:
                _encode_parameters(piece, row)
            rows.append(row)
            labels.append((channel, index))
            kinds.append(piece.type)
    pieces = np.array(rows, dtype=np.float64).reshape(len(rows), N_COLUMNS)
    table_time = np.concatenate(times) if times else np.zeros(0)
    table_value = np.concatenate(values) if values else np.zeros(0)
    return EncodedInputs(
        pieces,
        table_time.astype(np.float64),
        table_value.astype(np.float64),
        tuple(labels),
        tuple(kinds),
    )


def _encode_parameters(piece, row: np.ndarray) -> None:
    row[COL_START] = piece.start
    row[COL_AMPLITUDE] = piece._amplitude_si()
    if isinstance(piece, (BlockInput, RampInput, ChirpInput)):
        row[COL_DURATION] = piece.duration
    elif isinstance(piece, DoubletInput):
        row[COL_DURATION] = piece.half_duration
    elif isinstance(piece, Input3211):
        row[COL_DURATION] = piece.unit_duration
    elif isinstance(piece, SineInput):
        row[COL_DURATION] = math.inf if piece.duration is None else piece.duration
        row[COL_P0] = piece.frequency_hz
        row[COL_P1] = piece.phase_deg * DEG
    elif isinstance(piece, RateLimitedStepInput):
        row[COL_P0] = piece.rate if piece.rate is not None else piece.rate_deg_s * DEG
    if isinstance(piece, ChirpInput):
        row[COL_P0], row[COL_P1] = piece.f0_hz, piece.f1_hz
        row[COL_P2] = 1.0 if piece.sweep == "logarithmic" else 0.0


def _table_points(piece: TableInput, tables):
    """Times [s] and SI values of a table, inline or from its CSV file."""
    if piece.file is None:
        if piece.value is not None:
            return np.array(piece.time, float), np.array(piece.value, float)
        return np.array(piece.time, float), np.radians(np.array(piece.value_deg, float))
    t, v = tables[piece.file]
    return t, (np.radians(v) if piece.file_value_deg else v)


def read_table_csv(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a two-column CSV file (time [s], value); a header row and '#' comments allowed."""
    path = Path(path)
    problems: list[Problem] = []
    times: list[float] = []
    values: list[float] = []
    lines: list[int] = []
    try:
        with path.open(newline="", encoding="utf-8") as handle:
            for line, cells in enumerate(csv.reader(handle), start=1):
                cells = [cell.strip() for cell in cells]
                while cells and cells[-1] == "":
                    cells.pop()
                if not cells or cells[0].startswith("#"):
                    continue
                try:
                    numbers = [float(cell) for cell in cells]
                except ValueError:
                    if not times and not lines:  # the header row
                        lines.append(0)
                        continue
                    problems.append(Problem(str(path), "", f"not a number in {cells}", line))
                    continue
                if len(numbers) != 2:
                    problems.append(
                        Problem(
                            str(path),
                            "",
                            f"expected 2 columns (time, value), got {len(numbers)}",
                            line,
                        )
                    )
                    continue
                if not all(math.isfinite(x) for x in numbers):
                    problems.append(Problem(str(path), "", "values must be finite", line))
                    continue
                if times and not numbers[0] > times[-1]:
                    problems.append(
                        Problem(
                            str(path),
                            "",
                            f"time must be strictly increasing: {numbers[0]:g} is "
                            f"not after {times[-1]:g} (line {lines[-1]})",
                            line,
                        )
                    )
                    continue
                times.append(numbers[0])
                values.append(numbers[1])
                lines.append(line)
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError([Problem(str(path), "", f"cannot be read ({exc})")]) from None
    if not problems and not times:
        problems.append(Problem(str(path), "", "no data rows (expected lines 'time,value')"))
    if problems:
        raise InputFileError(problems)
    return np.array(times, dtype=np.float64), np.array(values, dtype=np.float64)


# ---------------------------------------------------------------------------------------------
# Evaluation
# ---------------------------------------------------------------------------------------------


@kernel
def _table_lookup(tau, offset, length, hold, table_time, table_value):
    """Interpolated table value at tau [s]; the end values outside the table."""
    first = offset
    last = offset + length - 1
    if tau <= table_time[first]:
        return table_value[first]
    if tau >= table_time[last]:
        return table_value[last]
    lo, hi = first, last  # table_time[lo] < tau < table_time[hi]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if table_time[mid] <= tau:
            lo = mid
        else:
            hi = mid
    if hold:
        return table_value[lo]
    fraction = (tau - table_time[lo]) / (table_time[hi] - table_time[lo])
    return table_value[lo] + fraction * (table_value[hi] - table_value[lo])


@kernel
def piece_value(t, pieces, i, table_time, table_value):
    """Value of encoded piece i (row i of pieces) at time t [s], in SI units."""
    kind = int(pieces[i, COL_TYPE])
    tau = t - pieces[i, COL_START]
    A = pieces[i, COL_AMPLITUDE]
    d = pieces[i, COL_DURATION]
    if kind == TABLE:
        return A * _table_lookup(
            tau,
            int(pieces[i, COL_P0]),
            int(pieces[i, COL_P1]),
            pieces[i, COL_P2] != 0.0,
            table_time,
            table_value,
        )
    if tau < 0.0:
        return 0.0
    if kind == STEP:
        return A
    if kind == BLOCK:
        return A if tau < d else 0.0
    if kind == DOUBLET:
        if tau < d:
            return A
        return -A if tau < 2.0 * d else 0.0
    if kind == S3211:
        if tau < 3.0 * d:
            return A
        if tau < 5.0 * d:
            return -A
        if tau < 6.0 * d:
            return A
        return -A if tau < 7.0 * d else 0.0
    if kind == RAMP:
        return A if tau >= d else A * tau / d
    if kind == SINE:
        if tau >= d:
            return 0.0
        return A * math.sin(2.0 * math.pi * pieces[i, COL_P0] * tau + pieces[i, COL_P1])
    if kind == CHIRP:
        if tau >= d:
            return 0.0
        return A * math.sin(
            _chirp_phase(tau, d, pieces[i, COL_P0], pieces[i, COL_P1], pieces[i, COL_P2])
        )
    if kind == RATE_LIMITED_STEP:
        reached = pieces[i, COL_P0] * tau
        return A if reached >= abs(A) else math.copysign(reached, A)
    return 0.0


@kernel
def _chirp_phase(tau, d, f0, f1, logarithmic):
    """Phase [rad] of a sweep from f0 to f1 [Hz] over d [s], at tau [s] after its start."""
    if logarithmic == 0.0:
        return 2.0 * math.pi * (f0 * tau + 0.5 * (f1 - f0) * tau * tau / d)
    k = f1 / f0
    if abs(k - 1.0) < 1e-12:
        return 2.0 * math.pi * f0 * tau
    return 2.0 * math.pi * f0 * d * (k ** (tau / d) - 1.0) / math.log(k)


@inline_kernel
def pilot_inputs(t, pieces, table_time, table_value, du):
    """Add the value of every piece at time t [s] to du (6,), by channel (du zeroed by caller).

    Inlined into the derivative: a compiled call with array arguments costs about 50 ns, as
    much as evaluating a piece."""
    for i in range(pieces.shape[0]):
        du[int(pieces[i, COL_CHANNEL])] += piece_value(t, pieces, i, table_time, table_value)


def inputs_at(encoded: EncodedInputs, t: float) -> np.ndarray:
    """Input increments (6,) at time t [s], through the kernel."""
    du = np.zeros(6)
    pilot_inputs(float(t), encoded.pieces, encoded.table_time, encoded.table_value, du)
    return du


def evaluate_inputs(encoded: EncodedInputs, times: np.ndarray) -> np.ndarray:
    """Input increments (len(times), 6) [rad, rpm, inHg], vectorised with numpy.

    An independent implementation of the kernel, for tests and plotting.
    """
    times = np.asarray(times, dtype=np.float64)
    result = np.zeros((times.size, 6))
    for row in encoded.pieces:
        result[:, int(row[COL_CHANNEL])] += _piece_values(row, times, encoded)
    return result


def _piece_values(row: np.ndarray, times: np.ndarray, encoded: EncodedInputs) -> np.ndarray:
    kind = int(row[COL_TYPE])
    tau = times - row[COL_START]
    A, d = row[COL_AMPLITUDE], row[COL_DURATION]
    on = tau >= 0.0
    if kind == TABLE:
        offset, length = int(row[COL_P0]), int(row[COL_P1])
        tt = encoded.table_time[offset : offset + length]
        tv = encoded.table_value[offset : offset + length]
        if row[COL_P2] == 0.0:
            return A * np.interp(tau, tt, tv)
        index = np.clip(np.searchsorted(tt, tau, side="right") - 1, 0, length - 1)
        return A * tv[index]
    if kind == STEP:
        return np.where(on, A, 0.0)
    if kind == BLOCK:
        return np.where(on & (tau < d), A, 0.0)
    if kind in (DOUBLET, S3211):
        edges = [0.0, 1.0, 2.0] if kind == DOUBLET else [0.0, 3.0, 5.0, 6.0, 7.0]
        out = np.zeros_like(tau)
        for j in range(len(edges) - 1):
            inside = (tau >= edges[j] * d) & (tau < edges[j + 1] * d)
            out[inside] = A if j % 2 == 0 else -A
        return out
    if kind == RAMP:
        return np.where(on, A * np.clip(tau / d, 0.0, 1.0), 0.0)
    if kind == SINE:
        return np.where(
            on & (tau < d), A * np.sin(2.0 * np.pi * row[COL_P0] * tau + row[COL_P1]), 0.0
        )
    if kind == CHIRP:
        f0, f1 = row[COL_P0], row[COL_P1]
        s = np.clip(tau, 0.0, d)
        if row[COL_P2] == 0.0:
            phase = 2.0 * np.pi * (f0 * s + 0.5 * (f1 - f0) * s**2 / d)
        elif abs(f1 / f0 - 1.0) < 1e-12:
            phase = 2.0 * np.pi * f0 * s
        else:
            k = f1 / f0
            phase = 2.0 * np.pi * f0 * d * (k ** (s / d) - 1.0) / np.log(k)
        return np.where(on & (tau < d), A * np.sin(phase), 0.0)
    if kind == RATE_LIMITED_STEP:
        reached = np.maximum(row[COL_P0] * tau, 0.0)
        return np.where(reached >= abs(A), A, np.copysign(reached, A))
    raise ValueError(f"unknown piece type code {kind}")
