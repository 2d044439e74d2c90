"""Running a scenario: prepare, integrate, assemble the results.

`simulate(scenario, resources)` trims the initial condition, encodes pilot inputs, wind and
stop conditions into arrays (run.PreparedRun), integrates all ensemble members at once
(integrators.py: fixed-step methods run entirely compiled; scipy's adaptive methods call the
compiled derivative member by member) and assembles the Results (assembly.py). The files a
scenario names are read beforehand, into `resources` (fdc_cli.formats.resources).
"""

from __future__ import annotations

import time as wallclock
from collections.abc import Callable, Mapping

import numpy as np

from ..errors import ExitStatus, FdcError, format_location
from . import compilation, integrators
from .assembly import RunInfo, assemble_results
from .budget import check_size
from .preparation import Member
from .recording import RecordLayout, RecordSink
from .resources import Resources
from .results import Results
from .run import PreparedRun
from .scenario import ADAPTIVE, Scenario


class UnknownSignals(FdcError):
    """Signals that checks or metrics name and the run will not record, found before any
    integration: `problems` is [(where the name was given, message)]."""

    exit_status = ExitStatus.USAGE

    def __init__(self, problems: list[tuple[tuple, str]]):
        super().__init__("\n".join(f"{format_location(at)}: {message}" for at, message in problems))
        self.problems = problems


class SimulationInterrupted(FdcError):
    """Ctrl-C during a run; `results` holds what was computed (marked incomplete)."""

    exit_status = ExitStatus.INTERRUPTED

    def __init__(self, results):
        super().__init__("interrupted")
        self.results = results


def simulate(
    scenario: Scenario,
    resources: Resources,
    *,
    scenario_text: str = "",
    scenario_file: str = "",
    progress: Callable[[float], None] | None = None,
    allow_large: bool = False,
    signals: Mapping[tuple, str] | None = None,
    sink: RecordSink | None = None,
):
    """Run a scenario and return its Results (see fdc_cli.simulation.results).

    resources: what the scenario's files hold (the aircraft model, trim files, input tables;
    fdc_cli.formats.resources.resolve_resources). progress: called with the fraction done
    between chunks. A run stopped by a model-validity guard returns results marked
    incomplete; Ctrl-C raises SimulationInterrupted carrying partial results. A run too large
    for memory (or days long) raises budget.RunTooLarge before any work, unless allow_large.
    signals: more signal names the caller will look up in the results (checks, metrics),
    by where they were given (e.g. ("metric", "theta_max", "signal")); these and those of
    the scenario's checks raise UnknownSignals before the integration when the run will not
    record one. sink: receives the samples as they are computed (recording.RecordSink: a
    results file that grows with the run, formats/results_file.py).
    """
    check_size(scenario, allow_large, scenario_file)
    started = wallclock.perf_counter()
    run = PreparedRun(scenario, resources, (signals or {}).values())
    check_signals(run, {**checked_signals(scenario), **(signals or {})})
    if sink is not None:
        columns = tuple((c.group, c.signal) for c in run.columns)
        sink.begin(RecordLayout(columns, None if len(run.members) == 1 else len(run.members),
                                run.n_records))  # fmt: skip
    interrupted = False
    # Ctrl-C while compiling: nothing computed, nothing to keep
    compile_time = compilation.prepare(run, scenario.integrator.method in ADAPTIVE)
    integration_started = wallclock.perf_counter()
    try:
        if scenario.integrator.method in ADAPTIVE:
            integrators.integrate_adaptive(run, progress)
        else:
            integrators.integrate_fixed(run, progress, sink)
    except KeyboardInterrupt:
        interrupted = True
    finished = wallclock.perf_counter()
    info = RunInfo(
        scenario_text,
        scenario_file,
        finished - started,
        finished - integration_started - run.sink_time,  # the file's writes are not integration
        interrupted,
        compile_time,
    )
    results = assemble_results(run, info)
    if "navigation" in run.record and "states" in results.groups:
        record_navigation(results, run.members, scenario)
    if interrupted:
        raise SimulationInterrupted(results)
    return results


def checked_signals(scenario: Scenario) -> dict[tuple, str]:
    """Where each of the scenario's checks names a signal -> that name."""
    return {("checks", k, "signal"): check.signal
            for k, check in enumerate(scenario.checks)
            if getattr(check, "signal", None)}  # fmt: skip


def check_signals(run: PreparedRun, signals: Mapping[tuple, str]) -> None:
    """UnknownSignals for every name in `signals` the run will not record."""
    if not signals:
        return
    from ..navigation.signals import SIGNALS_OF
    from .checks import missing_signal

    shape = (1,)
    skeleton = Results(time=np.zeros(1), members=None, groups={}, units={}, descriptions={})
    for column in run.columns:
        skeleton.add_group(column.group, {column.signal.name: np.zeros(shape)}, [column.signal])
    if "navigation" in run.record:
        for aid, kind in run.scenario.navaids.types().items():
            info = SIGNALS_OF[kind]
            skeleton.add_group(f"navigation/{aid}", {s.name: np.zeros(shape) for s in info}, info)
    problems = [(at, why) for at, name in signals.items()
                if (why := missing_signal(skeleton, name)) is not None]  # fmt: skip
    if problems:
        raise UnknownSignals(problems)


def preload_kernels(aircraft) -> None:
    """Load the serial compiled kernels of a run (from numba's cache) without running one.

    Worker processes forked afterwards start with them in memory. The parallel integration
    kernel is left alone: loading it starts its thread pool, after which forking is unsafe.
    """
    import numba

    from .start_kernel import start_members

    scenario = Scenario.model_validate(
        {"initial": {"state": {}}, "time": {"duration": 0.01, "step": 0.01}}
    )
    run = PreparedRun(scenario, Resources(aircraft))
    start_members.compile(tuple(numba.typeof(a) for a in run.start_arguments()))


def record_navigation(results, members: list[Member], scenario: Scenario) -> None:
    """Add the groups navigation/<aid> of every navigation aid, evaluated on the states."""
    from ..model.signals import STATE_NAMES
    from ..navigation.signals import encode_navaids, navigation_signals, signal_info

    encoded = [encode_navaids(m.scenario.navaids, m.x0) for m in members]
    X = np.stack([results.groups["states"][name] for name in STATE_NAMES], axis=-1)
    single = results.members is None
    signals = navigation_signals(
        encoded[0] if single else encoded,
        results.time,
        X,
        members[0].seed if single else [m.seed for m in members],
        sample_time=scenario.time.step,
    )
    info = signal_info(encoded[0])
    for aid, values in signals.items():
        results.add_group(f"navigation/{aid}", values, info[aid])
