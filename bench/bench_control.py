"""Control-law speed figures (`make bench`): what a ten-block controller costs a single run
and a 1000-member ensemble. Prints measurements; asserts nothing."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_sim import fdc_run, jsbsim_steps_per_second

SCENARIO = Path(__file__).resolve().parent / "ten-block-controller.yaml"


def main() -> None:
    reference = jsbsim_steps_per_second()
    plain, _, _ = fdc_run(["control=null"], repeat=5, scenario=SCENARIO)
    controlled, _, _ = fdc_run([], repeat=5, scenario=SCENARIO)
    print(
        f"control: a ten-block controller adds {100 * (controlled / plain - 1):.0f} % to a "
        f"600 s run's integration time ({plain:.3f} s -> {controlled:.3f} s; target ≤ 30 %)"
    )
    members = 1000
    overrides = ["time.duration=60", f"ensemble.members={members}", "record=[states]"]
    integration, _, _ = fdc_run(overrides, repeat=2, scenario=SCENARIO)
    rate = members * 6000 / integration
    line = (
        f"control: ensemble {members} × 60 s with it, RK4, states @ 10 Hz: "
        f"{rate:12,.0f} member-steps/s"
    )
    if reference:
        line += f"   ratio {rate / reference:.1f}× JSBSim (target ≥ 10×)"
    print(line)


if __name__ == "__main__":
    main()
