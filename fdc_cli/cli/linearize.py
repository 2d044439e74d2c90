"""`fdc linearize`: linear model and modal properties about a trim point."""

from __future__ import annotations

import math

import click

from ..errors import UsageError
from .conventions import fixed
from .trim import CONDITION_NAMES, check_condition, condition_from_options, condition_options


def _num(value, fmt="{:.4f}", width=10) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return f"{'—':>{width}}"
    return f"{fixed(value, fmt[2:-1]):>{width}}"


def format_modes(analysis, title: str) -> str:
    """The mode table: eigenvalue, ω0, ζ, period, T½ (or T2), τ per mode."""
    lines = [title, ""]
    width = max([22, *(len(m.name) + 2 for m in analysis.modes)])  # e.g. "control: pid.integral"
    head = (
        f"{'mode':<{width}}{'eigenvalue [1/s]':>26}{'wn [rad/s]':>11}{'zeta':>10}"
        f"{'P [s]':>10}{'T1/2 [s]':>10}{'T2 [s]':>10}{'tau [s]':>11}"
    )
    lines.append(head)
    for m in analysis.modes:
        lam = m.eigenvalue
        text = (
            f"{fixed(lam.real, '.5f')} ± {fixed(lam.imag, '.5f')}j"
            if m.pair
            else fixed(lam.real, ".5f")
        )
        oscillatory = m.pair
        lines.append(
            f"{m.name:<{width}}{text:>26}{_num(m.wn if oscillatory else None, width=11)}"
            f"{_num(m.zeta if oscillatory else None)}{_num(m.period, '{:.3f}')}"
            f"{_num(m.t_half, '{:.3f}')}{_num(m.t_double, '{:.3f}')}"
            f"{_num(m.tau, '{:.3f}', width=11)}"
        )
    n = len(analysis.states)
    lines.append("")
    lines.append(
        f"controllability rank {analysis.controllability_rank}/{n} (controls), "
        f"observability rank {analysis.observability_rank}/{n} (PBH test)"
    )
    return "\n".join(lines)


def format_matrices(lin, width: int = 12) -> str:
    """A, B, C, D as labelled tables (rows and columns by signal name, with units; SI, rad)."""
    from ..analysis.linearize import units

    def label(name: str) -> str:
        unit = units(name)
        return f"{name} [{unit}]" if unit else name

    blocks = []
    shapes = {"A": ("states", "states"), "B": ("states", "inputs"),
              "C": ("outputs", "states"), "D": ("outputs", "inputs")}  # fmt: skip
    for key, (rows, cols) in shapes.items():
        matrix, row_names, col_names = getattr(lin, key), getattr(lin, rows), getattr(lin, cols)
        first = max([len(key), *(len(label(n)) for n in row_names)]) + 2
        lines = [f"{key} ({matrix.shape[0]}x{matrix.shape[1]}: rows {rows}, columns {cols})"]
        lines.append(" " * first + "".join(f"{n:>{width}}" for n in col_names))
        for name, row in zip(row_names, matrix):
            cells = "".join(f"{v:>{width}.4g}" for v in row)
            lines.append(f"{label(name):<{first}}{cells}")
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks)


def _plot(path, lin, analysis, title, bode_pairs, step_inputs) -> None:
    from ..postprocessing.analysis_plots import linear_model_figures
    from ..postprocessing.plots import FORMATS

    if not str(path).lower().endswith(FORMATS):
        raise UsageError(f"--plot {path}: images are written as {', '.join(FORMATS)}")
    pairs = []
    for text in bode_pairs:
        source, sep, target = text.partition(":")
        if not sep or not source.strip() or not target.strip():
            raise UsageError(f"--bode {text!r}: expected INPUT:OUTPUT, e.g. deltae:q")
        pairs.append((source.strip(), target.strip()))
    linear_model_figures(
        lin, path, analysis=analysis, title=title, bode_pairs=pairs, step_inputs=step_inputs
    )


