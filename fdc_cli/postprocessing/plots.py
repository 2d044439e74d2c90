"""Time-history figures of simulation results (FDC's RESPLOT and more), as matplotlib Figures.

    res = Results.from_hdf5("oloop1.h5")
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
"""

from __future__ import annotations

import fnmatch
import json
import math
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..formats.files import replaced_atomically

DEG = 180.0 / math.pi
DEGREE_UNITS = {"rad": "deg", "rad/s": "deg/s", "rad/s^2": "deg/s^2", "1/rad": "1/deg"}
MEMBER_MODES = ("band", "percentile", "all")

# readable symbols for axis labels (the canonical name is used for anything else)
SYMBOLS = {
    "alpha": "α",
    "beta": "β",
    "psi": "ψ",
    "theta": "θ",
    "phi": "φ",
    "deltae": "δe",
    "deltaa": "δa",
    "deltar": "δr",
    "deltaf": "δf",
    "alphadot": "α̇",
    "betadot": "β̇",
    "psidot": "ψ̇",
    "thetadot": "θ̇",
    "phidot": "φ̇",
    "gamma": "γ",
    "chi": "χ",
    "Phi": "Φ",
    "rho": "ρ",
    "mu": "μ",
}


@dataclass(frozen=True)
class FigureSpec:
    """One figure of a preset: a title and the signals (names or globs) it shows."""

    title: str
    signals: tuple[str, ...]


FDC_FIGURES = (
    FigureSpec("airspeed, angle of attack, sideslip, altitude", ("V", "alpha", "beta", "H")),
    FigureSpec("body rates", ("p", "q", "r")),
    FigureSpec("attitude", ("psi", "theta", "phi")),
    FigureSpec(
        "controls and wind",
        ("deltae", "deltaa", "deltar", "wind/uw", "wind/vw", "wind/ww"),
    ),
)

PRESETS: dict[str, tuple[FigureSpec, ...]] = {
    "fdc": FDC_FIGURES,
    "longitudinal": (
        FigureSpec(
            "longitudinal motion",
            ("V", "alpha", "q", "theta", "H", "outputs/gamma", "deltae", "pz"),
        ),
    ),
    "lateral": (
        FigureSpec(
            "lateral motion",
            ("beta", "p", "r", "phi", "psi", "outputs/Ay", "deltaa", "deltar"),
        ),
    ),
    "controls": (FigureSpec("controls", ("inputs/*",)),),
    "airdata": (
        FigureSpec(
            "air data",
            (
                "V",
                "outputs/Vc",
                "outputs/Ve",
                "outputs/M",
                "outputs/qdyn",
                "outputs/rho",
                "alpha",
                "beta",
            ),
        ),
    ),
    "wind": (
        FigureSpec("wind", ("wind/*",)),
        FigureSpec("turbulence", ("turbulence/*", "turbulence/*/*")),
    ),
    "navigation": (FigureSpec("navigation", ("navigation/*", "navigation/*/*")),),
    "autopilot": (
        FigureSpec(
            "autopilot modes and captures",
            ("autopilot/sym_mode", "autopilot/sym_phase", "autopilot/asym_mode",
             "autopilot/asym_phase", "autopilot/loc_captured", "autopilot/gs_captured",
             "autopilot/nav_captured", "autopilot/alt_captured"),
        ),
        FigureSpec(
            "autopilot references and response",
            ("theta", "autopilot/theta_ref", "H", "autopilot/H_ref", "phi", "autopilot/phi_ref",
             "psi", "autopilot/psi_ref"),
        ),
        FigureSpec(
            "autopilot commands and actuators",
            ("autopilot/cmd_e", "autopilot/act_in_e", "autopilot/ddeltae_ap",
             "autopilot/cmd_a", "autopilot/act_in_a", "autopilot/ddeltaa_ap",
             "autopilot/cmd_r", "autopilot/act_in_r", "autopilot/ddeltar_ap"),
        ),
    ),
    "approach": (
        FigureSpec(
            "approach: beams, modes, flight path",
            ("navigation/*/i_loc", "navigation/*/i_gs", "autopilot/sym_mode",
             "autopilot/asym_mode", "H", "V", "phi", "deltae"),
        ),
    ),
}  # fmt: skip


@dataclass
class Run:
    """A results object with the label it carries in legends and titles."""

    results: Any
    label: str
    path: str | None = None

    @classmethod
    def from_path(cls, path: str | Path, label: str | None = None) -> Run:
        from ..simulation.results import Results

        return cls(Results.from_hdf5(path), label or Path(path).name, str(path))

    @property
    def scenario(self) -> str:
        name = str(self.results.metadata.get("scenario_file") or "")
        return Path(name).name if name else ""


