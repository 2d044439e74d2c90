"""The examples of docs/python-api.md run as written, in order, in one namespace.

They run in a temporary folder holding a copy of scenarios/ (the page's file names are
relative to the repository folder), in this process so the compiled kernels are shared.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "python-api.md"


def blocks() -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", PAGE.read_text(encoding="utf-8"), re.M | re.S)


def test_the_page_covers_the_library_operations():
    code = "\n".join(blocks())
    for call in ("load_aircraft(", "fdc_cli.trim(", "fdc_cli.linearize(", ".to_control()",
                 "fdc_cli.simulate(", "read_scenario(", "read_results(", ".to_xarray(",
                 "xr.open_dataset(", ".to_dataframe(", "fdc_cli.Simulation(", "controller=",
                 ".set_state(", ".reset(", ".results()", "FlightVectorEnv(", "envs.step(",
                 "gymnasium.make("):  # fmt: skip
        assert call in code, call


def test_the_examples_run(tmp_path, monkeypatch, capsys):
    pytest.importorskip("xarray")
    pytest.importorskip("pandas")
    pytest.importorskip("h5netcdf")
    pytest.importorskip("gymnasium")
    shutil.copytree(ROOT / "scenarios", tmp_path / "scenarios")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": "__main__"}
    for number, code in enumerate(blocks(), 1):
        try:
            exec(compile(code, f"{PAGE.name} example {number}", "exec"), namespace)
        except Exception as exc:
            pytest.fail(f"example {number} failed: {exc!r}\n{code}")
    assert (tmp_path / "doublet.h5").is_file()
    assert "short period:" in capsys.readouterr().out