@click.command("linearize")
@click.argument("trimfile", type=click.Path(dir_okay=False), required=False)
@click.option(
    "--scenario",
    "scenario_file",
    type=click.Path(dir_okay=False),
    help="closed loop: linearise this scenario (autopilot, control laws) at --at TIME",
)
@click.option(
    "--at",
    "at_time",
    type=float,
    metavar="TIME",
    help="with --scenario: the time [s] of the linearisation",
)
@condition_options
@click.option(
    "-a",
    "--aircraft",
    help="aircraft data file or bundled name (default: the one "
    "named in the trim file, else the Beaver)",
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    help="write the linear model: .h5/.hdf5, .json or .mat (FDC's Aac, Bac, Cac, Dac)",
)
@click.option(
    "--subset",
    type=click.Choice(["full", "longitudinal", "lateral"]),
    default="full",
    show_default=True,
    help="full model (the aircraft's states) or a decoupled one",
)
@click.option(
    "--outputs",
    "output_names",
    metavar="NAMES",
    help="comma-separated output signals (default: the states and Hdot, for the Beaver "
    "also pb2V, qc_V, rb2V)",
)
@click.option(
    "--matrices", is_flag=True, help="print A, B, C, D (labelled, SI and rad) before the modes"
)
@click.option(
    "--json",
    "as_json",
    is_flag=True,
    help="print the linear model and its modes as JSON (the layout of -o FILE.json)",
)
@click.option(
    "--plot",
    type=click.Path(dir_okay=False),
    help="save the pole map (with mode names) as .png, .svg or .pdf",
)
@click.option(
    "--bode",
    "bode_pairs",
    multiple=True,
    metavar="INPUT:OUTPUT",
    help="with --plot: add a Bode plot of this pair, e.g. deltae:q (repeatable)",
)
@click.option(
    "--step",
    "step_inputs",
    multiple=True,
    metavar="INPUT",
    help="with --plot: add the step response to this input (1°, 100 rpm, 1 inch Hg; repeatable)",
)
def linearize(
    scenario_file,
    at_time,
    trimfile,
    aircraft,
    output,
    subset,
    output_names,
    matrices,
    as_json,
    plot,
    bode_pairs,
    step_inputs,
    **condition,
):
    """Linearise the model about a trim and print its modes.

    TRIMFILE is a trim file from `fdc trim -o` (.yaml, .toml, .json) or an FDC .tri/.lin file;
    without it, the trim options (as for `fdc trim`) say where to trim first.
    """

    from ..formats.aircraft_file import load_aircraft
    from ..formats.outputs import check_outputs

    check_outputs({"-o": output, "--plot": plot}, [trimfile, aircraft, scenario_file])
    if scenario_file is not None or at_time is not None:
        if scenario_file is None or at_time is None or trimfile is not None:
            raise UsageError(
                "closed-loop linearisation takes --scenario FILE and --at TIME (and no trim file)"
            )
        return _closed_loop(scenario_file, at_time, as_json)
    context = click.get_current_context()
    given = [
        n
        for n in CONDITION_NAMES
        if context.get_parameter_source(n) is not click.core.ParameterSource.DEFAULT
    ]
    if trimfile is None:
        from ..analysis.trim import trim as solve

        model = load_aircraft(aircraft or "beaver")
        request = condition_from_options(**condition)
        check_condition(model, request)
        result = solve(model, request)
        x, u, warnings = result.x, result.u, list(result.warnings)
        source = result.condition.describe()
    elif given:
        raise UsageError(
            f"give a trim file or trim options (--{given[0].replace('_', '-')}), not both"
        )
    else:
        model, x, u, warnings = _from_trim_file(trimfile, aircraft)
        source = str(trimfile)
    return _analyse(
        model,
        x,
        u,
        source,
        output,
        subset,
        output_names,
        "json" if as_json else ("matrices" if matrices else "modes"),
        plot,
        bode_pairs,
        step_inputs,
        warnings,
    )


