"""Running a scenario: preparation, integration in chunks, and the results.

`simulate(scenario)` trims the initial condition, encodes pilot inputs, wind and stop
conditions into arrays, and runs the compiled loop of kernel.py over all ensemble members at
once. Fixed-step methods run entirely compiled; scipy's adaptive methods (reference accuracy)
call the compiled derivative member by member.
"""

from __future__ import annotations

import copy
import json
import math
import time as wallclock
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from ..autopilot import kernels as autopilot_kernels
from ..errors import ExitStatus, FdcError, UsageError
from ..model.signals import DERIVATIVES, INPUTS, OUTPUTS, STATES, WIND, Signal
from ..seeds import member_seeds
from ..version import __version__
from . import kernel
from .disturbances import encode_turbulence, encode_wind
from .overrides import set_path
from .pilot_inputs import encode_inputs
from .scenario import ADAPTIVE, RECORD_GROUPS, Scenario
from .turbulence import stationary_initial_state, white_noise

EARTH_WIND = (
    Signal("WN", "m/s", "wind velocity toward the north (Earth axes, deterministic wind)"),
    Signal("WE", "m/s", "wind velocity toward the east (Earth axes, deterministic wind)"),
    Signal("WD", "m/s", "wind velocity downward (Earth axes, deterministic wind)"),
)
TURBULENCE = (
    Signal("ug", "m/s", "turbulence velocity along the X body axis"),
    Signal("vg", "m/s", "turbulence velocity along the Y body axis"),
    Signal("wg", "m/s", "turbulence velocity along the Z body axis"),
    Signal("ugdot", "m/s^2", "time derivative of ug"),
    Signal("vgdot", "m/s^2", "time derivative of vg"),
    Signal("wgdot", "m/s^2", "time derivative of wg"),
)
#: (signal, column of the kernel's signal vector) of every recordable group
GROUP_COLUMNS = {
    "states": [(s, kernel.SIG_STATES + j) for j, s in enumerate(STATES)],
    "inputs": [(s, kernel.SIG_INPUTS + j) for j, s in enumerate(INPUTS)],
    "wind": [(s, kernel.SIG_WIND + j) for j, s in enumerate(WIND)]
    + [(s, kernel.SIG_EARTH_WIND + j) for j, s in enumerate(EARTH_WIND)],
    "turbulence": [(s, kernel.SIG_TURBULENCE + j) for j, s in enumerate(TURBULENCE)],
    "derivatives": [(s, kernel.SIG_DERIVATIVES + j) for j, s in enumerate(DERIVATIVES)],
    "outputs": [(s, kernel.SIG_OUTPUTS + j) for j, s in enumerate(OUTPUTS)],
    "autopilot": [
        (Signal(name, unit, description), kernel.SIG_AUTOPILOT + j)
        for j, (name, unit, description) in enumerate(autopilot_kernels.SIGNALS)
    ],
}
THETA_GUARD = math.radians(85.0)


class SimulationInterrupted(FdcError):
    """Ctrl-C during a run; `results` holds what was computed (marked incomplete)."""

    exit_status = ExitStatus.INTERRUPTED

    def __init__(self, results):
        super().__init__("interrupted")
        self.results = results


@dataclass(frozen=True)
class StopCondition:
    """One row of the stop table: a state leaving a bound."""

    state: int
    kind: int
    limit: float
    message: str  # e.g. "airspeed V below 15 m/s"
    guard: bool  # a model-validity guard (run incomplete) or a user's stop condition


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
    navaids: object | None = None  # fdc_cli.navigation.signals.EncodedNavaids, with autopilot


