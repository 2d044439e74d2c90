"""`fdc results`: what a results file holds, summary statistics, and export (FDC's RESULTS)."""

from __future__ import annotations

import json
from pathlib import Path

import click

from ..errors import UsageError


def _scenario_description(text: str) -> str:
    """The `description` field of the scenario text (YAML or TOML), '' when unreadable."""
    try:
        from ..formats.documents import parse_yaml_text

        data = parse_yaml_text(text)
    except Exception:
        data = None
    if not isinstance(data, dict):
        try:
            import tomllib  # Python 3.11+
        except ImportError:  # pragma: no cover
            return ""
        try:
            data = tomllib.loads(text)
        except Exception:
            return ""
    value = data.get("description", "")
    return value if isinstance(value, str) else ""


def _warnings(meta) -> list[str]:
    value = meta.get("warnings", "[]")
    if isinstance(value, str):
        try:
            value = json.loads(value)
        except ValueError:
            return [value]
    return [str(v) for v in value or []]


def summary(path, res, names: list[str] | None = None) -> str:
    """Metadata and the signal list (or the `names` of it), for people."""
    m = res.metadata
    lines = [f"{path}: fdc results (fdc-results/1), written by fdc {m.get('fdc_version', '?')}"]

    def row(label, text):
        if text not in (None, ""):
            lines.append(f"  {label:<11}{text}")

    row("created", m.get("created"))
    scenario = m.get("scenario_file", "")
    sha = m.get("scenario_sha256", "")
    row("scenario", f"{scenario} (sha256 {sha[:12]}…)" if sha else scenario)
    row("", _scenario_description(m.get("scenario_text", "") or ""))
    aircraft = m.get("aircraft", "")
    row("aircraft", f"{aircraft} ({m['aircraft_file']})" if m.get("aircraft_file") else aircraft)
    kind = "single run" if res.members is None else f"ensemble of {res.members} members"
    details = [kind, f"seed {m.get('seed', '?')}"]
    if m.get("model"):
        details.append(f"{m['model']} model")
    if m.get("integrator"):
        details.append(f"{m['integrator']} step {m.get('step', 0):g} s")
    if m.get("output_interval"):
        details.append(f"recorded every {m['output_interval']:g} s")
    row("run", ", ".join(details))
    if len(res.time):
        span = f"{res.time[0]:g} to {res.time[-1]:g} s ({len(res.time)} samples)"
        if m.get("duration") is not None:
            span += f"; scenario duration {m['duration']:g} s"
        row("time", span)
    complete = bool(m.get("complete", True))
    row("status", ("complete" if complete else "INCOMPLETE") + f": {m.get('stop_reason', '')}")
    if res.members is not None and m.get("member_stop_reason") is not None:
        stopped = [r for r in m["member_stop_reason"] if r not in ("completed", "")]
        row("members", f"{len(stopped)} of {res.members} stopped early" if stopped else "")
    if m.get("wall_time") is not None:
        row("wall time", f"{m['wall_time']:.3g} s")
    for warning in _warnings(m):
        row("warning", warning)
    names = res.signal_names() if names is None else names
    lines += ["", f"signals ({len(names)}; values in the units shown):"]
    width = max((len(n) for n in names), default=10) + 2
    for name in names:
        units = res.units_of(name) or ""
        lines.append(f"  {name:<{width}}{units:<10}{res.description_of(name)}".rstrip())
    return "\n".join(lines)


def info_dict(path, res, names: list[str] | None = None) -> dict:
    """Metadata and the signal list, for scripts."""
    from ..postprocessing.export import _jsonable

    return {
        "file": str(path),
        "format": "fdc-results/1",
        "members": res.members,
        "samples": len(res.time),
        "time": {
            "start": float(res.time[0]) if len(res.time) else None,
            "end": float(res.time[-1]) if len(res.time) else None,
        },
        "complete": bool(res.metadata.get("complete", True)),
        "stop_reason": res.metadata.get("stop_reason", ""),
        "metadata": _jsonable(dict(res.metadata)),
        "trim": _jsonable(dict(res.trim)),
        "signals": [
            {"name": n, "units": res.units_of(n), "description": res.description_of(n)}
            for n in (res.signal_names() if names is None else names)
        ],
    }


def _split(values) -> list[str] | None:
    names = [n.strip() for value in values for n in value.split(",") if n.strip()]
    return names or None


BINARY_FORMATS = ("mat", "netcdf", "parquet")
SUFFIXES = {".csv": "csv", ".json": "json", ".mat": "mat", ".nc": "netcdf",
            ".parquet": "parquet"}  # fmt: skip


