"""Python controllers in the loop: a Python version of a compiled discrete control law flies
the same; commands are held, recorded and checked."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

import fdc_cli
from fdc_cli.errors import UsageError

ROOT = Path(__file__).resolve().parents[2]
CONTROL = ROOT / "scenarios" / "control"
RATE_HZ = 20.0


def pitch_hold_scenario(with_blocks: bool) -> dict:
    """pitch-attitude-hold-20hz.yaml with its controller's elevator output direct (no
    actuator: a Python controller commands the elevator itself), recording every step;
    with_blocks False: without the control section."""
    scenario = yaml.safe_load((CONTROL / "pitch-attitude-hold-20hz.yaml").read_text())
    controller = yaml.safe_load((CONTROL / "controllers" / "pitch-attitude-hold.yaml").read_text())
    del controller["actuators"], controller["description"]
    scenario["control"] = {**controller, "sample_rate_hz": RATE_HZ} if with_blocks else None
    scenario["time"]["output_interval"] = scenario["time"]["step"]  # every step recorded
    return scenario


class PitchHold:
    """The controller of controllers/pitch-attitude-hold.yaml sampled at RATE_HZ, written
    out: a PI law on the attitude error (output limited to ±15°, back-calculation
    anti-windup with the tracking time Ti = |kp/ki|, forward-Euler integral as the compiled
    discrete PID's) plus q feedback; the reference steps 2° at t = 5 s."""

    kp, ki, damper, limit = -1.6, -0.5, 0.6, np.radians(15.0)

    def __init__(self, theta_trim: np.ndarray):
        self.theta_trim, self.integral = theta_trim, np.zeros_like(theta_trim)

    def __call__(self, t: float, signals) -> dict:
        reference = self.theta_trim + (np.radians(2.0) if t >= 5.0 else 0.0)
        error = reference - signals["theta"]
        unlimited = self.kp * error + self.integral
        limited = np.clip(unlimited, -self.limit, self.limit)
        tracking = abs(self.kp / self.ki)
        rate = self.ki * error + (limited - unlimited) / tracking
        self.integral = self.integral + rate / RATE_HZ
        return {"deltae": limited + self.damper * signals["q"]}


def test_a_python_controller_flies_as_the_compiled_discrete_control_law():
    compiled = fdc_cli.simulate(pitch_hold_scenario(with_blocks=True))
    sim = fdc_cli.Simulation(pitch_hold_scenario(with_blocks=False))
    controller = PitchHold(sim.signals["theta"])
    sim.run(until=7.3, controller=controller, rate_hz=RATE_HZ)
    sim.run(until=20, controller=controller, rate_hz=RATE_HZ)  # continues the schedule
    flown = sim.results()
    assert flown.metadata["complete"]
    theta = compiled["theta"]
    assert np.ptp(theta) > np.radians(1.5)  # it did fly the step
    for name in ("V", "alpha", "q", "theta", "H", "xe"):
        np.testing.assert_allclose(flown[name], compiled[name], rtol=0, atol=1e-9, err_msg=name)
    # the commands are recorded in the inputs, held between the 20 Hz samples
    np.testing.assert_allclose(flown["deltae"], compiled["deltae"], rtol=0, atol=1e-9)
    deltae = flown["deltae"][495:510]
    assert np.all(deltae[:5] == deltae[0]) and deltae[5] != deltae[4]  # a new sample at 5 s


def test_commands_are_held_added_to_trim_inputs_and_recorded():
    sim = fdc_cli.Simulation(pitch_hold_scenario(with_blocks=False), members=3)
    trim = sim.signals["deltae"]
    sim.set_commands(deltae=np.radians([0.0, 1.0, -1.0]))
    assert np.allclose(sim.signals["deltae"] - trim, np.radians([0.0, 1.0, -1.0]))
    sim.run(until=1.0)
    assert np.allclose(sim.commands["deltae"], np.radians([0.0, 1.0, -1.0]))
    recorded = sim.results()["deltae"]  # (members, samples so far)
    assert recorded.shape == (3, 101)
    np.testing.assert_allclose(recorded[:, 0] - trim, np.radians([0.0, 1.0, -1.0]), atol=1e-15)
    q = sim.signals["q"]
    assert q[1] < 0.0 < q[2]  # trailing edge down pitches the nose down (and up)


def test_controller_rates_and_commands_are_checked():
    sim = fdc_cli.Simulation(pitch_hold_scenario(with_blocks=False))
    with pytest.raises(UsageError, match="rate_hz = 30: the controller runs every whole number"):
        sim.run(until=1, controller=lambda t, s: None, rate_hz=30)
    with pytest.raises(UsageError, match="rate_hz = 200"):
        sim.run(until=1, controller=lambda t, s: None, rate_hz=200)
    with pytest.raises(UsageError, match="command 'elevator': not an input; the inputs are"):
        sim.run(until=1, controller=lambda t, s: {"elevator": 0.0})
    with pytest.raises(UsageError, match=r"command deltae: \(2,\) values for 1 members"):
        sim.set_commands(deltae=[0.0, 1.0])
    with pytest.raises(UsageError, match="command n: values must be finite"):
        sim.set_commands(n=np.nan)
    with pytest.raises(UsageError, match="a controller returns a mapping"):
        sim.run(until=1, controller=lambda t, s: 0.1)
