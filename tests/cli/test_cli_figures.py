"""Figures a user puts in a report, black box: presets listed in --help, one campaign figure
for `fdc plot` and `fdc campaign plot` (whole-number counts, campaign name, units, colour),
the trim curve's condition in its title, 'wrote FILE' everywhere."""

from __future__ import annotations

import pytest

from fdc_cli.postprocessing.presets import PRESET_SUMMARIES, PRESETS


@pytest.fixture
def summary(tmp_path):
    from fdc_cli.batch.summary import write_summary_h5

    records = [
        {"id": f"r{k}", "status": "passed", "seed": k,
         "parameters": {"initial.trim.speed": 40.0 + 5 * (k % 3),
                        "control.file": f"design-{'AB'[k % 2]}.yaml"},
         "figures": {"V_min": 38.0 + 0.1 * k, "theta_max_abs_deg": 1.0 + 0.01 * k}}
        for k in range(7)
    ]  # fmt: skip
    info = {"campaign_file": "/somewhere/pitch-designs.yaml",
            "campaign_text": "metrics:\n  - {name: theta_max_abs_deg, signal: theta_deg, "
                             "stat: max_abs}\n"}  # fmt: skip
    path = tmp_path / "summary.h5"
    write_summary_h5(records, path, info)
    return path


def test_help_lists_every_preset(fdc):
    r = fdc("plot", "--help")
    assert r.code == 0
    text = " ".join(r.out.split())
    assert set(PRESET_SUMMARIES) == set(PRESETS)
    for name in PRESETS:
        assert f"{name}:" in text, name


def _figure_of(monkeypatch):
    """Capture the figure the CLI saves."""
    import fdc_cli.postprocessing.figure_files as files

    saved = []
    original = files.save_figures

    def save(fig, path, dpi=120):
        saved.append(fig)
        original(fig, path, dpi)

    monkeypatch.setattr(files, "save_figures", save)
    return saved


def test_campaign_plot_and_plot_draw_the_same_figure(fdc, summary, tmp_path, monkeypatch):
    saved = _figure_of(monkeypatch)
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    r1 = fdc("campaign", "plot", summary, "theta_max_abs_deg", "-o", a)
    r2 = fdc("plot", summary, "theta_max_abs_deg", "-o", b)
    assert (r1.code, r2.code) == (0, 0)
    assert r1.out.strip() == f"wrote {a}" and r2.out.strip() == f"wrote {b}"
    first, second = (fig.axes[0] for fig in saved)
    assert first.get_title() == second.get_title()
    assert first.get_title().startswith("pitch-designs.yaml: theta_max_abs_deg over 7 runs")
    assert first.get_xlabel() == "theta_max_abs_deg [deg]"
    heights = [p.get_height() for p in first.patches]
    assert heights == [p.get_height() for p in second.patches] and sum(heights) == 7
    first.figure.canvas.draw()
    ticks = [t for t in first.get_yticks() if first.get_ylim()[0] <= t <= first.get_ylim()[1]]
    assert ticks and all(float(t).is_integer() for t in ticks)  # counts of runs


def test_scatter_has_a_title_units_and_a_colour(fdc, summary, tmp_path, monkeypatch):
    saved = _figure_of(monkeypatch)
    out = tmp_path / "s.png"
    r = fdc("plot", summary, "V_min", "--against", "param.initial.trim.speed",
            "--color", "param.control.file", "-o", out)  # fmt: skip
    assert r.code == 0, r.err
    ax = saved[0].axes[0]
    assert ax.get_title() == ("pitch-designs.yaml: V_min against param.initial.trim.speed "
                              "(7 runs)\ncolour: param.control.file")  # fmt: skip
    assert ax.get_xlabel() == "param.initial.trim.speed [m/s]" and ax.get_ylabel() == "V_min [m/s]"
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend == ["design-A.yaml", "design-B.yaml"]
    saved.clear()
    r = fdc("campaign", "plot", summary, "V_min", "--against", "param.initial.trim.speed",
            "--color", "seed", "-o", out)  # fmt: skip
    assert r.code == 0 and len(saved[0].axes) == 2  # a number: a colour bar
    bad = fdc("plot", summary, "V_min", "--color", "seed")
    assert bad.code == 2 and "--color colours the scatter of --against" in bad.err
    bad = fdc("campaign", "plot", summary, "V_min", "--against", "nope")
    assert bad.code == 2 and "--against no column 'nope'" in bad.err


def test_trim_curve_title_names_altitude_and_rpm(fdc, tmp_path):
    from fdc_cli.postprocessing.analysis_plots import sweep_title

    assert sweep_title("speed", 1000.0, 1800.0, "DHC-2 Beaver") == (
        "elevator trim curve over speed at H 1000 m, n 1800 rpm (DHC-2 Beaver)")  # fmt: skip
    assert (
        sweep_title("altitude", 1000.0, 1800.0) == "elevator trim curve over altitude at n 1800 rpm"
    )
    curve = tmp_path / "curve.svg"
    r = fdc("trim", "--sweep", "speed=40:50:10", "--altitude", "500", "--plot", curve)
    assert r.code == 0, r.err
    assert "elevator trim curve over speed at H 500 m, n " in curve.read_text()


def test_autopilot_figures_are_written_in_degrees_by_default(fdc, tmp_path):
    from fdc_cli.formats.hdf5_results import write_results

    from ..postprocessing.synthetic import autopilot_results

    results = tmp_path / "ap.h5"
    write_results(autopilot_results(), results)
    for preset in ("autopilot", "approach"):
        out = tmp_path / f"{preset}.svg"
        r = fdc("plot", results, "--preset", preset, "-o", out)
        assert r.code == 0 and r.out.strip() == f"wrote {out}"
        text = out.read_text()
        assert "GS coupled" in text and "+2.999999e2" not in text
    assert "θ [deg]" in (tmp_path / "autopilot.svg").read_text()
    assert "θ reference" in (tmp_path / "autopilot.svg").read_text()
