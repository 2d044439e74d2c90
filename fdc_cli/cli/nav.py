"""`fdc nav`: the signals of radio navigation aids at one aircraft position, for quick checks."""

from __future__ import annotations

import math

import click

from ..errors import InputFileError, Problem, UsageError, format_location
from .conventions import fixed

AID_OPTIONS = ("ils", "vor", "dme", "vordme")
_PREFIXES = ("threshold=", "station=", "position=", "at=")


def parse_numbers(option: str, text: str, minimum: int, maximum: int) -> list[float]:
    """'1,2,3' -> [1.0, 2.0, 3.0], between minimum and maximum numbers."""
    body = text.strip()
    for prefix in _PREFIXES:
        if body.startswith(prefix):
            body = body[len(prefix) :]
    parts = [p.strip() for p in body.split(",")]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    counts = str(minimum) if minimum == maximum else f"{minimum} to {maximum}"
    if not minimum <= len(values) <= maximum or not all(map(math.isfinite, values)):
        raise UsageError(f"{option} {text!r}: expected {counts} comma-separated numbers")
    return values


def _inline_aid(kind, position, runway_heading, course, glide_path):
    X, Y = position[0], position[1]
    H = position[2] if len(position) > 2 else 0.0
    if kind == "ils":
        aid = {
            "type": "ils",
            "threshold": {"at": [X, Y]},
            "elevation": H,
            "runway_heading_deg": runway_heading if runway_heading is not None else 0.0,
        }
        if glide_path is not None:
            aid["glide_path_deg"] = glide_path
        return aid
    aid = {"type": kind, "position": {"at": [X, Y]}, "elevation": H}
    if kind != "dme":
        aid["course_deg"] = course if course is not None else 0.0
    return aid


def _problems(source: str, exc) -> list[Problem]:
    """Problems of an aid given on the command line (field paths as for --set)."""
    from ..formats.documents import unknown_field
    from ..navigation.navaids import NavaidsSection

    problems = []
    for item in exc.errors(include_url=False):
        loc = [p for p in item["loc"][1:] if not (isinstance(p, str) and "[" in p)]
        message = item["msg"].removeprefix("Value error, ")
        if item["type"] == "extra_forbidden":
            message = unknown_field(exc.title, item["loc"], (NavaidsSection,))
            if "did you mean" not in message:
                message = "unknown field (see docs/navigation.md)"
        problems.append(Problem(source, format_location(tuple(loc)), message))
    return problems


def _scenario_navaids(path):
    """(NavaidsSection, x0 or None, document) of a scenario file's `navaids:` section."""
    import numpy as np
    from pydantic import BaseModel, ConfigDict, Field, ValidationError

    from ..formats.documents import problems_from_pydantic, read_document
    from ..navigation.navaids import NavaidsSection

    document = read_document(path)
    data = document.data if isinstance(document.data, dict) else {}
    if not data.get("navaids"):
        raise InputFileError([document.problem((), "the scenario has no `navaids:` section")])

    class _Navaids(BaseModel):
        model_config = ConfigDict(extra="ignore")
        navaids: NavaidsSection = Field(description="navigation aids")

    try:
        section = _Navaids.model_validate({"navaids": data["navaids"]}).navaids
    except ValidationError as exc:
        raise InputFileError(problems_from_pydantic(document, exc)) from None
    x0 = _initial_state(document, data, np)
    return section, x0, document


def _initial_state(document, data, np):
    """The aircraft's initial state from a scenario's `initial:` section (trimmed if a trim, as
    `fdc sim` does, so that aids placed relative to the aircraft land where they do in a run)."""
    initial = data.get("initial")
    from pydantic import ValidationError

    from ..formats.documents import problems_from_pydantic
    from ..model.signals import STATE_NAMES
    from ..simulation.scenario import InitialSection, TrimSpec

    x0 = np.zeros(12)
    try:
        section = (
            InitialSection(trim=TrimSpec())
            if initial is None
            else InitialSection.model_validate(initial)
        )
    except ValidationError as exc:
        problems = problems_from_pydantic(document, exc)
        raise InputFileError(
            [Problem(p.file, f"initial.{p.field}".rstrip("."), p.message, p.line) for p in problems]
        ) from None
    if section.trim is not None:
        from ..analysis.trim import trim
        from ..formats.aircraft_file import load_aircraft, resolve_relative

        aircraft = data.get("aircraft", "beaver") if isinstance(data, dict) else "beaver"
        if not isinstance(aircraft, str):
            raise InputFileError([document.problem(("aircraft",), "expected a file or name")])
        model = load_aircraft(resolve_relative(aircraft, document.path.parent))
        x0[:] = trim(model, section.trim.condition()).x[: len(x0)]  # the rigid body's
    elif section.trim_file is not None:
        from ..formats.trim_file import read_trim

        x0[:] = read_trim(document.path.parent / section.trim_file).x[: len(x0)]
    else:
        for name, value in (section.state or {}).items():
            x0[STATE_NAMES.index(name)] = value
    return x0


