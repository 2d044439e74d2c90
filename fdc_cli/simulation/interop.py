"""Results as xarray Datasets and pandas DataFrames, and their notebook display.

    res.to_xarray("states")     # Dataset: V, alpha, …; dims (time,) or (member, time)
    res.to_xarray()             # every group: variables named 'group/name'
    res.to_dataframe("states")  # DataFrame indexed by time, or by (member, time) for ensembles

The coordinates are `time` [s] and, for an ensemble, `member` (0 … N-1); every variable has
the attributes `units`, `long_name` and `description` (as in the HDF5 file, so
`xr.open_dataset(path, group="states")` gives the same Dataset). xarray and pandas are
optional: they are imported here, when asked for (`pip install "fdc[interop]"`).
"""

from __future__ import annotations

import importlib
from typing import Any

import numpy as np

from ..analysis.display import names, table

INSTALL_HINT = 'pip install "fdc[interop]"'


def _require(module: str, what: str) -> Any:
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        message = f"{what} needs {module}, which is not installed ({INSTALL_HINT})"
        raise ImportError(message) from exc


def _signals(results, group: str | None) -> list[tuple[str, str, str]]:
    """(group, name, variable name) of the signals of one group, or of every group."""
    if group is None:
        return [(g, n, f"{g}/{n}") for g, signals in results.groups.items() for n in signals]
    if group not in results.groups:
        raise KeyError(f"no group {group!r}; the results hold {', '.join(results.groups)}")
    return [(group, n, n) for n in results.groups[group]]


def _attributes(results, group: str, name: str) -> dict[str, str]:
    description = results.descriptions.get(group, {}).get(name, "")
    return {
        "units": results.units.get(group, {}).get(name, ""),
        "description": description,
        "long_name": description or name,
    }


def _axis(meaning: str, units: str) -> dict[str, str]:
    return {"units": units, "description": meaning, "long_name": meaning}


def _metadata(results) -> dict[str, Any]:
    """The scalar metadata (str, int, float, bool), as Dataset attributes."""
    return {
        key: value
        for key, value in results.metadata.items()
        if isinstance(value, (str, int, float, bool, np.generic))
    }


def to_xarray(results, group: str | None = None):
    """An xarray.Dataset of one group's signals (bare names) or of all ('group/name')."""
    xr = _require("xarray", "Results.to_xarray")
    dims = ("time",) if results.members is None else ("member", "time")
    coords = {"time": ("time", results.time, _axis("simulation time", "s"))}
    if results.members is not None:
        members = np.arange(results.members, dtype=np.int64)
        coords["member"] = ("member", members, _axis("ensemble member index", "1"))
    variables = {
        variable: (dims, results.groups[g][n], _attributes(results, g, n))
        for g, n, variable in _signals(results, group)
    }
    attrs = _metadata(results)
    if group is not None:
        attrs["group"] = group
    return xr.Dataset(variables, coords=coords, attrs=attrs)


def to_dataframe(results, group: str | None = None):
    """A pandas.DataFrame: one column per signal (bare names for a group, else 'group/name'),
    indexed by time [s], or by (member, time) for an ensemble (members one after the other);
    the units by column in `df.attrs["units"]`."""
    pd = _require("pandas", "Results.to_dataframe")
    signals = _signals(results, group)
    n = len(results.time)
    if results.members is None:
        index = pd.Index(results.time, name="time")
        columns = {v: results.groups[g][k] for g, k, v in signals}
    else:
        index = pd.MultiIndex.from_arrays(
            [np.repeat(np.arange(results.members), n), np.tile(results.time, results.members)],
            names=["member", "time"],
        )
        columns = {v: results.groups[g][k].reshape(-1) for g, k, v in signals}
    frame = pd.DataFrame(columns, index=index)
    frame.attrs["units"] = {v: results.units.get(g, {}).get(k, "") for g, k, v in signals}
    return frame


def results_html(results) -> str:
    """A compact HTML table: what ran, then one row per group with its signals."""
    kind = "single run" if results.members is None else f"{results.members} members"
    span = f"{results.time[0]:g} to {results.time[-1]:g} s" if len(results.time) else "empty"
    caption = f"Results: {kind}, {len(results.time)} samples, {span}"
    meta = results.metadata
    if meta.get("stop_reason"):
        caption += f", stopped: {meta['stop_reason']}"
    rows = [(g, len(s), names(list(s))) for g, s in results.groups.items()]
    for key in ("scenario_file", "aircraft_file", "integrator", "seed", "fdc_version"):
        if key in meta and meta[key] not in (None, ""):
            rows.append((key, "", meta[key]))
    return table(caption, ("group", "signals", "names"), rows)


__all__ = ["results_html", "to_dataframe", "to_xarray"]
