"""The loop's kernels run without numba's reference counting (model/_jit.py). Two rules keep
that safe, and these tests check both on real runs of each kind (plain, ensemble, autopilot,
control laws, stepped from Python):

- an uncounted kernel never returns an array (its counted caller would release a reference
  that was never taken, and free an array still in use);
- what the counted kernels allocate is all freed again (no array leaks per run).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from numba.core import types

from fdc_cli.model import _jit

pytestmark = pytest.mark.skipif(not _jit.JIT_ENABLED, reason="the kernels are not compiled")

ROOT = Path(__file__).resolve().parents[2]

#: one short run of each kind of compiled loop: (scenario, overrides)
RUNS = [
    ("scenarios/oloop1-elevator-block.yaml", ["time.duration=2"]),
    ("scenarios/ensemble-elevator.yaml", ["time.duration=2"]),
    ("scenarios/apilot1-alh.yaml", ["time.duration=2"]),
    ("scenarios/control/pitch-attitude-hold.yaml", ["time.duration=2"]),
    ("scenarios/control/pitch-attitude-hold-20hz.yaml", ["time.duration=2"]),
]


def _run_each_kind() -> None:
    import fdc_cli
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    for path, overrides in RUNS:
        loaded = read_scenario(ROOT / path, overrides)
        simulate(loaded.scenario, loaded.resources)
    sim = fdc_cli.Simulation(ROOT / RUNS[0][0])
    sim.run(1.0, controller=lambda t, signals: {"deltae": -0.5 * signals["q"]}, rate_hz=50)
    for _ in range(20):
        sim.step()


def _holds_an_array(typ) -> bool:
    if isinstance(typ, types.Array):
        return True
    if isinstance(typ, types.BaseTuple):
        return any(_holds_an_array(t) for t in typ.types)
    return False


def _kernel_dispatchers():
    import importlib

    package = Path(_jit.__file__).resolve().parents[1]
    for path in _jit.kernel_sources():
        name = ".".join(path.relative_to(package.parent).with_suffix("").parts)
        if name.endswith("__main__"):
            continue
        module = importlib.import_module(name.removesuffix(".__init__"))
        for value in vars(module).values():
            if hasattr(value, "targetoptions") and hasattr(value, "overloads"):
                yield name, value


def _load_cached_overloads(dispatcher) -> None:
    """Load every overload of `dispatcher` that numba's cache holds for this machine. A
    kernel compiled into its caller is cached under its own dispatcher, but loading the
    caller from the cache does not load it: without this, a process whose kernels all come
    from the cache would see only those it calls from Python."""
    cache_file = getattr(getattr(dispatcher, "_cache", None), "_cache_file", None)
    if cache_file is None:
        return
    magic = dispatcher.targetctx.codegen().magic_tuple()
    for signature, machine, *_ in cache_file._load_index():
        if machine == magic and signature not in dispatcher.overloads:
            dispatcher.compile(signature)  # (a load: the entry is this source's, this machine's)


def test_no_uncounted_kernel_returns_an_array():
    _run_each_kind()
    checked, wrong = 0, []
    for module, dispatcher in _kernel_dispatchers():
        if dispatcher.targetoptions.get("_nrt", True):
            continue
        _load_cached_overloads(dispatcher)
        for result in dispatcher.overloads.values():
            checked += 1
            if _holds_an_array(result.signature.return_type):
                wrong.append(f"{module}.{dispatcher.py_func.__name__} -> "
                             f"{result.signature.return_type}")  # fmt: skip
    assert checked > 50  # the runs compiled (or loaded) the uncounted kernels and callees
    assert not wrong, "uncounted kernels returning arrays (make them managed or inline):\n" + (
        "\n".join(wrong)
    )


PROBE = """
import gc, json, sys
from numba.core.runtime import rtsys
sys.path.insert(0, {tests!r})
from simulation.test_reference_counting import _run_each_kind

def outstanding():
    gc.collect()
    s = rtsys.get_allocation_stats()
    return s.alloc - s.free, s.mi_alloc - s.mi_free

_run_each_kind()  # compiles or loads everything, and warms every cache
before = outstanding()
_run_each_kind()
_run_each_kind()
print(json.dumps({{"before": before, "after": outstanding()}}))
"""


def test_the_counted_kernels_free_what_they_allocate():
    """Runs of every kind, twice over, leave no more arrays allocated than before them."""
    env = {**os.environ, "NUMBA_NRT_STATS": "1", "FDC_SERVER": "0"}
    done = subprocess.run(
        [sys.executable, "-c", PROBE.format(tests=str(ROOT / "tests"))],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-3000:]
    counts = json.loads(done.stdout.strip().splitlines()[-1])
    assert counts["after"] == counts["before"], counts
