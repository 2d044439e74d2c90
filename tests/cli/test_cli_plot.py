"""`fdc plot`: files in each format, presets, comparison, ensembles, errors; headless."""

from __future__ import annotations

import pytest

from tests.postprocessing import fixtures

# the session fixtures of the post-processing tests (small results files)
result_files = fixtures.result_files
loaded = fixtures.loaded

MAGIC = {".png": b"\x89PNG", ".pdf": b"%PDF", ".svg": b"<?xml"}


def pages(path) -> int:
    data = path.read_bytes()
    return data.count(b"/Type /Page") - data.count(b"/Type /Pages")


@pytest.mark.parametrize("suffix", [".png", ".pdf", ".svg"])
def test_default_fdc_figures_in_each_format(fdc, result_files, tmp_path, suffix):
    out = tmp_path / f"fdc{suffix}"
    r = fdc("plot", result_files["single"], "-o", out)
    assert r.code == 0, r.err
    assert out.read_bytes().startswith(MAGIC[suffix])
    if suffix == ".pdf":
        assert pages(out) == 4 and "4 pages" in r.out


def test_signals_globs_degrees_and_window(fdc, result_files, tmp_path):
    out = tmp_path / "sig.png"
    r = fdc("plot", result_files["single"], "V", "alpha", "outputs/C*", "--deg",
            "--time", "1:4", "-o", out)  # fmt: skip
    assert r.code == 0, r.err
    assert out.stat().st_size > 0


def test_compare_and_ensembles(fdc, result_files, tmp_path):
    out = tmp_path / "cmp.pdf"
    r = fdc("plot", result_files["single"], "--compare", result_files["other"],
            "--compare", result_files["ensemble"], "-o", out)  # fmt: skip
    assert r.code == 0, r.err
    assert pages(out) == 4
    r = fdc("plot", result_files["single"], result_files["other"], "V", "-o", tmp_path / "b.png")
    assert r.code == 0, r.err
    for mode in ("band", "percentile", "all"):
        r = fdc("plot", result_files["ensemble_stopped"], "H", "--members", mode,
                "-o", tmp_path / f"{mode}.svg")  # fmt: skip
        assert r.code == 0, r.err


def test_presets(fdc, result_files, tmp_path):
    for preset in ("longitudinal", "lateral", "controls", "airdata", "wind"):
        out = tmp_path / f"{preset}.png"
        r = fdc("plot", result_files["single"], "--preset", preset, "-o", out)
        assert r.code == 0, (preset, r.err)
        assert out.exists()


def test_default_output_name_and_show_without_display(fdc, result_files, tmp_path,
                                                      monkeypatch):  # fmt: skip
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    r = fdc("plot", result_files["single"], "--show")
    assert r.code == 0, r.err
    assert "no display" in r.err
    assert (tmp_path / "single.png").read_bytes().startswith(MAGIC[".png"])


def test_errors(fdc, result_files, tmp_path):
    r = fdc("plot", result_files["single"], "alpah", "-o", tmp_path / "x.png")
    assert r.code == 2 and "did you mean" in r.err and "Traceback" not in r.err
    r = fdc("plot", tmp_path / "missing.h5")
    assert r.code == 2 and "not found" in r.err
    bad = tmp_path / "bad.h5"
    bad.write_text("x")
    r = fdc("plot", bad)
    assert r.code == 2 and "not an HDF5 file" in r.err
    r = fdc("plot", result_files["single"], "-o", tmp_path / "x.jpg")
    assert r.code == 2 and ".png" in r.err
    r = fdc("plot", result_files["single"], "--preset", "nope")
    assert r.code == 2 and "longitudinal" in r.err
    r = fdc("plot", result_files["single"], "--preset", "navigation", "-o", tmp_path / "n.png")
    assert r.code == 2 and "navigation" in r.err
    r = fdc("plot", result_files["single"], "--time", "50:60", "-o", tmp_path / "t.png")
    assert r.code == 2 and "no samples" in r.err
    r = fdc("plot", result_files["single"], "--time", "abc", "-o", tmp_path / "t.png")
    assert r.code == 2
    r = fdc("plot", result_files["single"], "V", "--preset", "lateral")
    assert r.code == 2


def test_linearize_and_trim_plots(fdc, tmp_path):
    trim_file = tmp_path / "trim.yaml"
    assert fdc("trim", "--speed", 45, "--altitude", 609.6, "-o", trim_file).code == 0
    out = tmp_path / "poles.png"
    r = fdc("linearize", trim_file, "--subset", "longitudinal", "--plot", out,
            "--bode", "deltae:q", "--step", "deltae")  # fmt: skip
    assert r.code == 0, r.err
    assert out.read_bytes().startswith(MAGIC[".png"])
    r = fdc("linearize", trim_file, "--plot", tmp_path / "p.pdf")
    assert r.code == 0 and pages(tmp_path / "p.pdf") == 1
    r = fdc("linearize", trim_file, "--plot", out, "--bode", "deltae")
    assert r.code == 2 and "INPUT:OUTPUT" in r.err
    r = fdc("linearize", trim_file, "--bode", "deltae:q")
    assert r.code == 2 and "--plot" in r.err
    curve = tmp_path / "curve.svg"
    r = fdc("trim", "--sweep", "speed=40:50:5", "--plot", curve)
    assert r.code == 0 and curve.read_bytes().startswith(MAGIC[".svg"])


def test_plot_campaign_summary_histogram_and_scatter(fdc, tmp_path):
    summary = tmp_path / "summary.csv"
    summary.write_text("id,param.seed,V_min\nr0,1,40.5\nr1,2,41.0\nr2,3,39.8\n")
    out = tmp_path / "hist.png"
    result = fdc("plot", summary, "V_min", "-o", out)
    assert result.code == 0 and out.stat().st_size > 1000
    out2 = tmp_path / "scatter.svg"
    assert fdc("plot", summary, "V_min", "--against", "param.seed", "-o", out2).code == 0
    assert "<svg" in out2.read_text()
    bad = fdc("plot", summary, "nope")
    assert bad.code == 2 and "no column 'nope'" in bad.err


@pytest.mark.parametrize("preset", ["autopilot", "approach"])
def test_autopilot_presets_show_the_mode_history(fdc, tmp_path, preset):
    from ..conftest import ROOT

    results = tmp_path / "ap.h5"
    scenario = ROOT / "scenarios" / "apilot2-ils-approach.yaml"
    assert fdc("sim", scenario, "-o", results, "-q", "--set", "time.duration=45").code == 0
    out = tmp_path / f"{preset}.png"
    result = fdc("plot", results, "--preset", preset, "-o", out)
    assert result.code == 0, result.err
    assert out.stat().st_size > 10_000


def test_a_results_file_is_read_once_in_a_guarded_child(fdc, result_files, tmp_path,
                                                       monkeypatch):  # fmt: skip
    from fdc_cli.formats import hdf5_guard

    probed = []
    real = hdf5_guard.probe
    monkeypatch.setattr(
        hdf5_guard, "probe", lambda read, seconds: probed.append(1) or real(read, seconds)
    )
    out = tmp_path / "V.png"
    assert fdc("plot", result_files["single"], "V", "-o", out).code == 0
    assert len(probed) == 1  # one child reads it (whether a summary or results), not two
