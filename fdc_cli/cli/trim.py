"""`fdc trim`: find a steady flight condition (and sweeps of them)."""

from __future__ import annotations

import json
import math

import click

from ..errors import TrimError, UsageError
from ..units import RAD_TO_DEG
from .conventions import fixed

# The condition options and --sweep names, each the field of a trim request
# (fdc_cli.analysis.trim_request) it sets, in that field's unit.
OPTION_FIELDS = {
    "speed": "speed", "altitude": "altitude", "airspeed_type": "speed_type",
    "gamma": "gamma_deg", "climb_rate": "climb_rate", "pz": "pz",
    "turn_rate": "turn_rate_deg_s", "radius": "radius", "bank": "bank_deg",
    "pitch_rate": "pitch_rate_deg_s", "roll_rate": "roll_rate_deg_s", "roll_axis": "roll_axis",
    "flaps": "flaps_deg", "rpm": "rpm", "heading": "heading_deg",
}  # fmt: skip
#: --sweep NAME (the option's name, `pull-up` that of `--pitch-rate` too) -> trim-request field
SWEEPABLE = {
    name.replace("_", "-"): OPTION_FIELDS["pitch_rate" if name == "pull_up" else name]
    for name in ("speed", "altitude", "flaps", "rpm", "gamma", "climb_rate", "pz", "heading",
                 "turn_rate", "bank", "pitch_rate", "pull_up", "roll_rate")
}  # fmt: skip
_ANGLES = {
    "alpha",
    "beta",
    "p",
    "q",
    "r",
    "psi",
    "theta",
    "phi",
    "deltae",
    "deltaa",
    "deltar",
    "deltaf",
}


def parse_sweep(text: str) -> tuple[str, str, list[float]]:
    """'speed=30:60:3' -> (cli name, condition field, [30, 33, ..., 60]) (values in SI)."""
    name, sep, spec = text.partition("=")
    name = name.strip()
    if not sep or name not in SWEEPABLE:
        raise UsageError(
            f"--sweep {text!r}: expected NAME=START:STOP:STEP with NAME one of "
            f"{', '.join(SWEEPABLE)}"
        )
    try:
        parts = [float(p) for p in spec.split(":")]
    except ValueError:
        raise UsageError(f"--sweep {text!r}: START:STOP:STEP must be numbers") from None
    if len(parts) == 2:
        parts.append(1.0)
    if len(parts) != 3 or parts[2] == 0.0 or (parts[1] - parts[0]) / parts[2] < 0:
        raise UsageError(f"--sweep {text!r}: expected START:STOP:STEP with a step towards STOP")
    start, stop, step = parts
    count = math.floor((stop - start) / step + 1e-9) + 1
    if count > 10000:
        raise UsageError(f"--sweep {text!r}: {count} points is too many (at most 10000)")
    from ..analysis.trim_request import FIELDS, to_si

    user = SWEEPABLE[name]
    return name, FIELDS[user][0], [to_si(user, start + k * step) for k in range(count)]


def _fmt_value(name: str, value: float, units: dict[str, str]) -> tuple[str, str]:
    if name in _ANGLES:
        return fixed(value * RAD_TO_DEG, "12.6f"), units[name].replace("rad", "deg")
    return fixed(value, "12.6f"), units[name]


def format_result(result, aircraft) -> str:
    """The human-readable trim table (angles in degrees), in the aircraft's signal names."""
    lines = [f"trim: {result.condition.describe()}  ({aircraft.name}, method {result.method})", ""]
    units = {s.name: s.units for s in (*aircraft.states, *aircraft.inputs)}
    state = [(n, *_fmt_value(n, v, units)) for n, v in result.state.items()]
    inputs = [(n, *_fmt_value(n, v, units)) for n, v in result.inputs.items()]
    inputs.append(("gamma", fixed(result.gamma * RAD_TO_DEG, "12.6f"), "deg"))
    for k in range(max(len(state), len(inputs))):
        left = "{:<6} {} {:<7}".format(*state[k]) if k < len(state) else " " * 27
        right = "{:<7} {} {}".format(*inputs[k]) if k < len(inputs) else ""
        lines.append(f"  {left}   {right}".rstrip())
    lines.append("")
    lines.append(
        f"residual |[{' '.join(result.residual_names)}]| = {result.residual_norm:.2e}"
        f"  ({'converged' if result.converged else 'NOT converged'})"
    )
    return "\n".join(lines)


_SWEEP_COLUMNS = ("V", "alpha", "beta", "theta", "phi", "deltae", "deltaa", "deltar")


def _engine_columns(model) -> tuple[str, ...]:
    """The engine's solved input (pz, throttle) and its own states (pow) of a sweep's rows."""
    from ..analysis.trim_equations import THRUST_INPUTS

    states = model.state_names[12:]
    return (THRUST_INPUTS[model.propulsion.type][0], *states)