def simulate(
    scenario: Scenario,
    *,
    base_dir: str | Path = ".",
    scenario_text: str = "",
    scenario_file: str = "",
    progress: Callable[[float], None] | None = None,
    aircraft=None,
):
    """Run a scenario and return its Results (see fdc_cli.simulation.results).

    base_dir: folder that relative paths in the scenario are relative to. progress: called
    with the fraction done between chunks. aircraft: a model (fdc_cli.model.Aircraft) to fly
    instead of loading the scenario's aircraft file. A run stopped by a model-validity guard
    returns results marked incomplete; Ctrl-C raises SimulationInterrupted carrying partial
    results.
    """
    base_dir = Path(base_dir)
    started = wallclock.perf_counter()
    if aircraft is None:
        from ..formats.aircraft_file import load_aircraft, resolve_relative

        aircraft = load_aircraft(resolve_relative(scenario.aircraft, base_dir))
    members = prepare_members(scenario, aircraft, base_dir, scenario_file)
    run = _Run(scenario, aircraft, members)
    interrupted = False
    integration_started = wallclock.perf_counter()
    try:
        if scenario.integrator.method in ADAPTIVE:
            run.integrate_adaptive(progress)
        else:
            run.integrate_fixed(progress)
    except KeyboardInterrupt:
        interrupted = True
    finished = wallclock.perf_counter()
    results = run.results(
        scenario_text=scenario_text, scenario_file=scenario_file,
        wall_time=finished - started, integration_time=finished - integration_started,
        interrupted=interrupted,
    )  # fmt: skip
    if scenario.navaids.root and "navigation" in scenario.record and "states" in results.groups:
        record_navigation(results, members, scenario)
    if interrupted:
        raise SimulationInterrupted(results)
    return results


def preload_kernels(aircraft) -> None:
    """Load the serial compiled kernels of a run (from numba's cache) without running one.

    Worker processes forked afterwards start with them in memory. The parallel integration
    kernel is left alone: loading it starts its thread pool, after which forking is unsafe.
    """
    import numba

    scenario = Scenario.model_validate(
        {"initial": {"state": {"V": 45.0}}, "time": {"duration": 0.01, "step": 0.01}}
    )
    run = _Run(scenario, aircraft, prepare_members(scenario, aircraft, Path(".")))
    common = (run.cfg, run.model, run.members_arrays, run.autopilot_arrays, run.noise)
    kernel.start_members.compile(
        tuple(numba.typeof(a) for a in (run.Y, *common, run.rec_cols, run.records))
    )


def record_navigation(results, members: list[Member], scenario: Scenario) -> None:
    """Add the groups navigation/<aid> of every navigation aid, evaluated on the states."""
    from ..model.signals import STATE_NAMES
    from ..navigation.signals import encode_navaids, navigation_signals, signal_info

    encoded = [encode_navaids(m.scenario.navaids, m.x0) for m in members]
    X = np.stack([results.groups["states"][name] for name in STATE_NAMES], axis=-1)
    single = results.members is None
    signals = navigation_signals(
        encoded[0] if single else encoded, results.time, X,
        members[0].seed if single else [m.seed for m in members],
        sample_time=scenario.time.step,
    )  # fmt: skip
    info = signal_info(encoded[0])
    for aid, values in signals.items():
        results.add_group(f"navigation/{aid}", values, info[aid])


# --- preparation -----------------------------------------------------------------------------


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
        try:
            members.append(Scenario.model_validate(data))
        except Exception as exc:
            raise UsageError(
                f"ensemble member {i}: the varied scenario is invalid: {exc}"
            ) from None
    return members, drawn


def initial_condition(scenario: Scenario, aircraft, base_dir: Path) -> tuple:
    """(x0, u0, trim dict, warnings) of a scenario's initial section."""
    from ..model.signals import INPUT_NAMES, STATE_NAMES

    initial = scenario.initial
    if initial.trim is not None:
        from ..analysis.trim import trim

        result = trim(aircraft, initial.trim.condition())
        return result.x.copy(), result.u.copy(), result.to_dict(), list(result.warnings)
    if initial.trim_file is not None:
        from ..formats.trim_file import read_trim

        point = read_trim(base_dir / initial.trim_file)
        info = {
            "state": dict(zip(STATE_NAMES, point.x)),
            "inputs": dict(zip(INPUT_NAMES, point.u)),
            "condition": point.condition or {},
            "file": point.path,
        }
        return np.asarray(point.x, float), np.asarray(point.u, float), info, point.warnings
    x = np.zeros(12)
    x[0] = 45.0
    u = np.array([0.0, 0.0, 0.0, 0.0, 1800.0, 20.0])
    for name, value in (initial.state or {}).items():
        x[STATE_NAMES.index(name)] = value
    for name, value in (initial.inputs or {}).items():
        u[INPUT_NAMES.index(name)] = value
    info = {
        "state": dict(zip(STATE_NAMES, x.tolist())),
        "inputs": dict(zip(INPUT_NAMES, u.tolist())),
        "condition": {"kind": "explicit state"},
    }
    return x, u, info, []


