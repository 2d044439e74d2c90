"""The pieces under the compiled loop, without running it: the state-space realisations and
their discretisation against the analytic transfer functions, the order of evaluation, and
the noise generator."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import TypeAdapter
from scipy import stats

from fdc_cli.control.blocks import Block
from fdc_cli.control.graph import evaluation_order, feedthrough
from fdc_cli.control.kernels import gaussian
from fdc_cli.control.linear import discretised, realisation
from fdc_cli.control.schema import ControlSection

BLOCK = TypeAdapter(Block)
OMEGAS = np.array([0.0, 0.1, 1.0, 3.0, 10.0, 100.0])  # rad/s


def block(**fields):
    return BLOCK.validate_python({"input": "one", **fields})


def response(real, s):
    """C (sI - A)^-1 B + D of a single-input realisation at the complex frequencies s."""
    A, B, C, D = real
    n = A.shape[0]
    return np.array([(C @ np.linalg.solve(sk * np.eye(n) - A, B) + D)[0, 0] for sk in s])


def pade_frequency_response(delay, order, omega):
    """The (order, order) Padé approximant of exp(-delay s) at s = jω, from its classic
    coefficients (2n - k)! n! / ((2n)! k! (n - k)!) (∓delay s)^k."""
    n = order
    c = [math.factorial(2 * n - k) * math.factorial(n)
         / (math.factorial(2 * n) * math.factorial(k) * math.factorial(n - k))
         for k in range(n + 1)]  # fmt: skip
    s = 1j * omega * delay
    num = sum(ck * (-s) ** k for k, ck in enumerate(c))
    den = sum(ck * s**k for k, ck in enumerate(c))
    return num / den


W = 2.0 * math.pi * 1.5
CASES = {
    "first_order": (dict(type="first_order", time_constant=0.3, gain=2.0),
                    lambda s: 2.0 / (0.3 * s + 1.0)),
    "cutoff_hz": (dict(type="low_pass", cutoff_hz=2.0),
                  lambda s: 1.0 / (s / (2.0 * math.pi * 2.0) + 1.0)),
    "lead_lag": (dict(type="lead_lag", lead_time_constant=0.5, lag_time_constant=0.1, gain=3),
                 lambda s: 3.0 * (0.5 * s + 1.0) / (0.1 * s + 1.0)),
    "washout": (dict(type="washout", time_constant=2.0, gain=0.5),
                lambda s: 0.5 * 2.0 * s / (2.0 * s + 1.0)),
    "second_order": (dict(type="second_order", natural_frequency_hz=1.5, damping=0.4, gain=2),
                     lambda s: 2.0 * W**2 / (s**2 + 2 * 0.4 * W * s + W**2)),
    "transfer_function": (dict(type="transfer_function", num=[0, 2.0, 1.0, 3.0],
                               den=[1.0, 4.0, 5.0, 2.0]),
                          lambda s: (2 * s**2 + s + 3) / (s**3 + 4 * s**2 + 5 * s + 2)),
    "transport_delay": (dict(type="transport_delay", delay=0.2, pade_order=3),
                        lambda s: pade_frequency_response(0.2, 3, s / 1j)),
}  # fmt: skip


@pytest.mark.parametrize(("fields", "G"), CASES.values(), ids=CASES.keys())
def test_realisation_has_the_blocks_transfer_function(fields, G):
    s = 1j * OMEGAS
    assert response(realisation(block(**fields)), s) == pytest.approx(G(s), rel=1e-10, abs=1e-12)


@pytest.mark.parametrize("order", [1, 2, 4, 8])
def test_pade_delay_is_all_pass_with_the_delays_phase_at_low_frequency(order):
    real = realisation(block(type="transport_delay", delay=0.1, pade_order=order))
    G = response(real, 1j * OMEGAS)
    assert np.abs(G) == pytest.approx(1.0, abs=1e-9)
    low = OMEGAS * 0.1 <= 0.1  # ωτ ≤ 0.1: the phase is -ωτ to about (ωτ)^(2n+1)
    assert np.angle(G[low]) == pytest.approx(-OMEGAS[low] * 0.1, abs=1e-3)


def test_zoh_discretisation_of_a_first_order_lag():
    tau, T = 0.3, 0.05
    Ad, Bd, Cd, Dd = discretised(realisation(block(type="first_order", time_constant=tau)),
                                 T, "zoh")  # fmt: skip
    a = math.exp(-T / tau)
    assert Ad[0, 0] == pytest.approx(a, rel=1e-12)
    # y[k+1] = a y[k] + (1 - a) u[k]: the step response 1 - a^k, exact at the samples
    assert (Cd @ Bd)[0, 0] == pytest.approx(1.0 - a, rel=1e-12)
    assert Dd[0, 0] == 0.0


@pytest.mark.parametrize("name", ["first_order", "lead_lag", "second_order", "transfer_function"])
def test_tustin_is_the_bilinear_map(name):
    T = 0.02
    fields, G = CASES[name]
    real = discretised(realisation(block(**fields)), T, "tustin")
    z = np.exp(1j * OMEGAS * T)
    assert response(real, z) == pytest.approx(G(2.0 / T * (z - 1.0) / (z + 1.0)), rel=1e-9)


def section(blocks, **fields):
    return ControlSection.model_validate({"references": {"one": {"initial": 1.0}},
                                          "blocks": blocks, **fields})  # fmt: skip


def test_feedthrough_of_the_state_blocks():
    def through(discrete=False, **fields):
        return feedthrough(block(**fields), discrete)

    assert not through(type="pid", ki=1.0)  # the integral alone is a state
    assert through(type="pid", kp=1.0, ki=1.0)
    assert not through(type="lead_lag", lead_time_constant=0.0, lag_time_constant=0.1)
    assert through(type="transfer_function", num=[1, 0], den=[1, 1])
    assert not through(type="transfer_function", num=[0, 1], den=[1, 1])
    assert through(type="transport_delay", delay=0.1)  # Padé: (-1)^n at high frequency
    assert not through(True, type="transport_delay", delay=0.1)  # whole samples
    for fields in (dict(type="rate_limit", rate=1.0), dict(type="sample_hold", period=0.1)):
        assert not through(**fields)  # continuous: the output is a state or a held value
        assert through(True, **fields)  # sampled: it reads the input of the same sample


@pytest.mark.parametrize("rate", [None, 50])
def test_evaluation_order_computes_the_direct_inputs_first(rate):
    blocks = {
        "rl": {"type": "rate_limit", "input": "src", "rate": 1.0},
        "sh": {"type": "sample_hold", "input": "src", "period": 0.1},
        "out": {"type": "sum", "inputs": ["rl", "sh", "lag"]},
        "lag": {"type": "first_order", "input": "src", "time_constant": 0.1},
        "src": {"type": "gain", "input": "one", "gain": 2.0},
    }
    order = evaluation_order(section(blocks, sample_rate_hz=rate))
    assert sorted(order) == sorted(blocks)
    position = {name: k for k, name in enumerate(order)}
    assert position["out"] > max(position["rl"], position["sh"], position["lag"])
    if rate is not None:
        assert position["src"] < min(position["rl"], position["sh"])


def test_gaussian_samples_are_standard_normal_and_reproducible():
    samples = np.array([gaussian(12345.0, k) for k in range(20000)])
    assert abs(samples.mean()) < 4.0 / math.sqrt(samples.size)
    assert samples.std() == pytest.approx(1.0, abs=4.0 / math.sqrt(2 * samples.size))
    assert stats.kstest(samples, "norm").pvalue > 1e-3
    assert gaussian(12345.0, 17) == samples[17]
    other = np.array([gaussian(54321.0, k) for k in range(20000)])
    assert abs(np.corrcoef(samples, other)[0, 1]) < 4.0 / math.sqrt(samples.size)
