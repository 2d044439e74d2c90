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


def _preset_help() -> str:
    from ..postprocessing.presets import PRESET_SUMMARIES

    return "; ".join(f"{name}: {text}" for name, text in PRESET_SUMMARIES.items())


def angles_in_degrees(deg: bool, rad: bool, config) -> bool:
    """--deg / --rad, else the configured default (degrees unless config.toml says rad)."""
    if deg and rad:
        raise UsageError("give --deg or --rad, not both")
    return True if deg else False if rad else config.degrees


@click.command("plot")
@click.argument("results_file", type=click.Path(dir_okay=False))
@click.argument("signals", nargs=-1)
@click.option("--preset", metavar="NAME", help=_preset_help())
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="image file: .png or .svg (several figures as a grid), .pdf (one page per figure); "
    "default RESULTS name with .png (or the configured format) in the current folder",
)
@click.option(
    "--compare",
    "compare",
    multiple=True,
    type=click.Path(dir_okay=False),
    metavar="OTHER.h5",
    help="overlay another results file (repeatable; extra .h5 arguments do the same)",
)
@click.option("--deg", is_flag=True, help="angles in degrees (the default; see --rad)")
@click.option("--rad", is_flag=True, help="angles in rad, rad/s (as in the file)")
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
@click.option("--color", metavar="COLUMN", help="campaign summaries: colour the scatter by it")
@click.option("--bins", type=int, default=30, show_default=True,
              help="campaign summaries: histogram bins")  # fmt: skip
def plot(results_file, signals, preset, output, compare, deg, rad, time_window, members,
         percentiles, show, against, color, bins):  # fmt: skip
    """Plot signals of a results file written by `fdc sim`, or a campaign summary.

    Without SIGNALs: FDC's four standard figures (V α β H; p q r; ψ θ φ; δe δa δr and
    uw vw ww), or those of --preset. SIGNALs are names (V, alpha, outputs/Hdot) or globs
    (outputs/C*, 'wind/*'). Several results files (--compare, or more .h5 arguments) are
    overlaid with a legend; ensembles are drawn as the mean with a band. Angles are shown in
    degrees unless --rad (or `angles = "rad"` in ~/.config/fdc/config.toml). A summary
    (summary.h5, summary.csv) and one METRIC: its histogram, or its scatter --against a
    column. Works without a display; --show also opens a window when one exists.
    """
    from ..postprocessing import plots

    config = user_config()
    degrees = angles_in_degrees(deg, rad, config)
    first, summary = read_plotted(results_file)
    if summary is not None:
        if len(signals) > 1:
            raise UsageError(f"{results_file} is a summary: name one metric column to plot")
        return plot_summary(results_file, signals[0] if signals else None, against, color,
                            output, bins, summary=summary)  # fmt: skip
    if against or color:
        raise UsageError("--against and --color apply to campaign summaries "
                         "(fdc campaign run writes summary.h5)")  # fmt: skip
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
    runs = [plots.Run(first, Path(results_file).name, str(results_file))]
    runs += [plots.Run.from_path(path) for path in files[1:]]
    options = {"deg": degrees, "time_window": window, "members": members,
               "percentiles": (low, high), "width": config.width_in}  # fmt: skip
    displayed = show and has_display()
    if show and not displayed:
        click.echo("fdc: warning: no display; --show ignored (writing a file instead)", err=True)
    default_output = Path(f"{Path(results_file).stem}.{config.figure_format}")
    if output is None and not displayed:
        output = default_output
    if output is not None:
        from ..formats.outputs import check_outputs

        check_outputs({"-o": output}, files)
    with figure_style(config):
        _draw_and_save(plots, runs, names, preset, options, output, displayed, config,
                       default_output, files[0])  # fmt: skip


def _draw_and_save(plots, runs, names, preset, options, output, displayed, config, default,
                   first) -> None:  # fmt: skip
    pdf = output is not None and Path(output).suffix.lower() == ".pdf"
    try:
        if names:
            figures = [plots.time_history(runs, names, **options)]
        elif pdf or displayed:
            figures = plots.preset_figures(runs, preset or "fdc", **options)
        else:
            figures = [plots.figure_grid(runs, preset or "fdc", **options)]
    except KeyError as exc:
        raise signal_error(first, exc) from None
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if output is not None:
        if displayed and not pdf and len(figures) > 1:
            image = plots.figure_grid(runs, preset or "fdc", **options)
            plots.save_figures(image, output, dpi=config.dpi)
        else:
            plots.save_figures(figures, output, dpi=config.dpi)
        count = f" ({len(figures)} pages)" if pdf and len(figures) > 1 else ""
        click.echo(f"wrote {output}{count}")
    if displayed and not _show(figures):
        click.echo("fdc: warning: no interactive matplotlib backend; --show ignored", err=True)
        if output is None:
            grid = plots.figure_grid(runs, preset or "fdc", **options) if not names else figures[0]
            plots.save_figures(grid, default, dpi=config.dpi)
            click.echo(f"wrote {default}")


