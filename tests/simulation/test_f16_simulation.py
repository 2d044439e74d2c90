"""The F-16 (aircraft/f16.yaml, a jet engine with its own state) in the compiled loop.

Independent references: the model's state derivative integrated by scipy's DOP853 at tight
tolerances (a smooth elevator input), the power lag's closed-form response to a throttle
ramp, the model's own outputs function at the recorded states, and the bundled scenarios'
checks. The loop reuses the kernels of the Beaver's plain runs (same argument types).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import fdc_cli
from fdc_cli.errors import UsageError
from fdc_cli.formats.scenario_file import read_scenario
from fdc_cli.model.signals import STATE_NAMES
from fdc_cli.simulation.checks import evaluate_checks
from tests.conftest import ROOT

TRIM = {"trim": {"speed": 153.0, "altitude": 1524}}
STEP = {"type": "step", "start": 0.5, "amplitude": 0.1}
SINE = {"type": "sine", "start": 1, "duration": 5, "frequency_hz": 0.4, "amplitude_deg": 0.5}
RAMP = {"type": "rate_limited_step", "start": 2, "amplitude": 0.1, "rate": 0.05}


def f16_scenario(**sections) -> dict:
    return {"aircraft": "f16", "initial": TRIM, **sections}


@pytest.fixture(scope="module")
def aircraft():
    return fdc_cli.load_aircraft("f16")


@pytest.fixture(scope="module")
def sine_run():
    """An elevator sine (0.5 deg, 0.4 Hz, two periods from t = 1 s): smooth inputs."""
    scenario = f16_scenario(
        time={"duration": 8, "step": 0.01, "output_interval": 0.05},
        inputs={"deltae": [SINE]},
    )
    return fdc_cli.simulate(scenario)


def test_the_loop_flies_the_models_derivative(sine_run, aircraft):
    """The loop's RK4 at 0.01 s against DOP853 (rtol 1e-11) on Aircraft.derivatives with the
    same input: every one of the 13 states within 1e-6 of its scale."""
    r = sine_run
    names = aircraft.state_names
    x0 = np.array([r.groups["states"][n][0] for n in names])
    u0 = np.array([r.groups["inputs"][n][0] for n in aircraft.input_names])
    amplitude, f = math.radians(0.5), 0.4

    def rate(t, x):
        u = u0.copy()
        if 1.0 <= t < 6.0:
            u[0] += amplitude * math.sin(2 * math.pi * f * (t - 1.0))
        return aircraft.derivatives(x, u)

    segments = [(0.0, 1.0), (1.0, 6.0), (6.0, 8.0)]
    x, reference = x0, {}
    for a, b in segments:
        times = r.time[(r.time >= a) & (r.time <= b)]
        sol = solve_ivp(rate, (a, b), x, method="DOP853", rtol=1e-11, atol=1e-12, t_eval=times)
        reference.update({round(t, 6): sol.y[:, k] for k, t in enumerate(sol.t)})
        x = sol.y[:, -1]
    expected = np.array([reference[round(t, 6)] for t in r.time])
    got = np.stack([r.groups["states"][n] for n in names], axis=1)
    scale = np.maximum(np.abs(expected).max(axis=0), 1e-3)
    assert np.abs(got - expected).max(axis=0) / scale == pytest.approx(np.zeros(13), abs=1e-6)
    assert np.ptp(r.groups["states"]["q"]) > math.radians(0.3)  # the input did something


def test_the_results_carry_the_f16s_own_signals(sine_run, aircraft):
    r = sine_run
    assert tuple(r.groups["states"]) == aircraft.state_names
    assert tuple(r.groups["inputs"]) == ("deltae", "deltaa", "deltar", "deltaf", "throttle")
    assert "powdot" in r.groups["derivatives"] and "n" not in r.groups["inputs"]
    assert r.units_of("states/pow") == "%" and r.units_of("derivatives/powdot") == "%/s"
    assert r.units_of("inputs/throttle") == "1"
    assert "dpt" not in r.groups["outputs"] and "P" not in r.groups["outputs"]
    assert set(r.groups["outputs"]) == set(aircraft.output_names)


def test_the_recorded_outputs_are_the_models(sine_run, aircraft):
    """At every recorded sample the loop's outputs equal Aircraft.outputs at the recorded
    state and inputs (still air), to round-off."""
    r = sine_run
    X = np.stack([r.groups["states"][n] for n in aircraft.state_names], axis=1)
    U = np.stack([r.groups["inputs"][n] for n in aircraft.input_names], axis=1)
    expected = aircraft.outputs(X, U)
    for name in ("qdyn", "M", "Xp", "Az", "gamma", "Cm", "Hdot", "Vc"):
        np.testing.assert_allclose(r.groups["outputs"][name], expected[name], rtol=1e-12,
                                   atol=1e-12)  # fmt: skip
    assert r.groups["outputs"]["Xp"][0] > 0  # the thrust


def test_the_power_level_lags_the_throttle_as_the_book_says():
    """A throttle ramp of +0.1 at 0.05 1/s from t = 2 s below military power: the commanded
    power Pc = 64.94 thtl, and pow follows dpow/dt = Pc - pow (the lag's rate 1 1/s while
    Pc - pow <= 25 %): closed form p = Pc0 + s (tau - 1 + exp(-tau)) on the ramp (slope
    s = 64.94 * 0.05 %/s), then the exponential approach to Pc0 + 2 s."""
    scenario = f16_scenario(
        time={"duration": 10, "step": 0.01, "output_interval": 0.05},
        inputs={"throttle": [RAMP]},
    )
    r = fdc_cli.simulate(scenario)
    t, power = r.time, r.groups["states"]["pow"]
    p0 = power[0]
    assert p0 == pytest.approx(64.94 * r.groups["inputs"]["throttle"][0], rel=1e-12)
    s = 64.94 * 0.05
    tau = np.clip(t - 2.0, 0.0, None)
    on_ramp = p0 + s * (np.minimum(tau, 2.0) - 1.0 + np.exp(-np.minimum(tau, 2.0)))
    end = p0 + 2.0 * s
    after = end - (end - (p0 + s * (1.0 + math.exp(-2.0)))) * np.exp(-(tau - 2.0))
    expected = np.where(tau <= 2.0, on_ramp, after)
    np.testing.assert_allclose(power, expected, atol=1e-8)
    assert r.groups["derivatives"]["powdot"][-1] == pytest.approx(
        end - power[-1], abs=1e-9
    )  # the recorded rate is the lag's


def test_an_explicit_state_starts_the_engine_in_equilibrium():
    initial = {"state": {"V": 150.0, "H": 3000.0}, "inputs": {"throttle": 0.5}}
    scenario = {"aircraft": "f16", "time": {"duration": 0.1, "step": 0.01}, "initial": initial}
    r = fdc_cli.simulate(scenario)
    assert r.groups["states"]["pow"][0] == pytest.approx(64.94 * 0.5, rel=1e-12)
    assert r.groups["derivatives"]["powdot"][0] == 0.0


@pytest.mark.parametrize(
    ("sections", "words"),
    [
        ({"inputs": {"n": [STEP]}}, "inputs.n: F-16 (Stevens & Lewis) has no input n"),
        ({"autopilot": {"modes": ["PAH"]}}, "autopilot: the autopilot is the Beaver's"),
        ({"model": "linear"}, "model: the linear model runs carry the Beaver's"),
        (
            {"control": {"blocks": {"k": {"type": "gain", "input": "n", "gain": 1}},
                         "outputs": {"deltae": "k"},
                         "actuators": {"deltae": {"type": "first_order", "time_constant": 0.05}}}},
            "control.blocks.k.input: F-16 (Stevens & Lewis) has no signal n",
        ),
    ],
)  # fmt: skip
def test_what_the_f16_does_not_fly_is_refused(sections, words):
    scenario = f16_scenario(time={"duration": 1, "step": 0.01}, **sections)
    with pytest.raises(UsageError, match=re.escape(words)):
        fdc_cli.simulate(scenario)


def test_the_beaver_refuses_a_throttle():
    scenario = {
        "aircraft": "beaver",
        "initial": {"trim": {"speed": 45, "altitude": 600}},
        "time": {"duration": 1, "step": 0.01},
        "inputs": {"throttle": [STEP]},
    }
    with pytest.raises(UsageError, match=r"inputs.throttle: .* has no input throttle"):
        fdc_cli.simulate(scenario)
    del scenario["inputs"]
    scenario["control"] = {"blocks": {"k": {"type": "gain", "input": "q", "gain": 1}},
                           "outputs": {"throttle": "k"}}  # fmt: skip
    with pytest.raises(UsageError, match=r"control.outputs.throttle: DHC-2 Beaver has no input"):
        fdc_cli.simulate(scenario)


def test_a_beaver_trim_file_is_refused_for_the_f16(tmp_path):
    from fdc_cli.analysis.trim import trim
    from fdc_cli.analysis.trim_condition import TrimCondition
    from fdc_cli.formats.trim_file import write_trim

    beaver = fdc_cli.load_aircraft("beaver")
    point = trim(beaver, TrimCondition(speed=45.0, altitude=600.0))
    write_trim(tmp_path / "beaver.yaml", point, beaver)
    scenario = {"aircraft": "f16", "initial": {"trim_file": "beaver.yaml"},
                "time": {"duration": 1, "step": 0.01}}  # fmt: skip
    with pytest.raises(UsageError, match="are not those of F-16"):
        fdc_cli.simulate(scenario, base_dir=tmp_path)


@pytest.mark.parametrize("name", ["level-flight", "pitch-doublet", "coordinated-turn", "pitch-sas"])
def test_the_bundled_f16_scenarios_pass_their_checks(name):
    path = ROOT / "scenarios" / "f16" / f"{name}.yaml"
    r = fdc_cli.simulate(path)
    outcomes = evaluate_checks(read_scenario(path).scenario.checks, r)
    assert outcomes and all(c.passed for c in outcomes), [str(c) for c in outcomes]
    assert r.groups["states"]["pow"].shape == r.time.shape
    assert STATE_NAMES[0] in r.groups["states"]


def test_a_pitch_sas_stabilises_the_f16():
    """scenarios/f16/pitch-sas.yaml linearised closed loop (the compiled loop with its control
    blocks and actuator) against the SAS closed by hand on the open-loop linear model: the
    actuator 20.2/(s + 20.2) driven by 0.8 dalpha + 0.4 q. The short period (-3.0 ± 1.8j) and
    the phugoid agree, no root is unstable (the bare airframe's +0.114 1/s is gone)."""
    from fdc_cli.analysis.linearize import linearize
    from fdc_cli.simulation.closed_loop import closed_loop_model

    loaded = read_scenario(ROOT / "scenarios" / "f16" / "pitch-sas.yaml")
    closed = np.linalg.eigvals(closed_loop_model(loaded.scenario, loaded.resources, 0.5).A)
    aircraft = loaded.resources.aircraft
    point = fdc_cli.trim("f16", speed=153.0, altitude=1524.0)
    longitudinal = ("V", "alpha", "q", "theta", "H", "pow")
    open_loop = linearize(aircraft, point.x, point.u).subset(longitudinal)
    n = len(open_loop.states)
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = open_loop.A
    A[:n, n] = open_loop.B[:, open_loop.inputs.index("deltae")]
    A[n, n] = -1.0 / 0.0495
    A[n, open_loop.states.index("alpha")] = 0.8 / 0.0495
    A[n, open_loop.states.index("q")] = 0.4 / 0.0495
    by_hand = np.linalg.eigvals(A)
    assert max(np.linalg.eigvals(open_loop.A).real) > 0.1  # unstable without the SAS
    for root in by_hand[by_hand.imag > 0]:  # the short period and the phugoid
        assert np.min(np.abs(closed - root)) < 2e-3, (root, closed)
    short = by_hand[np.argmax(np.where(by_hand.imag > 0, -by_hand.real, -np.inf))]
    assert short == pytest.approx(-3.0 + 1.8j, abs=0.05)
    assert closed.real.max() < 1e-6


def test_the_sas_loop_margins_are_those_of_the_loop_closed_by_hand():
    """`fdc margins` of the SAS broken at deltae against python-control's margin of the same
    loop built from the open-loop linear model: L(s) = -(0.8 alpha + 0.4 q)/deltae(s) times
    the actuator 20.2/(s + 20.2) (negative feedback): phase margin 69.7 deg at 3.88 rad/s, no
    phase crossover."""
    import control as ct

    from fdc_cli.analysis.linearize import linearize
    from fdc_cli.simulation.loops import margins

    loaded = read_scenario(ROOT / "scenarios" / "f16" / "pitch-sas.yaml")
    [(_, found)] = margins(loaded.scenario, loaded.resources, ["deltae"])
    point = fdc_cli.trim("f16", speed=153.0, altitude=1524.0)
    lin = linearize(loaded.resources.aircraft, point.x, point.u)
    C = np.zeros((1, len(lin.states)))
    C[0, lin.states.index("alpha")], C[0, lin.states.index("q")] = 0.8, 0.4
    plant = ct.ss(lin.A, lin.B[:, [lin.inputs.index("deltae")]], C, 0)
    loop = -plant * ct.tf([1 / 0.0495], [1, 1 / 0.0495])
    _, phase_margin, _, crossover = ct.margin(loop)
    assert found.phase_margin_deg == pytest.approx(phase_margin, abs=0.05)
    assert found.gain_crossover == pytest.approx(crossover, rel=1e-3)
    assert math.isinf(found.gain_margin) and found.phase_crossover is None
