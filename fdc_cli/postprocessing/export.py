"""Export of recorded signals to CSV and JSON (and reading the CSV back); MAT, netCDF and
Parquet files are written by export_files.py from the same `columns`.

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


@dataclass
class Column:
    """One exported signal: its name ('group/name'), units, description and values ((n,), or
    (members, n) for an ensemble), after the time window and the optional degree conversion."""

    name: str
    units: str
    description: str
    values: np.ndarray


def columns(results, signals=None, *, time_window=None, deg: bool = False):
    """(time [s], [Column]) of the signals (names or globs; default all). With deg=True the
    angles (rad, rad/s, rad/s^2, 1/rad) are converted to degrees and labelled so."""
    from .selection import display_units

    names, mask = _selection(results, signals, time_window)
    out = []
    for name in names:
        units, factor = display_units(results.units_of(name), deg)
        values = np.asarray(results[name], dtype=float)[..., mask]
        out.append(Column(name, units, results.description_of(name), values * factor))
    return results.time[mask], out


def _text(value: float) -> str:
    return repr(value) if math.isfinite(value) else ("nan" if value != value else repr(value))


def to_csv(
    results,
    signals: Sequence[str] | None = None,
    *,
    units: str = "row",
    time_window=None,
    deg: bool = False,
) -> str:
    """The signals (names or globs; default all) as CSV text; see the module docstring."""
    if units not in UNIT_STYLES:
        raise ValueError(f"units {units!r}: expected one of {', '.join(UNIT_STYLES)}")
    t, selected = columns(results, signals, time_window=time_window, deg=deg)
    ensemble = results.members is not None
    headers = (["member"] if ensemble else []) + ["time", *(c.name for c in selected)]
    unit_list = ([""] if ensemble else []) + ["s"] + [c.units for c in selected]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    if units == "header":
        writer.writerow([f"{c} [{u}]" if u else c for c, u in zip(headers, unit_list)])
    else:
        writer.writerow(headers)
        writer.writerow(unit_list)
    data = [c.values for c in selected]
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
    deg: bool = False,
) -> dict:
    """The signals (names or globs; default all) as a JSON-ready dict."""
    t, selected = columns(results, signals, time_window=time_window, deg=deg)
    data: dict[str, Any] = {
        "format": EXPORT_FORMAT,
        "members": results.members,
        "time": _jsonable(t),
    }
    if metadata:
        data["metadata"] = _jsonable(dict(results.metadata))
        data["trim"] = _jsonable(dict(results.trim))
    data["signals"] = {
        c.name: {"units": c.units, "description": c.description, "values": _jsonable(c.values)}
        for c in selected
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


__all__ = [
    "EXPORT_FORMAT",
    "UNIT_STYLES",
    "Column",
    "Table",
    "columns",
    "read_csv",
    "to_csv",
    "to_json_data",
]