def read_plotted(path) -> tuple[object, tuple[dict, dict] | None]:
    """(Results, None) of a results file or (None, (columns, attributes)) of a campaign or
    batch summary (.csv, or HDF5 with the summary format), the file read once: in a child
    process with a time limit first (a damaged file can make the HDF5 library loop), then
    here."""
    if Path(path).suffix.lower() == ".csv":
        return None, read_summary(path)
    from ..formats.hdf5_guard import check_readable

    check_readable(path, lambda: _read_plotted(path), "results file")
    return _read_plotted(path)


def _read_plotted(path):
    from ..batch.summary import SUMMARY_FORMAT, read_summary_h5
    from ..formats.hdf5_results import read_results

    try:
        import h5py

        with h5py.File(path, "r") as f:
            summary = f.attrs.get("format") == SUMMARY_FORMAT
    except (OSError, ValueError):
        summary = False  # read_results says what is wrong with it
    if summary:
        return None, read_summary_h5(path, guard=False)
    return read_results(path), None


def read_summary(path) -> tuple[dict, dict]:
    """({column: values}, attributes) of a summary .h5 (attributes {} for a .csv)."""
    import csv

    from ..batch.summary import read_summary_h5

    if str(path).lower().endswith((".h5", ".hdf5")):
        return read_summary_h5(path)

    def value(text: str):
        try:
            return float(text) if text.strip() else None
        except ValueError:
            return text

    try:
        with open(path, newline="", encoding="utf-8") as handle:
            rows = list(csv.DictReader(handle))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise UsageError(f"{path}: cannot read the summary: {exc}") from None
    if not rows:
        raise UsageError(f"{path}: empty summary")
    return {k: [value(r.get(k) or "") for r in rows] for k in rows[0]}, {}


def plot_summary(path, metric, against=None, color=None, output=None, bins=30,
                 summary: tuple[dict, dict] | None = None) -> None:  # fmt: skip
    """`fdc plot SUMMARY METRIC` and `fdc campaign plot`: the histogram of a summary's metric,
    or its scatter --against a column (--color a second one); 'wrote FILE'. summary: its
    (columns, attributes) when already read."""
    from ..postprocessing.campaign_plots import campaign_figure

    columns, attrs = summary if summary is not None else read_summary(path)
    metrics = ", ".join(k for k in columns if not k.startswith("check.")) or "none"
    if not metric:
        raise UsageError(f"{path} is a summary: name one metric column to plot ({metrics})")
    for option, name in (("", metric), ("--against ", against), ("--color ", color)):
        if name and name not in columns:
            raise UsageError(f"{path}: {option}no column {name!r} (columns: {metrics})")
    if color and not against:
        raise UsageError("--color colours the scatter of --against COLUMN")
    if bins < 1:
        raise UsageError(f"--bins {bins}: expected at least 1")
    config = user_config()
    output = output or f"{Path(path).stem}-{metric}.{config.figure_format}"
    with figure_style(config):
        figure = campaign_figure(columns, metric, against, bins, color=color, attrs=attrs,
                                 path=path)  # fmt: skip
        save_summary_figure(figure, output, path, config.dpi)
    click.echo(f"wrote {output}")


def save_summary_figure(figure, output, summary, dpi: int = 120) -> None:
    """Save a figure of a campaign summary (never over the summary itself)."""
    from ..formats.outputs import check_outputs
    from ..postprocessing.figure_files import save_figures

    check_outputs({"-o": output}, [summary])
    try:
        save_figures(figure, output, dpi=dpi)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def user_config():
    """The user's defaults (config.toml; InputFileError for a bad file)."""
    from ..postprocessing.user_config import load_config

    return load_config()


def figure_style(config):
    """A context in which figures take the configured matplotlib style."""
    import contextlib

    if not config.style:
        return contextlib.nullcontext()
    import matplotlib.style

    return matplotlib.style.context(config.style)
