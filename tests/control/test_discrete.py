"""Discrete controllers (`sample_rate_hz`): outputs computed at the sample instants and held
between them, linear blocks discretised by ZOH or Tustin, whole-sample delays.

At 20 Hz and a 0.01 s step a sample is taken every 5 steps; the value recorded at a sample
instant t_k = kT is the one computed there, held until t_k+1.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from .harness import assert_matches, run, step_response_second_order

H, T = 0.01, 0.05  # step, sample period (20 Hz)
W = 2.0 * math.pi * 1.5  # the second-order filter [rad/s]
TAU_D = 1.0 / (2.0 * math.pi * 1.0)  # the PID's derivative filter
SINE = {"type": "sine", "frequency_hz": 1.0, "amplitude": 1.0}

DISCRETE = {
    "sample_rate_hz": 20,
    "discretisation": "zoh",
    "start": "zero",
    "references": {
        "one": {"initial": 1.0},
        "ramp": {"pieces": [{"type": "ramp", "start": 0, "duration": 10, "amplitude": 10}]},
    },
    "blocks": {
        "k": {"type": "gain", "input": "ramp", "gain": 2.0},
        "lag": {"type": "first_order", "input": "one", "time_constant": 0.3},
        "so": {"type": "second_order", "input": "one", "natural_frequency_hz": 1.5,
               "damping": 0.4},
        "integ": {"type": "integrator", "input": "one"},
        "integ_ramp": {"type": "integrator", "input": "ramp", "limits": [-1.0, 0.5]},
        "pid": {"type": "pid", "input": "one", "kp": 1.0, "ki": 2.0},
        "pid_d": {"type": "pid", "input": "one", "kd": 0.1, "derivative_filter_hz": 1.0},
        # rl_first and sh_first come before the block they read: the order of evaluation must
        # still compute that block first (their outputs depend on it at the same sample)
        "rl_first": {"type": "rate_limit", "input": "src", "rate": 4.0},
        "sh_first": {"type": "sample_hold", "input": "src_ramp", "period": 0.1},
        "src": {"type": "gain", "input": "one", "gain": 1.0},
        "src_ramp": {"type": "gain", "input": "ramp", "gain": 1.0},
        "rl": {"type": "rate_limit", "input": "one", "rate": 4.0},
        "sh": {"type": "sample_hold", "input": "ramp", "period": 0.1},
        "delay": {"type": "transport_delay", "input": "ramp", "delay": 0.1},
        "noise": {"type": "noise", "input": "one", "standard_deviation": 0.1},
    },
}  # fmt: skip


@pytest.fixture(scope="module")
def r():
    return run(DISCRETE, duration=2.0, step=H)


def last_sample(t):
    """The last sample instant at or before t."""
    return T * np.floor(np.asarray(t) / T + 1e-6)


def test_outputs_change_only_at_the_sample_instants(r):
    t = r.time
    instants = np.isclose(t / T, np.round(t / T), atol=1e-6)
    for name in DISCRETE["blocks"]:
        y = r[name]
        changed = np.flatnonzero(np.diff(y) != 0.0) + 1
        assert np.all(instants[changed]), name
    # a ramp through a gain: held between samples (a zero-order hold)
    assert_matches(t, r["k"], lambda t: 2.0 * last_sample(t), 1e-12)
    assert np.flatnonzero(np.diff(r["k"]) != 0.0).size == round(2.0 / T)


def test_zoh_first_order_is_exact_at_the_samples_for_a_step(r):
    assert_matches(r.time, r["lag"], lambda t: 1.0 - np.exp(-last_sample(t) / 0.3), 1e-12)


def test_zoh_second_order_is_exact_at_the_samples_for_a_step(r):
    assert_matches(r.time, r["so"], lambda t: step_response_second_order(last_sample(t), W, 0.4),
                   1e-12)  # fmt: skip


def test_discrete_integrator_and_pid(r):
    t = r.time
    k = np.round(last_sample(t) / T)
    # forward Euler: y[k] = T Σ_{j<k} u[j]
    assert_matches(t, r["integ"], lambda t: k * T, 1e-12)
    assert_matches(t, r["integ_ramp"], lambda t: np.minimum(T * T * k * (k - 1) / 2, 0.5), 1e-12)
    assert_matches(t, r["pid"], lambda t: 1.0 + 2.0 * k * T, 1e-12)
    # the derivative filter is discretised exactly (ZOH): kd/τ exp(-kT/τ) at the samples
    assert_matches(t, r["pid_d"], lambda t: 0.1 / TAU_D * np.exp(-k * T / TAU_D), 1e-12)


@pytest.mark.parametrize("name", ["rl", "rl_first"])
def test_discrete_rate_limit_moves_at_most_rate_times_period_per_sample(r, name):
    # from 0 towards 1 by 4 · 0.05 = 0.2 per sample, the first at t = 0
    k = np.round(last_sample(r.time) / T)
    assert_matches(r.time, r[name], lambda t: np.minimum(0.2 * (k + 1), 1.0), 1e-12)


@pytest.mark.parametrize("name", ["sh", "sh_first"])
def test_sample_hold_in_a_discrete_controller(r, name):
    assert_matches(r.time, r[name], lambda t: 0.1 * np.floor(t / 0.1 + 1e-6), 1e-12)


def test_discrete_transport_delay_is_whole_samples(r):
    # 0.1 s = 2 samples: y[k] = u[k - 2], zero before (the start at zero)
    assert_matches(r.time, r["delay"], lambda t: np.maximum(last_sample(t) - 0.1, 0.0), 1e-12)


def test_discrete_noise_is_held_over_the_sample(r):
    y = r["noise"]
    assert np.all(np.ptp(y[:-1].reshape(-1, 5), axis=1) == 0.0)
    assert np.unique(y).size == round(2.0 / T) + 1


# --- Tustin: the error of a discretised first-order lag shrinks with T² -------------------


def _lag_of_sine(t, tau, omega):
    """y of τ y' + y = sin(ω t), y(0) = 0."""
    wt = omega * tau
    return (np.sin(omega * t) - wt * np.cos(omega * t) + wt * np.exp(-t / tau)) / (1.0 + wt**2)


