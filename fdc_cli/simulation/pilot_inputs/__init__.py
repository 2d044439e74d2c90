"""Pilot input signals: the `inputs:` section of a scenario and its compiled evaluation.

    schema.py    the piece models and InputsSection (what a scenario may say)
    encoding.py  the piece row layout and encode_inputs (section + tables read -> rows)
    kernel.py    piece_value / pilot_inputs, evaluated inside the compiled loop
    twin.py      evaluate_inputs, the numpy twin of the kernel (tests, plots)

The piece models themselves are in schema.py (PIECE_MODELS lists them). Table files are read
at the edge (fdc_cli.formats.input_tables.read_input_tables) and handed to encode_inputs as
arrays.
"""

from .encoding import (
    COL_AMPLITUDE,
    COL_CHANNEL,
    COL_DURATION,
    COL_START,
    COL_TYPE,
    KIND_CODES,
    N_COLUMNS,
    PARAMETER_COLUMNS,
    PARAMETERS,
    ROW,
    TYPE_CODES,
    EncodedInputs,
    Tables,
    column,
    encode_inputs,
    encode_pieces,
)
from .kernel import inputs_at, piece_value, pilot_inputs
from .schema import (
    ALL_CHANNELS,
    CHANNEL_UNITS,
    CHANNELS,
    PIECE_KINDS,
    PIECE_MODELS,
    PIECE_TYPES,
    SURFACE_CHANNELS,
    InputPiece,
    InputsSection,
    validate_channel_inputs,
)
from .twin import evaluate_inputs

__all__ = [
    "ALL_CHANNELS",
    "CHANNELS",
    "CHANNEL_UNITS",
    "COL_AMPLITUDE",
    "COL_CHANNEL",
    "COL_DURATION",
    "COL_START",
    "COL_TYPE",
    "KIND_CODES",
    "N_COLUMNS",
    "PARAMETERS",
    "PARAMETER_COLUMNS",
    "PIECE_KINDS",
    "PIECE_MODELS",
    "PIECE_TYPES",
    "ROW",
    "SURFACE_CHANNELS",
    "TYPE_CODES",
    "EncodedInputs",
    "InputPiece",
    "InputsSection",
    "Tables",
    "column",
    "encode_inputs",
    "encode_pieces",
    "evaluate_inputs",
    "inputs_at",
    "piece_value",
    "pilot_inputs",
    "validate_channel_inputs",
]
