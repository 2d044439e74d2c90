"""Summary tables of a batch or campaign: one row per run.

Columns: id, scenario, member, seed, status, exit_code, wall_time, simulated_time,
stop_reason, checks_failed, failed_checks, message, file; then `param.<path>` (campaign
parameters), the figures and metrics by name, and per check `check.<name>` (PASS / FAIL /
ERROR) with `check.<name>.value` (the measured value).

    rows = summary_rows(records)
    write_summary(records, "summary.csv")    # .csv or .json (by the suffix), or .h5
    read_summary_h5("summary.h5")            # {column: array}, attributes
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

from ..errors import InputFileError, Problem

BASE_COLUMNS = ("id", "scenario", "member", "seed", "status", "exit_code", "wall_time",
                "simulated_time", "stop_reason", "checks_failed", "failed_checks", "message",
                "file")  # fmt: skip
SUMMARY_FORMAT = "fdc-summary/1"


def summary_rows(records: list[dict]) -> tuple[list[str], list[dict]]:
    """(columns, rows) of the records, in the order given."""
    params, figures, checks = [], [], []
    for record in records:
        for key in record.get("parameters") or {}:
            if f"param.{key}" not in params:
                params.append(f"param.{key}")
        for key in record.get("figures") or {}:
            if key not in figures:
                figures.append(key)
        for outcome in record.get("checks") or []:
            if f"check.{outcome['name']}" not in checks:
                checks.append(f"check.{outcome['name']}")
    base = [c for c in BASE_COLUMNS if c == "failed_checks" or any(c in r for r in records)]
    columns = [*base, *params, *figures]
    for name in checks:
        columns += [name, f"{name}.value"]
    rows = []
    for record in records:
        row = {key: record.get(key) for key in base}
        row["failed_checks"] = ", ".join(
            o["name"] for o in record.get("checks") or [] if not o["passed"]
        )
        row["message"] = (record.get("message") or "").splitlines()[0] if record.get(
            "message") else ""  # fmt: skip
        for key, value in (record.get("parameters") or {}).items():
            row[f"param.{key}"] = value
        for key, value in (record.get("figures") or {}).items():
            row[key] = value
        for outcome in record.get("checks") or []:
            name = f"check.{outcome['name']}"
            row[name] = "ERROR" if outcome.get("error") else "PASS" if outcome["passed"] else "FAIL"
            row[f"{name}.value"] = outcome.get("value")
        rows.append(row)
    return columns, rows


def _plain(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def summary_csv(records: list[dict]) -> str:
    columns, rows = summary_rows(records)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, columns, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: "" if row.get(k) is None else _csv_value(row.get(k)) for k in columns})
    return buffer.getvalue()


def _csv_value(value):
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else "nan"
    return value


def summary_json(records: list[dict], info: dict | None = None) -> str:
    """The summary as a JSON text (summary_data)."""
    return json.dumps(summary_data(records, info), indent=1, default=str) + "\n"


def summary_data(records: list[dict], info: dict | None = None) -> dict:
    """The summary's JSON layout: format, info, counts, columns, runs (one row each, the
    summary table's columns) and the full records."""
    columns, rows = summary_rows(records)
    counts: dict[str, int] = {}
    for record in records:
        counts[record["status"]] = counts.get(record["status"], 0) + 1
    data = {
        "format": SUMMARY_FORMAT,
        **(info or {}),
        "counts": counts,
        "columns": columns,
        "runs": [{k: _plain(row.get(k)) for k in columns} for row in rows],
        "records": records,
    }
    return data


def write_summary(records: list[dict], path: str | Path, info: dict | None = None) -> None:
    """Write the summary as CSV, JSON or HDF5, by the file's suffix."""
    from ..errors import UsageError
    from ..formats.files import write_text_atomic

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        write_text_atomic(path, summary_csv(records))
    elif suffix == ".json":
        write_text_atomic(path, summary_json(records, info))
    elif suffix in (".h5", ".hdf5"):
        write_summary_h5(records, path, info)
    else:
        raise UsageError(f"summary file {path}: use a .csv, .json or .h5 name")


