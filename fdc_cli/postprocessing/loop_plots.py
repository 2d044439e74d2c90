"""Figures of broken control loops: Bode (magnitude and phase) and Nichols charts of L(jω)
with the gain, phase and delay margins marked.

    fig = loop_figure(response, margins)          # one loop: Bode left, Nichols right
    loop_figures([(response, margins), ...], "margins.png")   # stacked (or PDF pages)

`response` is an fdc_cli.analysis.margins.LoopResponse (L(jω), computed by python-control)
and `margins` its LoopMargins; nothing is computed here but the drawing.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

GM_COLOR, PM_COLOR = "C3", "C2"


def _critical_phase(phase_deg: float) -> float:
    """The −180° + k·360° nearest to a phase [deg]."""
    return -180.0 + 360.0 * round((phase_deg + 180.0) / 360.0)


def _critical_phases(phase_deg: np.ndarray) -> list[float]:
    """The −180° + k·360° within 90° of the phase's range (at least the nearest one)."""
    low, high = float(np.nanmin(phase_deg)), float(np.nanmax(phase_deg))
    first = math.ceil((low - 90.0 + 180.0) / 360.0)
    last = math.floor((high + 90.0 + 180.0) / 360.0)
    found = [-180.0 + 360.0 * k for k in range(first, last + 1)]
    return found or [_critical_phase(0.5 * (low + high))]


def _at(response, omega: float) -> tuple[float, float]:
    """(magnitude [dB], phase [deg]) of the response at ω, interpolated in log ω."""
    x = np.log10(response.omega)
    w = math.log10(omega)
    return float(np.interp(w, x, response.magnitude_db)), float(np.interp(w, x, response.phase_deg))


def _bode(mag_ax, phase_ax, response, margins) -> None:
    omega = response.omega
    mag_ax.semilogx(omega, response.magnitude_db, color="C0")
    phase_ax.semilogx(omega, response.phase_deg, color="C0")
    mag_ax.axhline(0.0, color="0.4", linewidth=0.8)
    for critical in _critical_phases(response.phase_deg):
        phase_ax.axhline(critical, color="0.4", linewidth=0.8)
    w180 = margins.phase_crossover
    if w180 and omega[0] <= w180 <= omega[-1]:
        mag, phase = _at(response, w180)
        for ax in (mag_ax, phase_ax):
            ax.axvline(w180, color=GM_COLOR, linestyle=":", linewidth=1.0)
        mag_ax.plot([w180, w180], [mag, 0.0], color=GM_COLOR, linewidth=2.0)
        mag_ax.annotate(f"GM {margins.gain_margin_db:.1f} dB\nat {w180:.3g} rad/s", (w180, mag),
                        xytext=(6, -4), textcoords="offset points", fontsize=8,
                        color=GM_COLOR, va="top")  # fmt: skip
    wc = margins.gain_crossover
    if wc and omega[0] <= wc <= omega[-1]:
        _, phase = _at(response, wc)
        for ax in (mag_ax, phase_ax):
            ax.axvline(wc, color=PM_COLOR, linestyle=":", linewidth=1.0)
        phase_ax.plot([wc, wc], [phase, _critical_phase(phase)], color=PM_COLOR, linewidth=2.0)
        phase_ax.annotate(
            f"PM {margins.phase_margin_deg:.1f}°\nat {wc:.3g} rad/s\n"
            f"DM {margins.delay_margin:.3g} s", (wc, phase), xytext=(6, 4),
            textcoords="offset points", fontsize=8, color=PM_COLOR,
        )  # fmt: skip
    mag_ax.set_ylabel("|L| [dB]")
    phase_ax.set_ylabel("arg L [deg]")
    phase_ax.set_xlabel("ω [rad/s]")
    for ax in (mag_ax, phase_ax):
        ax.grid(True, which="both", alpha=0.4)


def _nichols(ax, response, margins) -> None:
    phase, mag = response.phase_deg, response.magnitude_db
    ax.plot(phase, mag, color="C0")
    finite = mag[np.isfinite(mag)]
    for critical in _critical_phases(phase):
        ax.plot(critical, 0.0, "+", color="k", markersize=12, markeredgewidth=1.5)
    w180 = margins.phase_crossover
    if w180 and response.omega[0] <= w180 <= response.omega[-1]:
        m, p = _at(response, w180)
        ax.plot([p, p], [m, 0.0], color=GM_COLOR, linewidth=2.0,
                label=f"GM {margins.gain_margin_db:.1f} dB")  # fmt: skip
    wc = margins.gain_crossover
    if wc and response.omega[0] <= wc <= response.omega[-1]:
        _, p = _at(response, wc)
        ax.plot([p, _critical_phase(p)], [0.0, 0.0], color=PM_COLOR, linewidth=2.0,
                label=f"PM {margins.phase_margin_deg:.1f}°")  # fmt: skip
    if finite.size:
        span = max(finite.max(), 10.0) - min(finite.min(), -10.0)
        ax.set_ylim(max(finite.min(), -80.0) - 0.05 * span, min(finite.max(), 80.0) + 0.05 * span)
    ax.axhline(0.0, color="0.4", linewidth=0.8)
    ax.set_xlabel("arg L [deg]")
    ax.set_ylabel("|L| [dB]")
    ax.set_title("Nichols chart", fontsize=9)
    ax.grid(True, alpha=0.4)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="best")


def loop_figure(response, margins, *, title: str | None = None, fig: Figure | None = None):
    """The Bode (left: magnitude over phase) and Nichols (right) charts of one broken loop,
    with the gain margin (at the phase crossover) and the phase margin (at the gain
    crossover) drawn as segments to the critical point."""
    fig = fig if fig is not None else Figure(figsize=(12.0, 5.5), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=(1.4, 1.0))
    mag_ax = fig.add_subplot(grid[0, 0])
    phase_ax = fig.add_subplot(grid[1, 0], sharex=mag_ax)
    _bode(mag_ax, phase_ax, response, margins)
    _nichols(fig.add_subplot(grid[:, 1]), response, margins)
    fig.suptitle(title or f"loop broken at {margins.loop}: L(jω)", fontsize=10)
    return fig


def loop_figures(
    items: Sequence[tuple], path, *, titles: Sequence[str] | None = None, dpi: int = 120
) -> int:
    """Save the loop_figure of every (response, margins) pair to `path`: a multi-page PDF, or
    one PNG/SVG with the loops stacked. Returns the number of loops drawn."""
    from .figure_files import save_figures

    titles = list(titles) if titles is not None else [None] * len(items)
    if str(path).lower().endswith(".pdf") or len(items) == 1:
        figures = [loop_figure(r, m, title=t) for (r, m), t in zip(items, titles)]
        save_figures(figures if len(figures) > 1 else figures[0], path, dpi=dpi)
        return len(figures)
    fig = Figure(figsize=(12.0, 5.5 * len(items)), layout="constrained")
    for (r, m), t, sub in zip(items, titles, np.atleast_1d(fig.subfigures(len(items), 1))):
        loop_figure(r, m, title=t, fig=sub)
    save_figures(fig, path, dpi=dpi)
    return len(items)


__all__ = ["loop_figure", "loop_figures"]
