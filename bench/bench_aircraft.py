"""Speed figures of the F-16 (aircraft/f16.yaml) beside the Beaver and JSBSim's own f16
(`make bench`). Prints; asserts nothing.

- the model derivative: one state, and per member of an ensemble of 1000, against the
  Beaver's (target: at most 2× its cost);
- a 1000-member RK4 ensemble of the F-16 (scenarios/f16/pitch-doublet.yaml, the doublet's
  amplitude varied per member) against JSBSim's f16 stepped in a Python loop of fdm.run()
  (target ≥ 5×), the two alternated in this process.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from bench_sim import jsbsim_aircraft, steps_per_second

from bench import median_time

ROOT = Path(__file__).resolve().parent.parent
DOUBLET = ROOT / "scenarios" / "f16" / "pitch-doublet.yaml"
ENSEMBLE = [
    "ensemble.members=1000",
    'ensemble.vary=[{path: "inputs.deltae[0].amplitude_deg", uniform: [0.5, 1.5]}]',
]


def derivative_costs(name: str, speed: float, altitude: float) -> tuple[float, float]:
    """(one state [s], per member of 1000 [s]) of the aircraft's derivative at a level trim."""
    import fdc_cli

    aircraft = fdc_cli.load_aircraft(name)
    point = fdc_cli.trim(name, speed=speed, altitude=altitude)
    x, u = point.x, point.u
    aircraft.derivatives(x, u)
    single = median_time(lambda: aircraft.derivatives(x, u), repeat=21, inner=2000)
    rng = np.random.default_rng(0)
    X = np.tile(x, (1000, 1)) + rng.normal(0, 0.01, (1000, len(x)))
    U = np.tile(u, (1000, 1))
    aircraft.derivatives(X, U)
    ensemble = median_time(lambda: aircraft.derivatives(X, U), repeat=21, inner=50) / 1000
    return single, ensemble


def main() -> None:
    beaver = derivative_costs("beaver", 45.0, 609.6)
    f16 = derivative_costs("f16", 153.0, 1524.0)
    print(
        f"f16: derivative, one state {f16[0] * 1e6:6.2f} µs (Beaver {beaver[0] * 1e6:.2f} µs: "
        f"{f16[0] / beaver[0]:.2f}×); per member of 1000 {f16[1] * 1e6:.3f} µs (Beaver "
        f"{beaver[1] * 1e6:.3f} µs: {f16[1] / beaver[1]:.2f}×)   (target ≤ 2×: "
        f"{'met' if f16[1] <= 2 * beaver[1] else 'NOT met'})"
    )
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.engine import simulate

    loaded = read_scenario(DOUBLET, ENSEMBLE)
    simulate(loaded.scenario, loaded.resources)  # load the compiled kernels
    fdm = jsbsim_aircraft("f16", 10000.0, 400.0, trim_required=False)
    rates, reference = [], []
    for _ in range(3):
        if fdm is not None:
            reference.append(steps_per_second(fdm, 12_000))
        results = simulate(loaded.scenario, loaded.resources)
        steps = 1000 * loaded.scenario.time.steps
        rates.append(steps / results.metadata["integration_time"])
    rate = max(rates)
    line = f"f16: 1000-member RK4 ensemble (pitch doublet) {rate:12,.0f} member-steps/s"
    if fdm is None:
        print(line + "   (JSBSim not installed: no ratio)")
        return
    jsbsim = max(reference)
    ratio = rate / jsbsim
    print(
        f"{line}   ratio {ratio:.1f}× JSBSim f16 {jsbsim:,.0f} steps/s (target ≥ 5×: "
        f"{'met' if ratio >= 5 else 'NOT met'})"
    )


if __name__ == "__main__":
    main()
