"""Simulation: a scenario stepped from Python (the package docstring)."""

from __future__ import annotations

import copy
import math
import time as wallclock
from collections.abc import Callable, Mapping

import numpy as np

from ..errors import UsageError
from ..simulation import compilation, integrators, kernel, step_kernel
from ..simulation.assembly import RunInfo, assemble_results, stop_message
from ..simulation.budget import check_size
from ..simulation.layout import N_SIGNALS
from ..simulation.run import PreparedRun
from .loading import Loaded, load
from .names import Signals, apply_commands, signal_columns, state_columns

#: members from which run() without a controller advances on all cores
PARALLEL_MEMBERS = 64
#: the recorded groups whose signals at an instant do not depend on the commands
UNCOMMANDED = frozenset({"states", "wind", "turbulence"})

Controller = Callable[[float, Signals], Mapping | None]


def bound_step(run: PreparedRun, sig: np.ndarray) -> Callable[[int, int, int], None]:
    """step(k0, k1, flags) of step_kernel.step_members with the run's arrays bound: the
    compiled entry point itself, without numba's argument dispatch (which costs more than a
    step of one aircraft)."""
    arrays = (run.h, run.state, *run.loop_arrays, run.stop_table, run.status, run.history,
              run.rec_cols, run.records, sig)  # fmt: skip
    function = step_kernel.step_members
    entry = function
    if hasattr(function, "overloads"):  # compiled (not FDC_DISABLE_JIT)
        import numba

        from ..simulation.compilation import compile_calls, kind_of

        # compiled (or loaded) as fdc sim's loop is: a long compile is announced
        compile_calls([(function, (0, 0, *arrays, 0))], f"{kind_of(run)}, stepped")
        signature = tuple(numba.typeof(a) for a in (0, 0, *arrays, 0))
        entry = function.overloads[signature].entry_point

    def step(k0: int, k1: int, flags: int) -> None:
        entry(k0, k1, *arrays, flags)

    return step


