"""Loop analysis of scenario control laws: broken loops and their margins, against
python-control, an independent crossover search, the nonlinear simulation and a loop whose
L(s) is known in closed form."""

from __future__ import annotations

import cmath
import copy
import math

import numpy as np
import pytest

from fdc_cli import simulate
from fdc_cli.analysis.margins import loop_margins, loop_response
from fdc_cli.errors import UsageError
from fdc_cli.formats.resources import resolve_resources
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.simulation.closed_loop import closed_loop_model
from fdc_cli.simulation.loops import broken_loop, broken_loops, loop_choices
from fdc_cli.simulation.scenario import Scenario

from ..conftest import ROOT
from .loop_scenarios import (
    ANALYTIC,
    ANALYTIC_GAIN,
    DAMPER,
    DAMPER_GAIN,
    crossovers,
    response,
    with_gain,
)

PITCH_HOLD = ROOT / "scenarios" / "control" / "pitch-attitude-hold.yaml"


def loaded(data: dict):
    scenario = Scenario.model_validate(data)
    return scenario, resolve_resources(scenario)


@pytest.fixture(scope="module")
def damper():
    scenario, resources = loaded(DAMPER)
    return broken_loops(scenario, resources, ["deltae", "damper", "q_sensor"])


def closed_poles(model) -> np.ndarray:
    """The poles of the loop closed with negative feedback: 1 + L(s) = 0."""
    gain = np.linalg.solve(np.eye(1) + model.D, model.C)
    return np.linalg.eigvals(model.A - model.B @ gain)


def same_set(a, b, tol) -> bool:
    """Whether the eigenvalues a and b are the same (each matched to its nearest)."""
    rest = list(b)
    if len(a) != len(rest):
        return False
    for x in a:
        k = int(np.argmin([abs(x - y) for y in rest]))
        if abs(x - rest[k]) > tol * max(1.0, abs(x)):
            return False
        rest.pop(k)
    return True


# -- the broken model --------------------------------------------------------------------------


def test_broken_model_names_and_sign_convention(damper):
    model = damper[0]
    assert model.inputs == ("break_in",) and model.outputs == ("deltae",)
    assert "control_q_sensor.x0" in model.states
    assert "control_actuator_deltae.position" in model.states
    assert not {"xe", "ye", "ground"} & set(model.states)
    assert model.info["broken_loop"] == "deltae" and model.info["signal"] == "damper"
    assert "negative feedback" in model.info["sign_convention"]
    # at low frequency the damper opposes the pitch rate: L(j·2) has a positive real part
    assert response(model, 2.0).real > 0.0
    # breaking anywhere in a single loop gives the same loop transfer function
    for other in damper[1:]:
        for w in (0.1, 1.0, 5.0, 13.0, 50.0):
            assert response(other, w) == pytest.approx(response(model, w), rel=1e-6)


def test_closing_the_broken_loops_gives_the_closed_loop_modes():
    # the pitch-attitude hold at t = 8 s (after its 2 deg step: the elevator holds an offset,
    # the PID integral is charged): each loop broken alone and closed again has the
    # eigenvalues of the closed-loop linearisation of the scenario as written
    scenario = read_scenario(PITCH_HOLD)
    closed = closed_loop_model(scenario.scenario, scenario.resources, 8.0)
    reference = np.linalg.eigvals(closed.A)
    loops = ["deltae", "attitude", "pitch_damper", "theta_error"]
    for model in broken_loops(scenario.scenario, scenario.resources, loops, 8.0):
        assert model.info["time"] == pytest.approx(8.0)
        assert abs(model.point["break_in"]) > 1e-5  # the loop signal is not zero there
        assert set(model.states) == set(closed.states)
        assert same_set(closed_poles(model), reference, 1e-5), model.info["broken_loop"]


def test_a_negated_signal_gives_the_same_loop():
    data = copy.deepcopy(DAMPER)
    data["control"]["blocks"]["damper"]["gain"] = -DAMPER_GAIN
    data["control"]["outputs"]["deltae"] = "-damper"
    scenario, resources = loaded(data)
    model = broken_loop(scenario, resources, "deltae")
    base, _ = loaded(DAMPER)
    reference = broken_loop(base, resources, "deltae")
    assert model.info["signal"] == "-damper"
    for w in (0.3, 3.0, 30.0):
        assert response(model, w) == pytest.approx(response(reference, w), rel=1e-6)


def test_choices_and_errors():
    scenario, resources = loaded(DAMPER)
    assert loop_choices(scenario.control) == ["deltae", "q_sensor", "damper"]
    with pytest.raises(UsageError, match=r"unknown loop 'elevator'.*deltae, q_sensor, damper"):
        broken_loop(scenario, resources, "elevator")
    with pytest.raises(UsageError, match="within the scenario's duration"):
        broken_loop(scenario, resources, "deltae", time=99.0)
    data = copy.deepcopy(DAMPER)
    data["control"]["blocks"]["spare"] = {"type": "gain", "input": "q", "gain": 1.0}
    spare, _ = loaded(data)
    with pytest.raises(UsageError, match="no block or control output reads it"):
        broken_loop(spare, resources, "spare")
    open_loop, _ = loaded({k: v for k, v in DAMPER.items() if k != "control"})
    with pytest.raises(UsageError, match="no control section"):
        broken_loop(open_loop, resources, "deltae")


# -- (a) margins against python-control and an independent search ------------------------------


