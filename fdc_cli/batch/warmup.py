"""Compiling the kernels of the bundled scenarios ahead of their first use (`fdc warmup`).

A run's compiled loop differs by what its arguments hold, not by their values: with the
autopilot, with control laws, both, or neither (turbulence, the linear model and navigation
aids are data in the same arrays), and an adaptive method calls other kernels. Compiling one
takes a minute or more, once per install or source version, and then loads from numba's cache
in a fraction of a second (simulation/compilation.py). `warm_up` classifies each scenario
from its validated sections (no trim, no encoding), keeps one scenario per kind, and prepares
and compiles each kind once in one of `jobs` processes: on a machine with several cores the
kinds compile side by side.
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
#: the parts of a kind's name that change the compiled code (compilation.kind_of names more)
COMPILED_PARTS = ("autopilot", "control laws")


@dataclass(frozen=True)
class Kind:
    """A kind of run: its name, the key of its compiled code, the scenario that stands for it
    and the others of the kind (tried in turn when it cannot be prepared)."""

    name: str
    signature: str
    scenario: Path
    alternatives: tuple[Path, ...] = ()


def bundled_scenarios(root: Path | None = None) -> list[Path]:
    """The bundled scenarios under `root` (default: bundled_root())."""
    root = bundled_root() if root is None else root
    return sorted(p for pattern in BUNDLED for p in root.glob(pattern))


def bundled_root() -> Path:
    """The folder holding the bundled scenarios: the source tree, or the current folder."""
    source = Path(__file__).resolve().parents[2]
    return source if (source / "scenarios").is_dir() else Path.cwd()


def load_warmed_kinds() -> int:
    """Load the serial kernels of every kind of run among the bundled scenarios, if `fdc
    warmup` compiled them for this version of the sources (else nothing: a compile here
    would take minutes). For a process that forks the runs after (the warm server): they
    then load nothing. The number of kinds loaded."""
    paths = bundled_scenarios()
    stamp = _stamp(paths)
    if stamp is None or not stamp.exists():
        return 0
    found, _ = kinds(paths)
    return sum(_compile(kind, every_loop=False)[1] is not None for kind in found)


def kind_of_scenario(scenario) -> tuple[str, str]:
    """(name, signature) of a validated Scenario's compiled code: 'plain', 'autopilot',
    'control laws' or 'autopilot, control laws'; an adaptive method's has its own."""
    from ..simulation.scenario import ADAPTIVE

    parts = [name for name, present in zip(COMPILED_PARTS, (scenario.autopilot is not None,
                                                            scenario.control is not None))
             if present]  # fmt: skip
    name = ", ".join(parts) or "plain"
    adaptive = scenario.integrator.method in ADAPTIVE
    return name, ("adaptive: " if adaptive else "") + name


def kinds(paths: Iterable[Path]) -> tuple[list[Kind], list[str]]:
    """One Kind per kind of compiled code among the scenarios at `paths` (read and
    validated, not prepared), and a message for each scenario that could not be read (it is
    skipped)."""
    from ..errors import FdcError
    from ..formats.scenario_file import read_scenario

    found: dict[str, tuple[str, list[Path]]] = {}
    skipped = []
    for path in paths:
        try:
            scenario = read_scenario(path).scenario
        except FdcError as exc:
            skipped.append(f"{path}: skipped ({exc.messages()[0]})")
            continue
        name, signature = kind_of_scenario(scenario)
        found.setdefault(signature, (name, []))[1].append(path)
    return [Kind(name, signature, group[0], tuple(group[1:]))
            for signature, (name, group) in found.items()], skipped  # fmt: skip


def _compile(kind: Kind, every_loop: bool = True) -> tuple[Kind, float | None, list[str]]:
    """Prepare the kind's scenario (an ensemble's kernels are those of a single run) and
    compile (or load) its kernels, the parallel loop of ensembles too unless not
    `every_loop`, without announcing it (the caller reports); (kind, seconds or None when none
    of its scenarios could be prepared, the messages of those skipped)."""
    from ..simulation import compilation

    notify, compilation.notify = compilation.notify, None
    try:
        return _compile_quietly(kind, every_loop)
    finally:
        compilation.notify = notify


def _compile_quietly(kind: Kind, every_loop: bool) -> tuple[Kind, float | None, list[str]]:
    from ..errors import FdcError
    from ..formats.scenario_file import read_scenario
    from ..simulation import compilation
    from ..simulation.run import PreparedRun
    from ..simulation.scenario import ADAPTIVE

    skipped = []
    for path in (kind.scenario, *kind.alternatives):
        try:
            loaded = read_scenario(path)
            scenario = loaded.scenario.model_copy(update={"ensemble": None})
            run = PreparedRun(scenario, loaded.resources)
        except FdcError as exc:
            skipped.append(f"{path}: skipped ({exc.messages()[0]})")
            continue
        seconds = compilation.prepare(run, scenario.integrator.method in ADAPTIVE, every_loop)
        return Kind(kind.name, kind.signature, path), seconds, skipped
    return kind, None, skipped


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
    work = sorted(found, key=_expected_seconds, reverse=True)
    if jobs <= 1 or len(work) <= 1:
        _report_all(map(_compile, work), report)
    else:
        context = multiprocessing.get_context("spawn")  # no inherited numba threads
        with context.Pool(min(jobs, len(work))) as pool:
            _report_all(pool.imap_unordered(_compile, work), report)
    if stamp is not None:
        stamp.touch()
    return time.perf_counter() - started


def _stamp(paths: list[Path]) -> Path | None:
    """The file that says these scenarios (as they are now) were warmed up for this version
    of the sources: in its kernel cache directory (None without one)."""
    from ..model import _jit

    directory = getattr(_jit, "CACHE_DIRECTORY", None)
    if directory is None:
        return None
    try:
        text = ";".join(f"{p.resolve()}:{p.stat().st_mtime_ns}" for p in paths)
    except OSError:
        return None
    return Path(directory) / f"warmed-{hashlib.sha1(text.encode()).hexdigest()[:16]}"


def _expected_seconds(kind: Kind) -> float:
    """How long the kind took to compile last time here (the longest of the kinds of run
    compiled with its code), else a guess by what it holds (control laws and the autopilot
    add the most code): the longest compile first, so that the processes finish together."""
    from ..simulation.compilation import compile_times, first_estimate

    guess = first_estimate(kind.name)
    known = [seconds for name, seconds in compile_times().items()
             if _compiled_name(name) == kind.name]  # fmt: skip
    return max(known, default=guess)


def _compiled_name(name: str) -> str:
    """'autopilot, turbulence' -> 'autopilot': what of a kind's name compiles code."""
    return ", ".join(p for p in name.split(", ") if p in COMPILED_PARTS) or "plain"


def _report_all(done, report) -> None:
    for kind, seconds, skipped in done:
        if not report:
            continue
        for line in skipped:
            report(line)
        if seconds is None:
            report(f"{kind.name}: not compiled (none of its scenarios could be prepared)")
        else:
            report(f"{kind.name}: {seconds:.1f} s ({kind.scenario.name})")