def prepare_members(scenario: Scenario, aircraft, base_dir: Path, source: str = "") -> list[Member]:
    scenarios, _ = member_scenarios(scenario)
    seeds = member_seeds(scenario.seed, len(scenarios))
    trims: dict[str, tuple] = {}
    encoded: dict[str, object] = {}
    members = []
    for member_scenario, seed in zip(scenarios, seeds):
        key = member_scenario.initial.model_dump_json()
        if key not in trims:
            trims[key] = initial_condition(member_scenario, aircraft, base_dir)
        x0, u0, trim_info, warnings = trims[key]
        inputs_key = member_scenario.inputs.model_dump_json()
        if inputs_key not in encoded:
            encoded[inputs_key] = encode_inputs(member_scenario.inputs, base_dir, source)
        inputs = encoded[inputs_key]
        wind, gusts = encode_wind(member_scenario.wind)
        rows = encode_turbulence(member_scenario.turbulence, float(x0[11]))
        member = Member(member_scenario, x0, u0, trim_info, inputs.pieces, inputs.table_time,
                        inputs.table_value, wind, gusts, rows, seed, list(warnings))  # fmt: skip
        if member_scenario.autopilot is not None:
            prepare_autopilot(member, aircraft)
        members.append(member)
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
    return members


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
            scenario.autopilot, member.x0, member.u0, member.navaids, aircraft=aircraft,
            trim_xdot=xdot0,
        )  # fmt: skip
    except ValueError as exc:
        raise UsageError(f"autopilot: {exc}") from None


def stop_conditions(scenario: Scenario, aircraft) -> list[StopCondition]:
    """Model-validity guards of the aircraft, then the scenario's own stop conditions."""
    env = aircraft.envelope
    below, above, absolute = kernel.STOP_BELOW, kernel.STOP_ABOVE, kernel.STOP_ABS_ABOVE
    deg = math.degrees
    rows = [
        StopCondition(
            0, below, env.airspeed_guard[0], f"airspeed V below {env.airspeed_guard[0]:g} m/s", True
        ),
        StopCondition(
            0, above, env.airspeed_guard[1], f"airspeed V above {env.airspeed_guard[1]:g} m/s", True
        ),
        StopCondition(
            1,
            below,
            env.alpha_guard[0],
            f"angle of attack below {deg(env.alpha_guard[0]):.3g}°",
            True,
        ),
        StopCondition(
            1,
            above,
            env.alpha_guard[1],
            f"angle of attack above {deg(env.alpha_guard[1]):.3g}° (no stall model)",
            True,
        ),
        StopCondition(
            2, below, env.beta_guard[0], f"sideslip below {deg(env.beta_guard[0]):.3g}°", True
        ),
        StopCondition(
            2, above, env.beta_guard[1], f"sideslip above {deg(env.beta_guard[1]):.3g}°", True
        ),
        StopCondition(
            7, absolute, THETA_GUARD, "|theta| above 85° (Euler-angle singularity at 90°)", True
        ),
        StopCondition(
            11,
            above,
            env.altitude_max,
            f"altitude above {env.altitude_max:g} m (troposphere model)",
            True,
        ),
    ]
    s = scenario.stop
    if s.altitude_below is not None:
        rows.append(
            StopCondition(
                11, below, s.altitude_below, f"altitude H below {s.altitude_below:g} m", False
            )
        )
    if s.altitude_above is not None:
        rows.append(
            StopCondition(
                11, above, s.altitude_above, f"altitude H above {s.altitude_above:g} m", False
            )
        )
    if s.airspeed_outside is not None:
        low, high = s.airspeed_outside
        rows.append(StopCondition(0, below, low, f"airspeed V below {low:g} m/s", False))
        rows.append(StopCondition(0, above, high, f"airspeed V above {high:g} m/s", False))
    if s.theta_abs_above_deg is not None:
        rows.append(
            StopCondition(
                7,
                absolute,
                math.radians(s.theta_abs_above_deg),
                f"|theta| above {s.theta_abs_above_deg:g}°",
                False,
            )
        )
    if s.phi_abs_above_deg is not None:
        rows.append(
            StopCondition(
                8,
                absolute,
                math.radians(s.phi_abs_above_deg),
                f"|phi| above {s.phi_abs_above_deg:g}°",
                False,
            )
        )
    return rows


