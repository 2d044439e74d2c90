"""Control-law speed figures (`make bench`): what a ten-block controller costs a single run
and a 1000-member ensemble. Prints measurements; asserts nothing."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_sim import fdc_run, met, ratio_text

SCENARIO = Path(__file__).resolve().parent / "ten-block-controller.yaml"


def main() -> None:
    plain, _, _, _ = fdc_run(["control=null"], repeat=5, scenario=SCENARIO)
    controlled, _, _, _ = fdc_run([], repeat=5, scenario=SCENARIO)
    added = 100 * (controlled / plain - 1)
    print(
        f"control: a ten-block controller adds {added:.0f} % to a 600 s run's integration "
        f"time ({plain:.3f} s -> {controlled:.3f} s; target ≤ 30 %: {met(added <= 30)})"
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