@click.command("nav")
@click.option("--ils", "ils", metavar="X,Y[,H]", help="an ILS with its threshold at X, Y [m] "
              "(north, east), elevation H [m]")  # fmt: skip
@click.option("--vor", "vor", metavar="X,Y[,H]", help="a VOR station at X, Y, elevation H [m]")
@click.option("--dme", "dme", metavar="X,Y[,H]", help="a DME station at X, Y, elevation H [m]")
@click.option("--vordme", "vordme", metavar="X,Y[,H]", help="a VOR/DME station at X, Y, H [m]")
@click.option("--scenario", "scenario", type=click.Path(dir_okay=False),
              help="use the `navaids:` section of a scenario file")  # fmt: skip
@click.option("--aid", "aid_names", multiple=True, metavar="NAME",
              help="with --scenario: only this aid (repeatable; default all)")  # fmt: skip
@click.option("--at", "at", metavar="XE,YE,H",
              help="aircraft position [m] (north, east, altitude); with --scenario the default "
              "is the initial position")  # fmt: skip
@click.option("--heading", "heading", type=float, metavar="DEG",
              help="aircraft heading [deg] (VOR TO/FROM; default: the runway heading or course, "
              "or the scenario's initial heading)")  # fmt: skip
@click.option("--runway-heading", "runway_heading", type=float, metavar="DEG",
              help="with --ils: runway heading (landing direction) [deg], default 0")  # fmt: skip
@click.option("--glide-path", "glide_path", type=float, metavar="DEG",
              help="with --ils: glide path angle [deg], negative (default -3)")  # fmt: skip
@click.option("--course", "course", type=float, metavar="DEG",
              help="with --vor/--vordme: selected course [deg], default 0")  # fmt: skip
@click.option("--set", "assignments", multiple=True, metavar="FIELD=VALUE",
              help="set a field of the --ils/--vor/--dme/--vordme definition, e.g. "
              "errors.category=II or noise.localizer=agard (repeatable)")  # fmt: skip
@click.option("--initial", "initial", metavar="XE,YE,H,PSI_DEG",
              help="the aircraft's initial position and heading, for aids placed relative to it "
              "(default: from the scenario, else the --at position)")  # fmt: skip
@click.option("--time", "time", type=float, metavar="T",
              help="include the noise at time T [s] of a run (default: no noise)")  # fmt: skip
@click.option("--seed", "seed", type=int, default=0, show_default=True,
              help="random seed of the noise (with --time)")  # fmt: skip
@click.option("--json", "as_json", is_flag=True, help="print machine-readable JSON")
def nav(ils, vor, dme, vordme, scenario, aid_names, at, heading, runway_heading, glide_path,
        course, assignments, initial, time, seed, as_json):  # fmt: skip
    """Evaluate ILS, VOR and DME signals at one aircraft position.

    Give one aid on the command line (--ils X,Y[,H] with --runway-heading, --vor/--dme/--vordme
    X,Y[,H] with --course, more fields with --set) or a scenario file's `navaids:` section
    (--scenario). Positions in Earth axes [m]: X north, Y east, H altitude up.
    """
    _check_sources(ils, vor, dme, vordme, scenario, aid_names, assignments)
    position = parse_numbers("--at", at, 3, 3) if at is not None else None
    x0 = None
    if scenario is not None:
        section, x0, names = _scenario_aids(scenario, aid_names)
        if position is None:
            position = [float(v) for v in _state_values(x0, "xe", "ye", "H")]
        default_heading = math.degrees(_state_values(x0, "psi")[0])
    else:
        aids = zip(AID_OPTIONS, (ils, vor, dme, vordme))
        kind, text = next((k, v) for k, v in aids if v is not None)
        if position is None:
            raise UsageError("--at XE,YE,H: the aircraft position is required")
        aid = _inline_aid(
            kind, parse_numbers(f"--{kind}", text, 2, 3), runway_heading, course, glide_path
        )
        section = _command_line_aid(kind, aid, assignments)
        names = [kind.upper()]
        default_heading = (runway_heading if kind == "ils" else course) or 0.0
    psi_deg = heading if heading is not None else default_heading
    if initial is not None:
        xe0, ye0, h0, psi0 = parse_numbers("--initial", initial, 4, 4)
        x0 = _placement(xe0, ye0, h0, math.radians(psi0))
    if x0 is None:
        x0 = _placement(*position, math.radians(psi_deg))
    if time is not None and time < 0:
        raise UsageError("--time must not be negative")
    result, info = _signals_at(section, x0, names, position, psi_deg, time, seed)
    if as_json:
        from .conventions import echo_json

        echo_json(result)
        return
    click.echo(_report(result, info))


