"""Report-ready figures: mode bands named by the mode table, references over responses, event
labels that never overlap (measured with the Agg renderer), plain ticks, flat signals."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from fdc_cli.autopilot.mode_table import SYMMETRIC
from fdc_cli.postprocessing import labels, plots, ticks
from fdc_cli.postprocessing.mode_bands import mode_labels, segments

from .synthetic import autopilot_results


def rendered_boxes(fig, texts):
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    return [t.get_window_extent(renderer) for t in texts]


def overlapping(boxes) -> list:
    return [(a, b) for a, b in itertools.combinations(boxes, 2) if a.overlaps(b)]


def test_labels_of_close_events_never_overlap_each_other_or_the_stop_text():
    fig = Figure(figsize=(6, 3), layout="constrained")
    ax = fig.subplots()
    ax.plot([0, 60], [0, 1])
    times = [10.0, 10.1, 10.2, 25.0, 40.0, 40.05, 59.9, 60.0]
    for k, t in enumerate(times):
        labels.queue_label(ax, labels.Label(t, f"event number {k} → GS coupled"))
    labels.queue_label(ax, labels.Label(60.0, "stopped: altitude below 600 m"))
    texts = labels.finish_figure(fig)
    assert len(texts) == len(times) + 1  # every label placed (none left for the note)
    boxes = rendered_boxes(fig, texts)
    assert overlapping(boxes) == []
    axes_box = ax.get_window_extent(FigureCanvasAgg(fig).get_renderer())
    assert all(axes_box.x0 - 1 <= b.x0 and b.x1 <= axes_box.x1 + 1 for b in boxes)  # inside


def test_rows_are_shared_when_there_is_room_and_overflow_goes_to_a_note():
    # two labels far apart share the top row; a third at the same time as the first goes below
    rows = labels.assign_rows([100.0, 300.0, 100.0], [50.0, 50.0, 50.0], 400.0, max_rows=3)
    assert [r for r, _ in rows] == [0, 0, 1]
    # a label at the left edge is written to the right of its line
    assert labels.assign_rows([2.0], [50.0], 400.0, 1) == [(0, "left")]
    # with one row only, the colliding label has none
    assert labels.assign_rows([100.0, 101.0], [50.0, 50.0], 400.0, 1)[1][0] == -1
    # wider than the room on either side of its line: from the axes' left edge, cut to fit
    assert labels.assign_rows([300.0], [350.0], 400.0, 1) == [(0, "start")]
    long = "stop condition: altitude H below 30 m at t = 196.21 s"
    cut = labels.fitted(long, 7.0, 100.0)
    assert cut.endswith("…") and long.startswith(cut[:-1])
    assert labels.text_size_pt(cut, 7.0)[0] <= 100.0 < labels.text_size_pt(long, 7.0)[0]


def test_text_sizes_grow_with_the_text_and_the_font():
    w1, h1 = labels.text_size_pt("GA", 7)
    w2, _ = labels.text_size_pt("GS coupled", 7)
    w3, h3 = labels.text_size_pt("GA", 14)
    assert w2 > 3 * w1 and w3 == pytest.approx(2 * w1, rel=0.15) and h3 > 1.8 * h1


def test_a_long_title_is_broken_at_its_separators_into_lines_that_fit():
    title = "apilot3-ils-approach.yaml (apilot3-ils-approach.h5) · trim 45 m/s, 300 m · seed 0"
    text = labels.wrapped(title, 12, 250.0, weight="bold")
    lines = text.split("\n")
    assert lines[0] == "apilot3-ils-approach.yaml"  # a part too wide is broken at a space
    words = [w for w in " ".join(lines).split() if w != "·"]
    assert words == [w for w in title.split() if w != "·"]  # nothing lost
    assert all(labels.text_size_pt(line, 12, weight="bold")[0] <= 250.0 for line in lines)
    assert labels.wrapped("short · title", 12, 250.0) == "short · title"


def test_the_grid_title_stays_inside_a_narrow_figure():
    long = "a-rather-long-scenario-name.yaml (a-rather-long-results-name.h5) · trim 45 m/s · seed 0"
    fig = plots.figure_grid(autopilot_results(), "autopilot", columns=1, width=6.0, title=long)
    (box,) = rendered_boxes(fig, [fig._suptitle])
    width_px = fig.get_figwidth() * fig.dpi
    assert box.x0 >= 0.0 and box.x1 <= width_px


def test_mode_codes_are_named_by_the_mode_table():
    codes = np.array([2.0, 2.0, 4.0, 4.0, 4.0, 5.0, np.nan])
    phases = np.array([0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0])
    names = mode_labels(codes, phases, SYMMETRIC)
    assert names == ["ALH", "ALH", "GS armed", "GS coupled", "GS coupled", "GA", ""]
    t = np.arange(7.0)
    assert segments(t, names) == [(0.0, 2.0, "ALH"), (2.0, 3.0, "GS armed"),
                                  (3.0, 5.0, "GS coupled"), (5.0, 6.0, "GA")]  # fmt: skip


def test_autopilot_preset_draws_named_bands_and_references_over_responses():
    res = autopilot_results()
    fig = plots.preset_figures(res, "autopilot", deg=True)[0]
    axes = [ax for ax in fig.axes if ax.get_visible()]
    bands = axes[0]
    ticks_text = [t.get_text() for t in bands.get_yticklabels()][::-1]  # top row first
    assert ticks_text == ["symmetric", "asymmetric", "LOC capture", "GS capture"]
    legend = [t.get_text() for t in bands.get_legend().get_texts()]
    assert {"ALH", "GS armed", "GS coupled", "GA", "LOC armed", "LOC coupled"} <= set(legend)
    written = {t.get_text() for t in bands.texts}
    assert "GS coupled" in written and "LOC coupled" in written  # wide bands carry their name
    by_label = {ax.get_ylabel(): ax for ax in axes[1:]}
    assert set(by_label) == {"θ [deg]", "H [m]"}  # no axes of their own for the references
    theta = by_label["θ [deg]"]
    ref = [line for line in theta.get_lines() if line.get_label() == "θ reference"]
    assert ref and np.allclose(ref[0].get_ydata()[:5], np.degrees(0.08))
    # band texts never overlap each other
    assert overlapping(rendered_boxes(fig, bands.texts)) == []


def test_mode_changes_are_labelled_by_name_where_there_are_no_bands():
    res = autopilot_results(stop_reason="altitude below 250 m")
    fig = plots.time_history(res, ["theta"], deg=True)
    texts = list(fig.axes[-1].texts)  # the event strip, made last
    words = [t.get_text() for t in texts]
    assert {"LOC coupled", "GS armed", "GS coupled", "GA", "altitude below 250 m"} <= set(words)
    assert not any("→" in w for w in words)
    assert overlapping(rendered_boxes(fig, texts)) == []


def test_flat_signals_get_a_minimum_span_and_plain_ticks():
    res = autopilot_results()
    fig = plots.time_history(res, ["autopilot/H_ref"])
    ax = fig.axes[0]
    low, high = ax.get_ylim()
    assert high - low >= 1.0 and low < 300.0 - 1e-4 < high  # one metre at least, centred
    FigureCanvasAgg(fig).draw()
    assert ax.yaxis.get_offset_text().get_text() == ""
    labels_text = [t.get_text() for t in ax.get_yticklabels() if t.get_text()]
    assert labels_text and all("e" not in s and len(s) <= 6 for s in labels_text)


def test_minimum_spans():
    assert ticks.padded_limits(299.9999, 299.9999, "m") == pytest.approx((299.4999, 300.4999))
    assert ticks.padded_limits(0.0, 10.0, "m") is None  # wide enough
    low, high = ticks.padded_limits(4.0, 4.0, "1")  # a flat code: 1 % of its value
    assert high - low == pytest.approx(0.04)
    assert ticks.minimum_span(0.0, "unknown") == ticks.ABSOLUTE_SPAN
    assert ticks.padded_limits(float("nan"), 1.0, "m") is None
