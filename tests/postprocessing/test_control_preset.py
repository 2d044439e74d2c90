"""The `control` plot preset shows a scenario's control laws: references with the
responses, commands over the applied increments, every block output, with units."""

from __future__ import annotations

from pathlib import Path

import fdc_cli
from fdc_cli.postprocessing import plots

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "control" / "altitude-hold.yaml"


def test_the_control_preset_draws_references_commands_and_blocks():
    results = fdc_cli.simulate(SCENARIO)
    figures = plots.preset_figures(results, "control")
    titles = [f._suptitle.get_text() for f in figures]
    assert [t.split(" — ")[0] for t in titles] == [
        "control laws: references and responses",
        "control laws: commands and applied increments",
        "control laws: block outputs",
    ]
    labels = [[ax.get_ylabel() for ax in f.get_axes() if ax.get_visible()] for f in figures]
    assert "H [m]" in labels[0] and "H_ref [m]" not in labels[0]  # drawn over its response
    altitude = next(ax for ax in figures[0].get_axes() if ax.get_ylabel() == "H [m]")
    assert "H reference" in [line.get_label() for line in altitude.get_lines()]
    # the elevator command dashed over the increment applied, in the elevator's colour; a
    # block merely named *_command has its own axes
    assert "Δδe [rad]" in labels[1] and "climb_command [rad]" in labels[1]
    elevator = next(ax for ax in figures[1].get_axes() if ax.get_ylabel() == "Δδe [rad]")
    styles = {line.get_label(): line.get_linestyle() for line in elevator.get_lines()}
    assert styles == {"Δδe": "-", "Δδe command": "--"}
    assert "attitude_limited [rad]" in labels[2]  # units inferred along the wiring
