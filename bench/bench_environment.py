"""The gymnasium vector environment's speed (`make bench`): 256 members of OLOOP1's level trim
flying the attitude task for 60 s, a numpy policy at 10 Hz over the 100 Hz model (RK4,
states recorded at 10 Hz), in member model steps per second, against JSBSim's single
aircraft in a Python loop of fdm.run() and `fdc sim` of the same ensemble, measured in this
process. Prints; asserts nothing.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_sim import OLOOP1, fdc_run, jsbsim_steps_per_second

MEMBERS, DURATION, RATE_HZ = 256, 60.0, 10.0
OVERRIDES = [f"time.duration={DURATION:g}", f"ensemble.members={MEMBERS}", "record=[states]"]


def environment_rate(overrides: list[str], repeat: int = 3) -> float:
    """Member model steps per second of whole episodes (reset, then steps to truncation)."""
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.stepping.environment import FlightVectorEnv

    scenario = read_scenario(OLOOP1, overrides).scenario
    task = {"type": "attitude", "pitch_deg": [-3.0, 3.0], "roll_deg": [-10.0, 10.0]}
    envs = FlightVectorEnv(scenario, task=task, rate_hz=RATE_HZ)
    rng = np.random.default_rng(0)
    gains = rng.normal(0.0, 0.05, (len(envs.observation_names), len(envs.action_names)))
    best = np.inf
    for seed in range(repeat):
        obs, _ = envs.reset(seed=seed)
        start = time.perf_counter()
        truncated = np.zeros(MEMBERS, dtype=bool)
        while not truncated.all():
            actions = np.tanh(obs @ gains)  # the policy: (256, n_obs) -> (256, n_actions)
            obs, _, _, truncated, _ = envs.step(actions)
        best = min(best, time.perf_counter() - start)
    return MEMBERS * round(DURATION * 100) / best


def main() -> None:
    reference = jsbsim_steps_per_second()
    for method in ("rk4", "ab2"):
        overrides = [*OVERRIDES, f"integrator.method={method}"]
        rate = environment_rate(overrides)
        integration, _, _, _ = fdc_run(overrides, repeat=2)
        sim_rate = MEMBERS * round(DURATION * 100) / integration
        if method == "rk4":
            line = (f"gym: vector env {MEMBERS} members, numpy policy {RATE_HZ:g} Hz over "
                    "100 Hz RK4: ")  # fmt: skip
        else:
            line = "gym: the same with AB2 (one model evaluation per step, as JSBSim's): "
        line += (
            f"{rate:12,.0f} member model steps/s   fdc sim of the same ensemble "
            f"{sim_rate:,.0f} ({rate / sim_rate:.2f}×, target ≥ 0.5×)"
        )
        if reference:
            line += f"   JSBSim single aircraft {reference:,.0f} steps/s ({rate / reference:.1f}×"
            line += ", target ≥ 5×)" if method == "rk4" else ")"
        elif method == "rk4":
            line += "   (JSBSim not installed: no reference)"
        print(line)


if __name__ == "__main__":
    main()
