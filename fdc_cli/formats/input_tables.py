"""Input tables of pilot-input `table` pieces, read from their CSV files."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputFileError, Problem
from ..simulation.pilot_inputs import CHANNELS, TableInput, read_table_csv


def read_input_tables(section, base_dir: str | Path, source: str = "") -> dict:
    """(time, value as in the file) of every table file an InputsSection names, keyed by
    the `file` as written; relative to base_dir."""
    tables: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for channel in CHANNELS:
        for index, piece in enumerate(getattr(section, channel)):
            if not isinstance(piece, TableInput) or piece.file is None or piece.file in tables:
                continue
            path = Path(piece.file)
            if not path.is_absolute():
                path = Path(base_dir) / path
            if not path.is_file():
                field = f"inputs.{channel}.{index}.file" if source else ""
                raise InputFileError(
                    [Problem(source or str(path), field, f"table file not found: {path}")]
                )
            tables[piece.file] = read_table_csv(path)
    return tables
