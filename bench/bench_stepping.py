"""Stepped-simulation speed figures (`make bench`): fdc_cli.Simulation called from Python
against JSBSim's Python loop in the same process. Prints measurements; asserts nothing.

- sim.step() of one aircraft (RK4 at 100 Hz, recording at 10 Hz) per call against
  fdm.run() of JSBSim's c172p (its default 120 Hz);
- a Python pitch-attitude hold at 50 Hz over a 100 Hz model, through sim.run(controller=...),
  against JSBSim at 100 Hz with the same controller reading and writing its properties every
  second step.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_sim import jsbsim_c172p

ROOT = Path(__file__).resolve().parent.parent
OLOOP1 = ROOT / "scenarios" / "oloop1-elevator-block.yaml"
DURATION = 600.0  # [s] simulated per measurement


def best(function, repeat: int = 3) -> float:
    """The best wall time [s] of `repeat` calls of function(), which returns the time of the
    part it measures (or None: all of it)."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        measured = function()
        times.append(time.perf_counter() - start if measured is None else measured)
    return min(times)


class PitchHold:
    """A PI pitch-attitude hold with a pitch damper on scalars or arrays [rad]."""

    def __init__(self, theta_ref, dt: float, kp=-1.6, ki=-0.5, kq=0.6):
        self.theta_ref, self.dt, self.kp, self.ki, self.kq = theta_ref, dt, kp, ki, kq
        self.integral = 0.0

    def command(self, theta, q):
        error = self.theta_ref - theta
        self.integral = self.integral + self.ki * error * self.dt
        return self.kp * error + self.integral + self.kq * q


def fdc_figures() -> tuple[float, float, float]:
    """(seconds per sim.step() of one aircraft, model steps per second with the controller
    reading floats, the same with the controller on (members,) arrays)."""
    import fdc_cli

    sim = fdc_cli.Simulation(_long(OLOOP1))
    steps = round(DURATION / sim.dt)
    sim.step()  # the compiled kernels loaded

    def stepping():
        sim.reset()
        step = sim.step
        for _ in range(steps):
            step()

    per_step = best(stepping) / steps

    def controlled(scalar: bool):
        sim.reset()
        hold = PitchHold(sim.signals["theta"][0] + math.radians(2.0), 1 / 50)

        def vectorised(t, s):  # on (members,) arrays
            return {"deltae": hold.command(s["theta"], s["q"])}

        def one_value(t, s):  # on floats, as with JSBSim's properties
            return {"deltae": hold.command(s["theta"][0], s["q"][0])}

        start = time.perf_counter()
        sim.run(until=DURATION, rate_hz=50, controller=one_value if scalar else vectorised)
        return time.perf_counter() - start

    return (
        per_step,
        steps / best(lambda: controlled(scalar=True)),
        steps / best(lambda: controlled(scalar=False)),
    )


def _long(path: Path):
    """The scenario as a Scenario, DURATION long."""
    from fdc_cli.formats.scenario_file import read_scenario

    return read_scenario(path, [f"time.duration={DURATION:g}"]).scenario


def jsbsim_figures() -> tuple[float, float] | None:
    """(seconds per fdm.run() at 120 Hz, steps per second with the controller at 50 Hz over
    100 Hz), or None without JSBSim."""
    fdm = jsbsim_c172p()
    if fdm is None:
        return None
    steps = round(DURATION * 120)

    def stepping():
        run = fdm.run
        for _ in range(steps):
            run()

    per_step = best(stepping) / steps
    model_steps = round(DURATION * 100)

    def controlled():
        plant = jsbsim_c172p(0.01)
        hold = PitchHold(plant["attitude/theta-rad"] + math.radians(2.0), 1 / 50)
        start = time.perf_counter()
        for k in range(model_steps):
            if k % 2 == 0:
                command = hold.command(plant["attitude/theta-rad"], plant["velocities/q-rad_sec"])
                plant["fcs/elevator-cmd-norm"] = min(1.0, max(-1.0, command / 0.4))  # ±0.4 rad
            plant.run()
        return time.perf_counter() - start

    return per_step, model_steps / best(controlled)


def main() -> None:
    step, scalar, vectorised = fdc_figures()
    reference = jsbsim_figures()
    line = f"stepping: sim.step(), one aircraft, RK4 100 Hz   {step * 1e6:8.2f} µs per call"
    if reference:
        line += f"   JSBSim fdm.run() {reference[0] * 1e6:.2f} µs (target: ≤ JSBSim's)"
    print(line)
    line = f"stepping: Python controller 50 Hz over 100 Hz   {scalar:12,.0f} model steps/s"
    if reference:
        line += f"   JSBSim the same way {reference[1]:,.0f} steps/s (target: ≥ JSBSim's)"
    else:
        line += "   (JSBSim not installed: no reference)"
    print(line)
    print(
        f"stepping: the same controller on (members,) arrays {vectorised:12,.0f} model steps/s "
        "(numpy's cost per operation on a one-element array)"
    )


if __name__ == "__main__":
    main()
