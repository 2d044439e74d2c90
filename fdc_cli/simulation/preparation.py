"""Preparing a run: the scenario of every ensemble member, its initial condition, and its
pilot inputs, wind, turbulence and autopilot encoded as arrays (all SI)."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np

from ..errors import UsageError
from ..model.signals import STATE_NAMES
from ..seeds import member_seeds
from .disturbances import encode_turbulence, encode_wind
from .overrides import set_path
from .pilot_inputs import encode_inputs
from .resources import Resources
from .scenario import Scenario, check_initial_altitude, invalid_member


@dataclass
class Member:
    """One ensemble member, prepared: trim, inputs, wind (all SI)."""

    scenario: Scenario
    x0: np.ndarray
    u0: np.ndarray
    trim: dict
    pieces: np.ndarray
    table_time: np.ndarray
    table_value: np.ndarray
    wind: np.ndarray  # wind component table (wind.py)
    gusts: int
    turbulence: np.ndarray  # filter rows (turbulence.py)
    seed: int
    warnings: list[str] = field(default_factory=list)
    autopilot: object | None = None  # fdc_cli.autopilot.EncodedAutopilot (prepare_autopilot)
    navaids: object | None = None  # fdc_cli.navigation.signals.EncodedNavaids (autopilot, blocks)
    control: object | None = None  # fdc_cli.control.encode.EncodedControl (prepare_control)


def member_scenarios(scenario: Scenario) -> tuple[list[Scenario], dict[str, np.ndarray]]:
    """The scenario of every ensemble member, and the values drawn per varied path."""
    ensemble = scenario.ensemble
    if ensemble is None:
        return [scenario], {}
    rng = np.random.default_rng(scenario.seed)
    drawn = {}
    for item in ensemble.vary:
        if item.values is not None:
            drawn[item.path] = np.asarray(item.values, dtype=float)
        elif item.normal is not None:
            drawn[item.path] = rng.normal(item.normal[0], item.normal[1], ensemble.members)
        else:
            drawn[item.path] = rng.uniform(item.uniform[0], item.uniform[1], ensemble.members)
    if not drawn:
        return [scenario] * ensemble.members, drawn
    base = scenario.model_dump(exclude_none=True, exclude={"ensemble"})
    members = []
    for i in range(ensemble.members):
        data = copy.deepcopy(base)
        for path, values in drawn.items():
            try:
                set_path(data, path, float(values[i]))
            except ValueError as exc:
                raise UsageError(f"ensemble.vary: {exc}") from None
        why = invalid_member(data)
        if why:
            values = ", ".join(f"{path} = {drawn[path][i]:.6g}" for path in drawn)
            raise UsageError(f"ensemble member {i} ({values}) {why}")
        members.append(Scenario.model_validate(data))
    return members, drawn


def initial_condition(scenario: Scenario, resources: Resources) -> tuple:
    """(x0, u0, trim dict, warnings) of a scenario's initial section."""
    initial = scenario.initial
    if initial.trim is not None:
        from ..analysis.trim import trim

        result = trim(resources.aircraft, initial.trim.condition())
        return result.x.copy(), result.u.copy(), result.to_dict(), list(result.warnings)
    if initial.trim_file is not None:
        from ..analysis.trim import equilibrium_residual, not_equilibrium

        point = resources.trim_point(initial.trim_file)
        aircraft = resources.aircraft
        names = (tuple(point.info.get("state", ())), tuple(point.info.get("inputs", ())))
        if names != (aircraft.state_names, aircraft.input_names):
            raise UsageError(
                f"initial.trim_file {initial.trim_file}: its states and inputs "
                f"({', '.join(names[0])}; {', '.join(names[1])}) are not those of "
                f"{aircraft.name} ({', '.join(aircraft.state_names)}; "
                f"{', '.join(aircraft.input_names)})"
            )
        warnings = list(point.warnings)
        residual = equilibrium_residual(resources.aircraft, point.x, point.u)
        warning = not_equilibrium(residual, "the run starts from a non-steady point")
        if warning:
            warnings.append(f"initial.trim_file {initial.trim_file}: {warning}")
        return point.x.copy(), point.u.copy(), point.info, warnings
    return explicit_condition(initial, resources.aircraft)


def explicit_condition(initial, aircraft) -> tuple:
    """(x0, u0, info, warnings) of an explicit initial state: the names given, the aircraft's
    nominal airspeed and inputs for what they leave out, 0 for the other states, an engine's
    own states in equilibrium with the inputs."""
    states, inputs = aircraft.state_names, aircraft.input_names
    for given, names, what in (
        (initial.state, states, "state"),
        (initial.inputs, inputs, "inputs"),
    ):
        unknown = sorted(set(given or {}) - set(names))
        if unknown:
            raise UsageError(
                f"initial.{what}: {aircraft.name} has no {what} {', '.join(unknown)} "
                f"(its {what}: {', '.join(names)})"
            )
    x = np.zeros(len(states))
    x[0] = aircraft.nominal.airspeed
    u = aircraft.nominal.input_vector()
    for name, value in (initial.inputs or {}).items():
        u[inputs.index(name)] = value
    x[12:] = aircraft.steady_engine_states(u[None, :])[0]
    for name, value in (initial.state or {}).items():
        x[states.index(name)] = value
    info = {
        "state": dict(zip(states, x.tolist())),
        "inputs": dict(zip(inputs, u.tolist())),
        "condition": {"kind": "explicit state"},
    }
    return x, u, info, []


def _check_altitude(x0: np.ndarray, scenario: Scenario) -> None:
    """UsageError when the initial state (of a trim file, say) starts below the ground or
    outside the atmosphere model."""
    wrong = check_initial_altitude(float(x0[STATE_NAMES.index("H")]), scenario.stop.ground)
    if wrong:
        raise UsageError(f"initial: {wrong}")


