"""The time-history figures: axes, labels with units, legends, lines, events and files."""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.figure import Figure

from fdc_cli.postprocessing import plots


def visible_axes(fig):
    """Visible axes in reading order of the figure: down each column, columns left to right."""
    shown = [ax for ax in fig.get_axes() if ax.get_visible()]
    fig.canvas.draw()
    return sorted(shown, key=lambda ax: (round(ax.get_position().x0, 2), -ax.get_position().y0))


def all_text(fig) -> str:
    texts = [t.get_text() for t in fig.findobj(lambda o: hasattr(o, "get_text"))]
    return "\n".join(texts)


def test_fdc_figures_are_the_four_standard_figures(loaded):
    figs = plots.fdc_figures(loaded["single"])
    assert len(figs) == 4
    assert all(isinstance(f, Figure) for f in figs)
    labels = [[ax.get_ylabel() for ax in visible_axes(f)] for f in figs]
    assert labels[0] == ["V [m/s]", "α [rad]", "β [rad]", "H [m]"]
    assert labels[1] == ["p [rad/s]", "q [rad/s]", "r [rad/s]"]
    assert labels[2] == ["ψ [rad]", "θ [rad]", "φ [rad]"]
    # the three surfaces share an axes (one colour each, named in its legend)
    assert labels[3] == ["deflections [rad]", "uw [m/s]", "vw [m/s]", "ww [m/s]"]
    surfaces = visible_axes(figs[3])[0]
    assert [t.get_text() for t in surfaces.get_legend().get_texts()] == ["δe", "δa", "δr"]
    for fig in figs:
        title = fig._suptitle.get_text()
        assert "oloop1-elevator-block.yaml" in title
        assert any(ax.get_xlabel() == "t [s]" for ax in visible_axes(fig))


def test_lines_hold_the_data(loaded):
    res = loaded["single"]
    fig = plots.time_history(res, ["V", "alpha"])
    v_ax, a_ax = visible_axes(fig)
    assert len(v_ax.get_lines()) == 1
    x, y = v_ax.get_lines()[0].get_data()
    np.testing.assert_array_equal(x, res.time)
    np.testing.assert_array_equal(y, res["V"])
    np.testing.assert_array_equal(a_ax.get_lines()[0].get_ydata(), res["alpha"])


def test_degrees_convert_angles_and_rates_only(loaded):
    res = loaded["single"]
    fig = plots.time_history(res, ["V", "alpha", "q", "qdot", "n"], deg=True)
    labels = [ax.get_ylabel() for ax in visible_axes(fig)]
    assert labels == ["V [m/s]", "α [deg]", "q [deg/s]", "qdot [deg/s^2]", "n [rpm]"]
    ax = visible_axes(fig)[1]
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), np.degrees(res["alpha"]))
    np.testing.assert_array_equal(visible_axes(fig)[0].get_lines()[0].get_ydata(), res["V"])


def test_globs_select_in_recording_order(loaded):
    res = loaded["single"]
    assert plots.select_signals(res, ["outputs/C?"]) == [
        "outputs/CX", "outputs/CY", "outputs/CZ", "outputs/Cl", "outputs/Cm", "outputs/Cn"
    ]  # fmt: skip
    assert plots.select_signals(res, ["wind/*", "V"])[-1] == "states/V"
    with pytest.raises(KeyError, match="several groups"):
        plots.select_signals(res, ["Hdot"])
    fig = plots.time_history(res, ["outputs/C*"])
    assert len(visible_axes(fig)) == 12
    assert visible_axes(fig)[0].get_ylabel() == "CX [-]"


def test_unknown_signals_suggest_close_matches(loaded):
    with pytest.raises(KeyError, match="did you mean"):
        plots.time_history(loaded["single"], ["alpah"])
    with pytest.raises(KeyError, match="no signal matches"):
        plots.time_history(loaded["single"], ["nothing/*"])


def test_comparison_overlays_runs_with_a_legend(loaded):
    runs = [("3 deg", loaded["single"]), ("2 deg", loaded["other"])]
    fig = plots.time_history(runs, ["V", "theta"])
    top = visible_axes(fig)[0]
    assert len(top.get_lines()) == 2
    legend = top.get_legend()
    assert legend is not None
    assert [t.get_text() for t in legend.get_texts()] == ["3 deg", "2 deg"]
    assert "3 deg vs 2 deg" in fig._suptitle.get_text()


def test_ensemble_band_percentile_and_all_members(loaded):
    ens = loaded["ensemble"]
    band = plots.time_history(ens, ["V"])
    ax = visible_axes(band)[0]
    assert len(ax.get_lines()) == 1  # the mean
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), ens["V"].mean(axis=0))
    assert len(ax.collections) == 1  # the min–max band
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("min–max" in t for t in texts) and any("mean" in t for t in texts)
    pct = plots.time_history(ens, ["V"], members="percentile", percentiles=(10, 90))
    texts = [t.get_text() for t in visible_axes(pct)[0].get_legend().get_texts()]
    assert any("10–90 %" in t for t in texts)
    every = plots.time_history(ens, ["V"], members="all")
    assert len(visible_axes(every)[0].get_lines()) == ens.members + 1
    with pytest.raises(ValueError):
        plots.time_history(ens, ["V"], members="some")


