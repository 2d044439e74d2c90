"""Autopilot speed figures (`make bench`). Prints; asserts nothing.

The APILOT3-like coupled ILS approach (scenarios/apilot3-ils-approach.yaml: category II errors,
ILS noise, sensor delays, boundary-layer wind, Dryden turbulence; 300 s at 100 Hz, stopping at
30 m) as a single run against JSBSim's c172p, and an ensemble of 100 such approaches, each
member with its own turbulence and noise seed.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from bench_sim import fdc_run, met, ratio_text  # noqa: E402

APPROACH = HERE.parent / "scenarios" / "apilot3-ils-approach.yaml"


def approach(overrides: list[str], repeat: int):
    """Best integration time, whole simulate() time, and the results over `repeat` runs."""
    return fdc_run(overrides, repeat, APPROACH)


def main() -> None:
    integration, whole, results, jsbsim = approach([], repeat=5)
    flown = float(results.time[np.isfinite(results["H"])][-1])
    steps = round(flown / 0.01)
    rate = steps / integration
    line = (
        f"autopilot: APILOT3-like approach, {flown:.0f} s @ 100 Hz RK4 (stops at 30 m), all "
        f"groups @ 10 Hz: {rate:12,.0f} steps/s (whole run incl. trim {steps / whole:,.0f} "
        "steps/s)"
    )
    print(line + ratio_text(rate, jsbsim, 1.5))

    members = 100
    start = time.perf_counter()
    integration, whole, results, _ = approach([f"ensemble={{members: {members}}}"], repeat=1)
    complete = results.metadata["complete"]
    print(
        f"autopilot: ensemble of {members} APILOT3-like approaches (own turbulence and noise "
        f"seeds): {whole:.1f} s wall time, integration {integration:.1f} s "
        f"(target ≤ 30 s: {met(whole <= 30)}; complete: {complete}; with the first load "
        f"{time.perf_counter() - start:.1f} s)"
    )


if __name__ == "__main__":
    main()
