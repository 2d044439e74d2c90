"""Export of recorded signals to MATLAB MAT, netCDF and Parquet files, units included.

Every format holds 'time' [s] and the selected signals (`export.columns`: SI units, or angles
in degrees with deg=True, labelled so); an ensemble adds a member dimension.

MAT (`write_mat`, MATLAB v5, scipy.io.savemat), two layouts:
  names="signals" (default): one variable per signal, named after it with '/' as '_'
    ('states_V'); a column (n x 1), for an ensemble n x members; `units` and `descriptions`
    structs with the same field names, `signal_names` (struct: variable -> 'group/name'),
    `fdc_export` = 'fdc-export/1'.
  names="fdc": FDC's workspace names: `time`, `y` (n x 12, the states in FDC's order V alpha
    beta p q r psi theta phi xe ye H), `In` (n x 12, FDC's input vector uu = deltae deltaa
    deltar deltaf n pz uw vw ww uwdot vwdot wwdot, the columns not recorded are NaN), then
    every signal as a vector under its bare name as FDC's RESULTS made them (V, alpha, Cm, ...;
    a name in two groups gets the group prefix), `units` (struct over all variables),
    `y_names`, `In_names` (cell arrays of the column names). Ensembles: a third dimension
    (n x 12 x members) for `y` and `In`, n x members for the vectors.
netCDF (`write_netcdf`, netCDF-4/HDF5 through netCDF4 or netCDF-3 64-bit offset through
  scipy): dimension `time` (and `member`), one variable per signal named with '/' as '.'
  ('states.V'), attributes `units`, `long_name` (the description) and `fdc_name`; global
  attributes `fdc_export`, `source`.
Parquet (`write_parquet`, pyarrow): columns 'time' (and first 'member': one block of rows per
  member, like the CSV) and the signals by name; each field's metadata holds `units` and
  `description`, the schema's `fdc_export`.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .export import EXPORT_FORMAT, Column, columns

FORMATS = ("mat", "netcdf", "parquet")
MAT_NAMES = ("signals", "fdc")
#: FDC's state vector x and input vector uu = [uaero; uprop; uwind], in its order
FDC_STATES = ("V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi", "xe", "ye", "H")
FDC_INPUTS = ("deltae", "deltaa", "deltar", "deltaf", "n", "pz",
              "uw", "vw", "ww", "uwdot", "vwdot", "wwdot")  # fmt: skip
_FDC_GROUPS = {"y": ("states", FDC_STATES), "In": (None, FDC_INPUTS)}


def matlab_name(name: str) -> str:
    """A MATLAB variable/field name for a signal: non-word characters as '_', at most 63."""
    text = re.sub(r"\W", "_", name)
    if not text or not text[0].isalpha():
        text = "s_" + text
    return text[:63]


def _time_major(values: np.ndarray) -> np.ndarray:
    """(n,) -> (n, 1); (members, n) -> (n, members): a column per run, as MATLAB plots."""
    return values[:, None] if values.ndim == 1 else values.T


def _mat_signals(t: np.ndarray, selected: list[Column]) -> dict:
    data: dict = {"fdc_export": EXPORT_FORMAT, "time": t[:, None]}
    units, descriptions, names = {}, {}, {}
    for c in selected:
        key = matlab_name(c.name)
        if key in names or key == "time":
            raise ValueError(f"signals {names.get(key, 'time')!r} and {c.name!r}: same MAT name")
        data[key] = _time_major(c.values)
        units[key], descriptions[key], names[key] = c.units, c.description, c.name
    data.update(time_units="s", units=units, descriptions=descriptions, signal_names=names)
    return data


def _find(selected: list[Column], group: str | None, bare: str) -> Column | None:
    for c in selected:
        g, _, b = c.name.rpartition("/")
        if b == bare and (group is None or g == group):
            return c
    return None


def _mat_fdc(t: np.ndarray, selected: list[Column], members: int | None) -> dict:
    data: dict = {"fdc_export": EXPORT_FORMAT, "time": t[:, None]}
    units: dict = {"time": "s"}
    for matrix, (group, names) in _FDC_GROUPS.items():
        shape = (len(t), len(names)) + (() if members is None else (members,))
        block = np.full(shape, np.nan)
        unit_list = []
        for k, bare in enumerate(names):
            c = _find(selected, group, bare)
            unit_list.append(c.units if c else "")
            if c is not None:
                block[:, k] = _time_major(c.values)[:, 0] if members is None else c.values.T
        data[matrix], units[matrix] = block, unit_list
        data[f"{matrix}_names"] = np.array(names, dtype=object)
    bare = [c.name.rpartition("/")[2] for c in selected]
    for c, b in zip(selected, bare):
        key = matlab_name(b if bare.count(b) == 1 else c.name)
        if key in data:
            key = matlab_name(c.name)
        data[key], units[key] = _time_major(c.values), c.units
    data["units"] = {k: np.array(v, dtype=object) if isinstance(v, list) else v
                     for k, v in units.items()}  # fmt: skip
    return data


def write_mat(results, path, signals=None, *, time_window=None, deg=False, names="signals"):
    """Write the signals to a MATLAB MAT file (v5, compressed); see the module docstring."""
    import scipy.io

    from ..formats.files import replaced_atomically

    if names not in MAT_NAMES:
        raise ValueError(f"MAT names {names!r}: expected one of {', '.join(MAT_NAMES)}")
    t, selected = columns(results, signals, time_window=time_window, deg=deg)
    data = _mat_fdc(t, selected, results.members) if names == "fdc" else _mat_signals(t, selected)
    with replaced_atomically(path) as tmp:
        scipy.io.savemat(str(tmp), data, appendmat=False, do_compression=True, oned_as="column")


def netcdf_name(name: str) -> str:
    """The netCDF variable of a signal: 'states/V' -> 'states.V'."""
    return name.replace("/", ".")


def write_netcdf(results, path, signals=None, *, time_window=None, deg=False):
    """Write the signals to a netCDF file (netCDF-4 when the netCDF4 package is installed,
    else netCDF-3 through scipy); see the module docstring."""
    from ..formats.files import replaced_atomically

    t, selected = columns(results, signals, time_window=time_window, deg=deg)
    dims = ("time",) if results.members is None else ("member", "time")
    source = str(results.metadata.get("scenario_file", ""))
    with replaced_atomically(path) as tmp:
        try:
            import netCDF4
        except ImportError:
            netCDF4 = None
        if netCDF4 is not None:
            f = netCDF4.Dataset(str(tmp), "w", format="NETCDF4")
        else:
            import scipy.io

            f = scipy.io.netcdf_file(str(tmp), "w", version=2)
        try:
            _fill_netcdf(f, t, selected, dims, results.members, netCDF4 is not None)
            f.fdc_export, f.source = EXPORT_FORMAT, source
        finally:
            f.close()


def _fill_netcdf(f, t, selected, dims, members, nc4: bool) -> None:
    f.createDimension("time", len(t))
    if members is not None:
        f.createDimension("member", members)
        member = f.createVariable("member", "i4", ("member",))
        member[:] = np.arange(members, dtype=np.int32)
    options = {"zlib": True} if nc4 else {}
    time = f.createVariable("time", "f8", ("time",), **options)
    time[:] = t
    time.units, time.long_name = "s", "time"
    for c in selected:
        var = f.createVariable(netcdf_name(c.name), "f8", dims, **options)
        var[:] = c.values
        var.units, var.long_name, var.fdc_name = c.units, c.description, c.name


def write_parquet(results, path, signals=None, *, time_window=None, deg=False):
    """Write the signals to a Parquet file (pyarrow); see the module docstring."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        raise ValueError(
            "Parquet export needs pyarrow: pip install 'fdc[export]' (or pyarrow)"
        ) from None
    from ..formats.files import replaced_atomically

    t, selected = columns(results, signals, time_window=time_window, deg=deg)
    members = results.members
    fields, arrays = [], []
    if members is not None:
        fields.append(pa.field("member", pa.int32()))
        arrays.append(pa.array(np.repeat(np.arange(members, dtype=np.int32), len(t))))
    fields.append(pa.field("time", pa.float64(), metadata={"units": "s", "description": "time"}))
    arrays.append(pa.array(t if members is None else np.tile(t, members)))
    for c in selected:
        meta = {"units": c.units, "description": c.description}
        fields.append(pa.field(c.name, pa.float64(), metadata=meta))
        arrays.append(pa.array(np.ravel(c.values)))
    schema = pa.schema(fields, metadata={"fdc_export": EXPORT_FORMAT})
    table = pa.Table.from_arrays(arrays, schema=schema)
    with replaced_atomically(path) as tmp:
        pq.write_table(table, str(tmp), compression="zstd")


WRITERS = {"mat": write_mat, "netcdf": write_netcdf, "parquet": write_parquet}


def write(fmt: str, results, path: str | Path, signals=None, **options) -> None:
    """Write the export `fmt` ('mat', 'netcdf', 'parquet') to `path`."""
    WRITERS[fmt](results, path, signals, **options)


__all__ = [
    "FDC_INPUTS",
    "FDC_STATES",
    "FORMATS",
    "MAT_NAMES",
    "matlab_name",
    "netcdf_name",
    "write",
    "write_mat",
    "write_netcdf",
    "write_parquet",
]
