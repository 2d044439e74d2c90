"""HDF5 results files ("fdc-results/1"): writing and reading `Results`.

    write_results(results, "run.h5")       # compression=None (fastest), "gzip" or "lzf"
    res = read_results("run.h5")           # InputFileError when it is not an fdc results file

Layout (documented for plain h5py users in docs/hdf5-results.md):

    /                      attributes: format = "fdc-results/1", groups (signal groups in order),
                           every metadata key, json_attributes (keys stored as JSON text)
    /time                  (n,) [s], a dimension scale
    /member                (N,) member index, a dimension scale (ensembles only)
    /<group>/<name>        (n,) or (N, n) signal; attributes units, description; scales attached
    /trim                  attribute json (the whole trim); readable copies as attributes of
                           /trim and its subgroups (/trim/state, /trim/inputs, ...)

Files are written to a temporary file in the target folder and renamed into place at the end
(formats/files.py: never half-written; a write that fails is one message, exit status 2);
`fdc sim` writes the samples while the run goes (formats/results_file.py: chunked datasets
resizable along time).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from ..errors import InputFileError, Problem
from ..simulation.results import Results
from .results_file import AXES as _AXES
from .results_file import FORMAT, ResultsFile
from .results_file import ROOT_ATTRIBUTES as _ROOT_ATTRIBUTES


def write_results(results: Results, path: str | Path, compression: str | None = None) -> None:
    """Write `results` to `path` atomically; compression None (fastest), 'gzip' or 'lzf'."""
    with ResultsFile(path, _data_size(results), compression) as file:
        file.finish(results)


def _data_size(results: Results) -> int:
    """The bytes of the signals and the axes of every group (the bulk of the file)."""
    signals = sum(np.asarray(v).nbytes for group in results.groups.values() for v in group.values())
    axes = np.asarray(results.time).nbytes + 8 * (results.members or 0)
    return signals + axes * (1 + len(results.groups))


def holds_complete_results(path: str | Path) -> bool:
    """Whether `path` is a results file of a complete run (False when unreadable)."""
    try:
        with h5py.File(path, "r") as f:
            return f.attrs.get("format") == FORMAT and bool(f.attrs.get("complete", False))
    except (OSError, ValueError):
        return False


def _decode(value: Any) -> Any:
    """An attribute as read by h5py, as plain Python."""
    if isinstance(value, bytes):
        return value.decode("utf-8")
    if isinstance(value, np.ndarray):
        return [_decode(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return value.item()
    return value


def _problem(path: Path, message: str) -> InputFileError:
    return InputFileError([Problem(str(path), "", message)])


def read_results(path: str | Path, *, guard: bool = False) -> Results:
    """Read a results file; InputFileError for a missing, non-HDF5 or non-fdc file.

    guard: read it first in a child process with a time limit (formats/hdf5_guard.py), for
    files of unknown origin: a damaged file on which the HDF5 library would loop forever is
    then an InputFileError too."""
    path = Path(path)
    if guard and path.is_file():
        from .hdf5_guard import check_readable

        # the child reads the signals' values too, up to a size where that would cost time
        small = path.stat().st_size <= 256 * 2**20
        check_readable(path, lambda: _read_file(path, data=small), "results file")
    return _read_file(path)


def _read_file(path: Path, data: bool = True) -> Results:
    if not path.is_file():
        raise _problem(path, "file not found")
    try:
        is_hdf5 = h5py.is_hdf5(path)
    except OSError as exc:
        raise _problem(path, f"cannot be read ({exc})") from None
    if not is_hdf5:
        raise _problem(path, "not an HDF5 file (expected an fdc results file, fdc-results/1)")
    try:
        with h5py.File(path, "r") as f:
            return _read(f, path, data)
    except OSError as exc:
        raise _problem(path, f"cannot be read ({exc})") from None
    except (KeyError, RuntimeError, ValueError, TypeError) as exc:
        # h5py: a damaged object header, a bad checksum, a datatype numpy has no type for;
        # Results: signals whose shapes disagree
        raise _problem(path, f"damaged results file: {_reason(exc)}") from None


def _reason(exc: BaseException) -> str:
    text = exc.args[0] if isinstance(exc, KeyError) and exc.args else str(exc)
    return str(text)


def _json_attribute(path: Path, key: str, value):
    """An attribute stored as JSON text, decoded (InputFileError when it is not)."""
    if isinstance(value, bytes):
        value = value.decode("utf-8", errors="replace")
    if not isinstance(value, str):
        raise _problem(
            path,
            f"damaged results file: attribute {key!r} is listed in json_attributes but holds "
            f"no text (a {type(value).__name__})",
        )
    try:
        return json.loads(value)
    except json.JSONDecodeError as exc:
        raise _problem(
            path, f"damaged results file: attribute {key!r} is not valid JSON ({exc})"
        ) from None


def _read(f: h5py.File, path: Path, data: bool = True) -> Results:
    fmt = _decode(f.attrs.get("format"))
    if fmt is None:
        raise _problem(
            path,
            f"an HDF5 file but not an fdc results file (no 'format' "
            f"attribute; expected {FORMAT!r})",
        )
    if fmt != FORMAT:
        raise _problem(path, f"unsupported results format {fmt!r} (this fdc reads {FORMAT!r})")
    if "time" not in f:
        raise _problem(path, "damaged results file: no /time dataset")

    json_keys = set(_decode(f.attrs.get("json_attributes", [])))
    metadata = {}
    for key, value in f.attrs.items():
        if key in _ROOT_ATTRIBUTES:
            continue
        metadata[key] = _json_attribute(path, key, value) if key in json_keys else _decode(value)

    groups: dict[str, dict[str, np.ndarray]] = {g: {} for g in _decode(f.attrs.get("groups", []))}
    units: dict[str, dict[str, str]] = {}
    descriptions: dict[str, dict[str, str]] = {}

    def walk(group: h5py.Group, prefix: str) -> None:
        for name in group:
            if not prefix and name in ("time", "member", "trim"):
                continue
            where = f"/{prefix}/{name}" if prefix else f"/{name}"
            try:
                item = group[name]
            except (KeyError, OSError, RuntimeError) as exc:
                raise _problem(
                    path, f"damaged results file: {where} cannot be read ({_reason(exc)})"
                ) from None
            if isinstance(item, h5py.Group):
                walk(item, f"{prefix}/{name}" if prefix else name)
            elif prefix and not isinstance(item, h5py.Dataset):  # a named datatype, say
                raise _problem(path, f"damaged results file: {where} is not a signal dataset")
            elif prefix and not (name in _AXES and item.is_scale):  # a group's own axes
                values = item[()] if data else np.zeros(item.shape, item.dtype)
                groups.setdefault(prefix, {})[name] = values
                units.setdefault(prefix, {})[name] = _decode(item.attrs.get("units", ""))
                descriptions.setdefault(prefix, {})[name] = _decode(
                    item.attrs.get("description", "")
                )

    walk(f, "")
    has_trim = "trim" in f and "json" in f["trim"].attrs
    trim = _json_attribute(path, "/trim json", f["trim"].attrs["json"]) if has_trim else {}
    members = int(f["member"].shape[0]) if "member" in f else None
    try:
        return Results(f["time"][()], groups, members, units, descriptions, trim, metadata)
    except ValueError as exc:
        raise _problem(path, f"damaged results file: {exc}") from None