def write_summary_h5(records: list[dict], path: str | Path, info: dict | None = None) -> None:
    """The summary as HDF5: /runs/<column> datasets (float64 or UTF-8 strings), one row per run;
    root attributes format, counts and the `info` (campaign name, seed, file text)."""
    import h5py
    import numpy as np

    from ..formats.files import new_hdf5_file

    columns, rows = summary_rows(records)
    with new_hdf5_file(path, 64 * len(rows) * len(columns)) as f:
        f.attrs["format"] = SUMMARY_FORMAT
        for key, value in (info or {}).items():
            f.attrs[key] = value if isinstance(value, (str, int, float)) else json.dumps(value)
        f.attrs["columns"] = json.dumps(columns)
        group = f.create_group("runs")
        for column in columns:
            values = [row.get(column) for row in rows]
            if all(
                v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))
                for v in values
            ) and any(v is not None for v in values):
                data = np.array([np.nan if v is None else float(v) for v in values])
                group.create_dataset(column, data=data)
            else:
                text = ["" if v is None else str(v) for v in values]
                group.create_dataset(column, data=text, dtype=h5py.string_dtype())


def read_summary_h5(path: str | Path, *, guard: bool = True) -> tuple[dict, dict]:
    """({column: numpy array}, root attributes) of an HDF5 summary; guard: read it first in
    a child process with a time limit (a damaged file can make the HDF5 library loop)."""
    import h5py

    from ..errors import InputFileError, Problem

    if guard:
        from ..formats.hdf5_guard import check_readable

        check_readable(path, lambda: read_summary_h5(path, guard=False), "summary file")

    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != SUMMARY_FORMAT:
                raise InputFileError([Problem(str(path), "", "not an fdc summary file")])
            columns = json.loads(f.attrs["columns"])
            data = {}
            for column in columns:
                ds = f["runs"][column]
                data[column] = ds.asstr()[:] if ds.dtype.kind == "O" else ds[:]
            return data, dict(f.attrs)
    except OSError as exc:
        raise InputFileError([Problem(str(path), "", f"cannot read: {exc}")]) from None


def format_table(records: list[dict], width: int = 100) -> str:
    """A readable table of the runs (id, status, wall time, checks, message)."""
    if not records:
        return "no runs"
    name_width = min(40, max(len(str(r["id"])) for r in records))
    lines = [f"{'run':<{name_width}}  {'status':<11} {'wall s':>7}  checks  message"]
    for r in records:
        checks = r.get("checks") or []
        passed = sum(o["passed"] for o in checks)
        check_text = f"{passed}/{len(checks)}" if checks else "-"
        message = (r.get("message") or "").splitlines()[0] if r.get("message") else ""
        line = (
            f"{str(r['id'])[:name_width]:<{name_width}}  {r['status']:<11} "
            f"{float(r.get('wall_time') or 0):7.2f}  {check_text:>6}  {message}"
        )
        lines.append(line[: width + 200])
    return "\n".join(lines)


def counts_line(records: list[dict]) -> str:
    counts: dict[str, int] = {}
    for record in records:
        counts[record["status"]] = counts.get(record["status"], 0) + 1
    parts = ", ".join(f"{n} {status}" for status, n in sorted(counts.items()))
    return f"{len(records)} runs: {parts}"


def read_summary_columns(path: str) -> dict:
    """Columns (name -> list of numbers, NaN where not numeric) of a summary .h5 or .csv."""
    path = str(path)
    if path.endswith((".h5", ".hdf5")):
        return read_summary_h5(path)[0]
    with open(path, newline="", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        raise InputFileError([Problem(path, "", "empty summary")])

    def number(text):
        try:
            return float(text)
        except ValueError:
            return float("nan")

    return {k: [number(r[k]) for r in rows] for k in rows[0]}