def _export_format(export_format: str | None, output: str | None, other: bool) -> str | None:
    """The export format from --export or the suffix of -o (UsageError when unclear)."""
    if output and not export_format:
        export_format = SUFFIXES.get(Path(output).suffix.lower())
        if export_format is None:
            raise UsageError(
                f"-o {output}: the export is written as {', '.join(SUFFIXES)} (or --export)"
            )
    if export_format and other:
        raise UsageError("--export writes the signals; use --stats or --json separately")
    if export_format in BINARY_FORMATS and not output:
        raise UsageError(f"--export {export_format} writes a file: give -o FILE")
    return export_format


def _export(fmt: str, res, names, output: str | None, options: dict) -> None:
    """Write the export to `output` (binary formats) or print it (csv, json without -o)."""
    from ..formats.files import write_text_atomic
    from ..postprocessing import export

    if fmt in BINARY_FORMATS:
        from ..postprocessing import export_files

        export_files.write(fmt, res, output, names, **options)
    else:
        if fmt == "csv":
            text = export.to_csv(res, names, **options)
        else:
            data = export.to_json_data(res, names, **options)
            text = json.dumps(data, indent=1, allow_nan=False) + "\n"
        if not output:
            click.echo(text, nl=False)
            return
        write_text_atomic(output, text)
    click.echo(f"wrote {output}", err=True)


@click.command("results")
@click.argument("results_file", type=click.Path(dir_okay=False))
@click.option("--stats", is_flag=True, help="min, max, mean, final value, times of min and max")
@click.option(
    "--export",
    "export_format",
    type=click.Choice(["csv", "json", "mat", "netcdf", "parquet"]),
    help="export the signals (to -o FILE; csv and json also to standard output)",
)
@click.option(
    "--signals",
    "signal_args",
    multiple=True,
    metavar="NAMES",
    help="signals (names or globs, comma-separated, repeatable) for --stats and --export; "
    "default all",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="export file (.csv, .json, .mat, .nc, .parquet; implies --export by its suffix)",
)
@click.option(
    "--mat-names",
    type=click.Choice(["signals", "fdc"]),
    default="signals",
    show_default=True,
    help="MAT: a variable per signal (states_V, ...), or FDC's workspace names (time, y, In, "
    "V, alpha, ...)",
)
@click.option(
    "--units",
    "unit_style",
    type=click.Choice(["row", "header"]),
    default="row",
    show_default=True,
    help="CSV: units in a second row, or in the headers as 'name [unit]'",
)
@click.option("--time", "time_window", metavar="START:END", help="time window [s] for stats/export")
@click.option("--per-member", is_flag=True, help="ensembles: statistics of each member")
@click.option(
    "--deg", is_flag=True, help="statistics table and export: angles in degrees (labelled deg)"
)
@click.option("--rad", is_flag=True, help="statistics table in rad (by default it shows degrees)")
@click.option(
    "--json", "as_json", is_flag=True, help="print metadata, signals (and --stats) as JSON"
)
def results(
    results_file,
    stats,
    export_format,
    signal_args,
    output,
    unit_style,
    mat_names,
    time_window,
    per_member,
    deg,
    rad,
    as_json,
):
    """Describe a results file written by `fdc sim`: metadata, signals, statistics, export.

    Without options: the scenario, fdc version, aircraft, seed, whether the run completed (and
    why it stopped), the time span, and every signal with units and meaning.
    """
    from ..formats.hdf5_results import read_results
    from ..postprocessing.plots import select_signals
    from ..postprocessing.statistics import format_statistics, signal_statistics
    from .plot import parse_time_window, signal_error

    export_format = _export_format(export_format, output, stats or as_json)
    window = parse_time_window(time_window)
    if output:
        from ..formats.outputs import check_outputs

        check_outputs({"-o": output}, [results_file])
    res = read_results(results_file, guard=True)
    names = _split(signal_args)
    try:
        if export_format:
            options = {"time_window": window, "deg": deg}
            if export_format == "csv":
                options["units"] = unit_style
            elif export_format == "mat":
                options["names"] = mat_names
            _export(export_format, res, names, output, options)
            return
        selected = None if names is None else select_signals(res, names)
        rows = (
            signal_statistics(res, selected, time_window=window, per_member=per_member)
            if stats
            else None
        )
    except KeyError as exc:
        raise signal_error(results_file, exc) from None
    except ValueError as exc:
        raise UsageError(f"{results_file}: {exc}") from None
    if as_json:
        data = info_dict(results_file, res, selected)
        if rows is not None:
            data["stats"] = [r.to_dict() for r in rows]
        from .conventions import echo_json

        echo_json(data)
    elif rows is not None:
        from .plot import angles_in_degrees, user_config

        click.echo(format_statistics(rows, deg=angles_in_degrees(deg, rad, user_config())))
    else:
        click.echo(summary(results_file, res, selected))
