"""Encoding an inputs section into the float64 piece rows the compiled loop evaluates.

Each piece becomes one row laid out by `ROW`: the channel (its place in CHANNELS), the type
code (the piece type's place in PIECE_KINDS), start [s], amplitude (SI), duration [s], then
the parameters of its type, named in `PARAMETERS`:

    type               amplitude        duration               parameters
    step               A                -                      -
    block / pulse      A                length                 -
    doublet            A                each half              -
    3211               A                unit duration Δt       -
    ramp               A (final value)  rise time              -
    sine               A                length (inf: no end)   frequency_hz, phase [rad]
    chirp              A                length                 f0_hz, f1_hz, logarithmic (0/1)
    rate_limited_step  A (final value)  -                      rate [SI unit/s]
    table              scale (1.0)      -                      offset, length, hold (0/1)
    sine_sweep         A                length T               f_min_hz, f_max_hz, fade_in [s],
                                                               fade_out [s]

Table points live in the flat arrays `table_time`, `table_value`; a table row holds the offset
and length of its points. A table's start column (0.0) shifts it in time and its amplitude
column scales it, so that ensembles can vary those like any other piece.

Ensembles: `EncodedInputs.for_members(N)` gives an (N, n_pieces, N_COLUMNS) copy, and
`EncodedInputs.locate(channel, index, field)` the row, column and factor to SI of a scenario
field such as `inputs.deltae[0].amplitude_deg`; set `member_pieces[:, row, column] = values *
factor`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ...errors import UsageError
from ...layout import Layout
from ...units import DEG
from .schema import (
    ALL_CHANNELS,
    CHANNELS,
    KIND_OF,
    MODEL_OF,
    PIECE_KINDS,
    SURFACE_CHANNELS,
    BlockInput,
    ChirpInput,
    DoubletInput,
    Input3211,
    InputsSection,
    RampInput,
    RateLimitedStepInput,
    SineInput,
    SineSweepInput,
    TableInput,
)

#: type code (column "type") of every piece type
KIND_CODES = {kind: code for code, kind in enumerate(PIECE_KINDS)}
#: type code of every accepted `type` value (aliases included)
TYPE_CODES = {name: KIND_CODES[kind] for name, kind in KIND_OF.items()}

#: the parameter columns of each piece type that has any, by name (units: module docstring)
PARAMETERS = {
    "sine": ("frequency_hz", "phase"),
    "chirp": ("f0_hz", "f1_hz", "logarithmic"),
    "rate_limited_step": ("rate",),
    "table": ("offset", "length", "hold"),
    "sine_sweep": ("f_min_hz", "f_max_hz", "fade_in", "fade_out"),
}
_COMMON = ("channel", "type", "start", "amplitude", "duration")
#: one piece row: the columns of every type, then room for the parameters of the widest type
ROW = Layout(*_COMMON, ("parameters", max(len(names) for names in PARAMETERS.values())))
#: the parameter columns of each piece type, at their place in the row
PARAMETER_COLUMNS = {
    kind: Layout(*names, start=ROW.offset("parameters")) for kind, names in PARAMETERS.items()
}
COL_CHANNEL = ROW.offset("channel")
COL_TYPE = ROW.offset("type")
COL_START = ROW.offset("start")
COL_AMPLITUDE = ROW.offset("amplitude")
COL_DURATION = ROW.offset("duration")
N_COLUMNS = ROW.size

#: scenario fields that set the duration column
_DURATION_FIELDS = ("duration", "half_duration", "unit_duration")


def column(kind: str, name: str) -> int:
    """Column of a named value in the row of a piece of type `kind` (aliases allowed)."""
    if name in ROW:
        return ROW.offset(name)
    kind = KIND_OF.get(kind, kind)
    if kind not in PARAMETER_COLUMNS:
        raise KeyError(f"piece type {kind!r} has no parameter {name!r}")
    return PARAMETER_COLUMNS[kind].offset(name)


def _variable_fields(kind: str, surface: bool) -> dict[str, tuple[int, float]]:
    """Numeric scenario fields of a piece type that set one column: field -> (column, factor
    to SI). Degree fields only on control-surface channels (a phase is in degrees anywhere)."""
    fields = MODEL_OF[kind].model_fields
    found = {}
    for name in ("start", "amplitude", "duration", *PARAMETERS.get(KIND_OF[kind], ())):
        plain = _DURATION_FIELDS if name == "duration" else (name,)
        candidates = [(field, 1.0) for field in plain]
        if surface or name == "phase":
            candidates += [(name + "_deg", DEG), (name + "_deg_s", DEG)]
        for field, factor in candidates:
            if field in fields:
                found[field] = (column(kind, name), factor)
    return found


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
        allowed = _variable_fields(self.kinds[row], channel in SURFACE_CHANNELS)
        if field not in allowed:
            raise KeyError(
                f"inputs.{channel}[{index}] ({self.kinds[row]}): {field!r} cannot "
                f"be varied (allowed: {', '.join(allowed) or 'none'})"
            )
        column_index, factor = allowed[field]
        return row, column_index, factor

    def with_value(self, row: int, column: int, value: float) -> EncodedInputs:
        """A copy with pieces[row, column] = value (SI)."""
        pieces = self.pieces.copy()
        pieces[row, column] = value
        return EncodedInputs(pieces, self.table_time, self.table_value, self.labels, self.kinds)

    def for_members(self, members: int) -> np.ndarray:
        """(members, n_pieces, N_COLUMNS) copy of the rows, one set per ensemble member."""
        return np.repeat(self.pieces[np.newaxis], members, axis=0)


Tables = Mapping[str, tuple[np.ndarray, np.ndarray]]


def encode_inputs(
    section: InputsSection,
    tables: Tables | None = None,
    inputs: tuple[str, ...] = CHANNELS,
    aircraft: str = "the Beaver",
) -> EncodedInputs:
    """Compile the inputs into piece rows and flat table arrays.

    `tables` maps the `file` of each table piece, exactly as written in the scenario, to its
    (time [s], value) arrays as read from the file (fdc_cli.formats.input_tables); values in
    degrees (`file_value_deg`) are converted here. A file missing from `tables` is a
    UsageError. `inputs`: the aircraft's input vector (a row's channel is the place of its
    input there; default the Beaver's); pieces on a channel it lacks are a UsageError.
    """
    lacking = [c for c in ALL_CHANNELS if c not in inputs and getattr(section, c)]
    if lacking:
        raise UsageError(
            "; ".join(f"inputs.{c}: {aircraft} has no input {c}" for c in lacking)
            + f" (its inputs: {', '.join(inputs)})"
        )
    channels = [(channel, getattr(section, channel)) for channel in inputs]
    return encode_pieces(channels, tables, "inputs")


def encode_pieces(
    channels: list[tuple[str, list]], tables: Tables | None = None, section: str = "inputs"
) -> EncodedInputs:
    """Compile named lists of pieces into rows; a row's channel is its list's place in
    `channels` (the inputs' CHANNELS, or a controller's references)."""
    tables = {} if tables is None else tables
    rows: list[np.ndarray] = []
    labels: list[tuple[str, int]] = []
    kinds: list[str] = []
    times: list[np.ndarray] = []
    values: list[np.ndarray] = []
    offset = 0
    for channel_index, (channel, channel_pieces) in enumerate(channels):
        for index, piece in enumerate(channel_pieces):
            if isinstance(piece, TableInput):
                t, v = _table_points(piece, tables, f"{section}.{channel}[{index}]")
                named = {"start": 0.0, "amplitude": 1.0, "offset": offset, "length": len(t)}
                named["hold"] = 1.0 if piece.interpolation == "hold" else 0.0
                times.append(t)
                values.append(v)
                offset += len(t)
            else:
                named = _named_values(piece)
            row = np.zeros(N_COLUMNS)
            row[COL_CHANNEL] = channel_index
            row[COL_TYPE] = TYPE_CODES[piece.type]
            for name, value in named.items():
                row[column(piece.type, name)] = value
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


def _named_values(piece) -> dict[str, float]:
    """SI value of each named column of a piece other than a table."""
    named = {"start": piece.start, "amplitude": piece.amplitude_si}
    if isinstance(piece, (BlockInput, RampInput, ChirpInput, SineSweepInput)):
        named["duration"] = piece.duration
    elif isinstance(piece, DoubletInput):
        named["duration"] = piece.half_duration
    elif isinstance(piece, Input3211):
        named["duration"] = piece.unit_duration
    elif isinstance(piece, SineInput):
        named["duration"] = math.inf if piece.duration is None else piece.duration
        named["frequency_hz"] = piece.frequency_hz
        named["phase"] = piece.phase_deg * DEG
    elif isinstance(piece, RateLimitedStepInput):
        named["rate"] = piece.rate if piece.rate is not None else piece.rate_deg_s * DEG
    if isinstance(piece, ChirpInput):
        named["f0_hz"], named["f1_hz"] = piece.f0_hz, piece.f1_hz
        named["logarithmic"] = 1.0 if piece.sweep == "logarithmic" else 0.0
    elif isinstance(piece, SineSweepInput):
        named["f_min_hz"], named["f_max_hz"] = piece.f_min_hz, piece.f_max_hz
        named["fade_in"], named["fade_out"] = piece.fade_in, piece.fade_out
    return named


def _table_points(piece: TableInput, tables: Tables, where: str):
    """Times [s] and SI values of a table, inline or from the tables read from files."""
    if piece.file is None:
        if piece.value is not None:
            return np.array(piece.time, float), np.array(piece.value, float)
        return np.array(piece.time, float), np.radians(np.array(piece.value_deg, float))
    if piece.file not in tables:
        read = ", ".join(repr(name) for name in tables) or "none"
        raise UsageError(
            f"{where}.file: the table file {piece.file!r} was not read (tables read: {read}); "
            "read them with fdc_cli.formats.input_tables.read_input_tables"
        )
    t, v = tables[piece.file]
    t, v = np.asarray(t, dtype=np.float64), np.asarray(v, dtype=np.float64)
    return t, (np.radians(v) if piece.file_value_deg else v)