def test_time_window_limits_the_data(loaded):
    res = loaded["single"]
    fig = plots.time_history(res, ["V"], time_window=(1.0, 2.0))
    x = visible_axes(fig)[0].get_lines()[0].get_xdata()
    assert x.min() >= 1.0 - 1e-12 and x.max() <= 2.0 + 1e-12
    with pytest.raises(ValueError, match="no samples"):
        plots.time_history(res, ["V"], time_window=(50.0, 60.0))


def test_stop_events_are_marked(loaded):
    stopped = loaded["stopped"]
    events = plots.events_of(stopped)
    assert len(events) == 1 and "altitude" in events[0].label
    assert math.isclose(events[0].time, stopped.time[-1])
    fig = plots.time_history(stopped, ["H"])
    ax = visible_axes(fig)[0]
    vertical = [line for line in ax.get_lines() if len(set(line.get_xdata())) == 1]
    assert vertical and "altitude" in all_text(fig)
    assert plots.events_of(loaded["single"]) == []
    ens = loaded["ensemble_stopped"]
    member_events = plots.events_of(ens)
    assert member_events and all(e.member is not None for e in member_events)
    fig = plots.time_history(ens, ["H"])
    texts = [t.get_text() for t in visible_axes(fig)[0].get_legend().get_texts()]
    assert "member stopped" in texts


def test_recorded_events_in_metadata(loaded):
    res = loaded["single"]
    copy = res.member(0) if res.members else type(res)(
        res.time, {g: dict(s) for g, s in res.groups.items()}, None, res.units,
        res.descriptions, res.trim, {**res.metadata, "events": '[{"time": 1.5, "label": "ALH"}]'},
    )  # fmt: skip
    assert plots.events_of(copy) == [plots.Event(1.5, "ALH")]


def test_presets(loaded):
    res = loaded["single"]
    for name in ("longitudinal", "lateral", "controls", "airdata", "wind"):
        figs = plots.preset_figures(res, name)
        assert figs, name
        for fig in figs:
            assert all("[" in ax.get_ylabel() for ax in visible_axes(fig))
    labels = [ax.get_ylabel() for ax in visible_axes(plots.preset_figures(res, "controls")[0])]
    assert labels == ["deflections [rad]", "n [rpm]", "pz [inHg]"]
    with pytest.raises(KeyError, match="navigation"):
        plots.preset_figures(res, "navigation")
    with pytest.raises(KeyError, match="presets"):
        plots.preset_figures(res, "nonsense")


def test_grid_holds_every_figure(loaded):
    fig = plots.figure_grid(loaded["single"])
    assert len(fig.subfigs) == 4
    assert len(visible_axes(fig)) == 4 + 3 + 3 + 4


@pytest.mark.parametrize("suffix", [".png", ".pdf", ".svg"])
def test_files_in_each_format(loaded, tmp_path, suffix):
    path = tmp_path / f"figure{suffix}"
    plots.save_figures(plots.time_history(loaded["single"], ["V"]), path)
    head = path.read_bytes()[:64]
    magic = {".png": b"\x89PNG", ".pdf": b"%PDF", ".svg": b"<?xml"}[suffix]
    assert head.startswith(magic)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_multi_page_pdf(loaded, tmp_path):
    path = tmp_path / "fdc.pdf"
    plots.save_figures(plots.fdc_figures(loaded["single"]), path)
    data = path.read_bytes()
    assert data.count(b"/Type /Page") - data.count(b"/Type /Pages") == 4
    with pytest.raises(ValueError, match="pdf"):
        plots.save_figures(plots.fdc_figures(loaded["single"]), tmp_path / "x.png")
    with pytest.raises(ValueError):
        plots.save_figures(plots.fdc_figures(loaded["single"])[0], tmp_path / "x.jpg")


def test_no_pyplot_state(loaded):
    import sys

    plots.fdc_figures(loaded["single"])
    if "matplotlib.pyplot" in sys.modules:
        import matplotlib.pyplot as plt

        assert plt.get_fignums() == []


def test_display_units_convert_per_radian_and_radians_opposite_ways():
    # a lift slope of 2 pi per radian is 2 pi / 57.2958 = 0.10966 per degree (thin-airfoil value)
    units, factor = plots.display_units("1/rad", deg=True)
    assert units == "1/deg" and 2 * math.pi * factor == pytest.approx(0.109662271, rel=1e-8)
    units, factor = plots.display_units("rad", deg=True)
    assert units == "deg" and math.pi * factor == pytest.approx(180.0, rel=1e-15)
    assert plots.display_units("rad", deg=False) == ("rad", 1.0)
    assert plots.display_units("m/s", deg=True) == ("m/s", 1.0)


def test_preset_figures_documents_every_preset():
    for name in plots.PRESETS:
        assert f" {name}" in plots.preset_figures.__doc__, name
