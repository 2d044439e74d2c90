"""The fixed-step loop on one thread (the stepping kernel's) and on all cores (run_chunk)
advance the members alike, to the bit; which one a run takes."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation import integrators, kernel, step_kernel
from fdc_cli.simulation.run import PreparedRun

ROOT = Path(__file__).resolve().parents[2]


def _run(overrides: list[str]) -> PreparedRun:
    loaded = read_scenario(ROOT / "scenarios" / "oloop2-dryden.yaml",
                           ["time.duration=20", *overrides])  # fmt: skip
    return PreparedRun(loaded.scenario, loaded.resources)


def _integrate(run: PreparedRun, serial: bool) -> PreparedRun:
    integrators.start(run)
    for k_end in (700, 1500, run.n_steps):  # in chunks, as integrate_fixed does
        function, arguments = integrators.chunk_call(run, k_end, serial)
        function(*arguments)
        run.steps_done = k_end
    return run


def test_serial_and_parallel_loops_agree_to_the_bit():
    """Four turbulent members, one of which stops (above 616 m) part-way."""
    overrides = ["ensemble.members=4", "stop.altitude_above=616"]
    serial = _integrate(_run(overrides), serial=True)
    parallel = _integrate(_run(overrides), serial=False)
    assert np.any(serial.status[:, kernel.ST_REASON] != 0)  # the stop is part of the test
    assert np.array_equal(serial.status, parallel.status)
    assert np.array_equal(serial.state, parallel.state, equal_nan=True)
    assert np.array_equal(serial.records, parallel.records, equal_nan=True)


def test_a_single_run_takes_the_serial_loop_and_an_ensemble_all_cores():
    single, ensemble = _run([]), _run(["ensemble.members=3"])
    assert integrators.chunk_call(single, 10)[0] is step_kernel.step_members
    assert integrators.chunk_call(ensemble, 10)[0] is (
        step_kernel.step_members if integrators._threads() == 1 else kernel.run_chunk
    )