# --- the run ---------------------------------------------------------------------------------


class _Run:
    """Arrays of one run and the two ways of integrating them."""

    def __init__(self, scenario: Scenario, aircraft, members: list[Member]):
        self.scenario, self.aircraft, self.members = scenario, aircraft, members
        t = scenario.time
        self.h, self.n_steps, self.every = t.step, t.steps, t.record_every
        self.n_records = self.n_steps // self.every + 1
        self.linear = scenario.model == "linear"
        turbulent = scenario.turbulence is not None
        excluded = {"outputs"} if self.linear else set()  # undefined for the linear model
        if not turbulent:
            excluded.add("turbulence")
        self.autopilot = scenario.autopilot is not None
        if not self.autopilot:
            excluded.add("autopilot")
        self.groups = [g for g in RECORD_GROUPS if g in scenario.record and g not in excluded]
        self.columns = [(g, s, c) for g in self.groups for s, c in GROUP_COLUMNS[g]]
        self.rec_cols = np.array([c for _, _, c in self.columns], dtype=np.int64)
        n = len(members)
        gusts = members[0].gusts
        self.X0 = np.array([m.x0 for m in members])
        self.U0 = np.array([m.u0 for m in members])
        wind = np.array([m.wind for m in members]).reshape(n, -1, members[0].wind.shape[1])
        turbulence_rows = np.array([m.turbulence for m in members])
        self.noise = self._noise() if turbulent else np.zeros((n, 1, 3))
        self.members_arrays = (
            self.X0, self.U0, np.ascontiguousarray(np.array([m.pieces for m in members])),
            members[0].table_time, members[0].table_value, wind, turbulence_rows,
            self._linear_models() if self.linear else np.zeros((n, 12, 25)),
        )  # fmt: skip
        self.autopilot_arrays = self._autopilot_arrays() if self.autopilot else None
        self.model = (aircraft._prm, aircraft._table)
        # combined state: aircraft, ground distance, gust distances, turbulence filters
        filters = [
            stationary_initial_state(
                rows, m.x0[0], np.random.default_rng(m.seed), self.noise_intensity
            )
            if turbulent and scenario.turbulence.stationary_start
            else np.zeros(int(rows[:, 0].sum()))
            for m, rows in zip(members, turbulence_rows)
        ]
        # the autopilot's continuous states follow (an empty block without it)
        self.Y = np.array(
            [
                np.concatenate([m.x0, np.zeros(1 + gusts), f, self._autopilot_y0(m)])
                for m, f in zip(members, filters)
            ]
        )
        method = 0 if scenario.integrator.method in ADAPTIVE else kernel.METHODS[
            scenario.integrator.method]  # fmt: skip
        self.cfg = np.zeros(kernel.CFG_SIZE, dtype=np.int64)
        self.cfg[kernel.CFG_MODEL] = int(self.linear)
        self.cfg[kernel.CFG_METHOD] = method
        self.cfg[kernel.CFG_EVERY] = self.every
        self.cfg[kernel.CFG_WIND] = int(wind.size > 0)
        self.cfg[kernel.CFG_GUSTS] = gusts
        self.cfg[kernel.CFG_TURBULENCE] = int(turbulent)
        self.cfg[kernel.CFG_NOISE_EVERY] = self.noise_every if turbulent else self.n_steps + 1
        n_ap = len(self._autopilot_y0(members[0]))
        self.cfg[kernel.CFG_AP_OFFSET] = self.Y.shape[1] - n_ap
        self.cfg[kernel.CFG_NAVAIDS] = self.autopilot_arrays[2].shape[1] if self.autopilot else 0
        self.stops = stop_conditions(scenario, aircraft)
        self.stop_table = np.array(
            [[s.state, s.kind, s.limit, i + 2] for i, s in enumerate(self.stops)], dtype=float
        ).reshape(-1, 4)
        self.status = np.zeros((n, 3), dtype=np.int64)
        self.history = np.zeros((n, 3, self.Y.shape[1]))
        self.records = np.full((n, self.n_records, len(self.rec_cols)), np.nan)
        self.steps_done = 0

    @staticmethod
    def _autopilot_y0(member: Member) -> np.ndarray:
        return np.zeros(0) if member.autopilot is None else member.autopilot.y0

    def _autopilot_arrays(self) -> tuple:
        """(ap_prm, ap_disc, nav_prm, nav_noise, nav_dt, nav_count) stacked per member: the
        autopilot's parameters (padded to the longest) and discrete state (updated in place by
        the loop), and the navaids it reads with their noise, identical to the noise of the
        recorded navigation signals (same seed and sample time)."""
        from ..navigation.layout import N_PARAMS
        from ..navigation.signals import noise_sequences

        n = len(self.members)
        encoded = [m.autopilot for m in self.members]
        width = max(len(e.params) for e in encoded)
        ap_prm = np.zeros((n, width))
        for i, e in enumerate(encoded):
            ap_prm[i, : len(e.params)] = e.params
        ap_disc = np.array([e.discrete for e in encoded])
        nav_prm = np.array([m.navaids.params for m in self.members]).reshape(n, -1, N_PARAMS)
        duration = self.scenario.time.duration
        tables = [
            noise_sequences(m.navaids, m.seed, duration, sample_time=self.h) for m in self.members
        ]
        samples = max(t.values.shape[1] for t in tables)
        channels = tables[0].values.shape[0]
        nav_noise = np.zeros((n, channels, samples))
        for i, t in enumerate(tables):
            nav_noise[i, :, : t.values.shape[1]] = t.values
        nav_dt = np.array([t.dt for t in tables]).reshape(n, channels)
        nav_count = np.array([t.count for t in tables], dtype=np.int64).reshape(n, channels)
        return ap_prm, ap_disc, nav_prm, nav_noise, nav_dt, nav_count

    def mode_changes(self) -> list[list[dict]]:
        """The autopilot's mode-change log of every member (from its discrete state)."""
        from ..autopilot.layout import ASYM_NAMES, D_LOG, D_LOG_COUNT, LOG_WIDTH, SYM_NAMES

        disc = self.autopilot_arrays[1]
        logs = []
        for i in range(len(self.members)):
            rows = disc[i, D_LOG : D_LOG + int(disc[i, D_LOG_COUNT]) * LOG_WIDTH]
            logs.append(
                [
                    {
                        "time": float(r[0]),
                        "symmetric": _mode_label(SYM_NAMES[int(r[1])], r[2]),
                        "asymmetric": _mode_label(ASYM_NAMES[int(r[3])], r[4]),
                    }
                    for r in rows.reshape(-1, LOG_WIDTH)
                ]
            )
        return logs

    def _noise(self) -> np.ndarray:
        """White-noise samples (N, n_samples, 3) of every member, from its own seed."""
        section = self.scenario.turbulence
        if section.fdc_noise:
            self.noise_every = 1  # FDC: a new sample every solver step
        else:
            sample = section.noise_sample_time or self.h
            self.noise_every = round(sample / self.h)
        samples = self.n_steps // self.noise_every + 2
        dt = self.noise_every * self.h
        # the intensity of the held noise: 1 (unit white noise), or dt for FDC's variance 1
        self.noise_intensity = dt if section.fdc_noise else 1.0
        return np.array([white_noise(m.seed, samples, dt, section.fdc_noise) for m in self.members])

    def _linear_models(self) -> np.ndarray:
        from ..analysis.linearize import linearize

        lin = np.zeros((len(self.members), 12, 25))
        cache: dict[bytes, np.ndarray] = {}
        for i, m in enumerate(self.members):
            key = m.x0.tobytes() + m.u0.tobytes()
            if key not in cache:
                model = linearize(self.aircraft, m.x0, m.u0)
                block = np.zeros((12, 25))
                block[:, 0] = self.aircraft.derivatives(m.x0, m.u0)
                block[:, 1:13] = model.A
                block[:, 13:25] = model.B
                cache[key] = block
            lin[i] = cache[key]
        return lin

    def integrate_fixed(self, progress) -> None:
        common = (self.cfg, self.model, self.members_arrays, self.autopilot_arrays, self.noise)
        kernel.start_members(self.Y, *common, self.rec_cols, self.records)
        chunk = max(1, min(self.n_steps, 200_000 // max(1, len(self.members))))
        k = 0
        while k < self.n_steps:
            k_end = min(self.n_steps, k + chunk)
            kernel.run_chunk(k, k_end, self.h, self.Y, *common, self.stop_table, self.status,
                             self.history, self.rec_cols, self.records)  # fmt: skip
            k = k_end
            self.steps_done = k
            if progress is not None:
                progress(k / self.n_steps)
            if np.all(self.status[:, 0] != 0):
                break

    def integrate_adaptive(self, progress) -> None:
        from scipy.integrate import solve_ivp

        times = np.arange(self.n_records) * self.every * self.h
        noise_dt = self.cfg[kernel.CFG_NOISE_EVERY] * self.h
        method = self.scenario.integrator.method
        for i in range(len(self.members)):
            member = kernel._member(self.members_arrays, i)
            noise = self.noise[i]

            def at(t, noise=noise):
                return noise[min(int(t / noise_dt + 1e-9), len(noise) - 1)]

            def rhs(t, y, member=member, at=at):
                return kernel.derivative_one(t, y, self.cfg, self.model, member, None, 0, at(t))

            solution = solve_ivp(
                rhs, (0.0, times[-1]), self.Y[i].copy(), t_eval=times,
                method="LSODA" if method == "lsoda" else method.upper(),
                rtol=self.scenario.integrator.rtol, atol=self.scenario.integrator.atol,
                events=[_event(s) for s in self.stops],
                # held noise: the solver must not step over a sample
                max_step=noise_dt if self.scenario.turbulence else np.inf,
            )  # fmt: skip
            for row, t in enumerate(solution.t):
                sig = kernel.signals_one(
                    t, solution.y[:, row], self.cfg, self.model, member, None, 0, at(t)
                )
                self.records[i, row] = sig[self.rec_cols]
            self.Y[i] = solution.y[:, -1]
            stopped = [j for j, ev in enumerate(solution.t_events) if len(ev)]
            if stopped:
                j = stopped[0]
                self.status[i, 0] = j + 2
                self.status[i, 1] = round(solution.t_events[j][0] / self.h)
            elif solution.status != 0 or not np.all(np.isfinite(solution.y)):
                self.status[i, 0] = kernel.NOT_FINITE
                self.status[i, 1] = round(solution.t[-1] / self.h)
            if progress is not None:
                progress((i + 1) / len(self.members))
        self.steps_done = self.n_steps

    # --- results -----------------------------------------------------------------------------

    def _reason(self, code: int) -> tuple[str, bool]:
        if code == kernel.NOT_FINITE:
            return "a state became infinite or NaN", True
        stop = self.stops[code - 2]
        return stop.message, stop.guard

    def results(
        self,
        *,
        scenario_text: str,
        scenario_file: str,
        wall_time: float,
        integration_time: float,
        interrupted: bool,
    ):
        from .results import Results

        n = len(self.members)
        member_reasons, member_times, guard_stop = [], [], False
        for i in range(n):
            code, step = int(self.status[i, 0]), int(self.status[i, 1])
            if code == 0:
                member_reasons.append("interrupted" if interrupted else "completed")
                member_times.append(self.steps_done * self.h)
                continue
            message, guard = self._reason(code)
            guard_stop |= guard
            kind = "model validity" if guard else "stop condition"
            member_reasons.append(f"{kind}: {message} at t = {step * self.h:.6g} s")
            member_times.append(step * self.h)
        records = self.records
        time = np.arange(self.n_records) * self.every * self.h
        if n == 1:
            # a single run ends at its last recorded sample
            last = int(
                min(self.status[0, 1] if self.status[0, 0] else self.steps_done, self.n_steps)
                // self.every
            )
            records, time = records[:, : last + 1], time[: last + 1]
            stop_reason = member_reasons[0]
        else:
            stopped = [r for r in member_reasons if r not in ("completed", "interrupted")]
            stop_reason = "interrupted" if interrupted else "completed"
            if stopped:
                stop_reason = f"{len(stopped)} of {n} members stopped early; first: {stopped[0]}"
        groups, units, descriptions = {}, {}, {}
        for column, (group, signal, _) in enumerate(self.columns):
            data = records[:, :, column]
            groups.setdefault(group, {})[signal.name] = data[0].copy() if n == 1 else data.copy()
            units.setdefault(group, {})[signal.name] = signal.units
            descriptions.setdefault(group, {})[signal.name] = signal.description
        scenario = self.scenario
        import hashlib

        metadata = {
            "fdc_version": __version__,
            "scenario_file": scenario_file,
            "scenario_text": scenario_text or scenario.model_dump_json(indent=2),
            "scenario_sha256": hashlib.sha256(
                (scenario_text or scenario.model_dump_json()).encode()
            ).hexdigest(),
            "aircraft": self.aircraft.name,
            "aircraft_file": self.aircraft.file or "",
            "aircraft_sha256": self.aircraft.file_sha256 or "",
            "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "seed": scenario.seed,
            "model": scenario.model,
            "integrator": scenario.integrator.method,
            "step": self.h,
            "output_interval": self.every * self.h,
            "duration": scenario.time.duration,
            "simulated_time": float(max(member_times)),
            "steps": round(max(member_times) / self.h),
            "member_steps": round(sum(member_times) / self.h),
            "wall_time": wall_time,
            "integration_time": integration_time,
            "complete": not (guard_stop or interrupted),
            "stop_reason": stop_reason,
            "warnings": json.dumps(sorted({w for m in self.members for w in m.warnings})),
        }
        if self.autopilot:
            logs = self.mode_changes()
            metadata["autopilot_mode_changes"] = json.dumps(logs[0] if n == 1 else logs)
            metadata["autopilot_actuators"] = self.members[0].autopilot.actuator_set
            metadata["autopilot_states"] = json.dumps(list(self.members[0].autopilot.state_names))
        if n > 1:
            metadata["member_stop_reason"] = member_reasons
            metadata["member_stop_time"] = np.array(member_times)
            metadata["member_seed"] = np.array([m.seed for m in self.members], dtype=np.int64)
        return Results(
            time=time,
            members=None if n == 1 else n,
            groups=groups,
            units=units,
            descriptions=descriptions,
            trim=self.members[0].trim,
            metadata=metadata,
        )


def _mode_label(mode: str, phase: float) -> str:
    """'GS armed', 'ALS captured', 'PAH': a mode with its phase where it has one."""
    phases = {"ALS": ("climbing", "captured"), "GS": ("armed", "coupled"),
              "NAV": ("armed", "coupled"), "LOC": ("armed", "coupled")}  # fmt: skip
    return f"{mode} {phases[mode][int(phase != 0)]}" if mode in phases else mode


def _event(stop: StopCondition):
    """A terminal solve_ivp event for a stop condition (zero crossing of the bound)."""

    def crossing(t, y):
        value = y[stop.state]
        if stop.kind == kernel.STOP_ABS_ABOVE:
            return stop.limit - abs(value)
        return value - stop.limit if stop.kind == kernel.STOP_BELOW else stop.limit - value

    crossing.terminal = True
    crossing.direction = -1
    return crossing