RunsLike = Any  # Results | Run | (label, Results) | a sequence of those


def as_runs(runs: RunsLike) -> list[Run]:
    """Normalise a Results, a Run, a (label, Results) pair or a sequence of them to [Run]."""
    if isinstance(runs, (Run, tuple)) or hasattr(runs, "signal_names"):
        runs = [runs]
    out: list[Run] = []
    for k, item in enumerate(runs):
        if isinstance(item, Run):
            out.append(item)
        elif isinstance(item, tuple):
            label, results = item
            out.append(Run(results, str(label)))
        else:
            scenario = Path(str(item.metadata.get("scenario_file") or "")).stem
            out.append(Run(item, scenario or f"run {k + 1}"))
    if not out:
        raise ValueError("no results to plot")
    labels = [r.label for r in out]
    if len(set(labels)) < len(labels):  # make legend entries distinct
        out = [Run(r.results, f"{r.label} ({k + 1})", r.path) for k, r in enumerate(out)]
    return out


def describe(runs: Sequence[Run]) -> str:
    """Text naming the scenario and file(s), for figure titles."""
    if len(runs) == 1:
        run = runs[0]
        name = Path(run.path).name if run.path else run.label
        scenario = run.scenario
        return f"{scenario} ({name})" if scenario and scenario != name else name
    return " vs ".join(r.label for r in runs)


# -- signal selection and units ---------------------------------------------------------------


def _is_glob(pattern: str) -> bool:
    return any(c in pattern for c in "*?[")


def select_signals(results, patterns: Iterable[str], *, strict: bool = True) -> list[str]:
    """Full names ('group/name') of the signals matching names or globs, in recording order.

    A bare name or glob (no '/') matches signal names in any group; 'outputs/C*' matches in a
    group. strict: a pattern matching nothing raises KeyError (with close-match suggestions
    for names); otherwise it is skipped.
    """
    names = results.signal_names()
    chosen: list[str] = []
    for pattern in patterns:
        pattern = pattern.strip()
        if not pattern:
            continue
        if _is_glob(pattern):
            if "/" in pattern:
                found = [n for n in names if fnmatch.fnmatchcase(n, pattern)]
            else:
                found = [n for n in names if fnmatch.fnmatchcase(n.rpartition("/")[2], pattern)]
            if not found and strict:
                raise KeyError(f"no signal matches {pattern!r}")
        else:
            try:
                group, bare = results.resolve(pattern)
                found = [f"{group}/{bare}"]
            except KeyError:
                if strict:
                    raise
                found = []
        chosen.extend(n for n in found if n not in chosen)
    return chosen


def display_units(units: str, deg: bool) -> tuple[str, float]:
    """(units shown, factor applied to values) for a signal's units."""
    if deg and units in DEGREE_UNITS:
        return DEGREE_UNITS[units], (1.0 / DEG if units == "1/rad" else DEG)
    return units, 1.0


def axis_label(name: str, units: str) -> str:
    """'α [deg]', 'V [m/s]', 'CX [-]' (dimensionless), 'name' (units unknown)."""
    bare = name.rpartition("/")[2]
    symbol = SYMBOLS.get(bare, bare)
    if not units:
        return symbol
    return f"{symbol} [{'-' if units == '1' else units}]"


def time_mask(time: np.ndarray, time_window) -> np.ndarray:
    """Boolean mask of the samples in (start, end) (either may be None); ValueError if empty."""
    if time_window is None:
        return np.ones(len(time), dtype=bool)
    start, end = time_window
    start = -np.inf if start is None else start
    end = np.inf if end is None else end
    if end <= start:
        raise ValueError(f"time window {start:g}:{end:g} is empty (END must exceed START)")
    mask = (time >= start) & (time <= end)
    if not mask.any():
        raise ValueError(
            f"time window {start:g}:{end:g} holds no samples (the results cover "
            f"{time[0]:g} to {time[-1]:g} s)"
        )
    return mask


# -- events -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Event:
    time: float
    label: str
    member: int | None = None


