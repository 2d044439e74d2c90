"""`fdc trim` and `fdc linearize` through the CLI: output, files, exit codes 0/2/3."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fdc_cli.cli.main import main

from .conftest import DATA


def run(capsys, *args):
    with pytest.raises(SystemExit) as info:
        main([str(a) for a in args])
    out, err = capsys.readouterr()
    return info.value.code, out, err


def test_trim_json(capsys):
    code, out, err = run(capsys, "trim", "--speed", 45, "--altitude", 609.6, "--json")
    assert code == 0, err
    data = json.loads(out)
    assert {"state", "inputs", "residual", "converged", "warnings", "condition"} <= set(data)
    assert data["converged"] is True
    assert data["state"]["alpha"] == pytest.approx(0.12602600, abs=1e-6)
    assert data["inputs"]["pz"] == pytest.approx(22.657375, abs=1e-6)
    assert data["residual_norm"] <= 1e-10


def test_trim_table(capsys):
    code, out, _ = run(capsys, "trim", "beaver", "--turn-rate", 3, "--altitude", 1000)
    assert code == 0
    assert "alpha" in out and "deg" in out and "residual" in out and "converged" in out


def test_trim_too_slow_exits_3(capsys):
    code, _, err = run(capsys, "trim", "--speed", 15)
    assert code == 3
    assert "15 m/s" in err and "Traceback" not in err


def test_trim_needing_too_much_power_exits_3(capsys):
    code, _, err = run(capsys, "trim", "--speed", 45, "--gamma", 15)
    assert code == 3
    assert "needs pz =" in err and "engine limit is 36.5" in err


@pytest.mark.parametrize(
    "args",
    [
        ["--speed", "abc"],
        ["--gamma", "3", "--pz", "20"],
        ["--turn-rate", "3", "--radius", "300"],
        ["--airspeed-type", "ground"],
        ["--sweep", "colour=1:2:1"],
        ["--sweep", "speed=30:60:-3"],
        ["--rpm", "5000"],
        ["no-such-aircraft.yaml"],
        ["-o", "trim.txt"],
    ],
)
def test_bad_arguments_exit_2(capsys, tmp_path, monkeypatch, args):
    monkeypatch.chdir(tmp_path)
    code, _, err = run(capsys, "trim", *args)
    assert code == 2, err
    assert "Traceback" not in err


@pytest.mark.parametrize("suffix", [".yaml", ".toml", ".json"])
def test_trim_file_round_trip_to_mat(capsys, tmp_path, suffix):
    from scipy.io import loadmat

    trim_path = tmp_path / f"trim{suffix}"
    code, _, err = run(capsys, "trim", "--speed", 45, "--altitude", 609.6, "-o", trim_path)
    assert code == 0, err
    mat = tmp_path / "lin.mat"
    code, out, err = run(capsys, "linearize", trim_path, "-o", mat)
    assert code == 0, err
    assert "short period" in out and "Dutch roll" in out
    data = loadmat(mat)
    assert data["Aac"].shape == (12, 12) and data["Bac"].shape == (12, 12)
    assert data["Cac"].shape == (16, 12) and data["Dac"].shape == (16, 12)
    assert data["xinco"].shape == (12, 1)
    assert data["uaero0"].shape == (4, 1) and data["uprop0"].shape == (2, 1)
    assert data["xinco"][1, 0] == pytest.approx(0.12602600, abs=1e-6)


def test_linearize_hdf5_json_and_subset(capsys, tmp_path):
    import h5py

    from fdc_cli.formats.linear_file import read_linear

    h5 = tmp_path / "lin.h5"
    code, _, err = run(capsys, "linearize", DATA / "test.lin", "-o", h5, "--subset", "longitudinal")
    assert code == 0, err
    with h5py.File(h5) as f:
        assert f["A"].shape == (4, 4)
        assert [s.decode() if isinstance(s, bytes) else s for s in f["A"].attrs["rows"]] == [
            "V",
            "alpha",
            "q",
            "theta",
        ]
        assert next(iter(f["B"].attrs["column_units"])) in ("rad", b"rad")
    model = read_linear(h5)
    assert model.states == ("V", "alpha", "q", "theta")
    code, out, err = run(capsys, "linearize", DATA / "test.lin", "--json")
    assert code == 0, err
    data = json.loads(out)
    names = {m["name"] for m in data["modes"]}
    assert {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral"} <= names
    sp = next(m for m in data["modes"] if m["name"] == "short period")
    assert sp["eigenvalue"][0] < 0 and sp["wn"] > 3
    assert np.array(data["A"]).shape == (12, 12)


def test_linearize_fdc_tri_warns_not_equilibrium(capsys):
    code, _, err = run(capsys, "linearize", DATA / "test.tri", "--subset", "lateral")
    assert code == 0
    assert "not an equilibrium" in err


def test_linearize_bad_inputs_exit_2(capsys, tmp_path):
    code, _, err = run(capsys, "linearize", tmp_path / "missing.yaml")
    assert code == 2 and "file not found" in err
    bad = tmp_path / "bad.yaml"
    bad.write_text("state: {V: 45}\ninputs: {deltae: fast}\n")
    code, _, err = run(capsys, "linearize", bad)
    assert code == 2
    assert "state.alpha" in err and "inputs.deltae" in err and "Traceback" not in err


def test_sweep_csv_and_plot(capsys, tmp_path):
    csv_path = tmp_path / "sweep.csv"
    png = tmp_path / "curve.png"
    code, out, err = run(
        capsys,
        "trim",
        "--sweep",
        "speed=30:60:3",
        "--altitude",
        1828.8,
        "--rpm",
        2000,
        "-o",
        csv_path,
        "--plot",
        png,
    )
    assert code == 0, err
    lines = csv_path.read_text().splitlines()
    assert len(lines) == 12 and lines[0].startswith("speed,")
    assert png.stat().st_size > 0
    code, out, _ = run(capsys, "trim", "--sweep", "speed=45:80:35", "--json")
    assert code == 0
    rows = json.loads(out)
    assert rows[0]["converged"] and not rows[1]["converged"]
    code, _, err = run(capsys, "trim", "--sweep", "speed=80:90:10")
    assert code == 3


def test_linearize_with_trim_options_equals_the_trim_file_route(capsys, tmp_path):
    trim_file = tmp_path / "t.yaml"
    assert run(capsys, "trim", "--speed", "45", "--altitude", "609.6", "-o", str(trim_file))[0] == 0
    code, out, _ = run(capsys, "linearize", str(trim_file), "--json")
    from_file = json.loads(out)
    code2, out2, _ = run(capsys, "linearize", "--speed", "45", "--altitude", "609.6", "--json")
    assert code == code2 == 0
    direct = json.loads(out2)
    np.testing.assert_allclose(direct["A"], from_file["A"], rtol=1e-9, atol=1e-12)
    assert "level flight at 45 m/s" in direct["trim_file"]


def test_linearize_trim_options_errors(capsys, tmp_path):
    trim_file = tmp_path / "t.yaml"
    run(capsys, "trim", "-o", str(trim_file))
    code, _, err = run(capsys, "linearize", str(trim_file), "--speed", "50")
    assert code == 2 and "not both" in err
    code, _, err = run(capsys, "linearize", "--speed", "15")
    assert code == 3 and "valid range" in err


def test_cli_pull_up_and_pitch_rate_are_one_option(capsys):
    results = []
    for option in ("--pull-up", "--pitch-rate"):
        code, out, err = run(capsys, "trim", option, 2, "--altitude", 1000, "--json")
        assert code == 0, err
        results.append(json.loads(out))
    assert results[0]["state"] == results[1]["state"]
    # a steady pull-up at θ̇ with wings level: q = θ̇ (06 §6.1)
    assert results[0]["state"]["q"] == pytest.approx(math.radians(2.0), rel=1e-12)


def test_linearize_json_is_the_layout_of_the_json_file(capsys, tmp_path):
    from fdc_cli.formats.linear_file import read_linear

    out = tmp_path / "lin.json"
    code, printed, err = run(capsys, "linearize", DATA / "test.lin", "--subset", "lateral",
                             "--json", "-o", out)  # fmt: skip
    assert code == 0 and f"wrote {out}" in err
    written = json.loads(out.read_text())
    assert json.loads(printed) == written
    assert written["format"] == "fdc-linear/1" and written["subset"] == "lateral"
    assert {m["name"] for m in written["modes"]} >= {"Dutch roll", "spiral"}
    model = read_linear(out)
    np.testing.assert_array_equal(model.A, np.array(written["A"]))


def test_linearize_matrices_prints_labelled_a_b_c_d(capsys, tmp_path):
    from fdc_cli.formats.linear_file import read_linear

    mat = tmp_path / "lon.mat"
    code, out, err = run(capsys, "linearize", DATA / "test.lin", "--subset", "longitudinal",
                         "--matrices", "-o", mat)  # fmt: skip
    assert code == 0 and f"wrote {mat}" in err
    model = read_linear(mat)
    lines = out.splitlines()
    for key in "ABCD":
        start = next(i for i, line in enumerate(lines) if line.startswith(f"{key} ("))
        matrix = getattr(model, key)
        columns = lines[start + 1].split()
        assert columns == list(model.inputs if key in "BD" else model.states)
        rows = lines[start + 2 : start + 2 + matrix.shape[0]]
        values = np.array([[float(v) for v in row.split()[2:]] for row in rows])
        np.testing.assert_allclose(values, matrix, rtol=1e-3, atol=1e-300)
    assert "short period" in out


def test_linearize_a_trim_file_moved_elsewhere(capsys, tmp_path):
    made = tmp_path / "made.yaml"
    assert run(capsys, "trim", "--speed", "45", "-o", made)[0] == 0
    moved = tmp_path / "elsewhere" / "moved.yaml"
    moved.parent.mkdir()
    made.rename(moved)
    code, out, err = run(capsys, "linearize", moved)
    assert code == 0, err
    assert "short period" in out and "warning" not in err
