"""Input tables of a scenario: the CSV files its `table` pilot-input pieces name.

Read at the edge, before the simulation: `read_input_tables(section, base_dir, source)` reads
every table file of an inputs section into arrays that
fdc_cli.simulation.pilot_inputs.encode_inputs takes. A CSV table has two columns, time [s]
and value; a header row and '#' comment lines are allowed. Every problem names the file and
line. Only files named .csv or .txt of at most MAX_BYTES are read, and a problem never quotes
the file's content (a scenario may name any file).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from ..errors import InputFileError, Problem
from ..simulation.pilot_inputs import ALL_CHANNELS, InputsSection

SUFFIXES = (".csv", ".txt")
MAX_BYTES = 64 * 2**20  # 64 MiB: millions of rows
MAX_PROBLEMS = 5  # per file; then one line says how many more


def read_input_tables(
    section: InputsSection, base_dir: str | Path, source: str = ""
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(time [s], value) arrays of every table file the section names, keyed by the `file`
    string as written; relative paths are relative to `base_dir`.

    `source` (the scenario file) is named in the message when a table file is missing; problems
    inside a CSV file name the CSV file and line. Values are as in the file (a piece's
    `file_value_deg` is applied when encoding). Raises InputFileError listing every problem.
    """
    base_dir = Path(base_dir)
    tables: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    problems: list[Problem] = []
    seen: set[str] = set()
    for channel in ALL_CHANNELS:
        for index, piece in enumerate(getattr(section, channel)):
            name = getattr(piece, "file", None)
            if name is None or name in seen:
                continue
            seen.add(name)
            path = Path(name) if Path(name).is_absolute() else base_dir / name
            refused = _refused(path)
            if refused:
                field = f"inputs.{channel}[{index}].file" if source else ""
                problems.append(Problem(source or str(path), field, refused))
                continue
            try:
                tables[name] = read_table_csv(path)
            except InputFileError as exc:
                problems += exc.problems
    if problems:
        raise InputFileError(problems)
    return tables


def _refused(path: Path) -> str:
    """Why a table file is not read ('' when it is)."""
    if path.suffix.lower() not in SUFFIXES:
        return (
            f"table file {path}: a table is a CSV file named .csv or .txt "
            f"(got {path.suffix or 'no extension'!r})"
        )
    if not path.is_file():
        return f"table file not found: {path}"
    if path.stat().st_size > MAX_BYTES:
        return f"table file {path} is larger than {MAX_BYTES // 2**20} MiB"
    return ""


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
                    column = next(k for k, cell in enumerate(cells, 1) if not _is_number(cell))
                    problems.append(
                        Problem(str(path), "", f"column {column} is not a number", line)
                    )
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
    except OSError as exc:
        raise InputFileError([Problem(str(path), "", f"cannot be read ({exc})")]) from None
    except (UnicodeDecodeError, csv.Error):
        raise InputFileError(
            [Problem(str(path), "", "cannot be read: not a UTF-8 text CSV file")]
        ) from None
    if len(problems) > MAX_PROBLEMS:
        more = len(problems) - MAX_PROBLEMS
        summary = f"and {more} more problems: is it a table of time, value?"
        problems = [*problems[:MAX_PROBLEMS], Problem(str(path), "", summary)]
    if not problems and not times:
        problems.append(Problem(str(path), "", "no data rows (expected lines 'time,value')"))
    if problems:
        raise InputFileError(problems)
    return np.array(times, dtype=np.float64), np.array(values, dtype=np.float64)


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True
