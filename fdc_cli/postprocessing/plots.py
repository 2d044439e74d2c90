"""Time-history figures of simulation results (FDC's RESPLOT and more), as matplotlib Figures.

    res = read_results("oloop1.h5")                          # fdc_cli.formats.hdf5_results
    figs = fdc_figures(res)                                  # FDC's four standard figures
    fig = time_history(res, ["V", "alpha", "outputs/C*"], deg=True, time_window=(0, 30))
    fig = time_history([("baseline", a), ("new", b)], ["V"])  # run comparison, with a legend
    fig = time_history(ensemble, ["V"], members="percentile")  # mean and 5–95 % band
    save_figures(figs, "oloop1.pdf")                         # one page per figure

No function here touches pyplot's global state: figures are `matplotlib.figure.Figure`
objects (pass `fig=` to draw into one you made, e.g. with `plt.figure()` to show it).
Axis labels carry the units of the HDF5 attributes; with `deg=True` signals in rad, rad/s
and rad/s^2 are converted to degrees. Stop events of a run (and of ensemble members) and
recorded events or mode changes are marked.

This module draws; what it draws comes from its neighbours, whose public names it re-exports:
`runs` (results and their labels), `selection` (signals, units, time windows), `presets` (the
figures of each preset), `events` (stops and mode changes), `figure_files` (saving).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from .events import Event, events_of
from .figure_files import FORMATS, save_figures
from .presets import FDC_FIGURES, PRESETS, FigureSpec, available_specs
from .runs import Run, RunsLike, as_runs, describe
from .selection import axis_label, display_units, select_signals, time_mask

MEMBER_MODES = ("band", "percentile", "all")


def _quiet(function, *args, **kwargs):
    """numpy's nan-reductions without 'All-NaN slice' warnings (stopped members are NaN)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return function(*args, **kwargs)


def _draw_signal(ax, t, values, *, color, label, members, percentiles):
    """One signal of one run on ax; returns the number of lines drawn."""
    if values.ndim == 1:
        ax.plot(t, values, color=color, label=label, linewidth=1.4)
        return 1
    if members == "all":
        for k, row in enumerate(values):
            ax.plot(
                t,
                row,
                color=color,
                alpha=0.35,
                linewidth=0.7,
                label=f"{label}: members" if k == 0 else None,
            )
        ax.plot(t, _quiet(np.nanmean, values, axis=0), color=color, linewidth=1.8,
                label=f"{label}: mean")  # fmt: skip
        return len(values) + 1
    if members == "percentile":
        low, high = _quiet(np.nanpercentile, values, percentiles, axis=0)
        band = f"{percentiles[0]:g}–{percentiles[1]:g} %"
    else:
        low, high = _quiet(np.nanmin, values, axis=0), _quiet(np.nanmax, values, axis=0)
        band = "min–max"
    mean = _quiet(np.nanmean, values, axis=0)
    ax.fill_between(t, low, high, color=color, alpha=0.25, linewidth=0, label=f"{label}: {band}")
    ax.plot(t, mean, color=color, linewidth=1.6, label=f"{label}: mean")
    return 1


def _mark_events(ax, run_events, color, top: bool):
    labelled = False
    for event, value in run_events:
        if event.member is None:
            ax.axvline(event.time, color=color, linestyle="--", linewidth=1.0, alpha=0.8)
            if top:
                ax.annotate(
                    event.label,
                    (event.time, 1.0),
                    xycoords=("data", "axes fraction"),
                    xytext=(-3, -3),
                    textcoords="offset points",
                    ha="right",
                    va="top",
                    fontsize=7,
                    color=color,
                )
        elif value is not None and np.isfinite(value):
            ax.plot(
                [event.time],
                [value],
                marker="x",
                color="red",
                markersize=6,
                linestyle="",
                label=None if labelled else "member stopped",
            )
            labelled = True


def _member_value(values, member, t, time):
    """Value of an ensemble member at its last finite sample at or before `time`."""
    row = values[member]
    ok = np.nonzero(np.isfinite(row) & (t <= time + 1e-9))[0]
    return float(row[ok[-1]]) if len(ok) else None


def draw_time_history(
    container,
    runs: RunsLike,
    signals: Sequence[str],
    *,
    deg: bool = False,
    time_window=None,
    members: str = "band",
    percentiles: tuple[float, float] = (5.0, 95.0),
    title: str | None = None,
    ncols: int | None = None,
    strict: bool = True,
) -> list:
    """Draw the signals of the runs into a Figure or SubFigure, one axes per signal.

    Signals are names or globs, selected in the first run (the others are drawn where they
    have them). Returns the axes.
    """
    runs = as_runs(runs)
    if members not in MEMBER_MODES:
        raise ValueError(f"members {members!r}: expected one of {', '.join(MEMBER_MODES)}")
    names = select_signals(runs[0].results, signals, strict=strict)
    for run in runs[1:]:
        names += [n for n in select_signals(run.results, signals, strict=False) if n not in names]
    if not names:
        raise KeyError(f"none of the signals {', '.join(signals)} is in the results")
    ncols = ncols or (1 if len(names) <= 4 else 2)
    nrows = math.ceil(len(names) / ncols)
    axes = container.subplots(nrows, ncols, sharex=True, squeeze=False)
    flat = list(axes.T.flat) if ncols > 1 else list(axes.flat)  # fill columns first
    colors = [f"C{k % 10}" for k in range(len(runs))]
    compare = len(runs) > 1
    for k, name in enumerate(names):
        ax = flat[k]
        units_shown = None
        for run, color in zip(runs, colors):
            res = run.results
            if name not in res:
                continue
            mask = time_mask(res.time, time_window)
            t = res.time[mask]
            units, factor = display_units(res.units_of(name), deg)
            units_shown = units if units_shown is None else units_shown
            values = np.asarray(res[name], dtype=float)[..., mask] * factor
            _draw_signal(
                ax,
                t,
                values,
                color=color,
                label=run.label,
                members=members,
                percentiles=percentiles,
            )
            marks = []
            for event in events_of(res):
                if not mask.any() or not (t[0] - 1e-9 <= event.time <= t[-1] + 1e-9):
                    continue
                value = (
                    _member_value(values, event.member, t, event.time)
                    if event.member is not None
                    else None
                )
                marks.append((event, value))
            _mark_events(ax, marks, "red" if not compare else color, top=k == 0)
        ax.set_ylabel(axis_label(name, units_shown or ""))
        ax.grid(True, alpha=0.4)
        if k == 0 and (compare or runs[0].results.members is not None):
            ax.legend(fontsize=7, loc="best")
    finish_time_grid(flat, len(names), nrows, ncols)
    heading = title or "time history"
    container.suptitle(f"{heading} — {describe(runs)}", fontsize=10)
    return flat[: len(names)]


