"""The commands of docs/getting-started.md run as written (```sh blocks, then ```python).

They run in order in a temporary folder holding a copy of scenarios/, with the venv's `fdc`
first on PATH, as a reader in the repository folder would run them.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "getting-started.md"


def blocks(language: str) -> list[str]:
    return re.findall(rf"^```{language}\n(.*?)^```", PAGE.read_text(), re.M | re.S)


def commands() -> list[str]:
    lines = [line.strip() for block in blocks("sh") for line in block.splitlines()]
    return [line for line in lines if line and not line.startswith("#")]


def test_the_page_has_commands():
    found = commands()
    assert any(c.startswith("fdc trim") for c in found)
    assert any(c.startswith("fdc linearize") for c in found)
    assert any(c.startswith("fdc sim") for c in found)
    assert any(c.startswith("fdc plot") for c in found)
    assert all(c.startswith("fdc ") for c in found), "only fdc commands in ```sh blocks"


def test_getting_started_commands_run(tmp_path):
    shutil.copytree(ROOT / "scenarios", tmp_path / "scenarios")
    bin_dir = Path(sys.executable).parent
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}"}
    env.pop("DISPLAY", None)
    env["MPLBACKEND"] = "Agg"
    for command in commands():
        done = subprocess.run(
            command, shell=True, cwd=tmp_path, env=env, capture_output=True, text=True
        )
        assert done.returncode == 0, f"{command}\n{done.stdout}\n{done.stderr}"
    for name in ("trim.yaml", "curve.png", "poles.png", "oloop1.h5", "oloop1.png",
                 "phugoid.png", "oloop1.csv", "ensemble.png", "compare.png"):  # fmt: skip
        assert (tmp_path / name).stat().st_size > 0, name
    for code in blocks("python"):
        done = subprocess.run(
            [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True
        )
        assert done.returncode == 0, f"{code}\n{done.stderr}"