class Simulation:
    """A scenario flown step by step: `fdc sim`'s compiled loop between Python calls.

    scenario: a scenario file, a mapping of scenario fields or a Scenario (as
    fdc_cli.simulate); members: run this many members (default: the scenario's ensemble, or
    one); base_dir: the folder relative file names in a mapping are relative to; aircraft: a
    model to fly instead of the scenario's. The scenario's time.duration is the horizon.
    Values are (members,) arrays in SI units and radians, even for one member.
    """

    def __init__(self, scenario, members: int | None = None, base_dir=None, *, aircraft=None,
                 allow_large: bool = False):  # fmt: skip
        self._loaded: Loaded = load(scenario, base_dir, aircraft, members)
        check_size(self._loaded.scenario, allow_large, self._loaded.file)
        self._start(self._loaded.scenario)

    def _start(self, scenario) -> None:
        started = wallclock.perf_counter()
        run = self._run = PreparedRun(scenario, self._loaded.resources)
        compilation.prepare(run)  # fdc sim's kernels: a long compile is announced
        integrators.start(run)
        self._initial = run.state.copy()  # for restart()
        if run.control is not None:  # the control laws' discrete values at t = 0, for restart()
            from ..control.arrays import clock_columns

            self._initial_disc = run.control.disc.copy()
            self._disc_values = np.setdiff1d(np.arange(run.control.disc.shape[1]),
                                             clock_columns(run.control))  # fmt: skip
        self._columns = signal_columns(run)
        self._state_columns = state_columns(self._columns)
        self._sig = np.empty((len(run.members), N_SIGNALS + run.config.control_signals))
        self._step = bound_step(run, self._sig)
        self._fresh = False  # whether _sig holds the signals at t
        # whether the recorded signals depend on the commands (the states, wind and
        # turbulence at an instant do not: new commands need no new sample of them)
        self._commands_recorded = any(c.group not in UNCOMMANDED for c in run.columns)
        self._rerecord = 0  # step_kernel.RERECORD: the sample at t is to be recorded again
        self._controlled_at = -1  # the step of the last controller call
        self._started = started

    # --- what it is ------------------------------------------------------------------------

    @property
    def t(self) -> float:
        """The simulated time [s]."""
        return self._run.steps_done * self._run.h

    @property
    def dt(self) -> float:
        """The model step [s]."""
        return self._run.h

    @property
    def members(self) -> int:
        return len(self._run.members)

    @property
    def scenario(self):
        """The validated scenario flown (fdc_cli.simulation.scenario.Scenario)."""
        return self._run.scenario

    @property
    def prepared_members(self) -> list:
        """The members as prepared for the run (simulation.preparation.Member: each one's
        scenario, initial state x0, trim inputs u0, seed)."""
        return self._run.members

    @property
    def state_names(self) -> tuple[str, ...]:
        """The names of a member's state vector: the aircraft's 12 states, then the ground
        distance, gust distances, turbulence filters, autopilot and control-law states."""
        return self._run.state_names

    @property
    def state(self) -> dict[str, np.ndarray]:
        """Every member's state by name (state_names): (members,) arrays, copies."""
        y = self._run.state
        return {name: y[:, j].copy() for j, name in enumerate(self._run.state_names)}

    @property
    def signals(self) -> Signals:
        """The named signals of every member at t (states, inputs, wind, turbulence,
        derivatives, outputs, the autopilot's and control laws' signals, by bare name or as
        group/name): signals["alpha"] is a (members,) array [rad]. Read them at t: a read
        after the simulation moved on is an error."""
        return Signals(self, self._columns, self._state_columns)

    def _signal_values(self) -> np.ndarray:
        """The signal vector of every member at t (members, n_signals), evaluated once."""
        if not self._fresh:
            k = self._run.steps_done
            self._step(k, k, step_kernel.SIGNALS | self._rerecord)
            self._rerecord, self._fresh = 0, True
        return self._sig

    @property
    def commands(self) -> dict[str, np.ndarray]:
        """The external commands added to the trim and pilot inputs, by input name [SI, rad]."""
        command = self._run.ensemble.command
        return {name: command[:, j].copy() for j, name in enumerate(self.input_names)}

    @property
    def input_names(self) -> tuple[str, ...]:
        """The aircraft's inputs, the names commands take (the Beaver's deltae … pz)."""
        return self._run.aircraft.input_names

    @property
    def stopped(self) -> np.ndarray:
        """(members,) bool: whether a member has stopped (a stop condition or a guard)."""
        return self._run.status[:, kernel.ST_REASON] != 0

    def stop_reason(self, member: int) -> str:
        """Why a member stopped, as the results' metadata says it ("model validity: airspeed V
        above 90 m/s at t = 12.3 s"); "" for a running member."""
        return stop_message(self._run, member)[0]

    # --- changing it -----------------------------------------------------------------------

    def set_commands(self, commands: Mapping | None = None, /, **by_name) -> None:
        """Set external commands {input name: value or (members,) values [SI, rad]}, added to
        the trim and pilot inputs (as the outputs of a control: section) and held until
        changed; recorded in the inputs."""
        changed = apply_commands(
            self._run.ensemble.command, {**(commands or {}), **by_name}, self.input_names
        )
        if changed:
            self._commands_changed()

    def _commands_changed(self) -> None:
        """The commands changed at t: the sample at t is recorded again if it shows them."""
        self._fresh = False
        if self._commands_recorded:
            self._rerecord = step_kernel.RERECORD

    def set_state(self, values: Mapping | None = None, /, member: int | None = None,
                  **by_name) -> None:  # fmt: skip
        """Set states by name (state_names) [SI, rad]: a value for every member, one per
        member, or, with `member`, that member's. The sample at t is recorded again and the
        multistep methods restart their history."""
        run = self._run
        for name, value in {**(values or {}), **by_name}.items():
            if name not in run.state_names:
                known = ", ".join(run.state_names)
                raise UsageError(f"state {name!r}: not a state; known: {known}")
            value = np.asarray(value, dtype=float)
            if not np.all(np.isfinite(value)):
                raise UsageError(f"state {name}: values must be finite")
            j = run.state_names.index(name)
            try:
                if member is None:
                    run.state[:, j] = value
                else:
                    run.state[member, j] = value
            except (ValueError, IndexError) as exc:
                raise UsageError(f"state {name}: {exc}") from None
        run.status[:, kernel.ST_HISTORY] = 0
        self._rerecord, self._fresh = step_kernel.RERECORD, False

    def restart(self, members) -> None:
        """Put members (a (members,) bool mask, or indices) back in their initial state (the
        whole state vector of t = 0, and the control laws' discrete states: held outputs,
        discrete filters, latches), their commands zero and running again (a stop cleared),
        while t goes on: the others are not touched. Pilot inputs, wind, turbulence, the
        control laws' sample instants, held references and noise samples, and the
        autopilot's modes stay on the scenario's clock."""
        run = self._run
        rows = np.flatnonzero(members) if np.asarray(members).dtype == bool else members
        run.state[rows] = self._initial[rows]
        if run.control is not None:
            values = np.ix_(np.atleast_1d(rows), self._disc_values)
            run.control.disc[values] = self._initial_disc[values]
        run.ensemble.command[rows] = 0.0
        run.status[rows] = 0
        self._rerecord, self._fresh = step_kernel.RERECORD, False

    def reset(self, seed: int | None = None) -> None:
        """Back to t = 0 (trim, initial states, commands zero); a seed redraws the random
        parts (ensemble variations, turbulence, noise) as `fdc sim` with that seed would."""
        scenario = self._run.scenario
        if seed is not None:
            scenario = scenario.model_copy(update={"seed": int(seed)})
        self._start(scenario)

    # --- running it ------------------------------------------------------------------------

    def step(self, n: int = 1) -> None:
        """Advance every running member n model steps (held commands)."""
        run = self._run
        k0 = run.steps_done
        k1 = k0 + n
        if n < 1 or k1 > run.n_steps:
            self._check_steps(n)
        self._step(k0, k1, self._rerecord)
        run.steps_done = k1
        self._rerecord = 0
        self._fresh = False

    def _check_steps(self, n) -> None:
        run = self._run
        if n < 1:
            raise UsageError(f"step(n): n is a number of steps from 1, not {n}")
        raise UsageError(
            f"step({n}) at t = {self.t:g} s: past the end of the scenario's time "
            f"({run.n_steps * run.h:g} s, time.duration)"
        )

    def run(self, until: float, controller: Controller | None = None,
            rate_hz: float | None = None) -> None:  # fmt: skip
        """Advance to t = until [s] (at most time.duration). With a controller, call
        controller(t, signals) -> {input name: command} at rate_hz (default: every step) at
        the instants t = j / rate_hz, holding the commands between calls (set_commands)."""
        run = self._run
        k_end = self._step_index(until)
        if controller is None:
            self._advance(k_end)
            return
        every = self._controller_steps(rate_hz)
        k, h, command = run.steps_done, run.h, run.ensemble.command
        step, inputs = self._step, self.input_names
        reasons, members = run.status[:, kernel.ST_REASON], len(run.members)
        while True:
            if k % every == 0 and k != self._controlled_at:
                if apply_commands(command, controller(k * h, self.signals), inputs):
                    self._commands_changed()
                self._controlled_at = k
            # (all stopped; count_nonzero is 3x faster than .all(), an element 20x)
            if k >= k_end or (reasons.item(0) != 0 if members == 1
                              else np.count_nonzero(reasons) == members):  # fmt: skip
                break
            k1 = min((k // every + 1) * every, k_end)
            step(k, k1, self._rerecord)
            run.steps_done = k = k1
            self._rerecord, self._fresh = 0, False
        if self._rerecord:  # the commands of the last instant, in its sample
            self._step(k, k, self._rerecord)
            self._rerecord = 0

    def _advance(self, k_end: int) -> None:
        run = self._run
        if len(run.members) < PARALLEL_MEMBERS:
            if k_end > run.steps_done or self._rerecord:
                self._step(run.steps_done, k_end, self._rerecord)
        else:
            if self._rerecord:
                self._step(run.steps_done, run.steps_done, self._rerecord)
            integrators.advance(run, k_end)
        run.steps_done = k_end
        self._rerecord, self._fresh = 0, False

    def _step_index(self, until: float) -> int:
        run = self._run
        k = round(until / run.h)
        if not math.isfinite(until) or abs(k * run.h - until) > 1e-9 * max(1.0, abs(until)):
            raise UsageError(f"until = {until!r} s: not a whole number of steps of {run.h:g} s")
        if k < run.steps_done or k > run.n_steps:
            raise UsageError(
                f"until = {until:g} s: between t = {self.t:g} s and the end of the scenario's "
                f"time, {run.n_steps * run.h:g} s"
            )
        return k

    def _controller_steps(self, rate_hz: float | None) -> int:
        """Model steps per controller call."""
        h = self._run.h
        if rate_hz is None:
            return 1
        steps = 1.0 / (rate_hz * h) if rate_hz > 0 else math.inf
        if not math.isfinite(steps) or steps < 1 - 1e-9 or abs(steps - round(steps)) > 1e-6:
            raise UsageError(
                f"rate_hz = {rate_hz:g}: the controller runs every whole number of model steps "
                f"of {h:g} s (the model rate {1 / h:g} Hz divided by 1, 2, 3, …)"
            )
        return round(steps)

    # --- results ---------------------------------------------------------------------------

    def results(self):
        """The Results `fdc sim` builds (fdc_cli.simulation.results.Results) with the samples
        computed so far; metadata["complete"] is False before the end of the scenario's time."""
        from ..simulation.engine import record_navigation

        run, loaded = self._run, self._loaded
        if self._rerecord:
            self._step(run.steps_done, run.steps_done, self._rerecord)
            self._rerecord = 0
        finished = run.steps_done >= run.n_steps or bool(self.stopped.all())
        view = run
        if not finished and len(run.members) > 1:  # the samples so far
            view = copy.copy(run)
            view.n_records = run.steps_done // run.every + 1
            view.records = run.records[:, : view.n_records]
        wall = wallclock.perf_counter() - self._started
        results = assemble_results(view, RunInfo(loaded.text, loaded.file, wall, wall))
        scenario = run.scenario
        if "navigation" in run.record and "states" in results.groups:
            record_navigation(results, run.members, scenario)
        if not finished:
            results.metadata["complete"] = False
            results.metadata["stop_reason"] = (
                f"stepped to t = {self.t:g} s of {run.n_steps * run.h:g} s"
            )
        return results

    def __repr__(self) -> str:
        return (
            f"<Simulation t = {self.t:g} s of {self._run.n_steps * self._run.h:g} s, "
            f"{self.members} member{'s' if self.members > 1 else ''}, step {self.dt:g} s>"
        )
