"""fdc speed figures (`make bench`). Prints measurements; asserts nothing.

Runs the model figures below, then every other bench/bench_*.py script in this folder.
"""

from __future__ import annotations

import runpy
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def median_time(function, repeat: int, inner: int) -> float:
    """Median over `repeat` batches of the time per call [s] of `inner` calls."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(inner):
            function()
        times.append((time.perf_counter() - start) / inner)
    return statistics.median(times)


def model_figures() -> None:
    from fdc_cli import load_aircraft
    from fdc_cli.formats.fdc_files import read_fdc_trim

    aircraft = load_aircraft("beaver")
    trim = read_fdc_trim(HERE.parent / "tests" / "data" / "fdc" / "test.lin")
    x, u = trim.x, trim.u
    aircraft.derivatives(x, u)  # compile / load the cached kernels

    single = median_time(lambda: aircraft.derivatives(x, u), repeat=21, inner=2000)
    print(f"model: one state, derivative call          {single * 1e6:8.2f} µs   (target ≤ 5 µs)")

    n = 1000
    rng = np.random.default_rng(0)
    X = np.tile(x, (n, 1)) + rng.normal(0, 0.01, (n, 12))
    U = np.tile(u, (n, 1))
    aircraft.derivatives(X, U)
    ensemble = median_time(lambda: aircraft.derivatives(X, U), repeat=21, inner=50)
    print(
        f"model: ensemble N = {n}, per member          {ensemble / n * 1e6:8.3f} µs   "
        "(target ≤ 1 µs)"
    )
    outputs = median_time(lambda: aircraft.evaluate(X, U), repeat=11, inner=20)
    print(f"model: ensemble with all 66 outputs, member {outputs / n * 1e6:8.3f} µs")


def help_figure() -> None:
    fdc = Path(sys.executable).parent / "fdc"
    command = [str(fdc)] if fdc.exists() else [sys.executable, "-m", "fdc_cli"]
    times = []
    for _ in range(7):
        start = time.perf_counter()
        subprocess.run([*command, "--help"], check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    print(
        f"cli: fdc --help wall time (median of 7)      {statistics.median(times):8.3f} s    "
        "(target ≤ 0.5 s)"
    )


def main() -> None:
    model_figures()
    help_figure()
    for script in sorted(HERE.glob("bench_*.py")):
        print()
        runpy.run_path(str(script), run_name="__main__")


if __name__ == "__main__":
    main()
