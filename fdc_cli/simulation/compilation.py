"""Compiling a run's kernels before its integration, visibly, and timing it apart.

numba compiles a kernel the first time it is called with new argument types and keeps the
machine code in its cache (fdc_cli.model._jit: one cache per version of the sources). The
first run of a kind (plain, with the autopilot, with control blocks, with turbulence, an
ensemble) after an install or an edit of the kernel sources therefore compiles for half a
minute or more, where a cached run loads its kernels in a fraction of a second. `prepare(run)`
compiles (or loads) the kernels of a run before its integration starts, so that the
integration time is the integration's own; when it takes longer than NOTICE_AFTER seconds,
`notify` is told once, with an estimate from the last compile of the same kind.
"""

from __future__ import annotations

import json
import sys
import threading
import time
from collections.abc import Callable, Sequence

from ..model._jit import JIT_ENABLED, cache_base
from . import integrators, pointwise
from .run import PreparedRun
from .start_kernel import start_members

#: seconds of loading after which a compile is announced (loading a cached kernel is faster)
NOTICE_AFTER = 1.5
#: the estimates for a kind of run never compiled on this machine [s], by the parts of its
#: kind (the longest part's): measured on a 2-core machine of 2026
FIRST_ESTIMATES = {"plain": 40.0, "linear model": 40.0, "autopilot": 60.0,
                   "control laws": 90.0, "turbulence": 40.0, "stepped": 10.0}  # fmt: skip
TIMES_FILE = "compile-times.json"


def _to_stderr(message: str) -> None:
    sys.stderr.write(f"fdc: note: {message}\n")
    sys.stderr.flush()


#: called with the announcement when a compile takes a while (default: a line on stderr,
#: for the command line and Python users alike); None: silent
notify: Callable[[str], None] | None = _to_stderr


def kind_of(run: PreparedRun) -> str:
    """The kind of a run, as far as its compiled code differs: e.g. 'autopilot, ensemble'."""
    parts = [
        name
        for name, present in (
            ("linear model", run.linear),
            ("autopilot", run.has_autopilot),
            ("control laws", run.has_control),
            ("turbulence", run.turbulent),
        )
        if present
    ]
    return ", ".join(parts) or "plain"


def prepare(run: PreparedRun, adaptive: bool = False, every_loop: bool = False) -> float:
    """Compile or load the kernels `run` calls (`every_loop`: the serial and the parallel
    loop, for a kind of run whose ensembles and single runs are to be ready); the seconds
    it took."""
    if not JIT_ENABLED:
        return 0.0
    started = time.perf_counter()
    _compile_generated(run)
    generated = time.perf_counter() - started
    if adaptive:
        member = run.member_arrays(0)
        calls = [(pointwise.derivative_one, (0.0, run.state[0], run.config, run.model, member,
                                          None, None, 0, run.noise_at(0, 0.0)))]  # fmt: skip
    else:
        loops = (True, False) if every_loop else (None,)
        calls = [(start_members, run.start_arguments())]
        calls += [integrators.chunk_call(run, run.steps_done, serial) for serial in loops]
    return generated + compile_calls(calls, kind_of(run))


def _compile_generated(run: PreparedRun) -> None:
    """The aircraft's term model and the control blocks as code of their own (the loop calls
    them through pointers: model/term_code.py, control/generated.py); a new term table or
    block diagram compiles in about a second, announced."""
    from ..model.term_code import with_compiled_terms

    def announce(what: str) -> Callable[[], None]:
        return lambda: notify(f"compiling {what} (first use, about 2 s)") if notify else None

    at = run.aircraft.term_values_at
    run.model = with_compiled_terms(run.model, at, announce("the aircraft's term model"))
    if run.control is not None:
        from ..control.generated import with_compiled_blocks

        run.control = with_compiled_blocks(run.control, announce("the control blocks"))


def compile_calls(calls: Sequence[tuple[object, tuple]], kind: str) -> float:
    """Compile (or load from the cache) each numba dispatcher for its arguments' types; the
    seconds it took. A compile that takes long is announced and its time remembered."""
    import numba

    started, misses = time.perf_counter(), _cache_misses(calls)
    timer = threading.Timer(NOTICE_AFTER, _announce, (kind,))
    timer.daemon = True
    timer.start()
    try:
        for dispatcher, arguments in calls:
            dispatcher.compile(tuple(numba.typeof(a) for a in arguments))
    finally:
        timer.cancel()
    seconds = time.perf_counter() - started
    # a load from the cache that only took long (another process compiling, a busy machine)
    # is no compile time: remembered only when numba missed its cache
    compiled = misses is None or _cache_misses(calls) != misses
    if seconds > NOTICE_AFTER and compiled:
        _remember(kind, seconds)
    return seconds


def _cache_misses(calls: Sequence[tuple[object, tuple]]) -> int | None:
    """How often numba missed its cache for these dispatchers so far (None: not known)."""
    try:
        return sum(sum(dispatcher.stats.cache_misses.values()) for dispatcher, _ in calls)
    except AttributeError:
        return None


def _announce(kind: str) -> None:
    if notify is None:
        return
    estimate = compile_times().get(kind) or first_estimate(kind)
    where = cache_base()
    cached = f"; cached in {where}" if where is not None else ""
    notify(
        f"compiling the simulation kernels for this kind of run ({kind}): first use after "
        f"an install or an update, about {_duration(estimate)}{cached}"
    )


def first_estimate(kind: str) -> float:
    """The estimate [s] for a kind never compiled here: its longest part's."""
    return max(FIRST_ESTIMATES.get(part, FIRST_ESTIMATES["plain"]) for part in kind.split(", "))


def _duration(seconds: float) -> str:
    return f"{seconds:.0f} s" if seconds < 90 else f"{seconds / 60:.0f} min"


def compile_times() -> dict[str, float]:
    """The last compile time [s] of each kind of run on this machine (compile-times.json)."""
    base = cache_base()
    try:
        data = json.loads((base / TIMES_FILE).read_text()) if base is not None else {}
    except (OSError, ValueError):
        return {}
    return {k: float(v) for k, v in data.items() if isinstance(v, (int, float))}


def _remember(kind: str, seconds: float) -> None:
    base = cache_base()
    if base is None:
        return
    times = compile_times()
    times[kind] = round(seconds, 1)
    try:
        base.mkdir(parents=True, exist_ok=True)
        (base / TIMES_FILE).write_text(json.dumps(times, indent=1, sort_keys=True))
    except OSError:  # a read-only cache folder: estimates stay the defaults
        pass