def test_tustin_first_order_converges_with_the_square_of_the_sample_time():
    tau, omega, step = 0.2, 2.0 * math.pi, 0.005
    errors = []
    for rate in (10, 20, 40):
        control = {
            "sample_rate_hz": rate,
            "discretisation": "tustin",
            "start": "zero",
            "references": {"wave": {"pieces": [SINE]}},
            "blocks": {"lag": {"type": "first_order", "input": "wave", "time_constant": tau}},
        }
        r = run(control, duration=2.0, step=step)
        period = 1.0 / rate
        at_samples = np.isclose(r.time / period, np.round(r.time / period), atol=1e-6)
        t, y = r.time[at_samples], r["lag"][at_samples]
        errors.append(np.max(np.abs(y - _lag_of_sine(t, tau, omega))))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert errors[0] < 0.05
    assert ratios == pytest.approx(4.0, rel=0.15), errors


@pytest.mark.parametrize("rate", [None, 20])
def test_the_steady_start_puts_the_filters_in_equilibrium(rate):
    """`start: steady` (the default): with a constant input, a chain of a lag, a lead-lag and
    a second-order filter start at (and keep) their steady outputs, a washout at zero, a rate
    limit and a delay at their input; continuous or sampled alike. (A chain: each block's
    steady state follows from the steady output of the one before.)"""
    control = {
        "references": {"level": {"initial": 0.7}},
        "blocks": {
            "lag": {"type": "first_order", "input": "level", "time_constant": 0.3},
            "lead": {
                "type": "lead_lag",
                "input": "lag",
                "lead_time_constant": 0.5,
                "lag_time_constant": 0.1,
                "gain": 2.0,
            },
            "so": {
                "type": "second_order",
                "input": "lead",
                "natural_frequency_hz": 1.5,
                "damping": 0.4,
            },
            "wash": {"type": "washout", "input": "so", "time_constant": 1.0},
            "rl": {"type": "rate_limit", "input": "so", "rate": 0.1},
            "delay": {"type": "transport_delay", "input": "rl", "delay": 0.1},
        },
    }
    if rate:
        control["sample_rate_hz"] = rate
    c = run(control, duration=0.5).groups["control"]
    for name, value in (("lag", 0.7), ("lead", 1.4), ("so", 1.4), ("wash", 0.0), ("rl", 1.4),
                        ("delay", 1.4)):  # fmt: skip
        np.testing.assert_allclose(c[name], value, rtol=0, atol=1e-9, err_msg=name)
