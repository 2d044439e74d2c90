"""Results: name lookup, member views, and the HDF5 file (round trip, scales, atomic write)."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.formats.hdf5_results import FORMAT, read_results, write_results
from fdc_cli.model.signals import INPUTS, OUTPUTS, STATES
from fdc_cli.simulation.results import Results

N_SAMPLES = 51


def make_results(members: int | None = None, seed: int = 0) -> Results:
    rng = np.random.default_rng(seed)
    time = np.linspace(0.0, 5.0, N_SAMPLES)
    shape = (N_SAMPLES,) if members is None else (members, N_SAMPLES)
    metadata = {
        "fdc_version": "0.1.0",
        "scenario_text": "time: {duration: 5}\n# ünïcode\n",
        "scenario_sha256": "ab" * 32,
        "scenario_file": "s.yaml",
        "aircraft_file": "beaver",
        "aircraft_sha256": "cd" * 32,
        "created": "2026-01-01T12:00:00Z",
        "seed": 42,
        "integrator": "rk4",
        "step": 0.01,
        "output_interval": 0.1,
        "complete": False,
        "stop_reason": "altitude below 0 m",
        "optional": None,
        "extra": {"a": [1, 2]},
    }
    if members is not None:
        metadata["member_stop_reason"] = ["" if i % 2 else "V above 80 m/s" for i in range(members)]
        metadata["member_stop_time"] = np.array([np.nan if i % 2 else 3.0 for i in range(members)])
        metadata["member_complete"] = [bool(i % 2) for i in range(members)]
    results = Results(
        time,
        {},
        members,
        metadata=metadata,
        trim={
            "state": {"V": 45.0, "alpha": np.float64(0.126)},
            "inputs": {"n": 1800.0, "pz": 22.66},
            "condition": {"speed": 45, "speed_type": "true", "flaps": [0, 1.5]},
            "converged": True,
        },
    )
    for group, signals in (("states", STATES), ("inputs", INPUTS), ("outputs", OUTPUTS[:8])):
        results.add_group(group, {s.name: rng.standard_normal(shape) for s in signals}, signals)
    results.add_group(
        "navigation/ils1", {"u": rng.standard_normal(shape), "V": rng.standard_normal(shape)}
    )
    results.units["navigation/ils1"] = {"u": "deg", "V": "m/s"}
    return results


# --- Results accessors --------------------------------------------------------------------------


def test_lookup_by_bare_and_qualified_name():
    res = make_results()
    assert res["alpha"] is res.groups["states"]["alpha"]
    assert res["states/alpha"] is res["alpha"]
    assert res["navigation/ils1/u"] is res.groups["navigation/ils1"]["u"]
    assert res.units_of("alpha") == "rad" and res.units_of("time") == "s"
    assert res.units_of("navigation/ils1/V") == "m/s"
    assert res.description_of("states/V") == "true airspeed"
    assert "states/q" in res.signal_names() and res.signal_names()[0] == "states/V"
    assert "pz" in res and "nope" not in res


def test_ambiguous_and_unknown_names_raise_with_suggestions():
    res = make_results()
    with pytest.raises(KeyError, match=r"states/V, navigation/ils1/V"):
        res["V"]
    with pytest.raises(KeyError, match=r"did you mean.*alpha"):
        res["alhpa"]
    with pytest.raises(KeyError, match=r"did you mean.*states/theta"):
        res["state/theta"]
    with pytest.raises(
        KeyError, match=r"no signal .zzzzzz.; the results hold \d+ signals in states, inputs"
    ):
        res["zzzzzz"]


def test_shapes_are_checked():
    with pytest.raises(ValueError, match="expected \\(3,\\)"):
        Results(np.arange(3.0), {"states": {"V": np.zeros(4)}})
    with pytest.raises(ValueError, match="expected \\(2, 3\\)"):
        Results(np.arange(3.0), {"states": {"V": np.zeros(3)}}, members=2)
    with pytest.raises(ValueError, match="invalid group name"):
        Results(np.arange(3.0), {"time": {"V": np.zeros(3)}})


def test_member_view():
    res = make_results(members=4)
    one = res.member(1)
    assert one.members is None
    np.testing.assert_array_equal(one["states/V"], res["states/V"][1])
    assert one.metadata["stop_reason"] == ""
    assert one.metadata["complete"] is True and one.metadata["member"] == 1
    assert not any(key.startswith("member_") for key in one.metadata)
    last = res.member(-1)
    np.testing.assert_array_equal(last["q"], res["q"][3])
    assert last.metadata["stop_time"] != last.metadata["stop_time"]  # NaN: did not stop
    assert res.member(0).metadata["stop_time"] == 3.0
    with pytest.raises(IndexError):
        res.member(4)
    with pytest.raises(ValueError, match="single run"):
        one.member(0)


# --- HDF5 round trip ------------------------------------------------------------------------------


@pytest.mark.parametrize("members", [None, 3])
def test_round_trip(tmp_path, members):
    res = make_results(members)
    path = tmp_path / "run.h5"
    write_results(res, path)
    back = read_results(path)
    assert back == res
    assert back.members == members
    assert back.signal_names() == res.signal_names()
    for name in res.signal_names():
        np.testing.assert_array_equal(back[name], res[name])
        assert back.units_of(name) == res.units_of(name)
        assert back.description_of(name) == res.description_of(name)
    assert back.trim["state"]["alpha"] == 0.126 and back.trim["converged"] is True
    assert back.metadata["complete"] is False and isinstance(back.metadata["seed"], int)
    assert back.metadata["optional"] is None and back.metadata["extra"] == {"a": [1, 2]}
    assert back.metadata["scenario_text"] == res.metadata["scenario_text"]
    assert list(tmp_path.iterdir()) == [path]


def test_round_trip_compressed_and_empty_group(tmp_path):
    res = make_results()
    res.groups["autopilot"] = {}
    write_results(res, tmp_path / "c.h5", compression="gzip")
    back = read_results(tmp_path / "c.h5")
    assert back == res and "autopilot" in back.groups
    with h5py.File(tmp_path / "c.h5") as f:
        assert f["states/V"].compression == "gzip"


def test_layout_for_plain_h5py(tmp_path):
    single, ensemble = make_results(), make_results(members=3)
    write_results(single, tmp_path / "s.h5")
    write_results(ensemble, tmp_path / "e.h5")
    with h5py.File(tmp_path / "s.h5", "r") as f:
        assert f.attrs["format"] == FORMAT
        assert f.attrs["stop_reason"] == "altitude below 0 m"
        assert f.attrs["complete"] == np.False_
        assert f["time"].attrs["units"] == "s" and f["time"].is_scale
        ds = f["states/alpha"]
        assert ds.shape == (N_SAMPLES,)
        assert ds.attrs["units"] == "rad" and ds.attrs["description"] == "angle of attack"
        assert ds.dims[0][0].name == "/states/time"  # each group has its own axes
        assert f["navigation/ils1/u"].dims[0][0].name == "/navigation/ils1/time"
        assert f["trim/state"].attrs["V"] == 45.0 and "json" in f["trim"].attrs
        assert "member" not in f
    with h5py.File(tmp_path / "e.h5", "r") as f:
        ds = f["outputs/u"]
        assert ds.shape == (3, N_SAMPLES)
        assert ds.dims[0][0].name == "/outputs/member"
        assert ds.dims[1][0].name == "/outputs/time"
        np.testing.assert_array_equal(f["member"][()], [0, 1, 2])
        assert list(f.attrs["member_stop_reason"]) == ensemble.metadata["member_stop_reason"]
        np.testing.assert_array_equal(
            f.attrs["member_stop_time"], ensemble.metadata["member_stop_time"]
        )


# --- atomic write -------------------------------------------------------------------------------


def test_failed_write_leaves_no_file(tmp_path):
    res = make_results()
    res.groups["outputs"]["bad"] = np.array([object()] * N_SAMPLES, dtype=object)
    path = tmp_path / "run.h5"
    with pytest.raises(TypeError):
        write_results(res, path)
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_the_previous_file(tmp_path):
    path = tmp_path / "run.h5"
    write_results(make_results(seed=1), path)
    before = path.read_bytes()
    res = make_results(seed=2)
    res.groups["outputs"]["bad"] = np.array([object()] * N_SAMPLES, dtype=object)
    with pytest.raises(TypeError):
        write_results(res, path)
    assert path.read_bytes() == before
    assert list(tmp_path.iterdir()) == [path]


def test_reserved_metadata_key_rejected(tmp_path):
    res = make_results()
    res.metadata["format"] = "mine"
    with pytest.raises(ValueError, match="reserved"):
        write_results(res, tmp_path / "r.h5")
    assert list(tmp_path.iterdir()) == []


# --- bad files ----------------------------------------------------------------------------------


def _problem(path) -> str:
    with pytest.raises(InputFileError) as info:
        read_results(path)
    [problem] = info.value.problems
    assert problem.file == str(path)
    return problem.message


def test_missing_file(tmp_path):
    assert _problem(tmp_path / "none.h5") == "file not found"


def test_not_hdf5(tmp_path):
    path = tmp_path / "text.h5"
    path.write_text("time,V\n0,45\n")
    assert "not an HDF5 file" in _problem(path)


def test_hdf5_but_not_fdc(tmp_path):
    path = tmp_path / "other.h5"
    with h5py.File(path, "w") as f:
        f["time"] = np.arange(3.0)
    assert "not an fdc results file (no 'format' attribute" in _problem(path)


def test_other_format_version(tmp_path):
    path = tmp_path / "future.h5"
    write_results(make_results(), path)
    with h5py.File(path, "a") as f:
        f.attrs["format"] = "fdc-results/9"
    assert "unsupported results format 'fdc-results/9'" in _problem(path)
