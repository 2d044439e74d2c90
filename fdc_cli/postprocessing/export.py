"""Export of recorded signals to CSV and JSON (and reading the CSV back).

CSV (`to_csv`): one column per signal named 'group/name', after 'time' (and, for an ensemble,
a first column 'member': one block of rows per member). The units are either a second row
(units="row", the default: 's', 'm/s', …) or part of the headers (units="header":
'time [s]', 'states/V [m/s]'). Numbers are written with the shortest text that reads back to
the same float64 (Python's repr), so the export round-trips exactly; NaN (an ensemble member
after its stop time) is written as 'nan'.

JSON (`to_json_data`): {"format": "fdc-export/1", "members", "time", "metadata",
"signals": {name: {"units", "description", "values"}}} where the values of an ensemble are a
list per member; NaN becomes null.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

EXPORT_FORMAT = "fdc-export/1"
UNIT_STYLES = ("row", "header")


def _selection(results, signals, time_window):
    from .selection import select_signals, time_mask

    names = results.signal_names() if signals is None else select_signals(results, signals)
    return names, time_mask(results.time, time_window)


def _text(value: float) -> str:
    return repr(value) if math.isfinite(value) else ("nan" if value != value else repr(value))


def to_csv(
    results,
    signals: Sequence[str] | None = None,
    *,
    units: str = "row",
    time_window=None,
) -> str:
    """The signals (names or globs; default all) as CSV text; see the module docstring."""
    if units not in UNIT_STYLES:
        raise ValueError(f"units {units!r}: expected one of {', '.join(UNIT_STYLES)}")
    names, mask = _selection(results, signals, time_window)
    t = results.time[mask]
    ensemble = results.members is not None
    columns = (["member"] if ensemble else []) + ["time", *names]
    unit_list = ([""] if ensemble else []) + ["s"] + [results.units_of(n) for n in names]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    if units == "header":
        writer.writerow([f"{c} [{u}]" if u else c for c, u in zip(columns, unit_list)])
    else:
        writer.writerow(columns)
        writer.writerow(unit_list)
    data = [np.asarray(results[n], dtype=float)[..., mask] for n in names]
    if not ensemble:
        table = np.column_stack([t, *data]) if data else t[:, None]
        for row in table.tolist():
            buffer.write(",".join(_text(v) for v in row) + "\n")
    else:
        for m in range(results.members):
            table = np.column_stack([t, *(d[m] for d in data)]) if data else t[:, None]
            for row in table.tolist():
                buffer.write(f"{m}," + ",".join(_text(v) for v in row) + "\n")
    return buffer.getvalue()


def _jsonable(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    return value


def to_json_data(
    results,
    signals: Sequence[str] | None = None,
    *,
    time_window=None,
    metadata: bool = True,
) -> dict:
    """The signals (names or globs; default all) as a JSON-ready dict."""
    names, mask = _selection(results, signals, time_window)
    data: dict[str, Any] = {
        "format": EXPORT_FORMAT,
        "members": results.members,
        "time": _jsonable(results.time[mask]),
    }
    if metadata:
        data["metadata"] = _jsonable(dict(results.metadata))
        data["trim"] = _jsonable(dict(results.trim))
    data["signals"] = {
        name: {
            "units": results.units_of(name),
            "description": results.description_of(name),
            "values": _jsonable(np.asarray(results[name], dtype=float)[..., mask]),
        }
        for name in names
    }
    return data


@dataclass
class Table:
    """Signals read back from an exported CSV file."""

    time: np.ndarray
    signals: dict[str, np.ndarray]
    units: dict[str, str] = field(default_factory=dict)
    members: int | None = None


def _split_header(cell: str) -> tuple[str, str]:
    cell = cell.strip()
    if cell.endswith("]") and " [" in cell:
        name, _, unit = cell[:-1].rpartition(" [")
        return name, unit
    return cell, ""


def read_csv(source: str | Path) -> Table:
    """Read a CSV written by to_csv (a path, or the text itself when it contains newlines)."""
    text = source if isinstance(source, str) and "\n" in source else Path(source).read_text()
    rows = list(csv.reader(io.StringIO(text)))
    header = [_split_header(c) for c in rows[0]]
    names = [n for n, _ in header]
    units = {n: u for n, u in header}
    body = rows[1:]
    time_col = names.index("time")
    if body and body[0] and body[0][time_col].strip() == "s":
        units = dict(zip(names, body[0]))
        body = body[1:]
    values = np.array([[float(v) for v in row] for row in body if row], dtype=float)
    if values.size == 0:
        values = np.zeros((0, len(names)))
    ensemble = names[0] == "member"
    if not ensemble:
        signals = {n: values[:, k] for k, n in enumerate(names) if n != "time"}
        return Table(values[:, time_col], signals, units, None)
    member = values[:, 0].astype(int)
    count = int(member.max()) + 1 if len(member) else 0
    per = len(member) // max(count, 1)
    time = values[:per, time_col]
    signals = {
        n: values[:, k].reshape(count, per)
        for k, n in enumerate(names)
        if n not in ("time", "member")
    }
    return Table(time, signals, {n: u for n, u in units.items() if n != "member"}, count)


__all__ = ["EXPORT_FORMAT", "UNIT_STYLES", "Table", "read_csv", "to_csv", "to_json_data"]
