"""A prepared run: every array the compiled loop needs, laid out, built once.

    run = PreparedRun(scenario, resources)     # trims, encodes, lays out the state vector
    integrators.integrate_fixed(run)           # or advance(run, k_end) step by step
    results = assembly.assemble_results(run, ...)

The run owns its state (`state`, (N, ny)), the recording buffer and the per-member status;
`derivative(i, t, y)` evaluates the compiled state derivative of member i (closed-loop
linearisation, adaptive integrators).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import UsageError
from ..layout import Layout
from ..model._jit import kernel_array
from ..model.signals import Signal
from ..model.thrust_equations import compiled_equations
from . import kernel, pointwise
from .fixed_step import EULER, METHODS
from .layout import N_SIGNALS, check_aircraft, group_columns, state_layout, state_names
from .preparation import Member, prepare_members
from .recording import recorded_groups
from .resources import Resources
from .scenario import ADAPTIVE, RECORD_GROUPS, Scenario
from .stops import FIRST_CODE, StopCondition, stop_conditions, stop_table
from .turbulence import stationary_initial_state, white_noise


@dataclass(frozen=True)
class Column:
    """One recorded signal: its group, the signal (name, units, description) and its column
    in the kernel's signal vector."""

    group: str
    signal: Signal
    index: int


