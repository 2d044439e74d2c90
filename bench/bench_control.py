"""Control-law speed figures (`make bench`): what a ten-block controller costs a single run
and a 1000-member ensemble. Prints measurements; asserts nothing."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_sim import fdc_run, met, ratio_text

SCENARIO = Path(__file__).resolve().parent / "ten-block-controller.yaml"


def interleaved_best(overrides: list[list[str]], repeat: int) -> list[float]:
    """Best integration time of the scenario under each set of overrides, run in turn
    `repeat` times: a machine that slows for a while slows both sides of the comparison
    alike (two blocks of runs, one after the other, gave shares from 4 % to 48 %)."""
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    loaded = [read_scenario(SCENARIO, o) for o in overrides]
    for run in loaded:
        simulate(run.scenario, run.resources)  # load the compiled kernels
    best = [float("inf")] * len(loaded)
    for _ in range(repeat):
        for j, run in enumerate(loaded):
            seconds = simulate(run.scenario, run.resources).metadata["integration_time"]
            best[j] = min(best[j], seconds)
    return best


def main() -> None:
    plain, controlled = interleaved_best([["control=null"], []], repeat=11)
    added = 100 * (controlled / plain - 1)
    print(
        f"control: a ten-block controller adds {added:.0f} % to a 600 s run's integration "
        f"time ({plain:.3f} s -> {controlled:.3f} s, best of 11 interleaved; "
        f"target ≤ 30 %: {met(added <= 30)})"
    )
    members = 1000
    overrides = ["time.duration=60", f"ensemble.members={members}", "record=[states]"]
    integration, _, _, jsbsim = fdc_run(overrides, repeat=3, scenario=SCENARIO)
    rate = members * 6000 / integration
    print(
        f"control: ensemble {members} × 60 s with it, RK4, states @ 10 Hz: "
        f"{rate:12,.0f} member-steps/s" + ratio_text(rate, jsbsim, 10)
    )


if __name__ == "__main__":
    main()
