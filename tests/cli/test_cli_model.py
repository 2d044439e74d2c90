"""End-to-end tests of the model commands: fdc aircraft, eval, signals, --help."""

import json
import subprocess
import sys

import numpy as np
import pytest

from fdc_cli.formats.fdc_files import read_fdc_trim

from ..conftest import FDC_DATA, ROOT, relative_error


def test_help_lists_commands_and_exit_codes(fdc):
    result = fdc("--help")
    assert result.code == 0
    for word in ("aircraft", "eval", "signals", "Exit status"):
        assert word in result.out


def test_help_does_not_import_the_numerical_stack():
    code = (
        "import sys\nfrom fdc_cli.cli.main import main\n"
        "try:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
        "print(sorted(m for m in ('numpy', 'numba', 'scipy', 'pydantic') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "[]"


def test_version(fdc):
    result = fdc("--version")
    assert result.code == 0 and "fdc" in result.out


def test_aircraft_show(fdc):
    result = fdc("aircraft", "show", "beaver")
    assert result.code == 0
    assert "DHC-2 Beaver" in result.out
    assert "CYbdot" not in result.out  # equations, not term names
    assert "0.16·betadot_b2V" in result.out
    assert "2288.231 kg" in result.out


def test_aircraft_validate_good_and_bad(fdc, tmp_path):
    assert fdc("aircraft", "validate", ROOT / "aircraft" / "testplane.yaml").code == 0
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        (ROOT / "aircraft" / "beaver.yaml")
        .read_text()
        .replace("mass: 2288.231", "mass: -1")
        .replace("Iy: 6928.93", "Iy: x")
    )
    result = fdc("aircraft", "validate", bad)
    assert result.code == 2
    lines = result.err.strip().splitlines()
    assert len(lines) == 2
    assert all(line.startswith(f"fdc: error: {bad}:") for line in lines)
    assert "mass_properties.mass: Input should be greater than 0" in result.err
    assert "Traceback" not in result.err


@pytest.mark.parametrize("suffix", [".yaml", ".toml"])
def test_import_fdc_writes_a_valid_equivalent_file(fdc, tmp_path, suffix, beaver):
    out = tmp_path / f"imported{suffix}"
    result = fdc("aircraft", "import-fdc", FDC_DATA / "aircraft.dat", "-o", out)
    assert result.code == 0, result.err
    assert fdc("aircraft", "validate", out).code == 0
    from fdc_cli import load_aircraft

    x, u = read_fdc_trim(FDC_DATA / "test.tri").x, read_fdc_trim(FDC_DATA / "test.tri").u
    np.testing.assert_allclose(
        load_aircraft(out).derivatives(x, u), beaver.derivatives(x, u), rtol=1e-10, atol=1e-14
    )
    again = fdc("aircraft", "import-fdc", FDC_DATA / "aircraft.dat", "-o", out)
    assert again.code == 2 and "--force" in again.err


def test_import_fdc_errors(fdc, tmp_path):
    result = fdc("aircraft", "import-fdc", tmp_path / "missing.dat", "-o", tmp_path / "a.yaml")
    assert result.code == 2 and "file not found" in result.err
    result = fdc("aircraft", "import-fdc", FDC_DATA / "aircraft.dat", "-o", tmp_path / "a.txt")
    assert result.code == 2 and "unknown file type" in result.err
    assert not (tmp_path / "a.yaml").exists()


@pytest.mark.parametrize("name", ["test.tri", "cr3540.tri"])
def test_eval_json_reproduces_fdc(fdc, name):
    result = fdc("eval", "--at", FDC_DATA / name, "--json")
    assert result.code == 0, result.err
    data = json.loads(result.out)
    xdot = list(data["derivatives"].values())
    assert relative_error(xdot, read_fdc_trim(FDC_DATA / name).xdot).max() <= 1e-9
    assert set(data) == {"aircraft", "state", "inputs", "wind", "derivatives", "outputs"}
    assert "Vc" in data["outputs"] and "Hdot" in data["derivatives"]


def test_eval_table_and_settings(fdc):
    result = fdc("eval", "--set", "V=40", "--set", "alpha_deg=8", "--set", "pz=25")
    assert result.code == 0, result.err
    assert "Vc" in result.out and "derivative" in result.out
    data = json.loads(fdc("eval", "--set", "alpha_deg=8", "--json").out)
    assert data["state"]["alpha"] == pytest.approx(np.radians(8))


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--set", "alpha=abc"], "not a number"),
        (["--set", "wingspan=3"], "NAME one of"),
        (["--set", "V=-3"], "airspeed V must be positive"),
        (["--at", "nowhere.tri"], "file not found"),
        (["--bogus"], "fdc: error: fdc eval: no such option '--bogus'"),
    ],
)
def test_eval_bad_arguments_exit_2(fdc, args, message):
    result = fdc("eval", *args)
    assert result.code == 2
    assert message in result.err
    assert "Traceback" not in result.err


def test_signals_listing_and_docs_in_sync(fdc):
    result = fdc("signals", "--group", "outputs")
    assert result.code == 0 and "Rc" in result.out and "V " not in result.out.split("\n")[1]
    markdown = fdc("signals", "--markdown").out
    assert (ROOT / "docs" / "signals.md").read_text() == markdown, "run `make docs`"
