"""Control laws against independent references: the blocks of FDC's Beaver autopilot fly
as the built-in modes do, and small closed-loop responses follow the closed-loop linear
model (`fdc linearize --scenario`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

import fdc_cli
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation import integrators
from fdc_cli.simulation.closed_loop import closed_loop_model
from fdc_cli.simulation.run import PreparedRun

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
COMPARED = ("V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi", "xe", "ye", "H",
            "deltae", "deltaa", "deltar")  # fmt: skip


@pytest.mark.parametrize("mode", ["pah", "alh"])
def test_the_autopilot_written_as_blocks_flies_as_the_built_in_mode(mode):
    built_in = fdc_cli.simulate(SCENARIOS / f"apilot1-{mode}.yaml")
    blocks = fdc_cli.simulate(SCENARIOS / "control" / f"apilot1-{mode}-blocks.yaml")
    assert np.array_equal(built_in.time, blocks.time)
    for name in COMPARED:
        a, b = built_in[name], blocks[name]
        scale = max(1.0, float(np.abs(a).max()))
        assert np.abs(a - b).max() <= 1e-9 * scale, name
    # the block version's own signals are the built-in autopilot's
    assert np.abs(blocks["act_in_e"] - built_in["autopilot/act_in_e"]).max() < 1e-12
    assert np.abs(blocks["cmd_e"] - built_in["autopilot/cmd_e"]).max() < 1e-12


def _perturbed_responses(path: Path, at: float, state: str, size: float, span: float,
                         overrides: tuple[str, ...] = ()):  # fmt: skip
    """(t, nonlinear, linear): the deviations of every closed-loop state from `at` [s] on
    after a kick of `size` in `state`, simulated and from the closed-loop linear model."""
    loaded = read_scenario(path, overrides)
    scenario, resources = loaded.scenario, loaded.resources
    model = closed_loop_model(scenario, resources, at)
    run = PreparedRun(scenario, resources)
    integrators.start(run)
    k0 = round(at / run.h)
    integrators.advance(run, k0)
    names = run.state_names
    # the same run without the kick gives the motion the kick is measured against
    reference = PreparedRun(scenario, resources)
    integrators.start(reference)
    integrators.advance(reference, k0)
    run.state[0, names.index(state)] += size
    keep = [names.index(s) for s in model.states]
    dx0 = np.zeros(len(keep))
    dx0[model.states.index(state)] = size
    times, nonlinear, linear = [], [], []
    steps = round(span / run.h)
    for k in range(1, steps + 1):
        integrators.advance(run, k0 + k)
        integrators.advance(reference, k0 + k)
        t = k * run.h
        times.append(t)
        nonlinear.append((run.state[0] - reference.state[0])[keep])
        linear.append(expm(model.A * t) @ dx0)
    return np.array(times), np.array(nonlinear), np.array(linear), model.states


@pytest.mark.parametrize(
    ("scenario", "state", "size", "compared"),
    [
        ("pitch-attitude-hold.yaml", "q", 0.005, ("q", "theta", "alpha")),
        ("yaw-damper.yaml", "r", 0.005, ("r", "beta", "p", "phi")),
        ("altitude-hold.yaml", "theta", 0.002, ("q", "theta", "alpha")),
    ],
)
def test_small_closed_loop_responses_follow_the_closed_loop_linear_model(
    scenario, state, size, compared
):
    """A kick at t = 1 s (before any pilot input or reference step) decays as the
    eigenvalues of the closed-loop Jacobian say, within 2 % of the response's peak."""
    _, nonlinear, linear, states = _perturbed_responses(
        SCENARIOS / "control" / scenario,
        at=1.0,
        state=state,
        size=size,
        span=3.5,
        overrides=("inputs.deltaa=[]",),
    )
    for name in compared:  # the states of the motion the kick excites
        j = states.index(name)
        peak = np.abs(linear[:, j]).max()
        error = np.abs(nonlinear[:, j] - linear[:, j]).max()
        assert error <= 0.02 * peak, (name, error, peak)
