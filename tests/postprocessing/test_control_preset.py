"""The `control` plot preset shows a scenario's control laws: references with the
responses, commands with the applied increments, every block output, with units."""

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
    assert "deltae_command [rad]" in labels[1] and "deltae_applied [rad]" in labels[1]
    assert "attitude_limited [rad]" in labels[2]  # units inferred along the wiring
