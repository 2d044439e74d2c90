"""Closed-loop linearisation with the autopilot engaged, against the nonlinear closed loop."""

import numpy as np
import pytest
from scipy.linalg import expm

from fdc_cli.analysis.linearize import linearize
from fdc_cli.analysis.modes import modes
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation.closed_loop import (
    closed_loop_model,
    closed_loop_modes,
    closed_loop_point,
)

from ..conftest import ROOT

PAH = ROOT / "scenarios" / "apilot1-pah.yaml"


@pytest.fixture(scope="module")
def pah():
    loaded = read_scenario(PAH)
    return loaded, closed_loop_model(loaded.scenario, loaded.resources, 20.0)


def test_linear_closed_loop_predicts_the_nonlinear_closed_loop(pah):
    # perturb the closed loop at t = 20 s and fly the nonlinear closed loop (the derivative the
    # simulation integrates, discrete state frozen) against exp(A t) of the linearisation
    loaded, model = pah
    _, y0, f, names = closed_loop_point(loaded.scenario, loaded.resources, 20.0)
    keep = [names.index(s) for s in model.states]
    dy = np.zeros_like(y0)
    dy[names.index("q")] = 0.01  # 0.6 deg/s pitch-rate disturbance
    y, h = y0 + dy, 0.005
    ref = y0.copy()  # the reference motion is not quite steady: subtract it
    for _ in range(int(4.0 / h)):
        for state, deriv in ((y, f), (ref, f)):
            k1 = deriv(state)
            k2 = deriv(state + 0.5 * h * k1)
            k3 = deriv(state + 0.5 * h * k2)
            k4 = deriv(state + h * k3)
            state += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    nonlinear = (y - ref)[keep]
    linear = expm(model.A * 4.0) @ dy[keep]
    for name in ("theta", "q", "alpha", "V"):
        k = model.states.index(name)
        assert nonlinear[k] == pytest.approx(linear[k], rel=0.05, abs=1e-5), name


def test_pitch_attitude_hold_damps_the_phugoid(pah):
    _, model = pah
    closed = {m.name: m for m in closed_loop_modes(model)}
    assert all(m.eigenvalue.real < 1e-3 for m in closed.values())  # stable but integrators
    open_loop = linearize(model_aircraft(), *trim_point()).longitudinal()
    phugoid_open = next(m for m in modes(open_loop.A, open_loop.states) if m.name == "phugoid")
    assert phugoid_open.zeta < 0.1
    assert closed["phugoid"].zeta > 0.5  # the control law's damping
    assert any(name.startswith("autopilot: actuator") for name in closed)


def model_aircraft():
    from fdc_cli import load_aircraft

    return load_aircraft("beaver")


def trim_point():
    from fdc_cli.analysis.trim import TrimCondition, trim

    result = trim(model_aircraft(), TrimCondition(speed=45.0, altitude=609.6))
    return result.x, result.u


def test_cli_closed_loop_table(fdc):
    result = fdc("linearize", "--scenario", PAH, "--at", "20")
    assert result.code == 0, result.err
    assert "closed-loop modes" in result.out and "phugoid" in result.out
    assert fdc("linearize", "--scenario", PAH).code == 2
    assert fdc("linearize", "--scenario", PAH, "--at", "500").code == 2