def _figure(fig, n_axes: int, ncols: int | None = None) -> Figure:
    if fig is not None:
        return fig
    ncols = ncols or (1 if n_axes <= 4 else 2)
    rows = math.ceil(n_axes / ncols)
    return Figure(figsize=(8.0 if ncols == 1 else 11.0, 1.0 + 1.9 * rows), layout="constrained")


def time_history(
    runs: RunsLike,
    signals: Sequence[str],
    *,
    fig: Figure | None = None,
    deg: bool = False,
    time_window=None,
    members: str = "band",
    percentiles: tuple[float, float] = (5.0, 95.0),
    title: str | None = None,
    ncols: int | None = None,
) -> Figure:
    """A figure with one axes per signal (names or globs) against time; see draw_time_history.

    runs: Results, (label, Results), Run or a list of them (overlaid, with a legend).
    members (ensembles): 'band' mean with min–max band, 'percentile' mean with the
    `percentiles` band, 'all' every member and the mean.
    """
    first = as_runs(runs)
    count = len(select_signals(first[0].results, signals))
    fig = _figure(fig, count, ncols)
    draw_time_history(
        fig,
        first,
        signals,
        deg=deg,
        time_window=time_window,
        members=members,
        percentiles=percentiles,
        title=title,
        ncols=ncols,
    )
    return fig


def preset_figures(
    runs: RunsLike, preset: str | Sequence[FigureSpec] = "fdc", **options
) -> list[Figure]:
    """One figure per FigureSpec of a preset (figures without any signal present are left out).

    Presets (PRESETS): fdc (FDC's four RESPLOT figures), longitudinal, lateral, controls,
    airdata, wind, navigation, autopilot, control, approach. options: as for time_history.
    """
    runs = as_runs(runs)
    figures = []
    for spec in available_specs(runs, preset):
        count = len(select_signals(runs[0].results, spec.signals, strict=False))
        fig = _figure(None, count, options.get("ncols"))
        draw_time_history(fig, runs, spec.signals, title=spec.title, strict=False, **options)
        figures.append(fig)
    return figures


def fdc_figures(runs: RunsLike, **options) -> list[Figure]:
    """FDC's four standard figures: V α β H; p q r; ψ θ φ; δe δa δr and uw vw ww."""
    return preset_figures(runs, "fdc", **options)


def figure_grid(
    runs: RunsLike,
    preset: str | Sequence[FigureSpec] = "fdc",
    *,
    columns: int = 2,
    title: str | None = None,
    **options,
) -> Figure:
    """All figures of a preset side by side in one Figure (a grid of subfigures), for PNG/SVG."""
    runs = as_runs(runs)
    specs = available_specs(runs, preset)
    columns = min(columns, len(specs))
    rows = math.ceil(len(specs) / columns)
    counts = [len(select_signals(runs[0].results, s.signals, strict=False)) for s in specs]
    tallest = max(math.ceil(c / (options.get("ncols") or (1 if c <= 4 else 2))) for c in counts)
    fig = Figure(figsize=(7.5 * columns, rows * (1.2 + 1.7 * tallest) + 0.6), layout="constrained")
    subfigures = np.atleast_1d(fig.subfigures(rows, columns, squeeze=False)).ravel()
    for spec, sub in zip(specs, subfigures):
        draw_time_history(sub, runs, spec.signals, title=spec.title, strict=False, **options)
    if title is not None or len(specs) > 1:
        fig.suptitle(title or describe(runs), fontsize=12, fontweight="bold")
    return fig


def finish_time_grid(axes, used: int, nrows: int, ncols: int) -> None:
    """Hide the unused axes of a column-major grid; label the time axis under each column."""
    for ax in axes[used:]:
        ax.set_visible(False)
    for col in range(ncols):
        column = [axes[i] for i in range(used) if i // nrows == col]
        if column:
            column[-1].set_xlabel("t [s]")
            column[-1].xaxis.set_tick_params(labelbottom=True)


__all__ = [
    "FDC_FIGURES",
    "FORMATS",
    "PRESETS",
    "Event",
    "FigureSpec",
    "Run",
    "as_runs",
    "available_specs",
    "axis_label",
    "describe",
    "display_units",
    "draw_time_history",
    "events_of",
    "fdc_figures",
    "figure_grid",
    "finish_time_grid",
    "preset_figures",
    "save_figures",
    "select_signals",
    "time_history",
    "time_mask",
]
