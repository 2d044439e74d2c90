"""The results of a simulation run or ensemble: recorded signals by name, with metadata.

    res = simulate(scenario)
    res["V"], res["states/V"]      # (n,) for a single run; (N, n) for an ensemble (member first)
    res.time                       # (n,) [s]
    res.units_of("V")              # "m/s"
    res.member(3)                  # a single-run view of member 3
    res.to_xarray("states"), res.to_dataframe("states")   # with xarray / pandas installed

Results are data only: reading and writing files is the formats layer's job
(`fdc_cli.formats.hdf5_results.write_results(res, "run.h5")`, `read_results("run.h5")`), so this
module imports nothing above the simulation layer.

Signals are grouped ('states', 'inputs', 'wind', 'derivatives', 'outputs', nested groups such as
'navigation/ils1'); a bare name resolves when it is unique across the groups. Values are in the
units of `units` (SI and radians for the model signals, see docs/signals.md). The file layout
is described in docs/hdf5-results.md.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

RESERVED = ("time", "member", "trim")  # top-level names of the file layout


@dataclass(eq=False)
class Results:
    """Recorded signals of one run (members None) or an ensemble of `members` runs.

    time          (n,) sample times [s]
    groups        group -> signal name -> (n,) or (members, n) array
    units         group -> signal name -> units ('' when unknown)
    descriptions  group -> signal name -> one-line meaning
    trim          the initial trim (JSON-able dict: 'state', 'inputs', 'condition', ...)
    metadata      fdc_version, scenario_text, scenario_sha256, created, seed, integrator, step,
                  complete, stop_reason, ...; keys 'member_<key>' hold one value per member
    """

    time: np.ndarray
    groups: dict[str, dict[str, np.ndarray]]
    members: int | None = None
    units: dict[str, dict[str, str]] = field(default_factory=dict)
    descriptions: dict[str, dict[str, str]] = field(default_factory=dict)
    trim: dict[str, Any] = field(default_factory=dict)
    metadata: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        self.time = np.asarray(self.time, dtype=np.float64)
        if self.time.ndim != 1:
            raise ValueError(f"time must be one-dimensional, got shape {self.time.shape}")
        shape = (len(self.time),) if self.members is None else (self.members, len(self.time))
        for group, signals in self.groups.items():
            _check_group_name(group)
            for name, values in signals.items():
                if not name or "/" in name:
                    raise ValueError(f"invalid signal name {name!r} in group {group!r}")
                values = np.asarray(values)
                if values.shape != shape:
                    raise ValueError(f"{group}/{name} has shape {values.shape}, expected {shape}")
                signals[name] = values
        self._index: dict[str, list[str]] | None = None

    # -- construction -------------------------------------------------------------------------

    def add_group(
        self, group: str, signals: Mapping[str, np.ndarray], info: Iterable | None = None
    ) -> None:
        """Add (or extend) a group; `info` is a sequence of objects with name, units, description
        (e.g. fdc_cli.model.signals.STATES) supplying the units and descriptions."""
        _check_group_name(group)
        known = {s.name: s for s in info} if info is not None else {}
        shape = (len(self.time),) if self.members is None else (self.members, len(self.time))
        target = self.groups.setdefault(group, {})
        for name, values in signals.items():
            values = np.asarray(values)
            if values.shape != shape:
                raise ValueError(f"{group}/{name} has shape {values.shape}, expected {shape}")
            target[name] = values
            if name in known:
                self.units.setdefault(group, {})[name] = known[name].units
                self.descriptions.setdefault(group, {})[name] = known[name].description
        self._index = None

    # -- lookup --------------------------------------------------------------------------------

    def signal_names(self) -> list[str]:
        """Every signal as 'group/name', in recording order."""
        return [f"{group}/{name}" for group, signals in self.groups.items() for name in signals]

    def resolve(self, name: str) -> tuple[str, str]:
        """(group, name) of 'name' or 'group/name'; KeyError with suggestions otherwise."""
        if "/" in name:
            group, _, bare = name.rpartition("/")
            if bare in self.groups.get(group, {}):
                return group, bare
        else:
            groups = self._bare_index().get(name, [])
            if len(groups) == 1:
                return groups[0], name
            if len(groups) > 1:
                options = ", ".join(f"{g}/{name}" for g in groups)
                raise KeyError(f"signal {name!r} is in several groups; give one of {options}")
        candidates = self.signal_names() + list(self._bare_index())
        close = difflib.get_close_matches(name, candidates, n=5, cutoff=0.6)
        if close:
            hint = f"; did you mean {', '.join(close)}?"
        else:
            groups = ", ".join(self.groups) or "no groups"
            hint = f"; the results hold {len(self.signal_names())} signals in {groups}"
        raise KeyError(f"no signal {name!r}{hint}")

    def __getitem__(self, name: str) -> np.ndarray:
        group, bare = self.resolve(name)
        return self.groups[group][bare]

    def __contains__(self, name: object) -> bool:
        try:
            self.resolve(str(name))
        except KeyError:
            return False
        return True

    def units_of(self, name: str) -> str:
        """Units of a signal ('' when unknown); 's' for 'time'."""
        if name == "time":
            return "s"
        group, bare = self.resolve(name)
        return self.units.get(group, {}).get(bare, "")

    def description_of(self, name: str) -> str:
        """One-line meaning of a signal ('' when unknown)."""
        group, bare = self.resolve(name)
        return self.descriptions.get(group, {}).get(bare, "")

    def _bare_index(self) -> dict[str, list[str]]:
        if getattr(self, "_index", None) is None:
            index: dict[str, list[str]] = {}
            for group, signals in self.groups.items():
                for name in signals:
                    index.setdefault(name, []).append(group)
            self._index = index
        return self._index

    # -- ensembles -----------------------------------------------------------------------------

    def member(self, i: int) -> Results:
        """Single-run view of member i (arrays are views, not copies).

        Metadata 'member_<key>' lists give that member's value under '<key>' (e.g.
        member_stop_reason -> stop_reason); metadata 'member' is set to i.
        """
        if self.members is None:
            raise ValueError("these results are a single run, not an ensemble")
        if not -self.members <= i < self.members:
            raise IndexError(f"member {i} out of range (0 to {self.members - 1})")
        i %= self.members
        groups = {g: {n: v[i] for n, v in signals.items()} for g, signals in self.groups.items()}
        metadata = {k: v for k, v in self.metadata.items() if not k.startswith("member_")}
        for key, values in self.metadata.items():
            if (
                key.startswith("member_")
                and isinstance(values, (list, tuple, np.ndarray))
                and len(values) == self.members
            ):
                metadata[key[len("member_") :]] = to_plain(values[i])
        metadata["member"] = i
        return Results(
            self.time,
            groups,
            None,
            _copy_nested(self.units),
            _copy_nested(self.descriptions),
            dict(self.trim),
            metadata,
        )

    # -- interop (xarray, pandas, notebooks; simulation/interop.py) ---------------------------

    def to_xarray(self, group: str | None = None):
        """An xarray.Dataset with coordinates time [s] (and member): one group's signals by
        bare name, or every group's as 'group/name'; attributes units and long_name."""
        from .interop import to_xarray

        return to_xarray(self, group)

    def to_dataframe(self, group: str | None = None):
        """A pandas.DataFrame indexed by time [s] (ensembles: by member and time); one column
        per signal (bare names for a group, else 'group/name'); units in df.attrs['units']."""
        from .interop import to_dataframe

        return to_dataframe(self, group)

    def _repr_html_(self) -> str:
        """A compact table for notebooks: the run, then each group and its signals."""
        from .interop import results_html

        return results_html(self)

    # -- comparison ----------------------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Results):
            return NotImplemented
        if (
            self.members != other.members
            or self.signal_names() != other.signal_names()
            or not np.array_equal(self.time, other.time)
        ):
            return False
        for group, signals in self.groups.items():
            for name, values in signals.items():
                if not np.array_equal(values, other.groups[group][name], equal_nan=True):
                    return False
                if self.units.get(group, {}).get(name, "") != other.units.get(group, {}).get(
                    name, ""
                ) or self.descriptions.get(group, {}).get(name, "") != other.descriptions.get(
                    group, {}
                ).get(name, ""):
                    return False
        return _same(self.trim, other.trim) and _same(self.metadata, other.metadata)

    def __repr__(self) -> str:
        kind = "single run" if self.members is None else f"{self.members} members"
        end = f"{self.time[-1]:g} s" if len(self.time) else "empty"
        return (
            f"<Results {kind}, {len(self.time)} samples to {end}, "
            f"{len(self.signal_names())} signals in {', '.join(self.groups) or 'no groups'}>"
        )


def _check_group_name(group: str) -> None:
    parts = group.split("/")
    if not group or any(not part for part in parts) or parts[0] in RESERVED:
        raise ValueError(
            f"invalid group name {group!r} (non-empty parts separated by '/'; "
            f"not {', '.join(RESERVED)})"
        )


def _copy_nested(mapping: dict) -> dict:
    return {key: dict(value) for key, value in mapping.items()}


def to_plain(value: Any) -> Any:
    """numpy scalars and arrays as plain Python values (JSON-able), recursively."""
    if isinstance(value, np.ndarray):
        return [to_plain(v) for v in value.tolist()] if value.ndim else to_plain(value.item())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): to_plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_plain(v) for v in value]
    return value


def _same(a: Any, b: Any) -> bool:
    """Equality of JSON-like values; NaN equals NaN; numpy and Python values compare alike."""
    a, b = to_plain(a), to_plain(b)
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b
    return type(a) is type(b) and a == b
