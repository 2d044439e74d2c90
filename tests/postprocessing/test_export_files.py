"""MAT, netCDF and Parquet export read back with each format's own reader: values and units."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.postprocessing.export_files import FDC_INPUTS, FDC_STATES
from tests.postprocessing import fixtures

result_files = fixtures.result_files
loaded = fixtures.loaded

SIGNALS = ("states/V", "states/alpha", "states/q", "inputs/n", "outputs/Cm")


def _struct(value):
    """A MATLAB struct read by scipy.io.loadmat -> {field: str or [str]}."""
    record = value[0, 0]
    out = {}
    for name in record.dtype.names:
        item = record[name]
        if item.dtype == object:
            out[name] = [str(np.ravel(v)[0]) if np.size(v) else "" for v in np.ravel(item)]
        else:
            out[name] = str(item[0]) if item.size else ""
    return out


def test_mat_signals_read_back_with_scipy(fdc, result_files, loaded, tmp_path):
    scipy_io = pytest.importorskip("scipy.io")
    out = tmp_path / "single.mat"
    r = fdc("results", result_files["single"], "-o", out, "--signals", ",".join(SIGNALS))
    assert r.code == 0 and f"wrote {out}" in r.err
    data, res = scipy_io.loadmat(out), loaded["single"]
    np.testing.assert_array_equal(data["time"][:, 0], res.time)
    units = _struct(data["units"])
    for name in SIGNALS:
        key = name.replace("/", "_")
        np.testing.assert_array_equal(data[key][:, 0], res[name])
        assert units[key] == res.units_of(name)
    assert _struct(data["signal_names"])["states_V"] == "states/V"
    ens = tmp_path / "ensemble.mat"
    assert fdc("results", result_files["ensemble"], "-o", ens, "--signals", "V").code == 0
    V = scipy_io.loadmat(ens)["states_V"]
    np.testing.assert_array_equal(V, loaded["ensemble"]["V"].T)  # a column per member


def test_mat_with_fdc_names_and_degrees(fdc, result_files, loaded, tmp_path):
    scipy_io = pytest.importorskip("scipy.io")
    out = tmp_path / "fdc.mat"
    r = fdc("results", result_files["single"], "-o", out, "--mat-names", "fdc", "--deg")
    assert r.code == 0, r.err
    data, res = scipy_io.loadmat(out), loaded["single"]
    for k, name in enumerate(FDC_STATES):
        factor = np.degrees(1.0) if res.units_of(name).startswith("rad") else 1.0
        np.testing.assert_allclose(data["y"][:, k], res[name] * factor, rtol=1e-15)
    np.testing.assert_array_equal(data["In"][:, FDC_INPUTS.index("n")], res["n"])
    np.testing.assert_allclose(data["alpha"][:, 0], np.degrees(res["alpha"]), rtol=1e-15)
    units = _struct(data["units"])
    assert units["alpha"] == "deg" and units["V"] == "m/s" and units["time"] == "s"
    assert units["y"][1] == "deg" and units["In"][4] == "rpm"
    assert [str(np.ravel(v)[0]) for v in np.ravel(data["y_names"])] == list(FDC_STATES)


def test_netcdf_read_back_with_netcdf4_and_xarray(fdc, result_files, loaded, tmp_path):
    netCDF4 = pytest.importorskip("netCDF4")
    xr = pytest.importorskip("xarray")
    out = tmp_path / "ens.nc"
    r = fdc("results", result_files["ensemble"], "--export", "netcdf", "-o", out, "--deg",
            "--signals", "V,alpha")  # fmt: skip
    assert r.code == 0, r.err
    ens = loaded["ensemble"]
    with netCDF4.Dataset(out) as f:
        assert f["states.alpha"].dimensions == ("member", "time")
        assert f["states.alpha"].units == "deg" and f["time"].units == "s"
        np.testing.assert_allclose(f["states.alpha"][:], np.degrees(ens["alpha"]), rtol=1e-15)
    with xr.open_dataset(out) as ds:
        np.testing.assert_array_equal(ds["time"].values, ens.time)
        np.testing.assert_array_equal(ds["states.V"].values, ens["V"])
        assert ds["states.V"].attrs["units"] == "m/s"
        assert ds["states.V"].attrs["fdc_name"] == "states/V"


def test_parquet_read_back_with_pyarrow_and_pandas(fdc, result_files, loaded, tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    pd = pytest.importorskip("pandas")
    out = tmp_path / "single.parquet"
    r = fdc("results", result_files["single"], "-o", out, "--signals", ",".join(SIGNALS))
    assert r.code == 0, r.err
    res = loaded["single"]
    schema = pq.read_schema(out)
    for name in SIGNALS:
        assert schema.field(name).metadata[b"units"].decode() == res.units_of(name)
    frame = pd.read_parquet(out)
    np.testing.assert_array_equal(frame["time"].to_numpy(), res.time)
    for name in SIGNALS:
        np.testing.assert_array_equal(frame[name].to_numpy(), res[name])
    ens_out = tmp_path / "ens.parquet"
    assert fdc("results", result_files["ensemble"], "-o", ens_out, "--signals", "V").code == 0
    ens, table = loaded["ensemble"], pd.read_parquet(ens_out)
    for m in range(ens.members):
        rows = table[table["member"] == m]
        np.testing.assert_array_equal(rows["states/V"].to_numpy(), ens["V"][m])


def test_deg_in_csv_and_json_and_binary_export_needs_a_file(fdc, result_files, loaded):
    from fdc_cli.postprocessing.export import read_csv

    r = fdc("results", result_files["single"], "--export", "csv", "--deg", "--signals", "alpha")
    table = read_csv(r.out)
    assert table.units["states/alpha"] == "deg"
    np.testing.assert_allclose(table.signals["states/alpha"], np.degrees(loaded["single"]["alpha"]))
    r = fdc("results", result_files["single"], "--export", "parquet")
    assert r.code == 2 and "-o FILE" in r.err
