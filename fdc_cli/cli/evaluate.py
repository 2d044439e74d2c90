"""`fdc eval`: the model's state derivative and outputs at one point."""

from __future__ import annotations

import math

import click

from ..errors import UsageError
from .conventions import fixed


def parse_assignments(assignments, allowed: dict[str, str]) -> dict[str, float]:
    """Parse NAME=VALUE pairs; angle names also accept NAME_deg=VALUE in degrees."""
    values = {}
    for item in assignments:
        name, sep, text = item.partition("=")
        name = name.strip()
        scale = 1.0
        if name.endswith("_deg") and allowed.get(name[:-4], "").startswith("rad"):
            name, scale = name[:-4], math.pi / 180.0
        if not sep or name not in allowed:
            raise UsageError(
                f"--set {item!r}: expected NAME=VALUE with NAME one of "
                f"{', '.join(allowed)} (angles also as NAME_deg)"
            )
        try:
            values[name] = float(text) * scale
        except ValueError:
            raise UsageError(f"--set {item!r}: {text!r} is not a number") from None
    return values


@click.command("eval")
@click.option(
    "-a",
    "--aircraft",
    default="beaver",
    show_default=True,
    help="aircraft data file or bundled aircraft name",
)
@click.option(
    "--at",
    "point_file",
    type=click.Path(dir_okay=False),
    help="take state and inputs from an FDC .tri or .lin file",
)
@click.option(
    "--set",
    "assignments",
    multiple=True,
    metavar="NAME=VALUE",
    help="set a state, input or wind value (SI, rad; or NAME_deg=degrees); repeatable",
)
@click.option("--json", "as_json", is_flag=True, help="print machine-readable JSON")
def evaluate(aircraft, point_file, assignments, as_json):
    """Evaluate the model's state derivative and outputs at a point.

    Without --at the point is the aircraft's nominal point (the Beaver: V = 45 m/s, n = 1800
    rpm, pz = 20 inHg), H = 0 and everything else zero; --set changes any state, input or
    wind component (for example --set alpha_deg=7 --set deltae=-0.03).
    """
    import numpy as np

    from ..formats.aircraft_file import load_aircraft
    from ..formats.fdc_files import read_fdc_trim
    from ..model.signals import OUTPUT_NAMES, OUTPUTS, WIND, derivative_signal

    model = load_aircraft(aircraft)
    states, inputs = model.state_names, model.input_names
    x = np.zeros(len(states))
    u = np.zeros(len(inputs))
    w = np.zeros(len(WIND))
    if point_file:
        trim = read_fdc_trim(point_file)
        if len(trim.x) != len(x) or len(trim.u) != len(u):
            raise UsageError(
                f"{point_file}: an FDC point of the Beaver's 12 states and 6 inputs; "
                f"{model.name} has {len(x)} and {len(u)} (give them with --set)"
            )
        x[:], u[:] = trim.x, trim.u
    else:
        x[0] = model.nominal.airspeed
        u[:] = model.nominal.input_vector()
        x[12:] = model.steady_engine_states(u[None, :])[0]
    signals = (*model.states, *model.inputs, *WIND)
    by_name = {s.name: s for s in (*signals, *map(derivative_signal, model.states), *OUTPUTS)}
    allowed = {s.name: s.units for s in signals}
    wind = tuple(s.name for s in WIND)
    for name, value in parse_assignments(assignments, allowed).items():
        for names, vector in ((states, x), (inputs, u), (wind, w)):
            if name in names:
                vector[names.index(name)] = value
    if x[0] <= 0:
        raise UsageError("the airspeed V must be positive")

    xdot, y = model.evaluate(x, u, w)
    result = {
        "aircraft": model.name,
        "state": dict(zip(states, x.tolist())),
        "inputs": dict(zip(inputs, u.tolist())),
        "wind": dict(zip(wind, w.tolist())),
        "derivatives": dict(zip(model.derivative_names, xdot[0].tolist())),
        "outputs": {n: float(y[0, OUTPUT_NAMES.index(n)]) for n in model.output_names},
    }
    if as_json:
        from .conventions import echo_json

        echo_json(result)
        return
    click.echo(_report(result, by_name, point_file))


def _report(result, by_name, point_file) -> str:
    lines = [f"{result['aircraft']} at " + (point_file or "the given point"), ""]
    lines.append(f"{'state':8s} {'value':>14s}  {'unit':6s}   {'derivative':>14s}  unit")
    for (name, value), (dname, dvalue) in zip(
        result["state"].items(), result["derivatives"].items()
    ):
        unit, dunit = by_name[name].units, by_name[dname].units
        lines.append(
            f"{name:8s} {fixed(value, '14.7g')}  {unit:6s}   {fixed(dvalue, '14.7g')}  {dunit}"
        )
    lines += [
        "",
        "inputs   "
        + "   ".join(
            f"{k} = {fixed(v, '.7g')} {by_name[k].units}" for k, v in result["inputs"].items()
        ),
    ]
    if any(result["wind"].values()):
        lines.append(
            "wind     " + "   ".join(f"{k} = {fixed(v, '.6g')}" for k, v in result["wind"].items())
        )
    lines += ["", "outputs"]
    cells = [
        f"{name:6s} {fixed(value, '13.6g')} {by_name[name].units:8s}"
        for name, value in result["outputs"].items()
    ]
    for i in range(0, len(cells), 3):
        lines.append("  " + "   ".join(cells[i : i + 3]))
    return "\n".join(lines)
