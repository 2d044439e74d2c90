"""End-to-end tests of `fdc sim` and `fdc schema` on the bundled scenarios."""

import json

import h5py
import numpy as np
import pytest

from fdc_cli.formats.hdf5_results import read_results

from ..conftest import ROOT

SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
BEAVER = ROOT / "aircraft" / "beaver.yaml"


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_bundled_scenarios_run(fdc, tmp_path, path):
    out = tmp_path / "r.h5"
    result = fdc("sim", path, "-o", out, "--set", "time.duration=6")
    assert result.code == 0, result.err
    assert "Stop: completed" in result.out
    r = read_results(out)
    assert r.metadata["complete"] and r.time[-1] == pytest.approx(6.0)
    assert r.metadata["scenario_text"].startswith("#")
    assert "# --set time.duration=6" in r.metadata["scenario_text"]


def test_oloop1_file_layout(fdc, tmp_path):
    out = tmp_path / "oloop1.h5"
    assert fdc("sim", ROOT / "scenarios" / "oloop1-elevator-block.yaml", "-o", out, "-q").code == 0
    with h5py.File(out, "r") as f:
        assert f.attrs["complete"] and f.attrs["integrator"] == "rk4"
        assert len(f.attrs["scenario_sha256"]) == 64 and len(f.attrs["aircraft_sha256"]) == 64
        assert f["time"].shape == (1201,)
        for group, count in (("states", 12), ("inputs", 6), ("wind", 9), ("outputs", 66)):
            assert len(f[group]) == count + 1  # the signals and the group's time axis
            for name, ds in f[group].items():
                assert ds.attrs["units"] and ds.attrs["description"], name
                if name != "time":
                    assert ds.dims[0][0].name == f"/{group}/time"
        deltae = f["inputs/deltae"][:]
        trim = f["trim"].attrs  # the initial trim is stored
        assert "json" in trim
    # the elevator block: +3° for the first 2 s, on top of the trim value
    trim_de = deltae[-1]
    assert np.degrees(deltae[0] - trim_de) == pytest.approx(3.0)
    assert deltae[25] == pytest.approx(trim_de)


def test_compressed_results_hold_the_same_values(fdc, tmp_path):
    path = ROOT / "scenarios" / "rudder-doublet.yaml"
    files = {"plain": [], "gzip": ["--compress"], "lzf": ["--compress", "lzf"]}
    for name, option in files.items():
        result = fdc("sim", path, "--set", "time.duration=20", "-q", "-o", tmp_path / name, *option)
        assert result.code == 0, result.err
    plain = read_results(tmp_path / "plain")
    for name in ("gzip", "lzf"):
        with h5py.File(tmp_path / name) as f:
            assert f["outputs/Ax"].compression == name and f["outputs/Ax"].shuffle
        packed = read_results(tmp_path / name)
        for signal in plain.signal_names():
            np.testing.assert_array_equal(packed[signal], plain[signal], err_msg=signal)
        assert (tmp_path / name).stat().st_size < (tmp_path / "plain").stat().st_size
    assert fdc("sim", path, "--compress", "zip").code == 2


def test_a_run_whose_file_exceeds_2_gib_is_announced(capsys):
    from fdc_cli.cli.sim import warn_size
    from fdc_cli.simulation.budget import RunSize

    warn_size(RunSize(members=1, steps=10**6, samples=10**6 + 1, columns=105, bytes=0), None)
    assert capsys.readouterr().err == ""  # 0.84 GB
    warn_size(RunSize(members=100, steps=30000, samples=30001, columns=105, bytes=0), None)
    text = capsys.readouterr().err
    assert text.count("\n") == 1 and text.startswith("fdc: warning: the results file will hold")
    assert "100 members × 30,001 samples × 105 signals" in text and "--compress" in text


