"""`fdc results`: summary, --stats, --export csv|json, --json, and the error cases."""

from __future__ import annotations

import json

import numpy as np

from fdc_cli.postprocessing.export import read_csv
from tests.postprocessing import fixtures

# the session fixtures of the post-processing tests (small results files)
result_files = fixtures.result_files
loaded = fixtures.loaded


def test_summary_lists_metadata_and_signals(fdc, result_files):
    r = fdc("results", result_files["single"])
    assert r.code == 0, r.err
    for text in ("fdc 0.1.0", "oloop1-elevator-block.yaml", "DHC-2 Beaver", "seed 0",
                 "complete: completed", "OLOOP1", "states/V", "m/s", "true airspeed",
                 "outputs/Hdot"):  # fmt: skip
        assert text in r.out, text
    ens = fdc("results", result_files["ensemble_stopped"])
    assert "ensemble of 5 members" in ens.out and "stopped early" in ens.out
    stopped = fdc("results", result_files["stopped"])
    assert "altitude H below 600 m" in stopped.out


def test_json_for_scripts(fdc, result_files, loaded):
    r = fdc("results", result_files["single"], "--json")
    assert r.code == 0
    data = json.loads(r.out)
    assert data["members"] is None and data["complete"] is True
    assert data["metadata"]["fdc_version"] == "0.1.0"
    assert [s["name"] for s in data["signals"]] == loaded["single"].signal_names()
    r = fdc("results", result_files["ensemble"], "--json", "--stats", "--signals", "V,alpha")
    data = json.loads(r.out)
    assert [s["name"] for s in data["stats"]] == ["states/V", "states/alpha"]
    assert data["stats"][0]["max"] == float(loaded["ensemble"]["V"].max())


def test_stats_table(fdc, result_files, loaded):
    r = fdc("results", result_files["single"], "--stats", "--signals", "V", "--signals", "q")
    assert r.code == 0
    lines = r.out.splitlines()
    assert lines[0].split()[:4] == ["signal", "units", "min", "max"]
    assert lines[1].split()[0] == "states/V" and lines[2].split()[0] == "states/q"
    assert float(lines[1].split()[3]) == float(f"{loaded['single']['V'].max():.6g}")
    deg = fdc("results", result_files["single"], "--stats", "--signals", "alpha", "--deg")
    assert "deg" in deg.out
    per = fdc("results", result_files["ensemble"], "--stats", "--signals", "V", "--per-member")
    assert len(per.out.splitlines()) == 1 + loaded["ensemble"].members


def test_export_csv_round_trips(fdc, result_files, loaded, tmp_path):
    out = tmp_path / "single.csv"
    r = fdc("results", result_files["single"], "--export", "csv", "-o", out)
    assert r.code == 0, r.err
    table = read_csv(out)
    res = loaded["single"]
    np.testing.assert_array_equal(table.time, res.time)
    for name in res.signal_names():
        np.testing.assert_array_equal(table.signals[name], res[name])
    r = fdc("results", result_files["ensemble"], "--export", "csv", "--signals", "V",
            "--units", "header")  # fmt: skip
    table = read_csv(r.out)
    np.testing.assert_array_equal(table.signals["states/V"], loaded["ensemble"]["V"])
    assert table.units["states/V"] == "m/s"


def test_export_json_and_suffix(fdc, result_files, loaded, tmp_path):
    out = tmp_path / "x.json"
    r = fdc("results", result_files["single"], "-o", out, "--signals", "outputs/C?",
            "--time", "1:2")  # fmt: skip
    assert r.code == 0, r.err
    data = json.loads(out.read_text())
    assert list(data["signals"]) == ["outputs/CX", "outputs/CY", "outputs/CZ", "outputs/Cl",
                                     "outputs/Cm", "outputs/Cn"]  # fmt: skip
    assert min(data["time"]) >= 1.0 and max(data["time"]) <= 2.0


def test_errors_exit_2_with_clear_messages(fdc, result_files, tmp_path):
    r = fdc("results", tmp_path / "missing.h5")
    assert r.code == 2 and "not found" in r.err and "Traceback" not in r.err
    text = tmp_path / "text.h5"
    text.write_text("not hdf5\n")
    r = fdc("results", text)
    assert r.code == 2 and "not an HDF5 file" in r.err
    import h5py

    other = tmp_path / "other.h5"
    with h5py.File(other, "w") as f:
        f["x"] = [1.0]
    r = fdc("results", other)
    assert r.code == 2 and "fdc results" in r.err
    r = fdc("results", result_files["single"], "--stats", "--signals", "alpah")
    assert r.code == 2 and "did you mean" in r.err and "alpha" in r.err
    r = fdc("results", result_files["single"], "--export", "csv", "--signals", "nope/*")
    assert r.code == 2 and "no signal matches" in r.err
    r = fdc("results", result_files["single"], "-o", tmp_path / "x.txt")
    assert r.code == 2 and ".csv, .json, .mat, .nc, .parquet" in r.err
    r = fdc("results", result_files["single"], "--export", "csv", "--stats")
    assert r.code == 2
    r = fdc("results", result_files["single"], "--stats", "--time", "5:1")
    assert r.code == 2 and "END" in r.err