def _sweep_rows(name, field, values, results, model):
    from ..analysis.trim_request import to_user_unit

    rows = []
    for value, result in zip(values, results):
        row = {name: to_user_unit(SWEEPABLE[name], value)}
        if isinstance(result, TrimError):
            row.update({"converged": False, "error": str(result)})
        else:
            signals = {**result.state, **result.inputs}
            for col in _SWEEP_COLUMNS + _engine_columns(model):
                v = signals[col]
                row[f"{col}_deg" if col in _ANGLES else col] = (
                    v * RAD_TO_DEG if col in _ANGLES else v
                )
            row["gamma_deg"] = result.gamma * RAD_TO_DEG
            row["residual_norm"] = result.residual_norm
            row["converged"] = bool(result.converged)
            row["warnings"] = "; ".join(result.warnings)
        rows.append(row)
    return rows


def _write_sweep(path, rows) -> None:
    import csv
    import io
    from pathlib import Path

    from ..formats.files import write_text_atomic

    suffix = Path(path).suffix.lower()
    if suffix == ".json":
        write_text_atomic(path, json.dumps(rows, indent=2) + "\n")
        return
    if suffix != ".csv":
        raise UsageError(f"{path}: sweep results are written as .csv or .json")
    keys = list(dict.fromkeys(k for row in rows for k in row))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=keys, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_text_atomic(path, buffer.getvalue())


def _plot_sweep(path, name, rows, condition, model) -> None:
    from ..postprocessing.analysis_plots import sweep_title, trim_curve_from_rows
    from ..postprocessing.plots import FORMATS, save_figures

    if not str(path).lower().endswith(FORMATS):
        raise UsageError(f"--plot {path}: images are written as {', '.join(FORMATS)}")
    rpm = condition.rpm
    if rpm is None and "n" in model.input_names:
        rpm = model.nominal.input("n")
    title = sweep_title(name, condition.altitude, rpm, model.name)
    save_figures(trim_curve_from_rows(rows, name, title=title), path)


_CONDITION_OPTIONS = [
    click.option(
        "--speed", type=float, help="airspeed [m/s] (default: the aircraft's nominal airspeed)"
    ),
    click.option("--altitude", type=float, default=0.0, show_default=True, help="altitude H [m]"),
    click.option(
        "--airspeed-type",
        type=click.Choice(["true", "indicated", "calibrated", "equivalent"]),
        default="true",
        show_default=True,
        help="what --speed is (indicated = calibrated: no instrument error)",
    ),
    click.option("--gamma", type=float, metavar="DEG", help="flight-path angle [deg] (pz solved)"),
    click.option("--climb-rate", type=float, metavar="M_S", help="rate of climb [m/s] (pz solved)"),
    click.option(
        "--pz",
        type=float,
        metavar="INHG",
        help="manifold pressure [inch Hg] (flight-path angle solved)",
    ),
    click.option("--turn-rate", type=float, metavar="DEG_S", help="coordinated turn rate [deg/s]"),
    click.option("--radius", type=float, metavar="M", help="coordinated turn radius [m] (+ right)"),
    click.option(
        "--bank",
        type=float,
        metavar="DEG",
        help="bank angle [deg]: coordinated turn at "
        "this bank; with --turn-rate or --radius an uncoordinated turn",
    ),
    click.option(
        "--pitch-rate",
        "--pull-up",
        "pitch_rate",
        type=float,
        metavar="DEG_S",
        help="pull-up pitch rate [deg/s]",
    ),
    click.option("--roll-rate", type=float, metavar="DEG_S", help="steady roll rate [deg/s]"),
    click.option(
        "--roll-axis",
        type=click.Choice(["stability", "body"]),
        default="stability",
        show_default=True,
    ),
    click.option("--flaps", type=float, default=0.0, show_default=True, metavar="DEG"),
    click.option(
        "--rpm", type=float, metavar="RPM", help="engine speed (default: the aircraft's nominal)"
    ),
    click.option("--heading", type=float, default=0.0, show_default=True, metavar="DEG"),
]


def condition_options(function):
    """The click options of a trim condition (shared by `fdc trim` and `fdc linearize`)."""
    for option in reversed(_CONDITION_OPTIONS):
        function = option(function)
    return function


CONDITION_NAMES = tuple(OPTION_FIELDS)


def check_condition(model, condition) -> None:
    """UsageError naming the option of every requested value outside the aircraft's
    atmosphere model or limits."""
    from ..analysis.trim import condition_problems

    problems = condition_problems(model, condition)
    if problems:  # the condition's fields altitude, flaps, rpm, pz are the options' names
        options = {"speed_type": "airspeed-type"}
        raise UsageError(
            "; ".join(f"--{options.get(field, field)}: {message}" for field, message in problems)
        )


