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
    from ..model.signals import (
        BY_NAME,
        DERIVATIVE_NAMES,
        INPUT_NAMES,
        OUTPUTS,
        STATE_NAMES,
        WIND_NAMES,
    )

    model = load_aircraft(aircraft, tools=True)
    x = np.zeros(12)
    u = np.zeros(6)
    w = np.zeros(6)
    if point_file:
        trim = read_fdc_trim(point_file)
        x[:], u[:] = trim.x, trim.u
    else:
        x[STATE_NAMES.index("V")] = model.nominal.airspeed
        u[:] = model.nominal.input_vector()
    allowed = {n: BY_NAME[n].units for n in (*STATE_NAMES, *INPUT_NAMES, *WIND_NAMES)}
    for name, value in parse_assignments(assignments, allowed).items():
        for names, vector in ((STATE_NAMES, x), (INPUT_NAMES, u), (WIND_NAMES, w)):
            if name in names:
                vector[names.index(name)] = value
    if x[0] <= 0:
        raise UsageError("the airspeed V must be positive")

    xdot, y = model.evaluate(x, u, w)
    result = {
        "aircraft": model.name,
        "state": dict(zip(STATE_NAMES, x.tolist())),
        "inputs": dict(zip(INPUT_NAMES, u.tolist())),
        "wind": dict(zip(WIND_NAMES, w.tolist())),
        "derivatives": dict(zip(DERIVATIVE_NAMES, xdot[0].tolist())),
        "outputs": {s.name: float(y[0, k]) for k, s in enumerate(OUTPUTS)},
    }
    if as_json:
        from .conventions import echo_json

        echo_json(result)
        return
    click.echo(_report(result, BY_NAME, point_file))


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
