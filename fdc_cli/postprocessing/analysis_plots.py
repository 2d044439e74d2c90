"""Figures of analysis results: the elevator trim curve, pole maps, Bode plots, step responses.

    fig = trim_curve(speeds, deltae)                        # −δe against V (FDC's TRIMDEMO)
    fig = pole_map(lin.longitudinal())                      # eigenvalues named by mode
    fig = bode(lin.longitudinal(), "deltae", "q")           # magnitude [dB] and phase [deg]
    fig = step_response(lin.longitudinal(), "deltae")       # 1° elevator step, linear model
    fig = step_response(lin.lateral(), "deltaa", impulse=True)

`lin` is an fdc_cli.analysis.LinearModel (SI, rad); with deg=True (the default) signals in
rad and rad/s are shown in degrees. Every function returns a `matplotlib.figure.Figure`
without touching pyplot's global state (pass `fig=` to draw into your own figure).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..units import DEG, RAD_TO_DEG
from .plots import finish_time_grid
from .selection import axis_label, display_units

# default step amplitudes by input units (rad: one degree)
DEFAULT_AMPLITUDE = {"rad": DEG, "rpm": 100.0, "inHg": 1.0, "m/s": 1.0}


def _units(name: str) -> str:
    from ..analysis.linearize import units

    unit = units(name)
    return "" if unit == "?" else unit


def _new(fig: Figure | None, size=(7.0, 4.5)) -> Figure:
    return fig if fig is not None else Figure(figsize=size, layout="constrained")


# -- trim curve -------------------------------------------------------------------------------


def trim_curve(
    x: Sequence[float],
    deltae: Sequence[float],
    *,
    xlabel: str = "V [m/s]",
    deltae_in_degrees: bool = False,
    title: str | None = None,
    fig: Figure | None = None,
) -> Figure:
    """The elevator trim curve: −δe [deg] against the swept variable x (FDC's TRIMDEMO).

    deltae in rad (or in degrees with deltae_in_degrees=True); NaN points (failed trims) are
    left out and marked along the x axis.
    """
    x = np.asarray(x, dtype=float)
    de = np.asarray(deltae, dtype=float) * (1.0 if deltae_in_degrees else RAD_TO_DEG)
    fig = _new(fig, (6.5, 4.2))
    ax = fig.add_subplot()
    ok = np.isfinite(de)
    ax.plot(x[ok], -de[ok], "o-", label="trimmed")
    if (~ok).any():
        ax.plot(x[~ok], np.zeros((~ok).sum()), "x", color="red", label="no trim")
        ax.legend(fontsize=8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("−δe [deg]")
    ax.set_title(title or "elevator trim curve")
    ax.grid(True, alpha=0.4)
    return fig


def trim_curve_from_rows(rows: Sequence[dict], name: str, *, title: str | None = None) -> Figure:
    """The trim curve of `fdc trim --sweep` rows (dicts with the swept `name`, 'deltae_deg',
    'converged')."""
    x = [r[name] for r in rows]
    de = [r["deltae_deg"] if r.get("converged") else float("nan") for r in rows]
    unit = {"speed": "m/s", "altitude": "m", "rpm": "rpm", "pz": "inHg", "climb-rate": "m/s",
            "turn-rate": "deg/s", "pull-up": "deg/s", "roll-rate": "deg/s"}  # fmt: skip
    xlabel = f"{name} [{unit.get(name, 'deg')}]"
    return trim_curve(x, de, xlabel=xlabel, deltae_in_degrees=True, title=title)


def sweep_title(name: str, altitude: float | None = None, rpm: float | None = None,
                aircraft: str = "") -> str:  # fmt: skip
    """'elevator trim curve over speed at 1000 m, 1800 rpm (DHC-2 Beaver)': what is swept
    and the altitude [m] and engine speed [rpm] held (those not swept)."""
    held = []
    if altitude is not None and name != "altitude":
        held.append(f"H {altitude:g} m")
    if rpm is not None and name != "rpm":
        held.append(f"n {rpm:g} rpm")
    where = f" at {', '.join(held)}" if held else ""
    return f"elevator trim curve over {name}{where}" + (f" ({aircraft})" if aircraft else "")


# -- pole map ---------------------------------------------------------------------------------


def pole_map(model, *, title: str | None = None, fig: Figure | None = None) -> Figure:
    """Eigenvalues of a LinearModel (or a ModalAnalysis) in the complex plane, named by mode.

    When the poles span more than a factor 20 in magnitude a second panel zooms in on the
    slow ones (phugoid, spiral, altitude and heading modes) near the origin.
    """
    from ..analysis.modes import ModalAnalysis, analyse

    analysis = model if isinstance(model, ModalAnalysis) else analyse(model)
    groups = _groups(analysis.modes)
    colors = {key: f"C{k % 10}" for k, key in enumerate(groups)}
    mags = [math.hypot(*key) for key in groups]
    nonzero = [v for v in mags if v > 1e-9]
    zoom = bool(nonzero) and max(nonzero) > 20.0 * min(nonzero)
    fig = _new(fig, (13.0, 5.0) if zoom else (9.0, 5.0))
    panels = fig.subplots(1, 2 if zoom else 1, squeeze=False)[0]
    extent = max([*mags, 1e-9])
    limit = extent
    if zoom:
        slow = [v for v in nonzero if v < 0.2 * extent]
        limit = 1.3 * max(slow) if slow else 0.1 * extent
    for k, ax in enumerate(panels):
        last = k == len(panels) - 1
        _draw_poles(ax, groups, colors, extent=extent if k == 0 else limit)
        ax.set_xlabel("Re λ [1/s]")
        ax.set_ylabel("Im λ [rad/s]")
        ax.axhline(0.0, color="0.5", linewidth=0.8)
        ax.axvline(0.0, color="0.5", linewidth=0.8)
        ax.grid(True, alpha=0.4)
        if k == 1:
            ax.set_xlim(-limit, limit)
            ax.set_ylim(-limit, limit)
            ax.set_title(f"near the origin (|λ| < {limit:.2g} 1/s)", fontsize=9)
        if last:
            handles = {}
            for a in panels:
                for h, lab in zip(*a.get_legend_handles_labels()):
                    handles.setdefault(lab, h)
            ax.legend(
                handles.values(), handles.keys(), fontsize=7, loc="center left",
                bbox_to_anchor=(1.02, 0.5), title="mode: λ [1/s]", title_fontsize=8,
            )  # fmt: skip
    states = ", ".join(analysis.states)
    fig.suptitle(title or f"poles of the linear model ({states})", fontsize=10)
    return fig


def _groups(modes) -> dict[tuple[float, float], list]:
    """Modes by eigenvalue (upper half plane), those at the same point together."""
    groups: dict[tuple[float, float], list] = {}
    for m in modes:
        lam = m.eigenvalue
        groups.setdefault((round(lam.real, 6), round(abs(lam.imag), 6)), []).append(m)
    return groups


def _eigen_text(re: float, im: float) -> str:
    return f"{re:.4g} ± {im:.4g}j" if im > 0 else f"{re:.4g}"


def _draw_poles(ax, groups, colors, *, extent: float) -> None:
    """Mark the poles within `extent` of the origin (with conjugates), one colour per mode,
    and name those that are not crowded by others (the legend names every mode)."""
    points = list(groups)
    for key in points:
        re, im = key
        if math.hypot(re, im) > extent * 1.0001:
            continue
        names = ", ".join(m.name for m in groups[key])
        ys = [im, -im] if im > 0 else [0.0]
        ax.plot(
            [re] * len(ys),
            ys,
            "x" if (re, im) != (0.0, 0.0) else "o",
            color=colors[key],
            markersize=8,
            markeredgewidth=2,
            fillstyle="none",
            linestyle="",
            label=f"{names}: {_eigen_text(re, im)}",
        )
        near = [p for p in points if p != key and math.hypot(p[0] - re, p[1] - im) < 0.12 * extent]
        if not near:
            ax.annotate(
                names, (re, im), xytext=(4, 6), textcoords="offset points", fontsize=8,
                color=colors[key],
            )  # fmt: skip


# -- frequency response -----------------------------------------------------------------------


def frequency_response(model, input_name: str, output_name: str, omega) -> np.ndarray:
    """G(jω) = C(jωI − A)⁻¹B + D of one input→output pair of a LinearModel (SI units)."""
    from ..errors import UsageError

    if input_name not in model.inputs:
        raise UsageError(f"input {input_name!r}: the model's inputs are {', '.join(model.inputs)}")
    if output_name not in model.outputs:
        raise UsageError(
            f"output {output_name!r}: the model's outputs are {', '.join(model.outputs)}"
        )
    j = model.inputs.index(input_name)
    i = model.outputs.index(output_name)
    A, b = np.asarray(model.A, float), np.asarray(model.B, float)[:, j]
    c, d = np.asarray(model.C, float)[i], float(np.asarray(model.D, float)[i, j])
    n = A.shape[0]
    out = np.empty(len(omega), dtype=complex)
    for k, w in enumerate(np.asarray(omega, dtype=float)):
        out[k] = c @ np.linalg.solve(1j * w * np.eye(n) - A, b) + d
    return out


def bode(
    model,
    input_name: str,
    output_name: str,
    *,
    omega: Sequence[float] | None = None,
    deg: bool = True,
    title: str | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Bode plot (magnitude [dB], phase [deg]) of an input→output pair of a LinearModel.

    The magnitude is that of output units per input unit (deg per deg for angles with deg=True).
    """
    omega = np.logspace(-3, 2, 600) if omega is None else np.asarray(omega, dtype=float)
    G = frequency_response(model, input_name, output_name, omega)
    out_units, out_factor = display_units(_units(output_name), deg)
    in_units, in_factor = display_units(_units(input_name), deg)
    G = G * out_factor / in_factor
    fig = _new(fig, (7.0, 5.5))
    mag_ax, phase_ax = fig.subplots(2, 1, sharex=True)
    with np.errstate(divide="ignore"):
        mag_ax.semilogx(omega, 20.0 * np.log10(np.abs(G)))
    phase_ax.semilogx(omega, np.degrees(np.unwrap(np.angle(G))))
    ratio = f"{out_units or '1'}/{in_units or '1'}"
    out_sym = axis_label(output_name, "")
    in_sym = axis_label(input_name, "")
    mag_ax.set_ylabel(f"|{out_sym}/{in_sym}| [dB re 1 {ratio}]")
    phase_ax.set_ylabel("phase [deg]")
    phase_ax.set_xlabel("ω [rad/s]")
    for ax in (mag_ax, phase_ax):
        ax.grid(True, which="both", alpha=0.4)
    fig.suptitle(title or f"Bode plot {in_sym} → {out_sym}", fontsize=10)
    return fig


# -- step and impulse responses ---------------------------------------------------------------


def _default_end(A: np.ndarray) -> float:
    lam = np.linalg.eigvals(A)
    rates = [abs(v.real) for v in lam if abs(v) > 1e-6 and abs(v.real) > 1e-9]
    return float(np.clip(4.0 / min(rates), 10.0, 120.0)) if rates else 60.0


def response(model, input_name: str, t, *, amplitude: float = 1.0, impulse: bool = False):
    """Output deviations (len(t), outputs) of a LinearModel to a step (or impulse) of size
    `amplitude` in one input, by scipy.signal.lsim (zero initial deviation)."""
    from scipy import signal

    from ..errors import UsageError

    if input_name not in model.inputs:
        raise UsageError(f"input {input_name!r}: the model's inputs are {', '.join(model.inputs)}")
    j = model.inputs.index(input_name)
    A = np.asarray(model.A, float)
    B = np.asarray(model.B, float)[:, [j]]
    C, D = np.asarray(model.C, float), np.asarray(model.D, float)[:, [j]]
    t = np.asarray(t, dtype=float)
    system = signal.StateSpace(A, B, C, D)
    if impulse:  # x(0+) = B·amplitude, no further input
        _, y, _ = signal.lsim(system, np.zeros(len(t)), t, X0=B[:, 0] * amplitude)
    else:
        _, y, _ = signal.lsim(system, np.full(len(t), amplitude), t)
    return np.asarray(y).reshape(len(t), -1)


def step_response(
    model,
    input_name: str,
    outputs: Sequence[str] | None = None,
    *,
    t_end: float | None = None,
    amplitude: float | None = None,
    impulse: bool = False,
    deg: bool = True,
    title: str | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Step (or impulse) response of a LinearModel: one axes per output (default: its states
    other than xe, ye), deviations from the operating point.

    amplitude in the input's SI units (default 1° for angles, 100 rpm, 1 inch Hg, 1 m/s);
    t_end default: four times the slowest time constant, 10 to 120 s.
    """
    in_units = _units(input_name)
    amplitude = DEFAULT_AMPLITUDE.get(in_units, 1.0) if amplitude is None else amplitude
    names = list(outputs) if outputs else [s for s in model.states if s not in ("xe", "ye")]
    names = [n for n in names if n in model.outputs] or list(model.outputs)
    t_end = _default_end(np.asarray(model.A, float)) if t_end is None else float(t_end)
    t = np.linspace(0.0, t_end, 1201)
    y = response(model, input_name, t, amplitude=amplitude, impulse=impulse)
    ncols = 1 if len(names) <= 4 else 2
    nrows = math.ceil(len(names) / ncols)
    fig = _new(fig, (8.0 if ncols == 1 else 11.0, 1.0 + 1.9 * nrows))
    axes = fig.subplots(nrows, ncols, sharex=True, squeeze=False)
    flat = list(axes.T.flat)
    for k, name in enumerate(names):
        ax = flat[k]
        units, factor = display_units(_units(name), deg)
        ax.plot(t, y[:, model.outputs.index(name)] * factor)
        ax.set_ylabel("Δ" + axis_label(name, units))
        ax.grid(True, alpha=0.4)
    finish_time_grid(flat, len(names), nrows, ncols)
    shown_units, factor = display_units(in_units, deg)
    size = f"{amplitude * factor:g} {shown_units}".strip()
    kind = "impulse" if impulse else "step"
    what = f"{kind} response to {size} {axis_label(input_name, '')}"
    if impulse:
        what += "·s"
    fig.suptitle(title or f"{what} (linear model)", fontsize=10)
    return fig


def linear_model_figures(
    model,
    path,
    *,
    analysis=None,
    title: str = "",
    bode_pairs: Sequence[tuple[str, str]] = (),
    step_inputs: Sequence[str] = (),
    impulse_inputs: Sequence[str] = (),
) -> int:
    """Save the pole map of a LinearModel, plus Bode plots and step/impulse responses, to
    `path`: a multi-page PDF, or one PNG/SVG with the figures stacked. Returns the count."""
    from .figure_files import save_figures

    makers = [lambda f: pole_map(analysis or model, title=f"poles — {title}" if title else None,
                                 fig=f)]  # fmt: skip
    for i, o in bode_pairs:
        makers.append(lambda f, i=i, o=o: bode(model, i, o, fig=f))
    for name in step_inputs:
        makers.append(lambda f, n=name: step_response(model, n, fig=f))
    for name in impulse_inputs:
        makers.append(lambda f, n=name: step_response(model, n, impulse=True, fig=f))
    if str(path).lower().endswith(".pdf") or len(makers) == 1:
        figures = [make(None) for make in makers]
        save_figures(figures if len(figures) > 1 else figures[0], path)
        return len(figures)
    heights = [5.0] + [5.5] * len(bode_pairs) + [8.0] * (len(step_inputs) + len(impulse_inputs))
    fig = Figure(figsize=(12.0, sum(heights)), layout="constrained")
    subfigures = fig.subfigures(len(makers), 1, height_ratios=heights)
    for make, sub in zip(makers, np.atleast_1d(subfigures)):
        make(sub)
    save_figures(fig, path)
    return len(makers)


__all__ = [
    "bode",
    "frequency_response",
    "linear_model_figures",
    "pole_map",
    "response",
    "step_response",
    "sweep_title",
    "trim_curve",
    "trim_curve_from_rows",
]
