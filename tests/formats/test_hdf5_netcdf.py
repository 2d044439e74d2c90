"""Results files open in xarray group by group, with time (and member) coordinates."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from fdc_cli.formats.hdf5_results import FORMAT, read_results, write_results
from tests.formats.test_hdf5_results import N_SAMPLES, make_results

xr = pytest.importorskip("xarray")
ENGINES = [
    pytest.param("h5netcdf", marks=pytest.mark.skipif(
        not __import__("importlib.util").util.find_spec("h5netcdf"), reason="no h5netcdf")),
    pytest.param("netcdf4", marks=pytest.mark.skipif(
        not __import__("importlib.util").util.find_spec("netCDF4"), reason="no netCDF4")),
]  # fmt: skip


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("members", [None, 4])
def test_every_group_opens_with_a_time_coordinate(tmp_path, engine, members):
    results = make_results(members)
    path = tmp_path / "run.h5"
    write_results(results, path)
    for group in results.groups:
        with xr.open_dataset(path, group=group, engine=engine) as ds:
            assert "time" in ds.coords, group
            np.testing.assert_array_equal(ds["time"].values, np.linspace(0.0, 5.0, N_SAMPLES))
            assert ds["time"].attrs["units"] == "s"
            assert ds["time"].attrs["long_name"] == "simulation time"
            expected_dims = ("time",) if members is None else ("member", "time")
            assert sorted(ds.data_vars) == sorted(results.groups[group])
            for name in ds.data_vars:
                assert ds[name].dims == expected_dims
                np.testing.assert_array_equal(ds[name].values, results.groups[group][name])
            if members is not None:
                np.testing.assert_array_equal(ds["member"].values, np.arange(members))


@pytest.mark.parametrize("members", [None, 3])
def test_open_dataset_and_to_xarray_give_the_same_dataset(tmp_path, members):
    results = make_results(members)
    path = tmp_path / "run.h5"
    write_results(results, path)
    for group in ("states", "navigation/ils1"):
        with xr.open_dataset(path, group=group, engine="h5netcdf") as ds:
            ours = results.to_xarray(group)
            xr.testing.assert_equal(ours, ds)
            for name in ds.variables:  # units, long_name, description alike
                assert ours[name].attrs == ds[name].attrs, name


def test_signals_carry_cf_units_and_long_name(tmp_path):
    results = make_results()
    path = tmp_path / "run.h5"
    write_results(results, path)
    with xr.open_dataset(path, group="states", engine="h5netcdf") as ds:
        assert ds["V"].attrs["units"] == "m/s"
        assert ds["V"].attrs["long_name"] == results.description_of("states/V")
    with xr.open_dataset(path, group="navigation/ils1", engine="h5netcdf") as ds:
        assert ds["u"].attrs["units"] == "deg"
        assert ds["u"].attrs["long_name"] == "u"  # no description: the name


def test_reading_gives_back_the_signals_without_the_group_axes(tmp_path):
    results = make_results(3)
    path = tmp_path / "run.h5"
    write_results(results, path)
    assert read_results(path) == results
    with h5py.File(path, "r") as f:
        assert f["states/V"].dims[1][0].name == "/states/time"
        assert f["states/V"].dims[0][0].name == "/states/member"
        assert f["time"].is_scale  # the root axes stay for plain h5py readers


def test_files_with_only_the_root_time_axis_still_read(tmp_path):
    path = tmp_path / "old.h5"
    with h5py.File(path, "w") as f:  # the layout before the groups had their own axes
        f.attrs["format"] = FORMAT
        f.attrs["groups"] = np.array(["states"], dtype=h5py.string_dtype())
        f.attrs["json_attributes"] = np.array([], dtype=h5py.string_dtype())
        time = f.create_dataset("time", data=np.arange(4) * 0.5)
        time.make_scale("time")
        V = f.create_dataset("states/V", data=np.array([45.0, 46.0, 47.0, 48.0]))
        V.attrs["units"] = "m/s"
        V.dims[0].attach_scale(time)
    results = read_results(path)
    assert results.signal_names() == ["states/V"]
    np.testing.assert_array_equal(results.time, [0.0, 0.5, 1.0, 1.5])
    assert results.units_of("V") == "m/s"


def test_a_signal_named_like_an_axis_is_refused(tmp_path):
    results = make_results()
    results.add_group("extra", {"time": np.zeros(N_SAMPLES)})
    with pytest.raises(ValueError, match="axes of every group"):
        write_results(results, tmp_path / "run.h5")
