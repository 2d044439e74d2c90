"""Writing results files ("fdc-results/1", docs/hdf5-results.md) that grow as the run goes.

    with ResultsFile("run.h5", size, compression="gzip") as sink:
        results = simulate(..., sink=sink)    # begin, then append after every chunk
        sink.finish(results)                  # the rest and the metadata; renamed into place

Every signal is a chunked dataset, resizable along time, that holds the samples computed
so far: an interrupted or stopped run's file ends at its last computed sample. The file is
built in a temporary file beside the target (in memory up to files.IN_MEMORY_LIMIT) and
renamed into place by `finish`, so readers never see a file being written; a run that ends
otherwise leaves nothing. SIGINT and SIGTERM wait until a chunk is written
(formats/interrupts.py). What a reader sees — groups, names, values, units attributes,
dimension scales, root metadata — is what `write_results` wrote before the file grew.
"""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from time import perf_counter
from typing import Any

import h5py
import numpy as np

from ..simulation.recording import RecordLayout
from ..simulation.results import Results, to_plain
from .files import (
    IN_MEMORY_LIMIT,
    check_free_space,
    put_in_place,
    replaced_atomically,
    temporary_beside,
    write_failure,
)
from .interrupts import deferred_signals

FORMAT = "fdc-results/1"
ROOT_ATTRIBUTES = ("format", "groups", "json_attributes")
AXES = ("time", "member")  # the dimension scales, at the root and in every group of signals
#: compression filters of `compression` (None: fastest, the largest file)
COMPRESSIONS = ("gzip", "lzf")
#: bytes of one chunk of a signal (members × samples)
CHUNK_BYTES = 64 * 2**10
#: the type and space of a text attribute as h5py's attrs[name] = str makes it (variable-length
#: UTF-8, scalar), for _text_attribute
_TEXT = h5py.h5t.py_create(h5py.string_dtype(), logical=True)
_SCALAR = h5py.h5s.create(h5py.h5s.SCALAR)