def test_margins_agree_with_python_control_and_an_independent_search(damper):
    import control

    model = damper[0]
    margins = loop_margins(model)
    # python-control on a system built here from the matrices
    system = control.ss(model.A, model.B, model.C, model.D)
    with np.errstate(all="ignore"):  # its polynomial method meets poles at ω = 0
        gm, pm, _, wpc, wgc, _ = control.stability_margins(system)
    assert margins.gain_margin == pytest.approx(gm, rel=1e-9)
    assert margins.phase_crossover == pytest.approx(wpc, rel=1e-9)
    assert margins.phase_margin_deg == pytest.approx(pm, rel=1e-9)
    assert margins.gain_crossover == pytest.approx(wgc, rel=1e-9)
    # brentq on |L(jω)| = 1 and Im L(jω) = 0 from (jωI - A)^-1
    gains, phases = crossovers(model)
    (w180, gain_margin) = min(phases, key=lambda p: abs(math.log(p[1])))
    assert margins.phase_crossover == pytest.approx(w180, rel=1e-7)
    assert margins.gain_margin == pytest.approx(gain_margin, rel=1e-7)
    assert margins.gain_margin_db == pytest.approx(20 * math.log10(gain_margin), rel=1e-7)
    wc, phase = min(gains, key=lambda g: abs(g[1]))
    assert margins.gain_crossover == pytest.approx(wc, rel=1e-7)
    assert margins.phase_margin_deg == pytest.approx(phase, abs=1e-6)
    delay = min(math.radians(p % 360.0) / w for w, p in gains)
    assert margins.delay_margin == pytest.approx(delay, rel=1e-7)
    assert 5.0 < margins.gain_margin < 20.0 and 5.0 < margins.phase_crossover < 30.0


# -- (b) the gain margin against the nonlinear simulation ---------------------------------------


def _growth(gain: float) -> float:
    """Ratio of the pitch-rate oscillation's size late in the run to early in it, after a
    0.2 deg elevator pulse of 0.1 s (the nonlinear closed loop, fixed-step RK4)."""
    data = with_gain(DAMPER, "damper", gain)
    data["inputs"] = {
        "deltae": [{"type": "block", "start": 0.2, "duration": 0.1, "amplitude_deg": 0.2}]
    }
    results = simulate(data)
    t, q = results.time, results["q"]

    def size(start, end):  # peak to peak about a quadratic trend (the slow modes)
        window = (t >= start) & (t < end)
        trend = np.polyval(np.polyfit(t[window], q[window], 2), t[window])
        return np.ptp(q[window] - trend)

    return size(12.0, 14.0) / size(1.0, 3.0)


def test_gain_margin_predicts_the_nonlinear_stability_boundary(damper):
    gm = loop_margins(damper[0]).gain_margin
    assert _growth(0.95 * gm * DAMPER_GAIN) < 0.5  # decays below the predicted margin
    assert _growth(1.05 * gm * DAMPER_GAIN) > 2.0  # grows above it


# -- (c) a loop known in closed form ----------------------------------------------------------


def test_analytic_loop():
    k = ANALYTIC_GAIN
    scenario, resources = loaded(ANALYTIC)
    models = broken_loops(scenario, resources, ["y3", "e", "y1"])
    wc = math.sqrt(k ** (2.0 / 3.0) - 1.0)  # |k/(jω+1)^3| = 1
    pm = 180.0 - 3.0 * math.degrees(math.atan(wc))
    for model in models:
        for w in (0.01, 0.5, 1.0, math.sqrt(3.0), 10.0):
            assert response(model, w) == pytest.approx(k / (1j * w + 1.0) ** 3, rel=1e-7)
        margins = loop_margins(model)
        assert margins.phase_crossover == pytest.approx(math.sqrt(3.0), rel=1e-7)
        assert margins.gain_margin == pytest.approx(8.0 / k, rel=1e-7)
        assert margins.gain_crossover == pytest.approx(wc, rel=1e-7)
        assert margins.phase_margin_deg == pytest.approx(pm, rel=1e-7)
        assert margins.delay_margin == pytest.approx(math.radians(pm) / wc, rel=1e-7)
    # the frequency response python-control computes for the plots
    data = loop_response(models[0], omega=[0.2, 2.0])
    expected = [k / (1j * w + 1.0) ** 3 for w in (0.2, 2.0)]
    assert data.response == pytest.approx(expected, rel=1e-7)
    assert data.phase_deg[1] == pytest.approx(math.degrees(cmath.phase(expected[1])) - 360.0)


def test_a_loop_free_input_has_infinite_margins():
    scenario, resources = loaded(ANALYTIC)
    model = broken_loop(scenario, resources, "deltaf")  # the flaps feed nothing back
    assert all(abs(response(model, w)) < 1e-9 for w in (0.01, 1.0, 100.0))
    margins = loop_margins(model).to_dict()
    assert margins["gain_margin"] == "inf" and margins["phase_margin_deg"] == "inf"
    assert margins["phase_crossover_rad_s"] is None and margins["gain_crossover_rad_s"] is None
    assert margins["delay_margin_s"] == "inf"


def test_sampled_controller_is_analysed_in_its_continuous_design():
    data = copy.deepcopy(DAMPER)
    data["control"]["sample_rate_hz"] = 50
    scenario, resources = loaded(data)
    model = broken_loop(scenario, resources, "deltae")
    assert model.info["sample_rate_hz"] == 50
    margins = loop_margins(model)
    assert "continuous design" in margins.notes[0]
    base, _ = loaded(DAMPER)
    assert margins.gain_margin == pytest.approx(loop_margins(broken_loop(base, resources,
                                                "deltae")).gain_margin)  # fmt: skip