def events_of(results) -> list[Event]:
    """Stop events, recorded events (metadata 'events': [{time, label}]) and mode changes.

    A single run that did not complete normally gets its stop time; an ensemble one event per
    member that stopped early. Mode changes are value changes of signals named '*mode*' in the
    'autopilot' group.
    """
    meta = results.metadata
    found: list[Event] = []
    reasons = meta.get("member_stop_reason")
    if results.members is not None and reasons is not None:
        times = list(meta.get("member_stop_time", []))
        for i, reason in enumerate(reasons):
            if reason not in ("completed", "") and i < len(times):
                found.append(Event(float(times[i]), str(reason), i))
    else:
        reason = str(meta.get("stop_reason", "") or "")
        if reason not in ("", "completed") and len(results.time):
            found.append(Event(float(results.time[-1]), reason))
    recorded = meta.get("events")
    if isinstance(recorded, str):
        try:
            recorded = json.loads(recorded)
        except ValueError:
            recorded = None
    if isinstance(recorded, list):
        for item in recorded:
            if isinstance(item, dict) and "time" in item:
                label = item.get("label") or item.get("name") or item.get("mode") or "event"
                found.append(Event(float(item["time"]), str(label)))
    for group, signals in results.groups.items():
        if group.split("/")[0] != "autopilot":
            continue
        for name, values in signals.items():
            if "mode" not in name.lower() or results.members is not None:
                continue
            values = np.asarray(values)
            finite = np.isfinite(values[1:]) & np.isfinite(values[:-1])  # NaN: not recorded
            change = np.nonzero((np.diff(values) != 0) & finite)[0]
            for k in change[:50]:
                found.append(Event(float(results.time[k + 1]), f"{name} → {values[k + 1]:g}"))
    return found


# -- drawing ----------------------------------------------------------------------------------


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


def _specs(preset: str | Sequence[FigureSpec]) -> Sequence[FigureSpec]:
    if isinstance(preset, str):
        if preset not in PRESETS:
            raise KeyError(f"no preset {preset!r}; presets: {', '.join(PRESETS)}")
        return PRESETS[preset]
    return preset


def available_specs(runs: RunsLike, preset: str | Sequence[FigureSpec]) -> list[FigureSpec]:
    """The figures of a preset that have at least one signal in the (first) results."""
    first = as_runs(runs)[0].results
    specs = [s for s in _specs(preset) if select_signals(first, s.signals, strict=False)]
    if not specs:
        name = preset if isinstance(preset, str) else "the figures"
        raise KeyError(f"none of the signals of {name} is in the results")
    return specs


def preset_figures(
    runs: RunsLike, preset: str | Sequence[FigureSpec] = "fdc", **options
) -> list[Figure]:
    """One figure per FigureSpec of a preset (figures without any signal present are left out).

    Presets: fdc (FDC's four RESPLOT figures), longitudinal, lateral, controls, airdata, wind,
    navigation. options: as for time_history.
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


# -- files ------------------------------------------------------------------------------------

FORMATS = (".png", ".pdf", ".svg")


def save_figures(figures: Figure | Sequence[Figure], path: str | Path, dpi: int = 120) -> None:
    """Save one figure (.png, .pdf, .svg), or several as a multi-page PDF.

    Written to a temporary file in the target folder and renamed, so a failure never leaves
    a partial image under the final name.
    """

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"{path}: figures are written as {', '.join(FORMATS)}")
    if isinstance(figures, Figure):
        figures = [figures]
    if len(figures) > 1 and suffix != ".pdf":
        raise ValueError(f"{path}: several figures need a .pdf (or combine them with figure_grid)")
    with replaced_atomically(path) as tmp:
        if suffix == ".pdf":
            from matplotlib.backends.backend_pdf import PdfPages

            with PdfPages(tmp) as pdf:
                for fig in figures:
                    pdf.savefig(fig)
        else:
            figures[0].savefig(tmp, format=suffix[1:], dpi=dpi)


__all__ = [
    "FDC_FIGURES",
    "PRESETS",
    "Event",
    "FigureSpec",
    "Run",
    "as_runs",
    "axis_label",
    "display_units",
    "draw_time_history",
    "events_of",
    "fdc_figures",
    "figure_grid",
    "preset_figures",
    "save_figures",
    "select_signals",
    "time_history",
    "time_mask",
]


def finish_time_grid(axes, used: int, nrows: int, ncols: int) -> None:
    """Hide the unused axes of a column-major grid; label the time axis under each column."""
    for ax in axes[used:]:
        ax.set_visible(False)
    for col in range(ncols):
        column = [axes[i] for i in range(used) if i // nrows == col]
        if column:
            column[-1].set_xlabel("t [s]")
            column[-1].xaxis.set_tick_params(labelbottom=True)
