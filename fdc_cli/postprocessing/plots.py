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
from matplotlib.figure import Figure, SubFigure

from .events import Event, events_of
from .figure_files import FORMATS, save_figures
from .labels import Label, finish_figure, queue_label
from .mode_bands import draw_timeline, is_timeline_signal, timeline_rows
from .presets import FDC_FIGURES, PRESETS, FigureSpec, available_specs
from .runs import Run, RunsLike, as_runs, describe
from .selection import SYMBOLS, axis_label, display_units, select_signals, time_mask
from .ticks import format_value_axis

MEMBER_MODES = ("band", "percentile", "all")
ONE_COLUMN = 5  # figures of up to this many axes have one column, more two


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


def _mark_events(ax, run_events, color, labelled_axes: bool, skip_modes: bool) -> None:
    """Event lines (and their labels on the labelled axes; see labels.py); crosses where
    ensemble members stopped."""
    labelled = False
    for event, value in run_events:
        if event.member is None:
            if skip_modes and event.kind == "mode":
                continue
            ax.axvline(event.time, color=color, linestyle="--", linewidth=1.0, alpha=0.8)
            if labelled_axes:
                queue_label(ax, Label(event.time, event.label, color))
        elif value is not None and np.isfinite(value):
            ax.plot([event.time], [value], marker="x", color="red", markersize=6, linestyle="",
                    label=None if labelled else "member stopped")  # fmt: skip
            labelled = True


def _member_value(values, member, t, time):
    """Value of an ensemble member at its last finite sample at or before `time`."""
    row = values[member]
    ok = np.nonzero(np.isfinite(row) & (t <= time + 1e-9))[0]
    return float(row[ok[-1]]) if len(ok) else None


CONTROLLER_GROUPS = ("autopilot", "control")


def reference_target(name: str, names: Sequence[str]) -> str | None:
    """The response a reference is drawn over: 'autopilot/theta_ref' -> 'states/theta' (and
    'control/H_ref' -> 'states/H') when that response is among `names`, else None."""
    group, _, bare = name.rpartition("/")
    if group.split("/")[0] not in CONTROLLER_GROUPS or not bare.endswith("_ref"):
        return None
    for other in names:
        other_group, _, other_bare = other.rpartition("/")
        if other_bare == bare[:-4] and other_group.split("/")[0] not in CONTROLLER_GROUPS:
            return other
    return None


TIMELINE = "#modes"  # the slot of the mode bands among the axes of a figure


def axes_plan(names: Sequence[str]) -> tuple[list[str], dict[str, list[str]]]:
    """(what each axes shows: TIMELINE or a signal, {response: references drawn over it}).

    The autopilot's mode, phase and capture signals become one band axes (first); a
    reference shares the axes of its response."""
    rest = [n for n in names if not is_timeline_signal(n)]
    overlays: dict[str, list[str]] = {}
    for name in rest:
        target = reference_target(name, rest)
        if target is not None:
            overlays.setdefault(target, []).append(name)
    paired = {r for refs in overlays.values() for r in refs}
    slots = [n for n in rest if n not in paired]
    if len(rest) < len(names):
        slots.insert(0, TIMELINE)
    return slots, overlays


def _draw_timeline(ax, runs, names, time_window) -> None:
    rows = []
    for run in runs:
        mask = time_mask(run.results.time, time_window)
        found = timeline_rows(run.results, names, mask)
        prefix = f"{run.label}: " if len(runs) > 1 else ""
        rows += [(prefix + row, segs) for row, segs in found]
    note = "member 1" if runs[0].results.members is not None else ""
    draw_timeline(ax, rows or [("modes", [])], note)


def _signal_axes(ax, runs, name, references, options, labelled: bool, skip_modes: bool):
    """Draw one signal (and the references over it) of every run on ax."""
    deg, time_window = options["deg"], options["time_window"]
    colors = [f"C{k % 10}" for k in range(len(runs))]
    compare = len(runs) > 1
    units_shown, low, high = None, np.inf, -np.inf
    for run, color in zip(runs, colors):
        res = run.results
        if name not in res:
            continue
        mask = time_mask(res.time, time_window)
        t = res.time[mask]
        units, factor = display_units(res.units_of(name), deg)
        units_shown = units if units_shown is None else units_shown
        values = np.asarray(res[name], dtype=float)[..., mask] * factor
        label = run.label if compare or res.members is not None or not references else None
        _draw_signal(ax, t, values, color=color, label=label or axis_label(name, ""),
                     members=options["members"], percentiles=options["percentiles"])  # fmt: skip
        drawn = [values]
        for ref in references:
            if ref in res:
                ref_values = np.asarray(res[ref], dtype=float)[..., mask] * factor
                ref_values = ref_values[0] if ref_values.ndim == 2 else ref_values
                ax.plot(
                    t,
                    ref_values,
                    color="k" if not compare else color,
                    linestyle="--",
                    linewidth=1.1,
                    label=_reference_label(ref, run.label if compare else ""),
                )
                drawn.append(ref_values)
        finite = np.concatenate([np.ravel(v)[np.isfinite(np.ravel(v))] for v in drawn])
        if finite.size:
            low, high = min(low, finite.min()), max(high, finite.max())
        marks = []
        for event in events_of(res):
            if mask.any() and t[0] - 1e-9 <= event.time <= t[-1] + 1e-9:
                value = None
                if event.member is not None:
                    value = _member_value(values, event.member, t, event.time)
                marks.append((event, value))
        _mark_events(ax, marks, "red" if not compare else color, labelled, skip_modes)
    ax.set_ylabel(axis_label(name, units_shown or ""))
    ax.grid(True, alpha=0.4)
    format_value_axis(ax, units_shown or "", (low, high) if low <= high else None)
    if compare or runs[0].results.members is not None or references:
        ax.legend(fontsize=7, loc="best")