def prepare_members(scenario: Scenario, resources: Resources) -> list[Member]:
    """Every ensemble member, prepared; members must share the structure of their arrays."""
    scenarios, _ = member_scenarios(scenario)
    seeds = member_seeds(scenario.seed, len(scenarios))
    trims: dict[str, tuple] = {}
    encoded: dict[str, object] = {}
    controls: dict[tuple, object] = {}
    members = []
    for member_scenario, seed in zip(scenarios, seeds):
        key = member_scenario.initial.model_dump_json()
        if key not in trims:
            trims[key] = initial_condition(member_scenario, resources)
            _check_altitude(trims[key][0], member_scenario)
        x0, u0, trim_info, warnings = trims[key]
        inputs_key = member_scenario.inputs.model_dump_json()
        if inputs_key not in encoded:
            encoded[inputs_key] = encode_inputs(
                member_scenario.inputs,
                resources.input_tables,
                resources.aircraft.input_names,
                resources.aircraft.name,
            )
        inputs = encoded[inputs_key]
        wind, gusts = encode_wind(member_scenario.wind)
        rows = encode_turbulence(member_scenario.turbulence, float(x0[11]))
        member = Member(
            member_scenario,
            x0,
            u0,
            trim_info,
            inputs.pieces,
            inputs.table_time,
            inputs.table_value,
            wind,
            gusts,
            rows,
            seed,
            list(warnings),
        )
        if member_scenario.autopilot is not None:
            prepare_autopilot(member, resources.aircraft)
        if member_scenario.control is not None:
            prepare_control(member, resources.aircraft, controls)
        members.append(member)
    _check_shared_structure(members)
    return members


def _check_shared_structure(members: list[Member]) -> None:
    if len({(m.wind.shape, m.gusts) for m in members}) > 1:
        raise UsageError("ensemble members must share the structure of their wind components")
    shapes = {m.pieces.shape for m in members}
    tables = {(m.table_time.tobytes(), m.table_value.tobytes()) for m in members}
    if len(shapes) > 1 or len(tables) > 1:
        raise UsageError("ensemble members must share the structure of their inputs and tables")
    if members[0].autopilot is not None:
        layouts = {(m.autopilot.state_names, m.navaids.params.shape) for m in members}
        if len(layouts) > 1:
            raise UsageError(
                "ensemble members must share the structure of their autopilot and navaids"
            )
    if members[0].control is not None:
        shapes = {
            (m.control.state_names, m.control.disc.shape, m.control.params.shape,
             m.control.ref_pieces.shape, m.control.ref_time.tobytes())
            for m in members
        }  # fmt: skip
        if len(shapes) > 1:
            raise UsageError("ensemble members must share the structure of their controller")


def initial_signals(aircraft, x0: np.ndarray, u0: np.ndarray) -> dict[str, float]:
    """Every aircraft signal's value at (x0, u0) in still air: states, inputs, derivatives,
    outputs, time and wind (zero)."""
    from ..model.signals import WIND_NAMES

    values = {"t": 0.0, **dict.fromkeys(WIND_NAMES, 0.0)}
    values.update(aircraft.outputs(x0, u0))
    rates = np.asarray(aircraft.derivatives(x0, u0), float)
    values.update(zip(aircraft.derivative_names, rates))
    values.update(zip(aircraft.input_names, u0))
    values.update(zip(aircraft.state_names, x0))
    return {name: float(v) for name, v in values.items()}


def prepare_control(member: Member, aircraft, cache: dict | None = None) -> None:
    """Encode the member's control section about its initial condition. Members with the
    same section and initial condition share one encoding (`cache`); the seed enters only
    through the noise blocks, so it is part of the key only for sections that have one."""
    from ..control.encode import encode_control
    from ..control.graph import aircraft_problems, reads_navigation
    from ..navigation.signals import encode_navaids

    scenario = member.scenario
    section = scenario.control
    problems = aircraft_problems(section, aircraft)
    if problems:
        raise UsageError(
            "; ".join(f"control.{'.'.join(map(str, loc))}: {m}" for loc, m in problems)
        )
    aids = scenario.navaids.types()
    if reads_navigation(section) and member.navaids is None:  # placed as for the autopilot
        member.navaids = encode_navaids(scenario.navaids, member.x0)
    noisy = any(block.type == "noise" for block in section.blocks.values())
    key = (section.model_dump_json(), scenario.time.step, member.x0.tobytes(),
           member.u0.tobytes(), member.seed if noisy else None)  # fmt: skip
    if cache is not None and key in cache:
        member.control = cache[key]
        return
    signals = initial_signals(aircraft, member.x0, member.u0)
    member.control = encode_control(section, signals, scenario.time.step, member.seed, aids)
    if cache is not None:
        cache[key] = member.control


def prepare_autopilot(member: Member, aircraft) -> None:
    """Encode the member's autopilot section about its initial condition (and its navaids,
    positioned from the same initial state, which the autopilot's radio modes read)."""
    from ..autopilot import encode_autopilot
    from ..navigation.signals import encode_navaids

    scenario = member.scenario
    member.navaids = encode_navaids(scenario.navaids, member.x0)
    xdot0 = np.asarray(aircraft.derivatives(member.x0, member.u0), dtype=float)
    try:
        member.autopilot = encode_autopilot(
            scenario.autopilot,
            member.x0,
            member.u0,
            member.navaids,
            aircraft=aircraft,
            trim_xdot=xdot0,
        )
    except ValueError as exc:
        raise UsageError(f"autopilot: {exc}") from None
