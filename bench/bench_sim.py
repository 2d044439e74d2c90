"""Simulation speed figures against JSBSim (`make bench`). Prints; asserts nothing.

JSBSim (pip install jsbsim, the `bench` extra) runs its bundled c172p, trimmed, with output
disabled, at its default 120 Hz step, in this same process.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OLOOP1 = ROOT / "scenarios" / "oloop1-elevator-block.yaml"


def jsbsim_aircraft(model: str, altitude_ft: float, speed_kt: float, dt: float | None = None,
                    trim_required: bool = True):  # fmt: skip
    """JSBSim's bundled `model` trimmed level at altitude_ft, speed_kt calibrated (its step:
    dt [s], default 1/120 s); None without JSBSim. trim_required False: an aircraft JSBSim
    does not trim runs untrimmed (a step costs the same)."""
    try:
        import jsbsim
    except ImportError:
        return None
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model(model)
    if dt is not None:
        fdm.set_dt(dt)
    fdm["ic/h-sl-ft"] = altitude_ft
    fdm["ic/vc-kts"] = speed_kt
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    try:
        fdm.do_trim(1)
    except Exception:
        if trim_required:
            raise
    return fdm


def jsbsim_c172p(dt: float | None = None):
    """JSBSim's c172p trimmed level at 3000 ft, 100 kt (its step: dt [s], default 1/120 s);
    None without JSBSim."""
    return jsbsim_aircraft("c172p", 3000.0, 100.0, dt)


_FDM: list = []  # the c172p, built once


def steps_per_second(fdm, steps: int) -> float:
    """Steps per second of `steps` calls of fdm.run() in a Python loop."""
    start = time.perf_counter()
    for _ in range(steps):
        fdm.run()
    return steps / (time.perf_counter() - start)


def jsbsim_burst(steps: int = 24_000) -> float | None:
    """Steps per second of one burst of JSBSim's c172p in a Python loop of fdm.run() (None
    without JSBSim)."""
    if not _FDM:
        fdm = jsbsim_c172p()
        if fdm is None:
            return None
        _FDM.append(fdm)
    return steps_per_second(_FDM[0], steps)


def jsbsim_steps_per_second(rounds: int = 3) -> float | None:
    """The best of `rounds` bursts of JSBSim (None without JSBSim)."""
    rates = [jsbsim_burst() for _ in range(rounds)]
    return None if rates[0] is None else max(rates)


def fdc_run(overrides: list[str], repeat: int, scenario: Path = OLOOP1):
    """(best integration time, best whole simulate() time, results, best JSBSim steps/s)
    over `repeat` alternations of a JSBSim burst and an fdc run: a machine busy for a
    moment slows one of each, and the best of each is taken (JSBSim None when missing)."""
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    loaded = read_scenario(scenario, overrides)
    simulate(loaded.scenario, loaded.resources)  # load the compiled kernels
    integration, whole, reference = [], [], []
    for _ in range(repeat):
        reference.append(jsbsim_burst())
        start = time.perf_counter()
        results = simulate(loaded.scenario, loaded.resources)
        whole.append(time.perf_counter() - start)
        integration.append(results.metadata["integration_time"])
    jsbsim = None if reference[0] is None else max(reference)
    return min(integration), min(whole), results, jsbsim


def ratio_text(rate: float, jsbsim: float | None, target: float, aim: float | None = None) -> str:
    """'ratio 6.1× JSBSim (target ≥ 5×: met)', or a note without JSBSim."""
    if jsbsim is None:
        return "   (JSBSim not installed: no ratio)"
    ratio = rate / jsbsim
    goal = f"target ≥ {target:g}×" + (f", aim {aim:g}×" if aim else "")
    return f"   ratio {ratio:.1f}× JSBSim {jsbsim:,.0f} steps/s ({goal}: {met(ratio >= target)})"


def met(ok: bool) -> str:
    return "met" if ok else "NOT met"


def fdc_command() -> list[str]:
    """The `fdc` of this Python (its script, else `python -m fdc_cli`)."""
    fdc = Path(sys.executable).parent / "fdc"
    return [str(fdc)] if fdc.exists() else [sys.executable, "-m", "fdc_cli"]


def end_to_end_seconds(command: list[str], repeat: int = 5, env: dict | None = None) -> float:
    """Best wall time of an `fdc` command (process start to exit) over `repeat` runs; in its
    own process unless `env` lets it use a warm server (bench_startup.py)."""
    env = env or {**os.environ, "FDC_SERVER": "0"}
    times = []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(repeat):
            start = time.perf_counter()
            subprocess.run([*fdc_command(), *command], check=True, capture_output=True,
                           cwd=folder, env=env)  # fmt: skip
            times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    if jsbsim_burst(100) is None:
        print("sim: JSBSim not installed (pip install jsbsim; `make bench` installs it): no ratios")

    steps = 60_000
    integration, whole, _, jsbsim = fdc_run(["time.duration=600"], repeat=5)
    single = steps / integration
    print(
        f"sim: single run 600 s @ 100 Hz RK4, all outputs @ 10 Hz: {single:12,.0f} steps/s "
        f"(whole run incl. trim {steps / whole:,.0f} steps/s)" + ratio_text(single, jsbsim, 5)
    )

    members = 1000
    ensemble = ["time.duration=60", f"ensemble.members={members}", "record=[states]"]
    integration, whole, _, jsbsim = fdc_run(ensemble, repeat=3)
    rate = members * 6000 / integration
    print(
        f"sim: ensemble {members} × 60 s @ 100 Hz RK4, states @ 10 Hz: {rate:12,.0f} "
        "member-steps/s" + ratio_text(rate, jsbsim, 15, aim=20)
    )
    integration, whole, _, jsbsim = fdc_run([*ensemble, "integrator.method=ab2"], repeat=3)
    rate = members * 6000 / integration
    print(
        f"sim: the same with AB2 (one model evaluation per step, as JSBSim's default "
        f"integrators): {rate:12,.0f} member-steps/s" + ratio_text(rate, jsbsim, 15)
    )
    everything = [*ensemble[:2], "record=[states, inputs, wind, derivatives, outputs]"]
    integration, whole, _, _ = fdc_run(everything, repeat=1)
    print(
        f"sim: the same, recording every signal group: {members * 6000 / integration:12,.0f} "
        "member-steps/s"
    )

    calm, _, _, _ = fdc_run(["time.duration=600"], repeat=5)
    turbulent, _, _, _ = fdc_run(
        ["time.duration=600", "turbulence={model: dryden, sigma: 1.0, scale_length: 150.0}"],
        repeat=5,
    )
    added = 100 * (turbulent / calm - 1)
    print(
        f"sim: Dryden turbulence adds {added:.0f} % to a 600 s run's integration time "
        f"(target ≤ 30 %: {met(added <= 30)})"
    )
    compile_times()  # (the end-to-end start-up figures: bench_startup.py)


def compile_times() -> None:
    """The last compile of each kind of run on this machine, as `fdc` remembered it
    (simulation/compilation.py), against the first-use targets."""
    import json

    from fdc_cli.model._jit import cache_base
    from fdc_cli.simulation.compilation import TIMES_FILE

    base = cache_base()
    path = None if base is None else base / TIMES_FILE
    try:
        times = json.loads(path.read_text()) if path else {}
    except (OSError, ValueError):
        times = {}
    plain, autopilot = times.get("plain"), times.get("autopilot")
    text = ", ".join(f"{kind} {seconds:.0f} s" for kind, seconds in sorted(times.items()))
    verdict = ""
    if plain is not None and autopilot is not None:
        verdict = f": {met(plain <= 10 and autopilot <= 15)}"
    print(
        f"sim: last compile of each kind of run here: {text or 'none remembered'} (targets: "
        f"none after `make install`; without warm-up plain ≤ 10 s, then the autopilot ≤ 15 s"
        f"{verdict})"
    )


if __name__ == "__main__":
    main()