class PreparedRun:
    """The arrays, layouts and configuration of one run of a scenario (all members)."""

    def __init__(self, scenario: Scenario, resources: Resources, signals: Iterable[str] = ()):
        """signals: more signal names the caller will look up (campaign metrics: a large
        ensemble without `record` records their groups, recording.recorded_groups)."""
        self.scenario, self.aircraft = scenario, resources.aircraft
        check_aircraft(self.aircraft)
        self.jet = self.aircraft.propulsion.type != "piston-dpt"
        if self.jet:
            _check_jet_scenario(scenario, self.aircraft)
        self.members: list[Member] = prepare_members(scenario, resources)
        t = scenario.time
        self.h, self.n_steps, self.every = t.step, t.steps, t.record_every
        self.n_records = self.n_steps // self.every + 1
        self.linear = scenario.model == "linear"
        self.turbulent = scenario.turbulence is not None
        self.has_autopilot = scenario.autopilot is not None
        self.has_control = scenario.control is not None
        self.record = recorded_groups(scenario, signals)
        self.columns = self._columns()
        self.rec_cols = np.array([c.index for c in self.columns], dtype=np.int64)
        self.noise_every, self.noise_intensity = self._noise_sampling()
        self.noise = self._noise() if self.turbulent else np.zeros((len(self.members), 1, 3))
        self.ensemble = self._ensemble_arrays()
        self.autopilot = self._autopilot_arrays() if self.has_autopilot else None
        self.control = self._control_arrays() if self.has_control else None
        self.model = self.aircraft.arrays
        self.layout = self._state_layout()
        self.state = self._initial_state()
        self.config = self._config()
        self.stops: list[StopCondition] = stop_conditions(scenario.stop, self.aircraft.envelope)
        self.stop_table = stop_table(self.stops)
        n, ny = self.state.shape
        self.status = np.zeros((n, kernel.STATUS.size), dtype=np.int64)
        self.history = np.zeros((n, 3, ny))
        self.records = np.full((n, self.n_records, len(self.rec_cols)), np.nan)
        self.steps_done = 0
        self.sink_time = 0.0  # [s] spent handing samples to a sink during the integration

    # --- layout ------------------------------------------------------------------------------

    @property
    def groups(self) -> list[str]:
        """The recorded groups, in file order."""
        return list(dict.fromkeys(c.group for c in self.columns))

    def _columns(self) -> list[Column]:
        groups = [g for g in RECORD_GROUPS if g in self.record]
        # the aircraft's own descriptions of its states and inputs (its data file's)
        own = {s.name: s for s in (*self.aircraft.states, *self.aircraft.inputs)}
        columns = [
            Column(g, own.get(s.name, s) if g in ("states", "inputs") else s, c)
            for g in groups
            for s, c in group_columns(g, self.aircraft)
        ]
        if "control" in self.record:
            columns += [
                Column("control", signal, N_SIGNALS + k)
                for k, signal in enumerate(self._control_signals())
            ]
        return columns

    def _control_signals(self) -> list[Signal]:
        """The recorded control signals (kernels.control_signals order)."""
        encoded = self.members[0].control
        from ..control.encode import descriptions

        described = descriptions(self.scenario.control)
        return [Signal(n, u, described.get(n, "")) for n, u in encoded.recorded()]

    def _state_layout(self) -> Layout:
        first = self.members[0]
        filters = int(first.turbulence[:, 0].sum())
        autopilot = 0 if first.autopilot is None else len(first.autopilot.y0)
        control = 0 if first.control is None else len(first.control.y0)
        return state_layout(first.gusts, filters, autopilot, control, self._engine_states)

    @property
    def _engine_states(self) -> int:
        """The number of the engine's own states (after the rigid body's twelve)."""
        return len(self.aircraft.states) - kernel.N_AIRCRAFT

    @property
    def state_names(self) -> tuple[str, ...]:
        """A name for every element of a member's state vector."""
        first = self.members[0]
        autopilot = () if first.autopilot is None else tuple(first.autopilot.state_names)
        control = () if first.control is None else first.control.state_names
        engine = self.aircraft.state_names[kernel.N_AIRCRAFT :]
        return state_names(self.layout, autopilot, control, engine)

    def _config(self) -> kernel.LoopConfig:
        method = self.scenario.integrator.method
        model = kernel.MODEL_JET if self.jet else kernel.MODEL_NONLINEAR
        return kernel.LoopConfig(
            model=kernel.MODEL_LINEAR if self.linear else model,
            method=EULER if method in ADAPTIVE else METHODS[method],
            record_every=self.every,
            wind=int(self.ensemble.wind.size > 0),
            gusts=self.layout["gusts"].size,
            turbulence=int(self.turbulent),
            turbulence_offset=self.layout.offset("turbulence"),
            noise_every=self.noise_every,
            autopilot_offset=self.layout.offset("autopilot"),
            navaids=self.autopilot.nav_prm.shape[1] if self.autopilot is not None else 0,
            control_offset=self.layout.offset("control"),
            control_bus=self.members[0].control.bus_size if self.has_control else 0,
            control_signals=len(self._control_signals()) if self.has_control else 0,
            engine_offset=self.layout.offset("engine"),
            engine_states=self._engine_states,
            equations=compiled_equations() if model == kernel.MODEL_JET else 0,
        )

    # --- arrays ------------------------------------------------------------------------------

    def _ensemble_arrays(self) -> kernel.EnsembleArrays:
        members, n = self.members, len(self.members)
        wind = np.array([m.wind for m in members]).reshape(n, -1, members[0].wind.shape[1])
        linear = (
            self._linear_models()
            if self.linear
            else np.zeros((n, kernel.N_AIRCRAFT, kernel.LINEAR_ROW.size))
        )
        u0 = np.zeros((n, kernel.N_INPUTS))  # the aircraft's inputs from the first place
        u0[:, : len(members[0].u0)] = [m.u0 for m in members]
        return kernel.EnsembleArrays(
            x0=np.array([m.x0 for m in members]),
            u0=u0,
            pieces=np.ascontiguousarray(np.array([m.pieces for m in members])),
            table_time=members[0].table_time,
            table_value=members[0].table_value,
            wind=wind,
            turbulence=np.array([m.turbulence for m in members]),
            linear=linear,
            command=np.zeros((n, kernel.N_INPUTS)),
        )

    def _initial_state(self) -> np.ndarray:
        """(N, ny): the trim state (the rigid body's), zero distances, the turbulence
        filters (stationary or zero), the autopilot's and control laws' initial states, the
        engine's own states of the trim."""
        stationary = self.turbulent and self.scenario.turbulence.stationary_start
        rows = []
        for m, filters in zip(self.members, self.ensemble.turbulence):
            if stationary:
                rng = np.random.default_rng(m.seed)
                f = stationary_initial_state(filters, m.x0[0], rng, self.noise_intensity)
            else:
                f = np.zeros(self.layout["turbulence"].size)
            distances = np.zeros(self.layout["ground"].size + self.layout["gusts"].size)
            autopilot = np.zeros(0) if m.autopilot is None else m.autopilot.y0
            control = np.zeros(0) if m.control is None else m.control.y0
            rigid, engine = m.x0[: kernel.N_AIRCRAFT], m.x0[kernel.N_AIRCRAFT :]
            rows.append(np.concatenate([rigid, distances, f, autopilot, control, engine]))
        state = np.array(rows)
        assert state.shape[1] == self.layout.size
        return state

    def _autopilot_arrays(self):
        """The members' autopilots as fdc_cli.autopilot.AutopilotArrays, with the navaids they
        read and their noise, identical to the noise of the recorded navigation signals (same
        seed and sample time)."""
        from ..autopilot import stack_autopilots

        encoded = [m.autopilot for m in self.members]
        return stack_autopilots(encoded, [m.navaids for m in self.members], self.nav_noise)

    @cached_property
    def nav_noise(self) -> list:
        """The noise tables of the members' navaids (shared by the autopilot and the control
        blocks), identical to the noise of the recorded navigation signals (same seed and
        sample time)."""
        from ..navigation.signals import noise_sequences

        duration = self.scenario.time.duration
        return [
            noise_sequences(m.navaids, m.seed, duration, sample_time=self.h) for m in self.members
        ]

    def _control_arrays(self):
        from ..control.arrays import stack_controls

        encoded = [m.control for m in self.members]
        if not encoded[0].aids:
            return stack_controls(encoded)
        return stack_controls(encoded, [m.navaids for m in self.members], self.nav_noise)

    def _noise_sampling(self) -> tuple[int, float]:
        """(steps per white-noise sample, intensity of the held noise): a sample every step
        for FDC's noise, else every noise_sample_time (default: the step); the intensity is 1
        (unit white noise), or the sample time for FDC's variance 1. Without turbulence one
        sample holds for the whole run."""
        section = self.scenario.turbulence
        if section is None:
            return self.n_steps + 1, 1.0
        if section.fdc_noise:
            return 1, self.h
        return round((section.noise_sample_time or self.h) / self.h), 1.0

    def _noise(self) -> np.ndarray:
        """White-noise samples (N, n_samples, 3) of every member, from its own seed."""
        fdc_noise = self.scenario.turbulence.fdc_noise
        samples = self.n_steps // self.noise_every + 2
        dt = self.noise_every * self.h
        return np.array([white_noise(m.seed, samples, dt, fdc_noise) for m in self.members])

    def _linear_models(self) -> np.ndarray:
        """(N, 12, LINEAR_ROW.size): [xdot0 | A | B] about each member's trim."""
        from ..analysis.linearize import linearize

        row = kernel.LINEAR_ROW
        lin = np.zeros((len(self.members), kernel.N_AIRCRAFT, row.size))
        cache: dict[bytes, np.ndarray] = {}
        for i, m in enumerate(self.members):
            key = m.x0.tobytes() + m.u0.tobytes()
            if key not in cache:
                model = linearize(self.aircraft, m.x0, m.u0)
                block = np.zeros((kernel.N_AIRCRAFT, row.size))
                block[:, row.offset("xdot0")] = self.aircraft.derivatives(m.x0, m.u0)
                block[:, row.slice("A")] = model.A
                block[:, row.offset("B_inputs") : row.stop] = model.B
                cache[key] = block
            lin[i] = cache[key]
        return lin

    def sample_times(self, start: int = 0, stop: int | None = None) -> np.ndarray:
        """The times [s] of recorded samples start..stop-1 (default: all of a complete run)."""
        stop = self.n_records if stop is None else stop
        return np.arange(self.n_records)[start:stop] * self.every * self.h

    def samples_done(self) -> int:
        """The recorded samples computed so far: up to the last of the member that went
        furthest (members that stopped earlier hold NaN after their stop)."""
        stopped = self.status[:, kernel.ST_REASON] != 0
        last_step = np.where(stopped, self.status[:, kernel.ST_STEP], self.steps_done)
        return int(min(int(last_step.max()), self.n_steps) // self.every) + 1

    # --- evaluation --------------------------------------------------------------------------

    @property
    def loop_arrays(self) -> tuple:
        """(config, model, ensemble, autopilot, control, noise): what every loop kernel
        reads."""
        return self.config, self.model, self.ensemble, self.autopilot, self.control, self.noise

    def start_arguments(self) -> tuple:
        """The arguments of start_kernel.start_members."""
        return (self.state, *self.loop_arrays, self.rec_cols, self.records)

    def member_arrays(self, i: int) -> kernel.MemberArrays:
        return kernel.member_arrays(self.ensemble, i)

    def noise_at(self, i: int, t: float) -> np.ndarray:
        """Member i's white-noise sample (3,) held at time t [s]."""
        sample = int(t / (self.noise_every * self.h) + 1e-9)
        return self.noise[i, min(sample, self.noise.shape[1] - 1)]

    def noise_at_step(self, i: int, k: int) -> np.ndarray:
        """Member i's white-noise sample (3,) held over step k (the last one past the end)."""
        return self.noise[i, min(k // self.noise_every, self.noise.shape[1] - 1)]

    def derivative(self, i: int, t: float, y: np.ndarray, noise=None) -> np.ndarray:
        """The compiled state derivative of member i at (t, y), the autopilot's discrete
        state and the noise (default: the sample held at t) as they are."""
        noise = self.noise_at(i, t) if noise is None else noise
        return pointwise.derivative_one(
            t,
            kernel_array(y),
            self.config,
            self.model,
            self.member_arrays(i),
            self.autopilot,
            self.control,
            i,
            noise,
        )

    def stop_reason(self, code: int) -> tuple[str, bool]:
        """(message, guard) of a status reason code."""
        if code == kernel.NOT_FINITE:
            return "a state became infinite or NaN", True
        stop = self.stops[code - FIRST_CODE]
        return stop.message, stop.guard


def _check_jet_scenario(scenario: Scenario, aircraft) -> None:
    """UsageError for what the simulation of an aircraft with a jet engine does not take:
    the Beaver autopilot, the linear model."""
    refused = [
        (scenario.autopilot is not None, "autopilot", "the autopilot is the Beaver's (its "
         "gains, limits and actuators were made for it)"),
        (scenario.model == "linear", "model", "the linear model runs carry the Beaver's twelve "
         "states; linearise the aircraft with `fdc linearize`"),
    ]  # fmt: skip
    problems = [f"{field}: {why}" for given, field, why in refused if given]
    if problems:
        engine = aircraft.propulsion.type
        raise UsageError(f"{aircraft.name} ({engine}): " + "; ".join(problems))
