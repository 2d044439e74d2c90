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
recorded events or mode changes are marked: a line through every axes, the names in an
event strip above them (labels.py), where no data line runs.

This module draws; what it draws comes from its neighbours, whose public names it re-exports:
`runs` (results and their labels), `selection` (signals, units, time windows), `panels`
(which signals share an axes), `presets` (the figures of each preset), `events` (stops and
mode changes), `figure_files` (saving).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure, SubFigure

from .events import Event, events_of
from .figure_files import FORMATS, save_figures
from .labels import (
    Label,
    draw_strip,
    finish_figure,
    root_figure,
    strip_height_in,
    strip_rows,
    wrapped,
)
from .mode_bands import draw_timeline, timeline_rows
from .panels import TIMELINE, Panel, axes_plan
from .presets import FDC_FIGURES, PRESETS, FigureSpec, available_specs
from .runs import Run, RunsLike, as_runs, describe
from .selection import axis_label, display_units, select_signals, time_mask
from .ticks import format_value_axis

MEMBER_MODES = ("band", "percentile", "all")
ONE_COLUMN = 5  # figures of up to this many axes have one column, more two


def _quiet(function, *args, **kwargs):
    """numpy's nan-reductions without 'All-NaN slice' warnings (stopped members are NaN)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return function(*args, **kwargs)


def _draw_signal(ax, t, values, *, color, label, members, percentiles, style="-"):
    """One signal of one run on ax; returns the number of lines drawn."""
    if values.ndim == 1:
        ax.plot(t, values, color=color, label=label, linewidth=1.4, linestyle=style,
                zorder=ZORDER.get(style, 2.0))  # fmt: skip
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


def _mark_events(ax, run_events, color, skip_modes: bool) -> None:
    """Event lines (their labels are in the event strip above the axes, see labels.py);
    crosses where ensemble members stopped."""
    labelled = False
    for event, value in run_events:
        if event.member is None:
            if skip_modes and event.kind == "mode":
                continue
            ax.axvline(event.time, color=color, linestyle="--", linewidth=1.0, alpha=0.8)
        elif value is not None and np.isfinite(value):
            ax.plot([event.time], [value], marker="x", color="red", markersize=6, linestyle="",
                    label=None if labelled else "member stopped")  # fmt: skip
            labelled = True


def _member_value(values, member, t, time):
    """Value of an ensemble member at its last finite sample at or before `time`."""
    row = values[member]
    ok = np.nonzero(np.isfinite(row) & (t <= time + 1e-9))[0]
    return float(row[ok[-1]]) if len(ok) else None


def _draw_timeline(ax, runs, names, time_window) -> None:
    rows = []
    for run in runs:
        mask = time_mask(run.results.time, time_window)
        found = timeline_rows(run.results, names, mask)
        prefix = f"{run.label}: " if len(runs) > 1 else ""
        rows += [(prefix + row, segs) for row, segs in found]
    note = "member 1" if runs[0].results.members is not None else ""
    draw_timeline(ax, rows or [("modes", [])], note)


ZORDER = {"-": 2.0, ":": 2.1, "--": 2.2}  # commands over the deflections they ask for


def _trace_label(run, panel: Panel, trace, compare: bool) -> str:
    label = trace.label or axis_label(trace.name, "")
    if not compare:
        return label
    return run.label if trace is panel.traces[0] else f"{run.label}: {label}"


def _panel_axes(ax, runs, panel: Panel, options, skip_modes: bool) -> None:
    """Draw the lines of a panel (a signal and the references over it, or deflections with
    their commands) of every run on ax."""
    compare = len(runs) > 1
    units_shown, low, high = None, np.inf, -np.inf
    legend = len(panel.traces) > 1 or compare
    for k, run in enumerate(runs):
        res, run_color = run.results, f"C{k % 10}"
        mask = time_mask(res.time, options["time_window"])
        t, first = res.time[mask], None
        for trace in panel.traces:
            if trace.name not in res:
                continue
            units, factor = display_units(res.units_of(trace.name), options["deg"])
            units_shown = units if units_shown is None else units_shown
            values = np.asarray(res[trace.name], dtype=float)[..., mask] * factor
            color = run_color if compare or trace.color is None else trace.color
            label = _trace_label(run, panel, trace, compare)
            if trace is panel.traces[0] or trace.style == "-":
                legend = legend or values.ndim == 2
                _draw_signal(ax, t, values, color=color, label=label, members=options["members"],
                             percentiles=options["percentiles"], style=trace.style)  # fmt: skip
            else:  # a reference or command: the first member of an ensemble
                values = values[0] if values.ndim == 2 else values
                ax.plot(t, values, color=color, linestyle=trace.style, linewidth=1.1,
                        label=label, zorder=ZORDER.get(trace.style, 2.2))  # fmt: skip
            first = values if first is None else first
            finite = np.ravel(values)[np.isfinite(np.ravel(values))]
            if finite.size:
                low, high = min(low, finite.min()), max(high, finite.max())
        if first is not None:
            _mark_events(ax, _marks(res, first, t, mask), "red" if not compare else run_color,
                         skip_modes)  # fmt: skip
    ax.set_ylabel(axis_label(panel.title or panel.name, units_shown or ""))
    ax.grid(True, alpha=0.4)
    format_value_axis(ax, units_shown or "", (low, high) if low <= high else None)
    if legend:  # beside the axes: a legend never hides data
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.005, 1.0), borderaxespad=0.0,
                  frameon=False)  # fmt: skip


def _marks(res, values, t, mask) -> list:
    """(event, value of its ensemble member or None) of the events within the samples."""
    marks = []
    for event in events_of(res):
        if mask.any() and t[0] - 1e-9 <= event.time <= t[-1] + 1e-9:
            value = None
            if event.member is not None and values.ndim == 2:
                value = _member_value(values, event.member, t, event.time)
            marks.append((event, value))
    return marks


def event_labels(runs: list[Run], time_window, skip_modes: bool) -> list[Label]:
    """The labels of the runs' events in the time window (stops, recorded events, and mode
    changes unless the mode bands show them), in the colour of their lines."""
    found = []
    compare = len(runs) > 1
    for k, run in enumerate(runs):
        t = run.results.time[time_mask(run.results.time, time_window)]
        color = f"C{k % 10}" if compare else "red"
        for event in events_of(run.results):
            shown = event.member is None and not (skip_modes and event.kind == "mode")
            if shown and len(t) and t[0] - 1e-9 <= event.time <= t[-1] + 1e-9:
                found.append(Label(event.time, event.label, color))
    return found


def _plan(runs: list[Run], signals, strict: bool, time_window=None):
    """(the signals selected, what each axes shows, the event labels)."""
    names = select_signals(runs[0].results, signals, strict=strict)
    for run in runs[1:]:
        names += [n for n in select_signals(run.results, signals, strict=False) if n not in names]
    if not names:
        raise KeyError(f"none of the signals {', '.join(signals)} is in the results")
    slots = axes_plan(names, runs[0].results.units_of, compare=len(runs) > 1)
    return names, slots, event_labels(runs, time_window, skip_modes=TIMELINE in slots)


def _strip_rows(runs, events, time_window, column_width_in: float) -> int:
    """How many rows of labels the event strip needs (0: no strip); the x limits are the
    data's with matplotlib's 5 % margins."""
    if not events:
        return 0
    spans = [r.results.time[time_mask(r.results.time, time_window)] for r in runs]
    t0, t1 = min(float(s[0]) for s in spans), max(float(s[-1]) for s in spans)
    pad = 0.05 * (t1 - t0)
    return strip_rows(events, (t0 - pad, t1 + pad), column_width_in)


def _make_axes(container, nrows: int, ncols: int, rows: int):
    """(the event strip or None, the axes of the grid in column-major order); the strip is
    made last, so that the figure's first axes is still the first signal's."""
    if not rows:
        axes = container.subplots(nrows, ncols, sharex=True, squeeze=False)
        return None, list(axes.T.flat) if ncols > 1 else list(axes.flat)
    # the data axes share what the figure's height leaves (title, time axis, gaps aside)
    height_in = container.bbox.height / root_figure(container).dpi
    axes_in = max(0.5, (height_in - 0.9 - strip_height_in(rows)) / nrows - 0.3)
    ratio = strip_height_in(rows) / axes_in
    grid = container.add_gridspec(nrows + 1, ncols, height_ratios=[ratio] + [1.0] * nrows)
    flat = []
    for j in range(ncols):
        for i in range(nrows):
            ax = container.add_subplot(grid[i + 1, j], sharex=flat[0] if flat else None)
            ax.xaxis.set_tick_params(labelbottom=False)
            flat.append(ax)
    return container.add_subplot(grid[0, 0], sharex=flat[0]), flat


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
    finish: bool = True,
) -> list:
    """Draw the signals of the runs into a Figure or SubFigure, one axes per signal or per
    panel of signals sharing one (panels.axes_plan).

    Signals are names or globs, selected in the first run (the others are drawn where they
    have them). Autopilot modes and captures are drawn as named bands on one axes, references
    (autopilot/theta_ref, control/H_ref) over their responses, deflections of one kind on one
    axes with their commands dashed over them. finish: place the event labels
    now (False: the caller calls labels.finish_figure once the whole figure is drawn).
    Returns the axes.
    """
    runs = as_runs(runs)
    if members not in MEMBER_MODES:
        raise ValueError(f"members {members!r}: expected one of {', '.join(MEMBER_MODES)}")
    names, slots, events = _plan(runs, signals, strict, time_window)
    ncols = ncols or (1 if len(slots) <= ONE_COLUMN else 2)
    nrows = math.ceil(len(slots) / ncols)
    width_in = container.bbox.width / root_figure(container).dpi / ncols
    strip, flat = _make_axes(container, nrows, ncols,
                             _strip_rows(runs, events, time_window, width_in))  # fmt: skip
    options = {"deg": deg, "time_window": time_window, "members": members,
               "percentiles": percentiles}  # fmt: skip
    for k, slot in enumerate(slots):
        if slot == TIMELINE:
            _draw_timeline(flat[k], runs, names, time_window)
        else:
            _panel_axes(flat[k], runs, slot, options, skip_modes=TIMELINE in slots)
    if strip is not None:
        draw_strip(strip, events)
    finish_time_grid(flat, len(slots), nrows, ncols)
    heading = title or "time history"
    if isinstance(container, SubFigure) and title:  # in figure_grid, whose title names the run
        container.suptitle(heading, fontsize=10)
    else:
        container.suptitle(f"{heading} — {describe(runs)}", fontsize=10)
    if finish:
        finish_figure(container)
    return flat[: len(slots)]


def _slot_count(runs: list[Run], signals, strict: bool = False, time_window=None,
                width: float | None = None) -> tuple[int, float]:  # fmt: skip
    """(the number of axes the signals take: mode bands share one, references their
    response, deflections of one kind theirs; the height of the event strip [in])."""
    _, slots, events = _plan(runs, signals, strict, time_window)
    ncols = 1 if len(slots) <= ONE_COLUMN else 2
    column = (width or (8.0 if ncols == 1 else 11.0)) / ncols
    rows = _strip_rows(runs, events, time_window, column)
    return len(slots), strip_height_in(rows) if rows else 0.0


def _figure(fig, n_axes: int, ncols: int | None = None, width: float | None = None,
            strip: float = 0.0) -> Figure:  # fmt: skip
    if fig is not None:
        return fig
    ncols = ncols or (1 if n_axes <= ONE_COLUMN else 2)
    rows = math.ceil(n_axes / ncols)
    width = width or (8.0 if ncols == 1 else 11.0)
    return Figure(figsize=(width, 1.0 + 1.9 * rows + strip), layout="constrained")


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
    width: float | None = None,
) -> Figure:
    """A figure of signals (names or globs) against time; see draw_time_history.

    runs: Results, (label, Results), Run or a list of them (overlaid, with a legend).
    members (ensembles): 'band' mean with min–max band, 'percentile' mean with the
    `percentiles` band, 'all' every member and the mean. width: figure width [in].
    """
    first = as_runs(runs)
    count, strip = _slot_count(first, signals, True, time_window, width)
    fig = _figure(fig, count, ncols, width, strip)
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
    runs: RunsLike,
    preset: str | Sequence[FigureSpec] = "fdc",
    *,
    width: float | None = None,
    **options,
) -> list[Figure]:
    """One figure per FigureSpec of a preset (figures without any signal present are left out).

    Presets (PRESETS): fdc (FDC's four RESPLOT figures), longitudinal, lateral, controls,
    airdata, wind, navigation, autopilot, control, approach. options: as for time_history.
    """
    runs = as_runs(runs)
    figures = []
    for spec in available_specs(runs, preset):
        count, strip = _slot_count(runs, spec.signals, False, options.get("time_window"), width)
        fig = _figure(None, count, options.get("ncols"), width, strip)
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
    width: float | None = None,
    **options,
) -> Figure:
    """All figures of a preset side by side in one Figure (a grid of subfigures), for PNG/SVG;
    width: the whole figure's width [in] (default 7.5 per column)."""
    runs = as_runs(runs)
    specs = available_specs(runs, preset)
    columns = min(columns, len(specs))
    rows = math.ceil(len(specs) / columns)
    column = width / columns if width else None
    sizes = [_slot_count(runs, s.signals, False, options.get("time_window"), column)
             for s in specs]  # fmt: skip
    per_column = [options.get("ncols") or (1 if c <= ONE_COLUMN else 2) for c, _ in sizes]
    tallest = max(math.ceil(c / n) for (c, _), n in zip(sizes, per_column))
    height = rows * (1.2 + 1.7 * tallest + max(strip for _, strip in sizes)) + 0.6
    fig = Figure(figsize=(width or 7.5 * columns, height), layout="constrained")
    subfigures = np.atleast_1d(fig.subfigures(rows, columns, squeeze=False)).ravel()
    for spec, sub in zip(specs, subfigures):
        draw_time_history(sub, runs, spec.signals, title=spec.title, strict=False, finish=False,
                          **options)  # fmt: skip
    heading = wrapped(title or describe(runs), 12, 72.0 * fig.get_figwidth() - 20.0,
                      weight="bold")  # fmt: skip
    fig.suptitle(heading, fontsize=12, fontweight="bold")
    finish_figure(fig)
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
