"""Shared fixtures: the bundled aircraft, FDC reference data, and a CLI runner."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
FDC_DATA = ROOT / "tests" / "data" / "fdc"
TRI_FILES = sorted(FDC_DATA.glob("*.tri"))


@pytest.fixture(scope="session")
def beaver():
    from fdc_cli import load_aircraft

    return load_aircraft("beaver")


@pytest.fixture(scope="session")
def testplane():
    from fdc_cli import load_aircraft

    return load_aircraft("testplane")


def trim_point(model_x_u_name: str = "test.lin"):
    """State and inputs of an FDC trim or linear-model file."""
    from fdc_cli.formats.fdc_files import read_fdc_trim

    trim = read_fdc_trim(FDC_DATA / model_x_u_name)
    return trim.x.copy(), trim.u.copy()


@pytest.fixture(scope="session", autouse=True)
def _own_server_folder(tmp_path_factory):
    """The commands the tests run reach only the servers the tests start, never a server of
    the user's: each test process (each pytest-xdist worker) has a socket folder of its own,
    so a server started by one test (docs/getting-started.md's `fdc server start`) does not
    serve the commands of tests running beside it. Tests of the server set their own."""
    folder = tmp_path_factory.mktemp("servers")
    folder.chmod(0o700)  # the client uses only a private folder
    patch = pytest.MonkeyPatch()
    patch.setenv("FDC_SERVER_DIR", str(folder))
    yield
    patch.undo()


@pytest.fixture(autouse=True)
def _no_user_config(monkeypatch):
    """The tests see fdc's own defaults, not the configuration file of whoever runs them."""
    monkeypatch.setenv("FDC_CONFIG", "")


@dataclass
class CliResult:
    code: int
    out: str
    err: str


@pytest.fixture
def fdc(capsys):
    """Run the fdc CLI in-process through its error funnel: fdc("aircraft", "show")."""
    from fdc_cli.cli.main import main

    def run(*args: str) -> CliResult:
        capsys.readouterr()
        with pytest.raises(SystemExit) as info:
            main([str(a) for a in args])
        captured = capsys.readouterr()
        return CliResult(int(info.value.code or 0), captured.out, captured.err)

    return run


def relative_error(value, reference):
    """|value - reference| / max(|reference|, 1), elementwise."""
    value, reference = np.asarray(value), np.asarray(reference)
    return np.abs(value - reference) / np.maximum(np.abs(reference), 1.0)
