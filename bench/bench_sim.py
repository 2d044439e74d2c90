"""Simulation speed figures against JSBSim (`make bench`). Prints; asserts nothing.

JSBSim (pip install jsbsim, the `bench` extra) runs its bundled c172p, trimmed, with output
disabled, at its default 120 Hz step, in this same process.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OLOOP1 = ROOT / "scenarios" / "oloop1-elevator-block.yaml"


def jsbsim_c172p(dt: float | None = None):
    """JSBSim's c172p trimmed level at 3000 ft, 100 kt (its step: dt [s], default 1/120 s);
    None without JSBSim."""
    try:
        import jsbsim
    except ImportError:
        return None
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("c172p")
    if dt is not None:
        fdm.set_dt(dt)
    fdm["ic/h-sl-ft"] = 3000.0
    fdm["ic/vc-kts"] = 100.0
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm.do_trim(1)
    return fdm


def jsbsim_steps_per_second(steps: int = 72_000) -> float | None:
    """Steps per second of JSBSim's c172p in a Python loop of fdm.run() (None if missing)."""
    fdm = jsbsim_c172p()
    if fdm is None:
        return None
    best = 0.0
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(steps // 3):
            fdm.run()
        best = max(best, (steps // 3) / (time.perf_counter() - start))
    return best


def fdc_run(overrides: list[str], repeat: int, scenario: Path = OLOOP1):
    """Best integration time, whole simulate() time and the results over `repeat` runs."""
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    loaded = read_scenario(scenario, overrides)
    simulate(loaded.scenario, loaded.resources)  # load the compiled kernels
    integration, whole = [], []
    for _ in range(repeat):
        start = time.perf_counter()
        results = simulate(loaded.scenario, loaded.resources)
        whole.append(time.perf_counter() - start)
        integration.append(results.metadata["integration_time"])
    return min(integration), min(whole), results


def end_to_end_seconds(repeat: int = 3) -> float:
    fdc = Path(sys.executable).parent / "fdc"
    times = []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(repeat):
            start = time.perf_counter()
            subprocess.run([str(fdc), "sim", str(OLOOP1), "-o", f"{folder}/r.h5", "-q"], check=True)
            times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    reference = jsbsim_steps_per_second()
    if reference is None:
        print(
            "sim: JSBSim not installed (pip install jsbsim, or `make bench` installs it); no ratios"
        )
    else:
        print(f"sim: JSBSim c172p, Python loop of run()  {reference:12,.0f} steps/s")

    steps = 60_000
    integration, whole, _ = fdc_run(["time.duration=600"], repeat=3)
    single = steps / integration
    line = (
        f"sim: single run 600 s @ 100 Hz RK4, all outputs @ 10 Hz: {single:12,.0f} steps/s "
        f"(whole run incl. trim {steps / whole:,.0f} steps/s)"
    )
    if reference:
        line += f"   ratio {single / reference:.1f}× (target ≥ 1×, aim 2×)"
    print(line)

    members = 1000
    integration, whole, _ = fdc_run(
        ["time.duration=60", f"ensemble.members={members}", "record=[states]"], repeat=2
    )
    rate = members * 6000 / integration
    line = (
        f"sim: ensemble {members} × 60 s @ 100 Hz RK4, states @ 10 Hz: {rate:12,.0f} member-steps/s"
    )
    if reference:
        line += f"   ratio {rate / reference:.1f}× (target ≥ 10×)"
    print(line)
    integration, whole, _ = fdc_run(
        [
            "time.duration=60",
            f"ensemble.members={members}",
            "record=[states]",
            "integrator.method=ab2",
        ],
        repeat=2,
    )
    rate = members * 6000 / integration
    line = (
        f"sim: the same with AB2 (one model evaluation per step, as JSBSim's default "
        f"integrators): {rate:12,.0f} member-steps/s"
    )
    if reference:
        line += f"   ratio {rate / reference:.1f}×"
    print(line)
    integration, whole, _ = fdc_run(["time.duration=60", f"ensemble.members={members}"], repeat=1)
    print(
        f"sim: the same, recording every signal group: {members * 6000 / integration:12,.0f} "
        "member-steps/s"
    )

    calm, _, _ = fdc_run(["time.duration=600"], repeat=5)
    turbulent, _, _ = fdc_run(
        ["time.duration=600", "turbulence={model: dryden, sigma: 1.0, scale_length: 150.0}"],
        repeat=5,
    )
    print(
        f"sim: Dryden turbulence adds {100 * (turbulent / calm - 1):.0f} % to a 600 s run's "
        "integration time (target ≤ 30 %)"
    )

    print(
        f"sim: `fdc sim oloop1` end to end (process start to file written): "
        f"{end_to_end_seconds():.2f} s (target ≤ 2 s)"
    )


if __name__ == "__main__":
    main()
