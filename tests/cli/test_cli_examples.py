"""Every command's `--help` has an Examples section, and every example runs (exit 0).

The examples run as a user would type them, in order (cli/conventions.EXAMPLES), in a
temporary folder holding a copy of scenarios/ and FDC's aircraft.dat, through the CLI's error
funnel. The simulations are the bundled OLOOP1 (the kernel the getting-started test compiles)
and the CI scenarios the batch tests run.
"""

from __future__ import annotations

import shlex
import shutil

import pytest

from ..conftest import FDC_DATA, ROOT


def command_paths() -> list[str]:
    """Every command and subcommand of `fdc` (groups included), by its path after `fdc`."""
    import click

    from fdc_cli.cli.main import cli

    ctx = click.Context(cli)
    paths = []
    for name in cli.list_commands(ctx):
        command = cli.get_command(ctx, name)
        paths.append(name)
        paths += [f"{name} {sub}" for sub in getattr(command, "commands", {})]
    return paths


def test_every_command_has_examples(fdc):
    from fdc_cli.cli.conventions import example_lines

    assert len(example_lines(fdc("--help").out)) >= 3
    for path in command_paths():
        help_text = fdc(*path.split(), "--help").out
        lines = example_lines(help_text)
        assert lines, f"fdc {path} --help has no examples"
        assert all(line.startswith(f"fdc {path}".split()[0]) for line in lines)
        leaf = path.split()[-1]
        assert all(leaf in line for line in lines), (path, lines)


def test_every_example_runs(fdc, tmp_path, monkeypatch):
    from fdc_cli.cli.conventions import EXAMPLES, example_lines

    shutil.copytree(ROOT / "scenarios", tmp_path / "scenarios")
    shutil.copy(FDC_DATA / "aircraft.dat", tmp_path / "aircraft.dat")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.setenv("FDC_SERVER_DIR", str(tmp_path / "server"))  # `fdc server start`'s own
    paths = command_paths()
    ordered = [p for p in EXAMPLES if p in paths] + [p for p in paths if p not in EXAMPLES]
    ran = 0
    for line in example_lines(fdc("--help").out):  # fdc's own: trim, linearize, sim
        result = fdc(*shlex.split(line)[1:])
        assert result.code == 0, f"{line}\n{result.out}\n{result.err}"
    for path in ordered:
        if len(path.split()) == 1 and any(p.startswith(path + " ") for p in paths):
            continue  # a group: its examples are those of its subcommands
        for line in example_lines(fdc(*path.split(), "--help").out):
            result = fdc(*shlex.split(line)[1:])
            assert result.code == 0, f"{line}\n{result.out}\n{result.err}"
            ran += 1
    assert ran >= len(paths)
    # what the bundled speed-grid campaign says it shows: the same elevator block pitches
    # faster and excites a larger phugoid at higher speed (elevator moment ~ dynamic pressure)
    import h5py

    with h5py.File(tmp_path / "oloop1-speed-grid-results" / "summary.h5") as f:
        speed = f["runs/param.initial.trim.speed"][()]
        q_peak, v_range = f["runs/q_max_abs_deg_s"][()], f["runs/V_range"][()]
    assert list(speed) == [40, 45, 50]
    assert q_peak[0] < q_peak[1] < q_peak[2] and v_range[0] < v_range[1] < v_range[2]


@pytest.mark.parametrize("path", ["trim", "campaign run"])
def test_examples_are_listed_under_their_command(fdc, path):
    text = fdc(*path.split(), "--help").out
    assert "Examples:" in text and text.index("Examples:") > text.index("--help")
