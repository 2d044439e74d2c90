"""Figures of trims and linear models: trim curve, pole map, Bode, step and impulse."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.postprocessing import analysis_plots as ap


@pytest.fixture(scope="module")
def lin(beaver):
    from fdc_cli.analysis import TrimCondition, linearize, trim

    point = trim(beaver, TrimCondition(speed=45.0, altitude=609.6))
    return linearize(beaver, point.x, point.u)


def test_trim_curve():
    fig = ap.trim_curve([30, 40, 50, 60], np.radians([-10.0, -4.0, float("nan"), 0.5]))
    (ax,) = fig.get_axes()
    assert ax.get_ylabel() == "−δe [deg]" and ax.get_xlabel() == "V [m/s]"
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), [10.0, 4.0, -0.5])
    assert len(ax.get_lines()) == 2  # the failed point is marked


def test_trim_curve_from_sweep_rows():
    rows = [
        {"speed": 40.0, "deltae_deg": -3.0, "converged": True},
        {"speed": 45.0, "converged": False, "error": "no"},
    ]
    fig = ap.trim_curve_from_rows(rows, "speed")
    assert fig.get_axes()[0].get_xlabel() == "speed [m/s]"


def test_pole_map_names_the_modes(lin):
    fig = ap.pole_map(lin.longitudinal())
    (ax,) = fig.get_axes()
    assert ax.get_xlabel() == "Re λ [1/s]" and ax.get_ylabel() == "Im λ [rad/s]"
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any(t.startswith("short period") for t in legend)
    assert any(t.startswith("phugoid") for t in legend)
    points = np.concatenate([line.get_xdata() for line in ax.get_lines() if line.get_marker()])
    eig = np.linalg.eigvals(lin.longitudinal().A)
    for value in eig.real:
        assert np.min(np.abs(points - value)) < 1e-3


def test_pole_map_of_the_full_model_zooms_near_the_origin(lin):
    fig = ap.pole_map(lin)
    assert len(fig.get_axes()) == 2
    legend = " ".join(t.get_text() for t in fig.get_axes()[1].get_legend().get_texts())
    for name in ("roll subsidence", "Dutch roll", "spiral", "phugoid", "short period"):
        assert name in legend


def test_bode_matches_the_transfer_function(lin):
    lon = lin.longitudinal()
    omega = np.array([0.1, 1.0, 10.0])
    G = ap.frequency_response(lon, "deltae", "q", omega)
    i, j = lon.outputs.index("q"), lon.inputs.index("deltae")
    for w, g in zip(omega, G):
        ref = lon.C[i] @ np.linalg.inv(1j * w * np.eye(4) - lon.A) @ lon.B[:, j] + lon.D[i, j]
        assert abs(g - ref) < 1e-12 * max(1.0, abs(ref))
    fig = ap.bode(lon, "deltae", "q", omega=omega)
    mag, phase = fig.get_axes()
    assert "dB" in mag.get_ylabel() and "deg/s/deg" in mag.get_ylabel()
    assert phase.get_ylabel() == "phase [deg]" and phase.get_xlabel() == "ω [rad/s]"
    np.testing.assert_allclose(mag.get_lines()[0].get_ydata(), 20 * np.log10(np.abs(G)))
    with pytest.raises(Exception, match="outputs"):
        ap.bode(lon, "deltae", "nothing")


def test_step_and_impulse_responses(lin):
    lon = lin.longitudinal()
    fig = ap.step_response(lon, "deltae", t_end=20.0)
    axes = fig.get_axes()
    assert [ax.get_ylabel() for ax in axes] == ["ΔV [m/s]", "Δα [deg]", "Δq [deg/s]", "Δθ [deg]"]
    assert "1 deg δe" in fig._suptitle.get_text()
    # final value of a short step against the DC gain is not reached in 20 s; check the start
    # and the linear scaling instead
    t = np.linspace(0, 5, 101)
    y1 = ap.response(lon, "deltae", t, amplitude=0.01)
    y2 = ap.response(lon, "deltae", t, amplitude=0.02)
    np.testing.assert_allclose(y2, 2 * y1, rtol=1e-10, atol=1e-15)
    assert np.all(y1[0] == 0)
    imp = ap.response(lon, "deltae", t, impulse=True)
    j = lon.inputs.index("deltae")
    np.testing.assert_allclose(imp[0], lon.C @ lon.B[:, j], rtol=1e-12)
    fig = ap.step_response(lin.lateral(), "deltaa", impulse=True, t_end=10.0)
    assert "impulse" in fig._suptitle.get_text()


def test_linear_model_figures_write_files(lin, tmp_path):
    lon = lin.longitudinal()
    png = tmp_path / "lin.png"
    count = ap.linear_model_figures(
        lon, png, title="test", bode_pairs=[("deltae", "q")], step_inputs=["deltae"]
    )
    assert count == 3 and png.read_bytes().startswith(b"\x89PNG")
    pdf = tmp_path / "lin.pdf"
    ap.linear_model_figures(lon, pdf, step_inputs=["deltae"])
    data = pdf.read_bytes()
    assert data.count(b"/Type /Page") - data.count(b"/Type /Pages") == 2
