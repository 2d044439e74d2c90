"""Results as xarray Datasets and pandas DataFrames, and their notebook display."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from fdc_cli.simulation import interop
from fdc_cli.simulation.results import Results

TIME = np.array([0.0, 0.5, 1.0])


def single() -> Results:
    return Results(
        TIME,
        {"states": {"V": np.array([45.0, 46.0, 47.0]), "alpha": np.zeros(3)},
         "navigation/ils1": {"loc": np.array([1.0, 2.0, 3.0])}},
        units={"states": {"V": "m/s", "alpha": "rad"}, "navigation/ils1": {"loc": "deg"}},
        descriptions={"states": {"V": "true airspeed"}},
        metadata={"seed": 7, "scenario_file": "a<b>.yaml", "extra": {"nested": 1}},
    )  # fmt: skip


def ensemble() -> Results:
    V = np.array([[1.0, 2.0, 3.0], [10.0, 20.0, 30.0]])
    return Results(TIME, {"states": {"V": V}}, 2, units={"states": {"V": "m/s"}})


def test_to_xarray_of_a_group_has_a_time_coordinate_and_units():
    ds = single().to_xarray("states")
    assert list(ds.data_vars) == ["V", "alpha"]
    assert ds["V"].dims == ("time",)
    np.testing.assert_array_equal(ds["time"].values, TIME)
    assert ds["time"].attrs["units"] == "s"
    assert ds["V"].attrs == {"units": "m/s", "description": "true airspeed",
                             "long_name": "true airspeed"}  # fmt: skip
    assert ds["alpha"].attrs["long_name"] == "alpha"  # no description: the name
    assert ds["V"].sel(time=0.5).item() == 46.0
    assert ds.attrs["group"] == "states" and ds.attrs["seed"] == 7
    assert "extra" not in ds.attrs  # only scalar metadata


def test_to_xarray_of_all_groups_names_variables_by_group():
    ds = single().to_xarray()
    assert list(ds.data_vars) == ["states/V", "states/alpha", "navigation/ils1/loc"]
    assert ds["navigation/ils1/loc"].attrs["units"] == "deg"


def test_to_xarray_of_an_ensemble_has_member_and_time():
    ds = ensemble().to_xarray("states")
    assert ds["V"].dims == ("member", "time")
    np.testing.assert_array_equal(ds["member"].values, [0, 1])
    assert ds["V"].sel(member=1, time=1.0).item() == 30.0
    assert float(ds["V"].mean("member").sel(time=0.0)) == 5.5


def test_to_dataframe_is_indexed_by_time():
    df = single().to_dataframe("states")
    assert list(df.columns) == ["V", "alpha"]
    assert df.index.name == "time"
    assert df.loc[1.0, "V"] == 47.0
    assert df.attrs["units"] == {"V": "m/s", "alpha": "rad"}
    assert list(single().to_dataframe().columns) == [
        "states/V", "states/alpha", "navigation/ils1/loc"]  # fmt: skip


def test_to_dataframe_of_an_ensemble_is_indexed_by_member_and_time():
    df = ensemble().to_dataframe("states")
    assert df.index.names == ["member", "time"]
    assert len(df) == 6
    assert df.loc[(1, 0.5), "V"] == 20.0
    assert df.loc[(0, 1.0), "V"] == 3.0


def test_an_unknown_group_is_named():
    with pytest.raises(KeyError, match="no group 'wind'"):
        single().to_xarray("wind")


def test_missing_xarray_is_a_clear_error(monkeypatch):
    real = importlib.import_module

    def without_xarray(name, *args):
        if name in ("xarray", "pandas"):
            raise ImportError(f"No module named {name!r}")
        return real(name, *args)

    monkeypatch.setattr(interop.importlib, "import_module", without_xarray)
    with pytest.raises(ImportError, match=r"to_xarray needs xarray.*fdc\[interop\]"):
        single().to_xarray()
    with pytest.raises(ImportError, match=r"to_dataframe needs pandas"):
        single().to_dataframe()


def test_html_is_a_compact_escaped_table():
    page = single()._repr_html_()
    assert page.startswith("<table>") and page.endswith("</table>")
    assert "single run, 3 samples, 0 to 1 s" in page
    assert "<td>states</td><td>2</td><td>V, alpha</td>" in page
    assert "a&lt;b&gt;.yaml" in page and "a<b>" not in page
    many = Results(TIME, {"outputs": {f"s{i}": np.zeros(3) for i in range(30)}})
    assert "… and 18 more" in many._repr_html_()
    assert "2 members" in ensemble()._repr_html_()
