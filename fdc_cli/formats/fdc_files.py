"""FDC 1.3.3 data files (MATLAB v4 MAT files): aircraft.dat, *.tri trims, *.lin models.

FDC's aircraft.dat holds the Beaver model as matrices: AM (6x19, aerodynamic coefficients
times the regressor below), EM (6x4, propulsive coefficients), GM1 (geometry, mass, inertia)
and GM2 (inertia coefficients, recomputed by fdc from GM1). The engine power constants are not
in the file (they are FDC's FMPROP code); the importer uses the Beaver's, and the Beaver's
control limits and nominal operating point.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydantic import ValidationError

from ..errors import InputFileError, Problem, format_location
from ..model.propulsion import BEAVER_ENGINE
from .aircraft_file import AircraftFile, format_product, read_aircraft_file

#: Columns of AM: FDC's aerodynamic regressor, as products of model variables.
AM_REGRESSOR = (
    "1", "alpha", "alpha^2", "alpha^3", "beta", "beta^2", "beta^3", "pb2V", "qc_V", "rb2V",
    "deltae", "deltaf", "deltaa", "deltar", "alpha*deltaf", "alpha*deltar", "alpha*deltaa",
    "beta^2*deltae", "betadot_b2V",
)  # fmt: skip
#: Columns of EM: FDC's propulsive regressor.
EM_REGRESSOR = ("dpt", "dpt^3", "alpha*dpt^2", "alpha^2*dpt")

_AERO = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
_SHORT = {
    "1": "0", "alpha": "a", "beta": "b", "pb2V": "p", "qc_V": "q", "rb2V": "r",
    "deltae": "de", "deltaf": "df", "deltaa": "da", "deltar": "dr", "betadot_b2V": "bdot",
    "dpt": "dpt",
}  # fmt: skip


def _load_mat(path: str | Path, required: tuple[str, ...]) -> dict:
    import scipy.io

    path = Path(path)
    try:
        data = scipy.io.loadmat(str(path))
    except FileNotFoundError:
        raise InputFileError([Problem(str(path), "", "file not found")]) from None
    except Exception as exc:  # scipy raises several types for non-MAT content
        raise InputFileError(
            [Problem(str(path), "", f"not a MATLAB MAT file FDC could have written ({exc})")]
        ) from None
    missing = [name for name in required if name not in data]
    if missing:
        raise InputFileError(
            [Problem(str(path), name, "variable missing from the MAT file") for name in missing]
        )
    return data


def _numbers(path: str | Path, data: dict, name: str) -> np.ndarray:
    """A MAT-file variable as a float array; InputFileError when it holds anything but
    finite numbers (the first offending entry named)."""
    if name not in data:
        raise InputFileError([Problem(str(path), name, "variable missing from the MAT file")])
    value = np.asarray(data[name])
    if not (np.issubdtype(value.dtype, np.number) and not np.iscomplexobj(value)):
        raise InputFileError([Problem(str(path), name, "must hold real numbers")])
    value = value.astype(float)
    bad = np.argwhere(~np.isfinite(value))
    if bad.size:
        where = ", ".join(str(int(k)) for k in bad[0])
        raise InputFileError(
            [
                Problem(
                    str(path), f"{name}[{where}]", f"is {value[tuple(bad[0])]}, not a finite number"
                )
            ]
        )
    return value


def _term_name(coefficient: str, product: str) -> str:
    parts = []
    for factor in product.split("*"):
        name, _, power = factor.partition("^")
        parts.append(_SHORT[name] + power)
    return coefficient + "".join(parts)


def import_fdc_aircraft(path: str | Path) -> AircraftFile:
    """Convert FDC's aircraft.dat into a validated fdc aircraft file."""
    data = _load_mat(path, ("AM", "EM", "GM1"))
    AM, EM = _numbers(path, data, "AM"), _numbers(path, data, "EM")
    GM1 = np.ravel(_numbers(path, data, "GM1"))
    shapes = {"AM": (AM.shape, (6, 19)), "EM": (EM.shape, (6, 4)), "GM1": (GM1.shape, (10,))}
    wrong = [
        Problem(str(path), k, f"has shape {s}, expected {e}")
        for k, (s, e) in shapes.items()
        if s != e
    ]
    if wrong:
        raise InputFileError(wrong)
    aero = {c: {} for c in _AERO}
    prop = {c + "p": {} for c in _AERO}
    for i, c in enumerate(_AERO):
        for j, product in enumerate(AM_REGRESSOR):
            if AM[i, j] != 0.0:
                aero[c][_term_name(c, product)] = {"value": float(AM[i, j]), "times": product}
        for j, product in enumerate(EM_REGRESSOR):
            if EM[i, j] != 0.0:
                name = _term_name(c, product)
                prop[c + "p"][name] = {"value": float(EM[i, j]), "times": product}
    cbar, b, S, Ix, Iy, Iz, Jxy, Jxz, Jyz, m = (float(v) for v in GM1)
    content = {
        "name": f"FDC model imported from {Path(path).name}",
        "description": "Imported from an FDC 1.3 aircraft.dat (matrices AM, EM, GM1).",
        "provenance": {
            "source": f"FDC aircraft model file {Path(path).name}",
            "notes": "Engine power constants are the Beaver's (FDC FMPROP); the envelope "
            "is fdc's default; control limits and nominal operating point are those of "
            "fdc's bundled Beaver.",
        },
        "geometry": {"chord": cbar, "span": b, "wing_area": S},
        "mass_properties": {
            "mass": m,
            "Ix": Ix,
            "Iy": Iy,
            "Iz": Iz,
            "Jxy": Jxy,
            "Jxz": Jxz,
            "Jyz": Jyz,
        },
        "aerodynamics": aero,
        "propulsion": {"engine": {"type": "piston-dpt", **BEAVER_ENGINE}, "coefficients": prop},
        "envelope": {},  # fdc's defaults: the Beaver's envelope
        **_beaver_limits_and_nominal(),
    }
    try:
        return AircraftFile.model_validate(content)
    except ValidationError as exc:  # e.g. a negative mass or inertia in GM1
        problems = [
            Problem(str(path), format_location(error["loc"]), error["msg"].removeprefix(
                "Value error, "))
            for error in exc.errors(include_url=False)
        ]  # fmt: skip
        raise InputFileError(problems) from None


