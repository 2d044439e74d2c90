"""Linear-model files: HDF5, JSON and MATLAB .mat (chosen by extension).

- HDF5 (.h5, .hdf5): datasets A, B, C, D; each with attributes `rows` and `columns` (signal
  names) and `row_units` / `column_units`; datasets `states`, `inputs`, `outputs` (names),
  `operating_point` (values, attribute `names`); root attributes fdc_version, description.
- JSON (.json): `linear_document`: {"format": "fdc-linear/1", "fdc_version", "states",
  "inputs", "outputs", "units", "A", "B", "C", "D", "operating_point", "y0", "info", ...the
  extra keys (from `fdc linearize`: "eigenvalues", "modes", "controllability_rank",
  "observability_rank", "order", "subset", "trim_file", "residual_norm", "warnings")} with
  matrices as row lists; `fdc linearize --json` prints the same document.
- MATLAB (.mat, scipy.io.savemat): FDC's names Aac, Bac, Cac, Dac, the trim as xinco (12×1),
  uaero0 (4×1), uprop0 (2×1) (another aircraft's, the F-16's: x0 and u0, in the order of its
  states and controls), and the names as cell arrays states, inputs, outputs.
All values SI and rad, deviations from the operating point.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import InputFileError, Problem, UsageError

SUFFIXES = (".h5", ".hdf5", ".json", ".mat")


def _units(names):
    from ..analysis.linearize import units

    return [units(n) for n in names]


def write_linear(path: str | Path, model, extra: dict | None = None) -> None:
    """Write a LinearModel; `extra` (JSON-ready) is stored alongside (e.g. modes, trim)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        raise UsageError(
            f"{path}: unknown linear-model file type {suffix!r} (allowed: {', '.join(SUFFIXES)})"
        )
    from .files import replaced_atomically

    with replaced_atomically(path) as tmp:
        {".json": _write_json, ".mat": _write_mat}.get(suffix, _write_h5)(tmp, model, extra or {})


def linear_document(model, extra: dict | None = None) -> dict:
    """The JSON document of a linear model (what .json files hold and `--json` prints)."""
    from ..version import __version__

    data = {"format": "fdc-linear/1", "fdc_version": __version__, **model.to_dict()}
    data.update({k: v for k, v in (extra or {}).items() if k not in data})
    return data


def _write_json(path: Path, model, extra: dict) -> None:
    text = json.dumps(linear_document(model, extra), indent=1)
    path.write_text(text + "\n", encoding="utf-8")


def _write_mat(path: Path, model, extra: dict) -> None:
    from scipy.io import savemat

    from ..model.signals import INPUT_NAMES, STATE_NAMES

    point = model.point
    mdict = {
        "Aac": model.A,
        "Bac": model.B,
        "Cac": model.C,
        "Dac": model.D,
        "states": np.array(model.states, dtype=object),
        "inputs": np.array(model.inputs, dtype=object),
        "outputs": np.array(model.outputs, dtype=object),
    }
    if all(n in point for n in (*STATE_NAMES, *INPUT_NAMES)):
        mdict["xinco"] = np.array([[point[n]] for n in STATE_NAMES])
        mdict["uaero0"] = np.array([[point[n]] for n in INPUT_NAMES[:4]])
        mdict["uprop0"] = np.array([[point[n]] for n in INPUT_NAMES[4:]])
    elif all(n in point for n in model.states):  # another aircraft (the F-16): its own names
        mdict["x0"] = np.array([[point[n]] for n in model.states])
        controls = [n for n in model.controls if n in point]
        mdict["u0"] = np.array([[point[n]] for n in controls])
    with open(path, "wb") as handle:
        savemat(handle, mdict, oned_as="column")


def _write_h5(path: Path, model, extra: dict) -> None:
    import h5py

    from ..version import __version__

    strings = h5py.string_dtype()
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "fdc-linear/1"
        f.attrs["fdc_version"] = __version__
        for key in ("states", "inputs", "outputs"):
            names = list(getattr(model, key))
            f.create_dataset(key, data=np.array(names, dtype=object), dtype=strings)
            f[key].attrs["units"] = np.array(_units(names), dtype=object).astype(strings)
        dims = {
            "A": ("states", "states"),
            "B": ("states", "inputs"),
            "C": ("outputs", "states"),
            "D": ("outputs", "inputs"),
        }
        for name, (rows, cols) in dims.items():
            ds = f.create_dataset(name, data=getattr(model, name))
            ds.attrs["rows"] = np.array(getattr(model, rows), dtype=object).astype(strings)
            ds.attrs["columns"] = np.array(getattr(model, cols), dtype=object).astype(strings)
            ds.attrs["row_units"] = np.array(_units(getattr(model, rows)), dtype=object).astype(
                strings
            )
            ds.attrs["column_units"] = np.array(_units(getattr(model, cols)), dtype=object).astype(
                strings
            )
        names = list(model.point)
        op = f.create_dataset("operating_point", data=np.array([model.point[n] for n in names]))
        op.attrs["names"] = np.array(names, dtype=object).astype(strings)
        if extra:
            f.attrs["extra_json"] = json.dumps(extra)


def read_linear(path: str | Path):
    """Read a LinearModel from .json, .h5/.hdf5 or .mat (written by write_linear)."""
    from ..analysis.linearize import LinearModel

    path = Path(path)
    suffix = path.suffix.lower()
    if not path.exists():
        raise InputFileError([Problem(str(path), "", "file not found")])
    if suffix == ".json":
        data = json.loads(path.read_text(encoding="utf-8"))
        arrays = {k: np.array(data[k], dtype=float) for k in "ABCD"}
        names = {k: tuple(data[k]) for k in ("states", "inputs", "outputs")}
        point = dict(data.get("operating_point", {}))
    elif suffix in (".h5", ".hdf5"):
        from .hdf5_guard import check_readable

        check_readable(path, lambda: _read_h5(path), "linear-model file")
        arrays, names, point = _read_h5(path)
    elif suffix == ".mat":
        from scipy.io import loadmat

        data = loadmat(path)
        arrays = {k: np.asarray(data[f"{k}ac"], dtype=float) for k in "ABCD"}
        names = {
            k: tuple(str(np.ravel(s)[0]).strip() for s in np.ravel(data[k]))
            for k in ("states", "inputs", "outputs")
        }
        point = {}
    else:
        raise InputFileError(
            [
                Problem(
                    str(path),
                    "",
                    f"unknown linear-model file type '{suffix}' (allowed: {', '.join(SUFFIXES)})",
                )
            ]
        )
    return LinearModel(
        arrays["A"],
        arrays["B"],
        arrays["C"],
        arrays["D"],
        names["states"],
        names["inputs"],
        names["outputs"],
        point,
    )


def _read_h5(path: Path):
    """(matrices, names, operating point) of an HDF5 linear model."""
    import h5py

    with h5py.File(path, "r") as f:
        arrays = {k: f[k][()] for k in "ABCD"}
        names = {k: tuple(_text(s) for s in f[k][()]) for k in ("states", "inputs", "outputs")}
        op_names = [_text(s) for s in f["operating_point"].attrs["names"]]
        point = dict(zip(op_names, map(float, f["operating_point"][()])))
    return arrays, names, point


def _text(value) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


__all__ = ["SUFFIXES", "linear_document", "read_linear", "write_linear"]