def _reference_label(name: str, run_label: str) -> str:
    bare = name.rpartition("/")[2][:-4]
    text = f"{SYMBOLS.get(bare, bare)} reference"
    return f"{run_label}: {text}" if run_label else text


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
    """Draw the signals of the runs into a Figure or SubFigure, one axes per signal.

    Signals are names or globs, selected in the first run (the others are drawn where they
    have them). Autopilot modes and captures are drawn as named bands on one axes, references
    (autopilot/theta_ref, control/H_ref) over their responses. finish: place the event labels
    now (False: the caller calls labels.finish_figure once the whole figure is drawn).
    Returns the axes.
    """
    runs = as_runs(runs)
    if members not in MEMBER_MODES:
        raise ValueError(f"members {members!r}: expected one of {', '.join(MEMBER_MODES)}")
    names = select_signals(runs[0].results, signals, strict=strict)
    for run in runs[1:]:
        names += [n for n in select_signals(run.results, signals, strict=False) if n not in names]
    if not names:
        raise KeyError(f"none of the signals {', '.join(signals)} is in the results")
    slots, overlays = axes_plan(names)
    ncols = ncols or (1 if len(slots) <= ONE_COLUMN else 2)
    nrows = math.ceil(len(slots) / ncols)
    axes = container.subplots(nrows, ncols, sharex=True, squeeze=False)
    flat = list(axes.T.flat) if ncols > 1 else list(axes.flat)  # fill columns first
    options = {"deg": deg, "time_window": time_window, "members": members,
               "percentiles": percentiles}  # fmt: skip
    first_signal = next((k for k, slot in enumerate(slots) if slot != TIMELINE), -1)
    for k, slot in enumerate(slots):
        if slot == TIMELINE:
            _draw_timeline(flat[k], runs, names, time_window)
        else:
            _signal_axes(flat[k], runs, slot, overlays.get(slot, []), options,
                         labelled=k == first_signal, skip_modes=TIMELINE in slots)  # fmt: skip
    finish_time_grid(flat, len(slots), nrows, ncols)
    heading = title or "time history"
    if isinstance(container, SubFigure) and title:  # in figure_grid, whose title names the run
        container.suptitle(heading, fontsize=10)
    else:
        container.suptitle(f"{heading} — {describe(runs)}", fontsize=10)
    if finish:
        finish_figure(container)
    return flat[: len(slots)]


def _slot_count(runs: list[Run], signals, strict: bool = False) -> int:
    """The number of axes the signals take (mode bands share one, references their response)."""
    return len(axes_plan(select_signals(runs[0].results, signals, strict=strict))[0])


def _figure(fig, n_axes: int, ncols: int | None = None, width: float | None = None) -> Figure:
    if fig is not None:
        return fig
    ncols = ncols or (1 if n_axes <= ONE_COLUMN else 2)
    rows = math.ceil(n_axes / ncols)
    width = width or (8.0 if ncols == 1 else 11.0)
    return Figure(figsize=(width, 1.0 + 1.9 * rows), layout="constrained")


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
    """A figure with one axes per signal (names or globs) against time; see draw_time_history.

    runs: Results, (label, Results), Run or a list of them (overlaid, with a legend).
    members (ensembles): 'band' mean with min–max band, 'percentile' mean with the
    `percentiles` band, 'all' every member and the mean. width: figure width [in].
    """
    first = as_runs(runs)
    count = _slot_count(first, signals, strict=True)
    fig = _figure(fig, count, ncols, width)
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
        count = _slot_count(runs, spec.signals)
        fig = _figure(None, count, options.get("ncols"), width)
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
    counts = [_slot_count(runs, s.signals) for s in specs]
    per_column = [options.get("ncols") or (1 if c <= ONE_COLUMN else 2) for c in counts]
    tallest = max(math.ceil(c / n) for c, n in zip(counts, per_column))
    height = rows * (1.2 + 1.7 * tallest) + 0.6
    fig = Figure(figsize=(width or 7.5 * columns, height), layout="constrained")
    subfigures = np.atleast_1d(fig.subfigures(rows, columns, squeeze=False)).ravel()
    for spec, sub in zip(specs, subfigures):
        draw_time_history(sub, runs, spec.signals, title=spec.title, strict=False, finish=False,
                          **options)  # fmt: skip
    fig.suptitle(title or describe(runs), fontsize=12, fontweight="bold")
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