def _beaver_limits_and_nominal() -> dict:
    """The control limits and nominal point of the bundled Beaver (neither is in FDC's file)."""
    beaver, _ = read_aircraft_file("beaver")
    return {
        "limits": beaver.limits.model_dump(exclude_none=True),
        "nominal": beaver.nominal.model_dump(),
    }


@dataclass(frozen=True)
class FdcTrim:
    """An FDC trimmed-flight file: state, inputs and FDC's state derivative there."""

    x: np.ndarray  # (12,)
    u: np.ndarray  # (6,) [deltae, deltaa, deltar, deltaf, n, pz]
    xdot: np.ndarray | None  # (12,) FDC's xdot0
    description: str


def read_fdc_trim(path: str | Path) -> FdcTrim:
    """Read an FDC .tri file (xinco, uaero0, uprop0 and, if present, xdot0)."""
    data = _load_mat(path, ("xinco", "uaero0", "uprop0"))
    x = np.ravel(_numbers(path, data, "xinco"))
    u = np.concatenate([np.ravel(_numbers(path, data, n)) for n in ("uaero0", "uprop0")])
    if x.shape != (12,) or u.shape != (6,):
        raise InputFileError(
            [Problem(str(path), "xinco/uaero0/uprop0", "expected 12 states, 4 + 2 inputs")]
        )
    xdot = np.ravel(_numbers(path, data, "xdot0")) if "xdot0" in data else None
    text = data.get("trimdef")
    description = "\n".join(s.rstrip() for s in text) if text is not None else ""
    return FdcTrim(x, u, xdot, description.strip())


def read_fdc_linear_model(path: str | Path) -> dict[str, np.ndarray]:
    """Read an FDC .lin file: Aac, Bac, Cac, Dac and the trim (xinco, uaero0, uprop0)."""
    data = _load_mat(path, ("Aac", "Bac", "Cac", "Dac"))
    result = {k: _numbers(path, data, k) for k in ("Aac", "Bac", "Cac", "Dac")}
    if "xinco" in data:
        result["x"] = np.ravel(_numbers(path, data, "xinco"))
        result["u"] = np.concatenate(
            [np.ravel(_numbers(path, data, n)) for n in ("uaero0", "uprop0")]
        )
    return result


__all__ = ["format_product", "import_fdc_aircraft", "read_fdc_linear_model", "read_fdc_trim"]
