"""Report-ready time histories of a real autopilot run (the bundled go-around): deflections of
one kind on one axes with each command dashed over its deflection in the surface's colour,
engine inputs on their own axes, legends beside the axes, and event labels in a strip of
their own that no data line crosses (checked in display coordinates, as drawn by Agg)."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba

from fdc_cli.postprocessing import plots
from fdc_cli.postprocessing.panels import TIMELINE, axes_plan

AUTOPILOT_FIGURE = "autopilot commands and actuators"


def _units(name: str) -> str:
    return {"inputs/n": "rpm", "inputs/pz": "inHg"}.get(name, "rad")


def test_deflections_share_an_axes_and_commands_pair_with_their_surface():
    names = ["autopilot/cmd_e", "autopilot/act_in_e", "autopilot/ddeltae_ap",
             "autopilot/cmd_a", "autopilot/ddeltaa_ap", "inputs/deltae", "inputs/deltaa",
             "inputs/n", "inputs/pz", "states/theta", "autopilot/theta_ref"]  # fmt: skip
    slots = axes_plan(names, _units)
    assert [s.name for s in slots] == ["autopilot/ddeltae_ap", "inputs/deltae", "inputs/n",
                                       "inputs/pz", "states/theta"]  # fmt: skip
    autopilot = slots[0]
    lines = [(t.name.rpartition("/")[2], t.color, t.style) for t in autopilot.traces]
    assert lines == [("ddeltae_ap", "C0", "-"), ("cmd_e", "C0", "--"), ("act_in_e", "C0", ":"),
                     ("ddeltaa_ap", "C1", "-"), ("cmd_a", "C1", "--")]  # fmt: skip
    assert [t.label for t in slots[1].traces] == ["δe", "δa"] and slots[1].title == "deflections"
    assert [len(s.traces) for s in slots[2:4]] == [1, 1]  # n and pz: one axes each
    assert [t.name for t in slots[4].traces] == ["states/theta", "autopilot/theta_ref"]
    # comparing runs, the colour tells the runs apart: one axes per surface
    compared = axes_plan(names[:5], _units, compare=True)
    assert [[t.name for t in s.traces] for s in compared] == [
        ["autopilot/ddeltae_ap", "autopilot/cmd_e", "autopilot/act_in_e"],
        ["autopilot/ddeltaa_ap", "autopilot/cmd_a"],
    ]
    # a control law's command to the throttle shares the axes of what it applied
    law = axes_plan(["control/n_command", "control/n_applied", "autopilot/sym_mode"], _units)
    assert law[0] == TIMELINE and [t.style for t in law[1].traces] == ["-", "--"]


@pytest.fixture(scope="module")
def go_around(autopilot_file):
    return plots.Run.from_path(autopilot_file)


def _drawn(fig):
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return canvas.get_renderer()


def test_the_commands_figure_overlays_commands_on_deflections(go_around):
    fig = plots.preset_figures(go_around, [plots.PRESETS["autopilot"][1]], deg=True)[0]
    renderer = _drawn(fig)
    axes = [ax for ax in fig.axes if ax.get_visible() and not getattr(ax, "_fdc_strip", 0)]
    assert len(axes) == 1  # nine signals, one axes (and the strip of the mode changes)
    ax = axes[0]
    assert ax.get_ylabel() == "autopilot Δδ [deg]"
    lines = {line.get_label(): line for line in ax.get_lines()}
    for surface, color in (("δe", "C0"), ("δa", "C1"), ("δr", "C2")):
        actual, command = lines[f"Δ{surface}"], lines[f"Δ{surface} command"]
        assert actual.get_linestyle() == "-" and command.get_linestyle() == "--"
        assert to_rgba(actual.get_color()) == to_rgba(command.get_color()) == to_rgba(color)
        assert command.get_zorder() > actual.get_zorder()  # drawn over the deflection
    # degrees: the elevator increment of the go-around is a few degrees, not radians
    assert 1.0 < np.nanmax(np.abs(lines["Δδe"].get_ydata())) < 20.0
    legend = ax.get_legend().get_window_extent(renderer)
    assert not legend.overlaps(ax.get_window_extent(renderer))  # beside, never over data


def test_the_controls_preset_groups_surfaces_and_gives_engine_inputs_their_axes(go_around):
    fig = plots.preset_figures(go_around, "controls", deg=True)[0]
    labels = [ax.get_ylabel() for ax in fig.axes if ax.get_visible() and ax.get_ylabel()]
    assert labels[:3] == ["deflections [deg]", "n [rpm]", "pz [inHg]"]
    pz = fig.axes[2]
    assert 10.0 < np.nanmin(pz.get_lines()[0].get_ydata()) < 35.0  # inHg, as in the file


def _inside(box, xy, margin: float = 0.0) -> np.ndarray:
    x, y = xy[:, 0], xy[:, 1]
    return ((box.x0 - margin <= x) & (x <= box.x1 + margin)
            & (box.y0 - margin <= y) & (y <= box.y1 + margin))  # fmt: skip


def _label_boxes_and_line_points(fig):
    renderer = _drawn(fig)
    strips = [ax for ax in fig.axes if getattr(ax, "_fdc_strip", False)]
    boxes = [t.get_window_extent(renderer) for ax in strips for t in ax.texts]
    points = []
    for ax in fig.axes:
        if ax in strips or not ax.get_visible():
            continue
        for line in ax.get_lines():
            xy = np.column_stack([line.get_xdata(orig=False), line.get_ydata(orig=False)])
            xy = xy[np.isfinite(xy).all(axis=1)]
            if len(xy):
                shown = ax.transData.transform(xy)
                points.append(shown[_inside(ax.get_window_extent(renderer), shown)])
    return strips, boxes, np.concatenate(points)


@pytest.mark.parametrize("figure", ["signals", "commands"])
def test_event_labels_never_lie_over_data_lines(go_around, figure):
    # no mode bands on these figures: every mode change is labelled
    if figure == "signals":
        fig = plots.time_history(go_around, ["theta", "H", "deltae", "pz"], deg=True)
    else:
        fig = plots.preset_figures(go_around, [plots.PRESETS["autopilot"][1]], deg=True)[0]
    strips, boxes, points = _label_boxes_and_line_points(fig)
    assert len(strips) == 1 and len(points) > 1000
    words = {t.get_text() for t in strips[0].texts}
    assert {"LOC coupled", "GS armed", "GS coupled", "GA", "RAH"} <= words
    for box in boxes:  # no drawn point of a data line within a pixel of a label
        assert not _inside(box, points, margin=1.0).any(), box
    pairs = [(a, b) for k, a in enumerate(boxes) for b in boxes[k + 1 :] if a.overlaps(b)]
    assert pairs == []