def test_default_output_name_in_current_folder(fdc, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = ROOT / "scenarios" / "rudder-doublet.yaml"
    assert fdc("sim", path, "--set", "time.duration=2", "-q").code == 0
    assert (tmp_path / "rudder-doublet.h5").exists()


def test_envelope_exit_writes_incomplete_file_and_exits_4(fdc, tmp_path):
    out = tmp_path / "flap.h5"
    result = fdc(
        "sim",
        ROOT / "scenarios" / "flap-step.yaml",
        "-o",
        out,
        "--set",
        "inputs.deltaf[0].amplitude_deg=10",
        "--set",
        "inputs.deltaf[0].rate_deg_s=2",
    )
    assert result.code == 4, result.err
    assert "simulation stopped: model validity: " in result.err
    assert "INCOMPLETE" in result.out
    r = read_results(out)
    assert not r.metadata["complete"] and r.time[-1] < 90
    # the file ends at the last sample before the stop
    assert 0 <= r.metadata["simulated_time"] - r.time[-1] < r.metadata["output_interval"]


def write(tmp_path, text, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


GOOD = """\
aircraft: {aircraft}
initial:
  trim: {{speed: 45, altitude: 609.6}}
time: {{duration: 10, step: 0.01}}
inputs:
  deltae:
    - {{type: block, start: 0, duration: 2, amplitude_deg: 3}}
"""


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            "time: {duration: 10, step: 0.01}",
            "time: {duration: 10, step: 0.01, dt: 1}",
            ":4: time.dt: unknown field",
        ),
        ("duration: 10,", "duration: ten,", ":4: time.duration: Input should be a valid number"),
        ("step: 0.01}", "step: -0.01}", ":4: time.step: Input should be greater than 0"),
        ("duration: 10,", "duration: 10.005,", "not a whole number of steps"),
        ("type: block,", "type: blok,", ":7: inputs.deltae[0]: unknown input type 'blok'"),
        (
            "start: 0, duration: 2, amplitude_deg: 3}",
            "start: 0, duration: 2, amplitude_deg: 3}\n  tables:",
            ":8: inputs.tables: unknown field",
        ),
        ("amplitude_deg: 3}", "amplitude_deg: 3, amplitude: 0.05}", "not both"),
    ],
)
def test_bad_scenarios_exit_2_with_file_line_and_field(fdc, tmp_path, old, new, message):
    text = GOOD.format(aircraft=BEAVER)
    assert old in text
    path = write(tmp_path, text.replace(old, new))
    out = tmp_path / "r.h5"
    result = fdc("sim", path, "-o", out)
    assert result.code == 2, result.err
    assert f"fdc: error: {path}" in result.err
    assert message in result.err, result.err
    assert "Traceback" not in result.err
    assert not out.exists()


def test_missing_aircraft_file_and_table_problems(fdc, tmp_path):
    path = write(tmp_path, GOOD.format(aircraft="nowhere/plane.yaml"))
    result = fdc("sim", path)
    assert (
        result.code == 2
        and "aircraft file not found" in result.err
        and ":1: aircraft:" in result.err
    )
    table = GOOD.format(aircraft="beaver").replace(
        "{type: block, start: 0, duration: 2, amplitude_deg: 3}",
        "{type: table, time: [0, 2, 1], value_deg: [0, 1, 2]}",
    )
    result = fdc("sim", write(tmp_path, table, "table.yaml"))
    assert result.code == 2 and "strictly increasing" in result.err


def test_toml_scenario_and_set_overrides(fdc, tmp_path):
    path = write(
        tmp_path,
        """\
aircraft = "beaver"
[initial.trim]
speed = 45
[time]
duration = 4
step = 0.02
[[inputs.deltaa]]
type = "doublet"
start = 1
half_duration = 0.5
amplitude_deg = 2
""",
        "s.toml",
    )
    out = tmp_path / "s.h5"
    result = fdc("sim", path, "-o", out, "--set", "initial.trim.altitude=1000", "-q")
    assert result.code == 0, result.err
    r = read_results(out)
    assert r["H"][0] == pytest.approx(1000.0)
    assert r.metadata["step"] == 0.02
    bad = fdc("sim", path, "--set", "time.duration=-4")
    assert bad.code == 2 and "(from --set)" in bad.err
    bad = fdc("sim", path, "--set", "nonsense")
    assert bad.code == 2 and "PATH=VALUE" in bad.err


def test_schema_is_json_schema_of_scenarios(fdc):
    result = fdc("schema")
    assert result.code == 0
    schema = json.loads(result.out)
    assert schema["title"] == "fdc scenario"
    for key in ("aircraft", "initial", "time", "inputs", "wind", "stop", "ensemble", "model"):
        assert key in schema["properties"]


def test_a_check_of_a_signal_the_run_does_not_record_is_refused_before_the_run(fdc, tmp_path):
    text = GOOD.format(aircraft="beaver") + (
        "checks:\n"
        "  - {name: pitch, type: max_abs, signal: theta_deg, limit: 20}\n"
        "  - {name: typo, type: max_abs, signal: thetaa_deg, limit: 20}\n"
        "  - {name: not recorded, type: max_abs, signal: alpha_deg, limit: 20}\n"
        "record: [states]\n"
    )
    path = write(tmp_path, text)
    out = tmp_path / "r.h5"
    result = fdc("sim", path, "-o", out)
    assert result.code == 2, result.err
    lines = result.err.strip().splitlines()
    # states hold alpha; the outputs (not recorded here) would not be needed for it
    assert len(lines) == 1, result.err
    assert f"{path}:10: checks[1].signal: no signal 'thetaa_deg'; did you mean" in lines[0]
    assert not out.exists()
    result = fdc("sim", path, "-o", out, "--set", "checks[2].signal=pitch_deg")
    assert result.code == 2 and "checks[2].signal: no signal 'pitch_deg'" in result.err