class ResultsFile:
    """A results file written while the run goes (a simulation.recording.RecordSink)."""

    def __init__(self, path: str | Path, size: int = 0, compression: str | None = None):
        """size: about the bytes of its data (small files are built in memory, large ones
        on disk, uncompressed ones after a check of the free space: OutputError before any
        work when they would not fit); compression: None, 'gzip' or 'lzf'."""
        if compression not in (None, *COMPRESSIONS):
            raise ValueError(f"compression {compression!r}: allowed None, gzip, lzf")
        self.path, self.size, self.compression = Path(path), size, compression
        self._image: io.BytesIO | None = None
        self._tmp: Path | None = None
        self.file: h5py.File | None = None
        self._members: int | None = None
        self._samples = 1  # expected samples of a complete run (sets the chunks)
        self._axes: list[h5py.Dataset] = []  # the time scales, root's and groups'
        self._scales: dict[str, tuple] = {}  # group name -> its (time, member) scales
        self._streamed: dict[tuple[str, str], h5py.Dataset] = {}
        self._rows = 0  # samples written
        self.write_time = 0.0  # [s] spent writing (the samples as they come, then the rest)

    def __enter__(self) -> ResultsFile:
        with deferred_signals():
            if self.size <= IN_MEMORY_LIMIT:
                self._image = io.BytesIO()
                self.file = h5py.File(self._image, "w", track_order=True)
                return self
            if self.compression is None:  # a compressed file's size is not known
                check_free_space(self.path, self.size)
            self._tmp = temporary_beside(self.path)
            try:
                self.file = h5py.File(self._tmp, "w", track_order=True)
            except OSError as exc:
                self._discard()
                raise write_failure(self.path, exc) from None
        return self

    def __exit__(self, *exc_info) -> None:
        with deferred_signals():
            self._discard()

    def _discard(self) -> None:
        """Close and remove what is not finished (nothing once `finish` has placed it)."""
        if self.file is not None:
            with suppress(OSError, RuntimeError):  # a file being torn down
                self.file.close()
            self.file = None
        if self._tmp is not None:
            self._tmp.unlink(missing_ok=True)
            self._tmp = None
        self._image = None

    # --- the run's samples as they come ------------------------------------------------------

    def begin(self, layout: RecordLayout) -> None:
        """Create the axes and an empty dataset for every recorded signal."""
        with deferred_signals(), self._failing_as_output_error():
            self._members, self._samples = layout.members, max(1, layout.samples)
            self._axes.append(self._new_axes(self.file)[0])
            groups: dict[str, h5py.Group] = {}
            for group_name, signal in layout.columns:
                if group_name not in groups:
                    groups[group_name] = _require_group(self.file, group_name)
                    self._axes.append(self._new_axes(groups[group_name])[0])
                dataset = self._new_signal(groups[group_name], signal.name, None)
                _describe(dataset, signal.units, signal.description,
                          signal.description or signal.name)  # fmt: skip
                self._streamed[(group_name, signal.name)] = dataset

    def append(self, time: np.ndarray, records: np.ndarray) -> None:
        """Write the next samples: time (n,) [s], records (N, n, columns) in layout order."""
        started = perf_counter()
        with deferred_signals(), self._failing_as_output_error():
            start, stop = self._rows, self._rows + len(time)
            for axis in self._axes:
                axis.resize((stop,))
                axis[start:stop] = time
            for k, dataset in enumerate(self._streamed.values()):
                if self._members is None:
                    dataset.resize((stop,))
                    dataset[start:stop] = records[0, :, k]
                else:
                    dataset.resize((self._members, stop))
                    dataset[:, start:stop] = records[:, :, k]
            self._rows = stop
            self.write_time += perf_counter() - started

    # --- the end -----------------------------------------------------------------------------

    def finish(self, results: Results, path: str | Path | None = None) -> None:
        """Complete the file with `results` (the samples not yet written, the groups added
        after the run, the metadata and the trim) and rename it onto `path` (default: the
        path it was opened for, in the same folder)."""
        _check_names(results)
        target = self.path if path is None else Path(path)
        started = perf_counter()
        with deferred_signals():
            with self._failing_as_output_error(target):
                self._complete(results)
                self.file.close()
                self.file = None
            if self._image is not None:
                with replaced_atomically(target) as tmp:
                    tmp.write_bytes(self._image.getbuffer())
                self._image = None
            else:
                tmp, self._tmp = self._tmp, None
                put_in_place(tmp, target)
            self.write_time += perf_counter() - started

    def _complete(self, results: Results) -> None:
        f = self.file
        self._members = results.members
        self._samples = max(self._samples, len(results.time))
        f.attrs["format"] = FORMAT
        f.attrs["groups"] = np.array(list(results.groups), dtype=h5py.string_dtype())
        as_json = _write_attributes(f.attrs, results.metadata)
        f.attrs["json_attributes"] = np.array(as_json, dtype=h5py.string_dtype())
        for axis in self._axes:
            axis.resize((len(results.time),))
            axis[...] = results.time
        if "time" not in f:
            self._new_axes(f, results.time)
        for group_name, signals in results.groups.items():
            group = _require_group(f, group_name)
            if signals and "time" not in group:
                self._new_axes(group, results.time)
            units = results.units.get(group_name, {})
            descriptions = results.descriptions.get(group_name, {})
            for name, values in signals.items():
                dataset = self._streamed.pop((group_name, name), None)
                if dataset is None:
                    dataset = self._new_signal(group, name, np.asarray(values))
                    text = descriptions.get(name, "")
                    _describe(dataset, units.get(name, ""), text, text or name)
                else:
                    dataset.resize(np.shape(values))
                    tail = np.asarray(values)[..., self._rows :]
                    if tail.size:
                        dataset[..., self._rows :] = tail
        for dataset in self._streamed.values():  # signals the results do not hold
            del f[dataset.name]
        if "autopilot" in f and "autopilot_mode_changes" in results.metadata:
            # the mode-change log next to the autopilot's signals (also in the root metadata)
            f["autopilot"].attrs["mode_changes"] = results.metadata["autopilot_mode_changes"]
        _write_trim(f, results.trim)

    # --- datasets ----------------------------------------------------------------------------

    def _chunks(self, members: int | None) -> tuple[int, ...]:
        """At most about CHUNK_BYTES of samples (all members of a span of time, up to 256),
        the spans dividing a complete run's samples evenly: a file holds whole chunks, and
        the last one is then almost full."""
        across = 1 if members is None else max(1, min(members, 256))
        most = max(16, CHUNK_BYTES // (8 * across))
        spans = -(-self._samples // most)
        rows = -(-self._samples // spans)
        return (rows,) if members is None else (across, rows)

    def _filters(self) -> dict[str, Any]:
        if self.compression is None:
            return {}
        return {"compression": self.compression, "shuffle": True}

    def _new_signal(self, group: h5py.Group, name: str, values: np.ndarray | None):
        """A signal dataset, resizable along time, empty or holding `values`; its dimension
        scales attached."""
        members = self._members
        time, member = self._scales.get(group.name) or (group["time"], group.get("member"))
        shape = (0,) if members is None else (members, 0)
        dataset = group.create_dataset(  # with its values in the same call: a third faster
            name,
            shape=shape if values is None else values.shape,
            dtype=np.float64 if values is None else values.dtype,
            data=values if values is not None and values.size else None,
            maxshape=(None,) if members is None else (members, None),
            chunks=self._chunks(members),
            **self._filters(),
        )
        if members is None:
            dataset.dims[0].attach_scale(time)
        else:
            dataset.dims[0].attach_scale(member)
            dataset.dims[1].attach_scale(time)
        return dataset

    def _new_axes(self, group: h5py.Group, time: np.ndarray | None = None):
        """The `time` (empty, or holding `time`; resizable) and, for an ensemble, `member`
        dimension scales of one group: every group holding signals has its own, so netCDF
        readers (xarray) find the coordinates in it."""
        members = self._members
        rows = 0 if time is None else len(time)
        axis = group.create_dataset("time", shape=(rows,), dtype=np.float64, maxshape=(None,),
                                    chunks=self._chunks(None), **self._filters())  # fmt: skip
        if rows:
            axis[...] = time
        _describe(axis, "s", "simulation time", "simulation time")
        axis.make_scale("time")
        member = None
        if members is not None:
            member = group.create_dataset("member", data=np.arange(members, dtype=np.int64))
            _describe(member, "1", "ensemble member index", "ensemble member index")
            member.make_scale("member")
        self._scales[group.name] = axis, member
        return axis, member

    @contextmanager
    def _failing_as_output_error(self, path: Path | None = None) -> Iterator[None]:
        """OSError (a full disk, say) becomes OutputError naming the file."""
        try:
            yield
        except OSError as exc:
            raise write_failure(self.path if path is None else path, exc) from None


def _check_names(results: Results) -> None:
    reserved = [key for key in results.metadata if key in ROOT_ATTRIBUTES]
    if reserved:
        raise ValueError(f"metadata keys {reserved} are reserved by the file format")
    clashes = [f"{g}/{n}" for g, signals in results.groups.items() for n in signals if n in AXES]
    if clashes:
        raise ValueError(f"signals {clashes}: 'time' and 'member' are the axes of every group")


def _describe(dataset: h5py.Dataset, units: str, description: str, long_name: str) -> None:
    """The text attributes of a new dataset: units, description, long_name (CF's)."""
    _text_attribute(dataset, "units", units)
    _text_attribute(dataset, "description", description)
    _text_attribute(dataset, "long_name", long_name)


def _text_attribute(dataset: h5py.Dataset, name: str, text: str) -> None:
    """A new text attribute, as attrs[name] = text makes it, in half the time (the low-level
    calls without h5py's type guessing; a file's signals have three each). Anything but a
    str, or text that UTF-8 cannot hold, goes through attrs[name] (which raises for it)."""
    if not isinstance(text, str):
        dataset.attrs[name] = text
        return
    try:
        value = np.array(text.encode().decode(), dtype=h5py.string_dtype())
    except UnicodeError:
        dataset.attrs[name] = text
        return
    h5py.h5a.create(dataset.id, name.encode(), _TEXT, _SCALAR).write(value)


def _write_trim(f: h5py.File, trim: dict) -> None:
    """/trim: the whole trim as JSON, readable copies as attributes of it and its
    subgroups."""
    group = f.create_group("trim", track_order=True)
    group.attrs["json"] = json.dumps(to_plain(trim))
    for key, value in trim.items():
        if key == "json":
            continue
        if isinstance(value, dict):
            _write_attributes(_require_group(group, str(key)).attrs, value)
        else:
            _write_attributes(group.attrs, {key: value})


def _require_group(parent: h5py.Group, path: str) -> h5py.Group:
    group = parent
    for part in path.split("/"):
        group = group[part] if part in group else group.create_group(part, track_order=True)
    return group


def _write_attributes(attrs, values: dict) -> list[str]:
    """Store each value natively where HDF5 can, else as JSON text; return the JSON keys."""
    as_json = []
    for key, value in values.items():
        stored = _native(to_plain(value))
        if stored is None:
            attrs[str(key)] = json.dumps(to_plain(value))
            as_json.append(str(key))
        else:
            attrs[str(key)] = stored
    return as_json


def _native(value: Any):
    """An HDF5 attribute value for scalars and flat lists, or None (store as JSON)."""
    if isinstance(value, bool):
        return np.bool_(value)
    if isinstance(value, int):
        return np.int64(value) if -(2**63) <= value < 2**63 else None
    if isinstance(value, float):
        return np.float64(value)
    if isinstance(value, str):
        return value
    if isinstance(value, list) and value:
        if all(isinstance(v, str) for v in value):
            return np.array(value, dtype=h5py.string_dtype())
        if all(isinstance(v, bool) for v in value):
            return np.array(value, dtype=np.bool_)
        if all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            try:
                return np.array(value, dtype=np.int64)
            except OverflowError:
                return None
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return np.array(value, dtype=np.float64)
    return None
