"""Compiling the kernels of the bundled scenarios ahead of their first use (`fdc warmup`).

Every kind of run (plain, autopilot, control laws, turbulence, the linear model, adaptive
methods) has its own compiled loop; compiling one takes a minute or more, once per install or
source version, and then loads from numba's cache in a fraction of a second
(simulation/compilation.py). `warm_up` prepares each bundled scenario (trim and encoding, no
integration), keeps one scenario per distinct set of compiled argument types, and compiles
those in `jobs` processes at once: on a machine with several cores the kinds compile side by
side.
"""

from __future__ import annotations

import hashlib
import multiprocessing
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

#: the bundled scenarios (relative to the project's root) whose kernels are compiled
BUNDLED = ("scenarios/*.yaml", "scenarios/control/*.yaml", "scenarios/ci/*.yaml")


@dataclass(frozen=True)
class Kind:
    """A kind of run: its description and the scenario that stands for it."""

    name: str
    signature: str
    scenario: Path


def bundled_scenarios(root: Path) -> list[Path]:
    return sorted(p for pattern in BUNDLED for p in root.glob(pattern))


def _prepared(path: Path):
    """The scenario at `path` and its PreparedRun as one member (an ensemble's kernels are
    those of a single run: the same array types)."""
    from ..formats.scenario_file import read_scenario
    from ..simulation.run import PreparedRun

    loaded = read_scenario(path)
    scenario = loaded.scenario.model_copy(update={"ensemble": None})
    return scenario, PreparedRun(scenario, loaded.resources)


def _signature(scenario, run) -> str:
    """The compiled argument types of a run's kernels, as text (equal text: one compile)."""
    import numba

    from ..simulation.scenario import ADAPTIVE

    adaptive = scenario.integrator.method in ADAPTIVE
    arguments = (run.config, run.model, run.member_arrays(0)) if adaptive else (
        run.state, *run.loop_arrays, *run.start_arguments())  # fmt: skip
    return ("adaptive:" if adaptive else "") + repr([numba.typeof(a) for a in arguments])


def kinds(paths: Iterable[Path]) -> tuple[list[Kind], list[str]]:
    """One Kind per distinct compiled signature among the scenarios at `paths`, and a message
    for each scenario that could not be prepared (it is skipped)."""
    from ..errors import FdcError
    from ..simulation.compilation import kind_of

    found: dict[str, Kind] = {}
    skipped = []
    for path in paths:
        try:
            scenario, run = _prepared(path)
        except FdcError as exc:
            skipped.append(f"{path}: skipped ({exc.messages()[0]})")
            continue
        signature = _signature(scenario, run)
        found.setdefault(signature, Kind(kind_of(run), signature, path))
    return list(found.values()), skipped


def _compile(path: str) -> tuple[str, float]:
    """In a worker: compile (or load) the kernels of the scenario at `path`; (path, seconds)."""
    from ..simulation import compilation
    from ..simulation.scenario import ADAPTIVE

    compilation.notify = None  # the parent reports
    scenario, run = _prepared(Path(path))
    return path, compilation.prepare(run, scenario.integrator.method in ADAPTIVE)


def warm_up(
    paths: Iterable[Path], jobs: int = 1, report: Callable[[str], None] | None = None
) -> float:
    """Compile the kernels of every kind of run among `paths` in `jobs` processes; the wall
    time [s]. `report` is told each kind as it is done."""
    started = time.perf_counter()
    paths = list(paths)
    stamp = _stamp(paths)
    if stamp is not None and stamp.exists():
        if report:
            report("already compiled for these scenarios and this version of the sources")
        return time.perf_counter() - started
    found, skipped = kinds(paths)
    for line in skipped:
        if report:
            report(line)
    names = {str(k.scenario): k.name for k in found}
    work = [str(k.scenario) for k in sorted(found, key=_expected_seconds, reverse=True)]
    if jobs <= 1 or len(work) <= 1:
        done = map(_compile, work)
        _report_all(done, names, report)
    else:
        context = multiprocessing.get_context("spawn")  # no inherited numba threads
        with context.Pool(min(jobs, len(work))) as pool:
            _report_all(pool.imap_unordered(_compile, work), names, report)
    if stamp is not None:
        stamp.touch()
    return time.perf_counter() - started


def _stamp(paths: list[Path]) -> Path | None:
    """The file that says these scenarios (as they are now) were warmed up for this version
    of the sources: in its kernel cache directory (None without one)."""
    from ..model import _jit

    directory = getattr(_jit, "_cache", None)
    if directory is None:
        return None
    try:
        text = ";".join(f"{p.resolve()}:{p.stat().st_mtime_ns}" for p in paths)
    except OSError:
        return None
    return Path(directory) / f"warmed-{hashlib.sha1(text.encode()).hexdigest()[:16]}"


def _expected_seconds(kind: Kind) -> float:
    """How long the kind took to compile last time here, else a guess by what it holds
    (control laws and the autopilot add the most code): the longest compile first, so that
    the processes finish together."""
    from ..simulation.compilation import compile_times

    guess = 60.0 * (1 + 2 * ("control laws" in kind.name) + ("autopilot" in kind.name))
    return compile_times().get(kind.name, guess)


def _report_all(done, names: dict[str, str], report) -> None:
    for path, seconds in done:
        if report:
            report(f"{names[path]}: {seconds:.1f} s ({Path(path).name})")