def _check_sources(ils, vor, dme, vordme, scenario, aid_names, assignments) -> None:
    """Exactly one source of aids, and only the options that go with it."""
    given = [f"--{k}" for k, v in zip(AID_OPTIONS, (ils, vor, dme, vordme)) if v is not None]
    if scenario is not None:
        given.append("--scenario")
    if len(given) != 1:
        raise UsageError(
            "give exactly one of --ils, --vor, --dme, --vordme or --scenario"
            + (f" (got {', '.join(given)})" if given else "")
        )
    if scenario is None and aid_names:
        raise UsageError("--aid goes with --scenario")
    if scenario is not None and assignments:
        raise UsageError("--set changes an aid given on the command line, not a scenario's")


def _scenario_aids(scenario: str, aid_names):
    """(NavaidsSection, initial state, names of the aids asked for) of a scenario file."""
    section, x0, _ = _scenario_navaids(scenario)
    unknown = [n for n in aid_names if n not in section.root]
    if unknown:
        raise UsageError(
            f"--aid: no navaid {', '.join(unknown)} in {scenario} "
            f"(defined: {', '.join(section.root)})"
        )
    return section, x0, list(aid_names) or list(section.root)


def _command_line_aid(kind: str, aid: dict, assignments):
    """The NavaidsSection of one aid given on the command line, with its --set fields."""
    from pydantic import ValidationError

    from ..formats.scenario_file import parse_override
    from ..navigation.navaids import NavaidsSection
    from ..simulation.overrides import set_path

    for item in assignments:
        try:
            field, value = parse_override(item)
            set_path(aid, field, value)
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    try:
        return NavaidsSection.model_validate({kind.upper(): aid})
    except ValidationError as exc:
        raise InputFileError(_problems(f"--{kind}", exc)) from None


def _placement(xe: float, ye: float, H: float, psi: float, V: float = 0.0):
    """An aircraft state vector (12,) with only position [m], heading [rad] and airspeed set."""
    import numpy as np

    from ..model.signals import STATE_NAMES

    x = np.zeros(len(STATE_NAMES))
    for name, value in (("xe", xe), ("ye", ye), ("H", H), ("psi", psi), ("V", V)):
        x[STATE_NAMES.index(name)] = value
    return x


def _state_values(x, *names: str) -> list[float]:
    from ..model.signals import STATE_NAMES

    return [x[STATE_NAMES.index(name)] for name in names]


def _signals_at(section, x0, names, position, psi_deg: float, time, seed: int):
    """(result dict, signal info) of the aids `names` seen from `position` with heading
    psi_deg [deg], the aids placed with the initial state x0; noise only at a given time."""
    import numpy as np

    from ..navigation import encode_navaids, navigation_signals, signal_info
    from ..navigation.layout import DME_NOISE, ILS_NOISE_GS, ILS_NOISE_LOC, VOR_NOISE

    encoded = encode_navaids(section, x0)
    x = _placement(*position, math.radians(psi_deg), V=45.0)  # the Beaver's nominal airspeed
    t = 0.0 if time is None else float(time)
    if time is None:
        noise_columns = [ILS_NOISE_LOC, ILS_NOISE_GS, VOR_NOISE, DME_NOISE]
        encoded.params[:, noise_columns] = -1.0  # every noise channel off
    signals = navigation_signals(encoded, np.array([t]), x[None, :], seed)
    info = signal_info(encoded)
    result = {
        "position": {"xe": position[0], "ye": position[1], "H": position[2]},
        "heading_deg": psi_deg,
        "time": t if time is not None else None,
        "seed": seed if time is not None else None,
        "aids": {},
    }
    for name in names:
        values = {}
        for sig in info[name]:
            v = signals[name][sig.name][0]
            values[sig.name] = bool(v) if sig.flag else float(v)
        result["aids"][name] = {
            "type": encoded.kinds[encoded.names.index(name)],
            "signals": values,
            "units": {s.name: s.units for s in info[name]},
        }
    return result, info


def _report(result: dict, info) -> str:
    p = result["position"]
    head = (
        f"aircraft at xe = {p['xe']:g} m, ye = {p['ye']:g} m, H = {p['H']:g} m, heading "
        f"{result['heading_deg']:g} deg"
    )
    if result["time"] is not None:
        head += f"; noise at t = {result['time']:g} s, seed {result['seed']}"
    else:
        head += "; no noise"
    lines = [head]
    for name, aid in result["aids"].items():
        lines += ["", f"{name} ({aid['type']})", f"  {'signal':16s} {'value':>14s}  {'unit':5s}"]
        for sig in info[name]:
            v = aid["signals"][sig.name]
            if sig.flag:
                text, unit, extra = ("yes" if v else "no"), "", ""
            else:
                text, unit = fixed(v, "14.6g"), sig.units
                extra = f"  ({fixed(math.degrees(v), '.4g')} deg)" if sig.units == "rad" else ""
            lines.append(f"  {sig.name:16s} {text:>14s}  {unit:5s}  {sig.description}{extra}")
    return "\n".join(lines)