def _from_trim_file(trimfile, aircraft):
    """The model, state, inputs and warnings of a trim file."""
    import numpy as np

    from ..formats.aircraft_file import load_aircraft
    from ..formats.trim_file import read_trim, trim_aircraft

    point = read_trim(trimfile)
    warnings = []
    model = load_aircraft(trim_aircraft(point) if aircraft is None else aircraft)
    if point.aircraft_sha256 and model.file_sha256 and point.aircraft_sha256 != model.file_sha256:
        warnings.append(
            f"the aircraft file {model.file} has changed since the trim was made "
            f"(sha256 differs); the point may no longer be an equilibrium"
        )
    return model, np.array(point.x), np.array(point.u), warnings


def _analyse(
    model,
    x,
    u,
    trimfile,
    output,
    subset,
    output_names,
    show,
    plot,
    bode_pairs,
    step_inputs,
    warnings,
):
    """Linearise about (x, u), print the modes (show: 'modes', 'matrices' with A, B, C, D
    first, 'json'), write the files asked for."""

    from ..analysis.linearize import default_outputs
    from ..analysis.linearize import linearize as linearise
    from ..analysis.modes import analyse
    from ..formats.linear_file import linear_document, write_linear

    outputs = default_outputs(model)
    if output_names:
        outputs = tuple(n.strip() for n in output_names.split(",") if n.strip())
        if not outputs:
            raise UsageError("--outputs: give at least one signal name")
    from ..analysis.trim import equilibrium_residual, not_equilibrium

    residual = equilibrium_residual(model, x, u)
    warning = not_equilibrium(residual, "the linear model is about a non-steady point")
    if warning:
        warnings.append(warning)
    full = linearise(model, x, u, outputs=outputs)
    lin = full.decoupled(subset)
    analysis = analyse(lin)
    title = (
        f"modes of the {subset} linear model ({len(lin.states)} states: "
        f"{', '.join(lin.states)}) about {trimfile}"
    )
    extra = {
        **analysis.to_dict(),
        "subset": subset,
        "trim_file": str(trimfile),
        "residual_norm": residual,
        "warnings": warnings,
    }
    if (bode_pairs or step_inputs) and not plot:
        raise UsageError("--bode and --step need --plot FILE")
    if output:
        write_linear(output, lin, extra)
        click.echo(f"wrote {output}", err=True)
    if plot:
        _plot(plot, lin, analysis, f"{subset} model about {trimfile}", bode_pairs, step_inputs)
        click.echo(f"wrote {plot}", err=True)
    if show == "json":
        from .conventions import echo_json

        echo_json(linear_document(lin, extra))
    else:
        if show == "matrices":
            click.echo(format_matrices(lin) + "\n")
        click.echo(format_modes(analysis, title))
    for warning in warnings:
        click.echo(f"fdc: warning: {warning}", err=True)


def _closed_loop(scenario_file, at_time, as_json) -> None:
    """Print the closed-loop modes of a scenario at a time."""
    import numpy as np

    from ..analysis.modes import ModalAnalysis
    from ..formats.scenario_file import read_scenario
    from ..simulation.closed_loop import closed_loop_model, closed_loop_modes

    loaded = read_scenario(scenario_file)
    if not 0 < at_time <= loaded.scenario.time.duration:
        raise UsageError(f"--at {at_time:g}: a time within the scenario's duration")
    try:
        model = closed_loop_model(loaded.scenario, loaded.resources, at_time)
    except ValueError as exc:
        raise UsageError(f"{scenario_file}: {exc}") from None
    modes = closed_loop_modes(model)
    analysis = ModalAnalysis(
        modes=modes,
        eigenvalues=np.linalg.eigvals(model.A),
        states=model.states,
        controllability_rank=0,
        observability_rank=0,
    )
    if as_json:
        data = analysis.to_dict()
        for key in ("controllability_rank", "observability_rank"):
            data.pop(key, None)
        from .conventions import echo_json

        echo_json(
            {"scenario": str(scenario_file), "time": at_time, "states": list(model.states), **data}
        )
        return
    title = (
        f"closed-loop modes of {scenario_file} at t = {at_time:g} s "
        f"({len(model.states)} states; discrete states frozen)"
    )
    click.echo("\n".join(format_modes(analysis, title).splitlines()[:-2]))
