"""`fdc plot`: figures of simulation results (FDC's RESPLOT, and more)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import click

from ..errors import UsageError

RESULT_SUFFIXES = (".h5", ".hdf5")


def parse_time_window(text: str | None):
    """'START:END' (either may be empty) -> (start, end) with None for an open end."""
    if text is None:
        return None
    start, sep, end = text.partition(":")
    try:
        window = (float(start) if start.strip() else None, float(end) if end.strip() else None)
    except ValueError:
        window = None
    if not sep or window is None:
        raise UsageError(f"--time {text!r}: expected START:END in seconds, e.g. 0:30 or 10:")
    if window[0] is not None and window[1] is not None and window[1] <= window[0]:
        raise UsageError(f"--time {text!r}: END must be greater than START")
    return window


def signal_error(path, exc: KeyError) -> UsageError:
    """A KeyError of a signal lookup as a user error naming the file."""
    message = exc.args[0] if exc.args else str(exc)
    if "did you mean" not in message:
        message += f" (`fdc results {path}` lists them)"
    return UsageError(f"{path}: {message}")


def has_display() -> bool:
    if sys.platform.startswith("linux") or "bsd" in sys.platform:
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


def _show(figures) -> bool:
    """Open the figures in windows; False when no interactive backend is available."""
    import matplotlib.pyplot as plt

    if plt.get_backend().lower() in ("agg", "pdf", "svg", "ps", "cairo", "template"):
        return False
    for figure in figures:  # give each Figure a window manager of the interactive backend
        host = plt.figure(figsize=figure.get_size_inches())
        manager = host.canvas.manager
        manager.canvas.figure = figure
        figure.set_canvas(manager.canvas)
    plt.show()
    return True


@click.command("plot")
@click.argument("results_file", type=click.Path(dir_okay=False))
@click.argument("signals", nargs=-1)
@click.option(
    "--preset",
    metavar="NAME",
    help="fdc (default: FDC's four figures), longitudinal, lateral, controls, airdata, wind, "
    "navigation, autopilot, approach, control (your control laws)",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="image file: .png or .svg (several figures as a grid), .pdf (one page per figure); "
    "default RESULTS name with .png in the current folder",
)
@click.option(
    "--compare",
    "compare",
    multiple=True,
    type=click.Path(dir_okay=False),
    metavar="OTHER.h5",
    help="overlay another results file (repeatable; extra .h5 arguments do the same)",
)
@click.option("--deg", is_flag=True, help="show signals in rad, rad/s, rad/s^2 in degrees")
@click.option("--time", "time_window", metavar="START:END", help="time window [s], e.g. 0:30")
@click.option(
    "--members",
    type=click.Choice(["band", "percentile", "all"]),
    default="band",
    show_default=True,
    help="ensembles: mean with min–max band, mean with a percentile band, or every member",
)
@click.option(
    "--percentiles",
    default="5:95",
    show_default=True,
    metavar="LOW:HIGH",
    help="the band of --members percentile [%]",
)
@click.option("--show", is_flag=True, help="open the figures in a window (when there is a display)")
@click.option(
    "--against",
    metavar="COLUMN",
    help="campaign summaries: scatter the metric against this column (e.g. a param.PATH)",
)
def plot(
    results_file,
    signals,
    preset,
    output,
    compare,
    deg,
    time_window,
    members,
    percentiles,
    show,
    against,
):
    """Plot signals of a results file written by `fdc sim`.

    Without SIGNALs: FDC's four standard figures (V α β H; p q r; ψ θ φ; δe δa δr and
    uw vw ww), or those of --preset. SIGNALs are names (V, alpha, outputs/Hdot) or globs
    (outputs/C*, 'wind/*'). Several results files (--compare, or more .h5 arguments) are
    overlaid with a legend; ensembles are drawn as the mean with a band. Works without a
    display; --show also opens a window when one exists.
    """
    from ..postprocessing import plots

    if _is_summary(results_file):
        return _plot_summary(results_file, signals, against, output)
    if against:
        raise UsageError("--against applies to campaign summaries (fdc campaign run --summary)")
    files = [results_file, *compare]
    names = []
    for item in signals:
        if Path(item).suffix.lower() in RESULT_SUFFIXES and Path(item).is_file():
            files.append(item)
        else:
            names.append(item)
    if names and preset:
        raise UsageError("give SIGNALs or --preset, not both")
    if preset and preset not in plots.PRESETS:
        raise UsageError(f"--preset {preset!r}: expected one of {', '.join(plots.PRESETS)}")
    window = parse_time_window(time_window)
    try:
        low, high = (float(v) for v in percentiles.split(":"))
        if not 0.0 <= low < high <= 100.0:
            raise ValueError
    except ValueError:
        raise UsageError(
            f"--percentiles {percentiles!r}: expected LOW:HIGH with 0 <= LOW < HIGH <= 100"
        ) from None
    if output is not None and Path(output).suffix.lower() not in plots.FORMATS:
        raise UsageError(f"-o {output}: figures are written as {', '.join(plots.FORMATS)}")
    runs = [plots.Run.from_path(path) for path in files]
    options = {"deg": deg, "time_window": window, "members": members, "percentiles": (low, high)}
    displayed = show and has_display()
    if show and not displayed:
        click.echo("fdc: warning: no display; --show ignored (writing a file instead)", err=True)
    if output is None and not displayed:
        output = Path(Path(results_file).stem + ".png")
    if output is not None:
        from ..formats.outputs import check_outputs

        check_outputs({"-o": output}, files)
    pdf = output is not None and Path(output).suffix.lower() == ".pdf"
    try:
        if names:
            figures = [plots.time_history(runs, names, **options)]
        elif pdf or displayed:
            figures = plots.preset_figures(runs, preset or "fdc", **options)
        else:
            figures = [plots.figure_grid(runs, preset or "fdc", **options)]
    except KeyError as exc:
        raise signal_error(files[0], exc) from None
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if output is not None:
        if displayed and not pdf and len(figures) > 1:
            image = plots.figure_grid(runs, preset or "fdc", **options)
            plots.save_figures(image, output)
        else:
            plots.save_figures(figures, output)
        count = f" ({len(figures)} pages)" if pdf and len(figures) > 1 else ""
        click.echo(f"wrote {output}{count}")
    if displayed and not _show(figures):
        click.echo("fdc: warning: no interactive matplotlib backend; --show ignored", err=True)
        if output is None:
            output = Path(Path(results_file).stem + ".png")
            grid = plots.figure_grid(runs, preset or "fdc", **options) if not names else figures[0]
            plots.save_figures(grid, output)
            click.echo(f"wrote {output}")


def _is_summary(path: str) -> bool:
    """A campaign or batch summary (.csv, or HDF5 with the summary format) rather than results."""
    if Path(path).suffix.lower() == ".csv":
        return True
    try:
        import h5py

        from ..batch.summary import SUMMARY_FORMAT
        from ..formats.hdf5_guard import check_readable

        def read_format():
            with h5py.File(path, "r") as f:
                return f.attrs.get("format")

        check_readable(path, read_format)  # a damaged file can make the HDF5 library loop
        return read_format() == SUMMARY_FORMAT
    except (OSError, ValueError):
        return False


def _plot_summary(path, signals, against, output) -> None:
    """Histogram of a summary's metric (the first SIGNAL), or its scatter --against a column."""
    from ..batch.summary import read_summary_columns
    from ..postprocessing.campaign_plots import campaign_figure

    columns = read_summary_columns(path)
    if len(signals) != 1:
        metrics = ", ".join(k for k in columns if not k.startswith("check.")) or "none"
        raise UsageError(f"{path} is a summary: name one metric column to plot ({metrics})")
    for name in (signals[0], against):
        if name and name not in columns:
            raise UsageError(f"{path}: no column {name!r}")
    output = output or f"{Path(path).stem}-{signals[0]}.png"
    save_summary_figure(campaign_figure(columns, signals[0], against), output, path)
    click.echo(f"wrote {output}")


def save_summary_figure(figure, output, summary) -> None:
    """Save a figure of a campaign summary (never over the summary itself)."""
    from ..formats.outputs import check_outputs
    from ..postprocessing.figure_files import save_figures

    check_outputs({"-o": output}, [summary])
    try:
        save_figures(figure, output)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