def condition_from_options(**options):
    """The TrimCondition of the command-line options (converted as a trim request's fields)."""
    from ..analysis.trim_request import condition_from_user

    return condition_from_user({OPTION_FIELDS[name]: value for name, value in options.items()})


@click.command("trim")
@click.argument("aircraft", required=False, default="beaver")
@click.option(
    "-a",
    "--aircraft",
    "aircraft_option",
    metavar="AIRCRAFT",
    help="aircraft data file or bundled name (the same as the argument; e.g. f16)",
)
@condition_options
@click.option(
    "--method",
    type=click.Choice(["root", "fdc"]),
    default="root",
    show_default=True,
    help="root solve (default) or FDC's Nelder-Mead cost minimisation",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="write the trim file (.yaml, .toml, .json); with --sweep .csv or .json",
)
@click.option("--json", "as_json", is_flag=True, help="print machine-readable JSON")
@click.option(
    "--sweep",
    "sweep_spec",
    metavar="NAME=START:STOP:STEP",
    help=f"trim at a range of one parameter ({', '.join(SWEEPABLE)}; CLI units)",
)
@click.option(
    "--plot",
    type=click.Path(dir_okay=False),
    help="with --sweep: save the elevator trim curve (-δe) as an image",
)
def trim(aircraft, aircraft_option, method, output, as_json, sweep_spec, plot, **condition_options):
    """Trim the aircraft (default: the bundled Beaver; `f16` the F-16) in steady flight.

    Without --gamma, --climb-rate or --pz the trim is level flight (γ = 0) with the engine's
    thrust input solved (the Beaver's pz, the F-16's throttle, its power level at equilibrium);
    without --speed or --rpm, the aircraft's nominal airspeed or engine speed.
    Exit status 3 when no steady condition exists (the message says why), 2 for bad
    arguments.
    """
    from ..analysis.trim import sweep
    from ..analysis.trim import trim as solve
    from ..formats.aircraft_file import load_aircraft
    from ..formats.trim_file import write_trim

    if plot and not sweep_spec:
        raise UsageError("--plot needs --sweep")
    condition = condition_from_options(**condition_options)
    given = click.get_current_context().get_parameter_source("aircraft")
    explicit = given is not click.core.ParameterSource.DEFAULT
    if aircraft_option and explicit and aircraft_option != aircraft:
        raise UsageError(f"give the aircraft once: {aircraft} or --aircraft {aircraft_option}")
    model = load_aircraft(aircraft_option or aircraft)
    from ..formats.outputs import check_outputs

    check_outputs({"-o": output, "--plot": plot}, [model.file])
    if sweep_spec:
        name, field, values = parse_sweep(sweep_spec)
        results = sweep(model, condition, field, values, method=method)
        rows = _sweep_rows(name, field, values, results, model)
        if output:
            _write_sweep(output, rows)
        if plot:
            _plot_sweep(plot, name, rows, condition, model)
        failed = [r for r in rows if not r["converged"]]
        none = None
        if len(failed) == len(rows):
            none = TrimError(f"no point of the sweep could be trimmed: {failed[0]['error']}")
        if none and as_json:  # one JSON object on stdout: the failure's (cli/main.py)
            raise none
        if as_json:
            from .conventions import echo_json

            echo_json(rows)
        else:
            click.echo(_sweep_table(name, rows, model))
        if none:
            raise none
        for result, row in zip(results, rows):
            at = f"{name} = {row[name]:g}"
            if isinstance(result, TrimError):
                click.echo(f"fdc: warning: {at}: {row['error']}", err=True)
            else:
                for warning in result.warnings:
                    click.echo(f"fdc: warning: {at}: {warning}", err=True)
        return
    check_condition(model, condition)
    result = solve(model, condition, method=method)
    if output:
        write_trim(output, result, model)
    if as_json:
        data = result.to_dict()
        data["aircraft"] = {"name": model.name, "file": model.file, "sha256": model.file_sha256}
        from .conventions import echo_json

        echo_json(data)
    else:
        click.echo(format_result(result, model))
    for warning in result.warnings:
        click.echo(f"fdc: warning: {warning}", err=True)


def _sweep_table(name, rows, model) -> str:
    cols = [
        name,
        "alpha_deg",
        "beta_deg",
        "theta_deg",
        "deltae_deg",
        "deltaa_deg",
        "deltar_deg",
        *_engine_columns(model),
        "gamma_deg",
        "residual_norm",
    ]
    lines = ["  ".join(f"{c:>12}" for c in cols)]
    for row in rows:
        if not row["converged"]:
            lines.append(f"{row[name]:>12g}  failed: {row['error']}")
            continue
        cells = [f"{row[name]:>12g}"] + [
            fixed(row[c], ">12.3e" if c == "residual_norm" else ">12.5f") for c in cols[1:]
        ]
        lines.append("  ".join(cells))
    return "\n".join(lines)
