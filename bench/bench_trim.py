"""Speed of trim, linearisation and a trim sweep, in-process (targets 50 ms / 50 ms / 0.5 s).

Run: .venv/bin/python bench/bench_trim.py
"""

from __future__ import annotations

import time

import numpy as np

from fdc_cli import load_aircraft
from fdc_cli.analysis import TrimCondition, analyse, linearize, sweep, trim


def best_of(fn, repeat: int = 20) -> float:
    """Best wall time of `repeat` calls [s] (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    ac = load_aircraft("beaver")
    condition = TrimCondition(speed=45.0, altitude=609.6)
    result = trim(ac, condition)
    t_trim = best_of(lambda: trim(ac, condition))
    t_lin = best_of(lambda: linearize(ac, result.x, result.u))
    t_modes = best_of(lambda: analyse(linearize(ac, result.x, result.u)))
    base = TrimCondition(altitude=1828.8, rpm=2000.0)
    speeds = np.arange(30.0, 61.0, 3.0)
    t_sweep = best_of(lambda: sweep(ac, base, "speed", speeds), repeat=5)
    print(f"one trim (45 m/s, 609.6 m):          {t_trim * 1e3:8.2f} ms   (target 50 ms)")
    print(f"full linearisation (A, B, C, D):     {t_lin * 1e3:8.2f} ms   (target 50 ms)")
    print(f"linearisation + modes + ranks:       {t_modes * 1e3:8.2f} ms")
    print(f"11-point speed sweep (30:60:3 m/s):  {t_sweep * 1e3:8.2f} ms   (target 500 ms)")


if __name__ == "__main__":
    main()
