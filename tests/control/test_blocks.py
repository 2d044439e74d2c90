"""Every block type of a continuous control section against its analytic response.

The blocks are fed by references (pilot-input pieces) and drive no aircraft input, so the
aircraft stays in trim and only the blocks' outputs matter. One simulation records them
all: `start: zero` starts every filter at rest, so a reference with a non-zero initial value
is a unit step at t = 0, which RK4 integrates to about 1e-8 (h = 0.01 s). Where a block
reaches a limit or a reference steps within the run, the response may lead or lag by up to
one integration step (`shift=H`).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator
from scipy.linalg import expm

from fdc_cli.units import DEG

from .harness import assert_matches, run, sine_fit, step_response_second_order

H = 0.01  # integration step [s]
SMOOTH = 1e-7  # RK4 at h = 0.01 s on smooth responses with time constants of 0.2 s or more


def rk4(T: float, amplitude: float = 1.0) -> float:
    """Tolerance of RK4's global error on amplitude·exp(-t/T): about (h/T)⁴/120 per unit
    amplitude (twice that, to be safe)."""
    return 2.0 * amplitude * (H / T) ** 4 / 120.0


# the derivative filter of the PID: 2 Hz
TAU_D = 1.0 / (2.0 * math.pi * 2.0)
# the 2-D lookup tables
X_POINTS, Y_POINTS = [0.5, 1.5, 2.5], [-1.0, 0.0, 1.0]
BILINEAR = [[1.0 + 2.0 * x - y + 0.5 * x * y for y in Y_POINTS] for x in X_POINTS]
IRREGULAR = [[0.0, 2.0, -1.0], [4.0, 1.0, 3.0], [-2.0, 5.0, 0.5]]
# the state-space block: two inputs (one, ramp)
SS_A = [[0.0, 1.0], [-8.0, -2.0]]
SS_B = [[0.0, 0.0], [1.0, 0.5]]
SS_C = [1.0, 0.5]
SS_D = [0.2, 0.0]
W1 = 2.0 * math.pi * 1.2  # second-order transfer function, step response
W2 = 2.0 * math.pi * 2.0  # second-order transfer function, frequency response
PID = {"type": "pid", "input": "sq", "kp": 1.0, "ki": 2.0, "output_limits": [-10.0, 2.0]}

CONTINUOUS = {
    "start": "zero",
    "references": {
        "one": {"initial": 1.0},  # a unit step at t = 0 (the filters start at rest)
        "ramp": {"pieces": [{"type": "ramp", "start": 0, "duration": 10, "amplitude": 10}]},
        "wave": {"pieces": [{"type": "sine", "frequency_hz": 1.0, "amplitude": 1.0}]},
        "slow": {"pieces": [{"type": "sine", "frequency_hz": 0.5, "amplitude": 2.0}]},
        # +1, then -1 from t = 1.5
        "sq": {"initial": 1.0, "pieces": [{"type": "step", "start": 1.5, "amplitude": -2.0}]},
    },
    "blocks": {
        "k_gain": {"type": "gain", "input": "ramp", "gain": 2.5},
        "k_sum": {"type": "sum", "inputs": ["ramp", "-one", "+wave"], "bias": 0.5},
        "k_prod": {"type": "product", "inputs": ["ramp", "wave", "-slow"]},
        "integ": {"type": "integrator", "input": "one", "gain": 2.0, "initial": 0.25},
        "integ_lim": {"type": "integrator", "input": "sq", "gain": 2.0, "limits": [-0.5, 1.0]},
        "integ_deg": {"type": "integrator", "input": "-one", "limits_deg": [-10, 10]},
        "pid": {"type": "pid", "input": "one", "kp": 2.0, "ki": 0.5, "kd": 0.1,
                "derivative_filter_hz": 2.0},
        "pid_clamp": {**PID, "anti_windup": "clamping"},
        "pid_none": {**PID, "anti_windup": "none"},
        "pid_back": {**PID, "anti_windup": "back_calculation"},  # Tt = Ti = |kp/ki| = 0.5 s
        "pid_back_tt": {**PID, "anti_windup": "back_calculation", "tracking_time_constant": 0.25},
        # saturated low while the error drives the integral back up: the integral runs
        "pid_unwind": {"type": "pid", "input": "one", "kp": -3.0, "ki": 1.0,
                       "output_limits": [-2.0, 10.0]},
        "tf1": {"type": "transfer_function", "input": "one", "num": [2.0], "den": [0.5, 1.0]},
        "tf2": {"type": "transfer_function", "input": "one", "num": [W1**2],
                "den": [1.0, 2 * 0.3 * W1, W1**2]},
        "tf_zero": {"type": "transfer_function", "input": "one", "num": [1.0, 3.0],
                    "den": [1.0, 3.0, 2.0]},
        "tf_biproper": {"type": "transfer_function", "input": "one", "num": [2.0, 1.0],
                        "den": [1.0, 1.0]},
        "tf_gain": {"type": "transfer_function", "input": "ramp", "num": [3.0], "den": [2.0]},
        "tf_freq1": {"type": "transfer_function", "input": "wave", "num": [1.0],
                     "den": [0.1, 1.0]},
        "tf_freq2": {"type": "transfer_function", "input": "wave", "num": [0.5, W2**2],
                     "den": [1.0, 2 * 0.7 * W2, W2**2]},
        "ss": {"type": "state_space", "inputs": ["one", "ramp"], "A": SS_A, "B": SS_B,
               "C": SS_C, "D": SS_D},
        "leadlag": {"type": "lead_lag", "input": "one", "lead_time_constant": 0.5,
                    "lag_time_constant": 0.1, "gain": 2.0},
        "wash": {"type": "washout", "input": "one", "time_constant": 0.5, "gain": 1.5},
        "fo_tc": {"type": "first_order", "input": "one", "time_constant": 0.3},
        "fo_hz": {"type": "lag", "input": "one", "cutoff_hz": 0.5, "gain": 3.0},
        "fo_ramp": {"type": "low_pass", "input": "ramp", "time_constant": 0.2},
        "so": {"type": "second_order", "input": "one", "natural_frequency_hz": 1.0,
               "damping": 0.2},
        "so_gain": {"type": "second_order", "input": "one", "natural_frequency_hz": 2.0,
                    "damping": 0.5, "gain": -0.5},
        "sat": {"type": "saturation", "input": "slow", "limits": [-1.0, 0.5]},
        "sat_deg": {"type": "saturation", "input": "slow", "limits_deg": [-30, 45]},
        "rl": {"type": "rate_limit", "input": "one", "rate": 2.0, "time_constant": 0.2},
        "rl_fast": {"type": "rate_limit", "input": "sq", "rate_deg_s": 90},
        "dz": {"type": "dead_zone", "input": "slow", "width": 0.5},
        "dz_deg": {"type": "dead_zone", "input": "slow", "width_deg": 20},
        "quant": {"type": "quantizer", "input": "ramp", "resolution": 0.25},
        "quant_deg": {"type": "quantizer", "input": "slow", "resolution_deg": 5},
        "sw_above": {"type": "switch", "condition": {"signal": "ramp", "above": 1.005},
                     "when_true": "wave", "when_false": "-one"},
        "sw_below": {"type": "switch", "condition": {"signal": "slow", "below": -0.5},
                     "when_true": "one", "when_false": "ramp"},
        "sw_deg": {"type": "switch", "condition": {"signal": "ramp", "above_deg": 100},
                   "when_true": "one", "when_false": "-one"},
        "sw_nolatch": {"type": "switch", "condition": {"signal": "wave", "above": 0.5},
                       "when_true": "one", "when_false": "ramp"},
        "sw_latch": {"type": "switch", "condition": {"signal": "wave", "above": 0.5},
                     "when_true": "one", "when_false": "ramp", "latch": True},
        "look1": {"type": "lookup", "inputs": ["ramp"], "breakpoints": [[0.5, 1.0, 2.0]],
                  "values": [1.0, 3.0, 0.0]},
        "look2": {"type": "lookup", "inputs": ["ramp", "slow"],
                  "breakpoints": [X_POINTS, Y_POINTS], "values": BILINEAR},
        "look2_irregular": {"type": "lookup", "inputs": ["ramp", "slow"],
                            "breakpoints": [X_POINTS, Y_POINTS], "values": IRREGULAR},
        "sched1": {"type": "gain_schedule", "input": "wave", "schedule": ["ramp"],
                   "breakpoints": [[0.0, 2.0]], "gains": [1.0, 3.0]},
        "sched2": {"type": "gain_schedule", "input": "-one", "schedule": ["ramp", "slow"],
                   "breakpoints": [[0.0, 2.0], [-2.0, 2.0]], "gains": [[1.0, 2.0], [3.0, 5.0]]},
        "delay_step": {"type": "transport_delay", "input": "one", "delay": 0.3, "pade_order": 3},
        "delay_sine": {"type": "transport_delay", "input": "slow", "delay": 0.2, "pade_order": 4},
        "sh": {"type": "sample_hold", "input": "ramp", "period": 0.1},
    },
}  # fmt: skip


@pytest.fixture(scope="module")
def r():
    return run(CONTINUOUS, duration=3.0, step=H)


@pytest.fixture(scope="module")
def t(r):
    return r.time


def ramp(t):
    return np.clip(t, 0.0, 10.0)


def wave(t):
    return np.where(t >= 0.0, np.sin(2 * math.pi * t), 0.0)


def slow(t):
    return np.where(t >= 0.0, 2.0 * np.sin(math.pi * t), 0.0)


def sq(t):
    return np.where(t < 1.5, 1.0, -1.0)


def test_references_are_their_pieces(r, t):
    assert t[1] - t[0] == pytest.approx(H) and t[-1] == pytest.approx(3.0)
    assert np.all(r["one"] == 1.0)
    assert_matches(t, r["ramp"], ramp, 1e-12)
    assert_matches(t, r["wave"], wave, 1e-12)
    assert_matches(t, r["sq"], sq, 0.0)


def test_gain(r, t):
    assert_matches(t, r["k_gain"], lambda t: 2.5 * ramp(t), 1e-12)


def test_sum_adds_with_signs_and_bias(r, t):
    assert_matches(t, r["k_sum"], lambda t: ramp(t) - 1.0 + wave(t) + 0.5, 1e-12)


def test_product_multiplies_with_signs(r, t):
    assert_matches(t, r["k_prod"], lambda t: -ramp(t) * wave(t) * slow(t), 1e-12)


def test_integrator_integrates_from_its_initial_value(r, t):
    assert_matches(t, r["integ"], lambda t: 0.25 + 2.0 * t, 1e-10)
    # limits_deg: -1 per second from 0, held at -10 deg (reached at 0.1745 s)
    assert_matches(t, r["integ_deg"], lambda t: np.maximum(-t, -10 * DEG), 1e-12, shift=H)


def test_integrator_limits_clamp_and_release(r, t):
    # 2 t up to the upper limit 1 (t = 0.5), held there while the input pushes on; released
    # at once when the input reverses at 1.5, down at -2 to the lower limit -0.5 (t = 2.25)
    def expected(t):
        return np.where(t < 1.5, np.minimum(2 * t, 1.0), np.maximum(1.0 - 2 * (t - 1.5), -0.5))

    y = r["integ_lim"]
    assert_matches(t, y, expected, 1e-9, shift=H)
    assert y.max() == 1.0 and y.min() == -0.5  # the output never leaves the limits
    held = (t > 0.52) & (t < 1.5)
    assert np.all(y[held] == 1.0)
    assert np.all(y[t > 2.27] == -0.5)


def test_pid_parallel_form_with_filtered_derivative(r, t):
    # kp + ki t + kd/τ exp(-t/τ): kd s/(τ s + 1) of a unit step
    def expected(t):
        return 2.0 + 0.5 * t + 0.1 / TAU_D * np.exp(-t / TAU_D)

    assert_matches(t, r["pid"], expected, rk4(TAU_D, 0.1 / TAU_D))
    assert r["pid"][0] == pytest.approx(2.0 + 0.1 / TAU_D, abs=1e-12)  # the derivative kick


def test_pid_clamping_stops_the_integral_while_saturated(r, t):
    # e = +1: 1 + 2t reaches the limit 2 at t = 0.5, the integral stops at 1; e = -1 from
    # t = 1.5: -1 + 1 - 2 (t - 1.5), at once out of saturation
    def expected(t):
        return np.where(t < 1.5, np.minimum(1.0 + 2 * t, 2.0), -2.0 * (t - 1.5))

    assert_matches(t, r["pid_clamp"], expected, 1e-9, shift=H)
    assert r["pid_clamp.integral"][(t > 0.52) & (t < 1.5)] == pytest.approx(1.0, abs=2 * H)


def test_pid_without_anti_windup_winds_up(r, t):
    # the integral runs on to 3 at t = 1.5: the output leaves the limit only as it unwinds
    def expected(t):
        return np.where(t < 1.5, np.minimum(1.0 + 2 * t, 2.0), 2.0 - 2.0 * (t - 1.5))

    assert_matches(t, r["pid_none"], expected, 1e-9, shift=H)
    assert_matches(t, r["pid_none.integral"], lambda t: 2 * np.minimum(t, 1.5) - 2 *
                   np.maximum(t - 1.5, 0), 1e-9, shift=H)  # fmt: skip


def _back_calculation(t, tt):
    """The back-calculation PID of the PID fixture, integrated by hand: I' = ki e +
    (limited - unlimited)/Tt with unlimited = kp e + I; (output, integral)."""
    # t < 0.5: I = 2t, unsaturated. Saturated (1 + I > 2) until 1.5:
    # I' = 2 + (2 - 1 - I)/Tt -> I = I∞ - (I∞ - 1) exp(-(t - 0.5)/Tt), I∞ = 1 + 2 Tt.
    # From 1.5, e = -1 and -1 + I < 2: unsaturated, I' = -2.
    infinity = 1.0 + 2.0 * tt
    saturated = infinity - (infinity - 1.0) * np.exp(-(np.clip(t, 0.5, 1.5) - 0.5) / tt)
    integral = np.where(t < 0.5, 2 * t, saturated) - 2.0 * np.maximum(t - 1.5, 0.0)
    output = np.where(t < 1.5, np.minimum(1.0 + integral, 2.0), -1.0 + integral)
    return output, integral


@pytest.mark.parametrize(("name", "tt"), [("pid_back", 0.5), ("pid_back_tt", 0.25)])
def test_pid_back_calculation_drives_the_integral_back(r, t, name, tt):
    assert_matches(t, r[name], lambda t: _back_calculation(t, tt)[0], 1e-6, shift=H)
    assert_matches(t, r[f"{name}.integral"], lambda t: _back_calculation(t, tt)[1], 1e-6,
                   shift=H)  # fmt: skip


def test_pid_clamping_lets_the_integral_unwind_while_saturated(r, t):
    # -3 + t is below the lower limit -2 until t = 1, but e > 0 drives the integral up (out of
    # saturation): it runs throughout
    assert_matches(t, r["pid_unwind"], lambda t: np.maximum(-3.0 + t, -2.0), 1e-9)
    assert_matches(t, r["pid_unwind.integral"], lambda t: t, 1e-9)


def test_transfer_function_step_responses(r, t):
    assert_matches(t, r["tf1"], lambda t: 2.0 * (1.0 - np.exp(-2.0 * t)), SMOOTH)
    assert_matches(t, r["tf2"], lambda t: step_response_second_order(t, W1, 0.3), 1e-6)
    # (s + 3)/((s + 1)(s + 2)): residues 3/2, -2, 1/2
    assert_matches(t, r["tf_zero"], lambda t: 1.5 - 2.0 * np.exp(-t) + 0.5 * np.exp(-2 * t),
                   SMOOTH)  # fmt: skip
    # (2 s + 1)/(s + 1) = 2 - 1/(s + 1): the direct feedthrough, 2 at t = 0
    assert_matches(t, r["tf_biproper"], lambda t: 1.0 + np.exp(-t), SMOOTH)
    assert r["tf_biproper"][0] == pytest.approx(2.0, abs=1e-12)
    assert_matches(t, r["tf_gain"], lambda t: 1.5 * ramp(t), 1e-12)  # no states: a gain


@pytest.mark.parametrize(
    ("name", "num", "den"),
    [("tf_freq1", [1.0], [0.1, 1.0]), ("tf_freq2", [0.5, W2**2], [1.0, 2 * 0.7 * W2, W2**2])],
)
def test_transfer_function_frequency_response(r, t, name, num, den):
    omega = 2.0 * math.pi  # the 1 Hz sine 'wave'
    G = np.polyval(num, 1j * omega) / np.polyval(den, 1j * omega)
    tail = t >= 2.0 - 1e-9  # the transients have decayed below 1e-7 by then
    amplitude, phase = sine_fit(t[tail], r[name][tail], omega)
    assert amplitude == pytest.approx(abs(G), rel=1e-6)
    assert phase == pytest.approx(np.angle(G), abs=1e-6)
    assert_matches(t, r[name], lambda t: abs(G) * np.sin(omega * t + np.angle(G)), 1e-6,
                   where=tail)  # fmt: skip


def test_state_space(r, t):
    # inputs (1, t): the augmented system z = [x, u1, u2, u2'] has z' = M z, z(0) = [0 0 1 0 1]
    A, B = np.array(SS_A), np.array(SS_B)
    M = np.zeros((5, 5))
    M[:2, :2], M[:2, 2:4], M[3, 4] = A, B, 1.0

    def expected(t):
        z = np.array([expm(M * tk) @ [0, 0, 1, 0, 1] for tk in np.atleast_1d(t)])
        return z[:, :2] @ SS_C + z[:, 2:4] @ SS_D

    assert_matches(t, r["ss"], expected, 1e-6)
    assert r["ss"][0] == pytest.approx(0.2, abs=1e-12)  # D u(0)


def test_lead_lag(r, t):
    # 2 (0.5 s + 1)/(0.1 s + 1): from 2 Tlead/Tlag = 10 at t = 0 to the static gain 2
    assert_matches(t, r["leadlag"], lambda t: 2.0 * (1.0 + 4.0 * np.exp(-t / 0.1)), rk4(0.1, 8))
    assert r["leadlag"][0] == pytest.approx(10.0, abs=1e-12)


def test_washout(r, t):
    assert_matches(t, r["wash"], lambda t: 1.5 * np.exp(-t / 0.5), SMOOTH)


def test_first_order_time_constant_and_cutoff(r, t):
    assert_matches(t, r["fo_tc"], lambda t: 1.0 - np.exp(-t / 0.3), SMOOTH)
    tc = 1.0 / (2.0 * math.pi * 0.5)
    assert_matches(t, r["fo_hz"], lambda t: 3.0 * (1.0 - np.exp(-t / tc)), SMOOTH)
    # a ramp through a lag: t - T (1 - exp(-t/T))
    assert_matches(t, r["fo_ramp"], lambda t: t - 0.2 * (1.0 - np.exp(-t / 0.2)), SMOOTH)


def test_second_order_step_response_and_overshoot(r, t):
    omega, zeta = 2.0 * math.pi, 0.2
    y = r["so"]
    assert_matches(t, y, lambda t: step_response_second_order(t, omega, zeta), 1e-6)
    # the peak: 1 + exp(-ζπ/√(1-ζ²)) at t = π/ωd (sampled every 0.01 s: within 3e-4)
    overshoot = math.exp(-zeta * math.pi / math.sqrt(1.0 - zeta**2))
    assert y.max() == pytest.approx(1.0 + overshoot, abs=3e-4)
    assert t[np.argmax(y)] == pytest.approx(math.pi / (omega * math.sqrt(1 - zeta**2)), abs=H)
    expected = step_response_second_order(t, 4.0 * math.pi, 0.5, gain=-0.5)
    assert_matches(t, r["so_gain"], lambda t: expected, 1e-6)


def test_saturation(r, t):
    assert_matches(t, r["sat"], lambda t: np.clip(slow(t), -1.0, 0.5), 1e-12)
    assert_matches(t, r["sat_deg"], lambda t: np.clip(slow(t), -30 * DEG, 45 * DEG), 1e-12)


def test_rate_limit_tracks_at_the_rate_then_with_its_time_constant(r, t):
    # ẏ = clip((1 - y)/T, ±2), T = 0.2: at the rate 2 up to y = 1 - 2 T = 0.6 (t = 0.3), then
    # the lag: 1 - 0.4 exp(-(t - 0.3)/T)
    def expected(t):
        return np.where(t < 0.3, 2.0 * t, 1.0 - 0.4 * np.exp(-(t - 0.3) / 0.2))

    y = r["rl"]
    assert_matches(t, y, expected, 1e-5)
    ramp_part = t < 0.29
    assert np.diff(y[ramp_part]) / H == pytest.approx(2.0, abs=1e-9)


def test_rate_limit_in_degrees_per_second(r, t):
    # 90 deg/s up to 1 (and the default 0.01 s tracking lag), down again from t = 1.5
    rate = 90 * DEG
    y = r["rl_fast"]
    slope = np.diff(y) / H
    rising = t[:-1] < 1.0 / rate - 0.02
    falling = (t[:-1] > 1.5 + H) & (t[:-1] < 1.5 + 2.0 / rate - 0.02)
    assert slope[rising] == pytest.approx(rate, abs=1e-9)
    assert slope[falling] == pytest.approx(-rate, abs=1e-9)
    assert np.all(np.abs(slope) <= rate * (1 + 1e-12))
    assert y[(t > 1.0) & (t < 1.5)] == pytest.approx(1.0, abs=1e-3)
    assert y[-1] == pytest.approx(-1.0, abs=1e-3)


def test_dead_zone(r, t):
    def dead(u, w):
        return np.where(u > w, u - w, np.where(u < -w, u + w, 0.0))

    assert_matches(t, r["dz"], lambda t: dead(slow(t), 0.5), 1e-12)
    assert_matches(t, r["dz_deg"], lambda t: dead(slow(t), 20 * DEG), 1e-12)


def test_quantizer(r, t):
    assert_matches(t, r["quant"], lambda t: 0.25 * np.floor(ramp(t) / 0.25 + 0.5), 1e-12)
    q = 5 * DEG
    assert_matches(t, r["quant_deg"], lambda t: q * np.floor(slow(t) / q + 0.5), 1e-12)


def test_switch_above_and_below(r, t):
    assert_matches(t, r["sw_above"], lambda t: np.where(ramp(t) > 1.005, wave(t), -1.0), 1e-12)
    assert_matches(t, r["sw_below"], lambda t: np.where(slow(t) < -0.5, 1.0, ramp(t)), 1e-12)
    assert_matches(t, r["sw_deg"], lambda t: np.where(ramp(t) > 100 * DEG, 1.0, -1.0), 0.0)


def test_switch_latch(r, t):
    # sin(2π t) > 0.5 for t in (1/12, 5/12) + k: unlatched it toggles, latched it stays on
    # from the first step boundary where the condition holds (t = 0.09)
    on = wave(t) > 0.5
    assert_matches(t, r["sw_nolatch"], lambda t: np.where(on, 1.0, ramp(t)), 1e-12)
    latched = t >= 0.09 - 1e-9
    assert_matches(t, r["sw_latch"], lambda t: np.where(latched, 1.0, ramp(t)), 1e-12)
    assert r["sw_latch.latched"][t >= 0.09 - 1e-9] == pytest.approx(1.0)


def test_lookup_1d_interpolates_and_holds_the_end_values(r, t):
    assert_matches(t, r["look1"], lambda t: np.interp(ramp(t), [0.5, 1.0, 2.0], [1, 3, 0]),
                   1e-12)  # fmt: skip
    assert np.all(r["look1"][t <= 0.5] == 1.0) and np.all(r["look1"][t >= 2.0] == 0.0)


def test_lookup_2d_bilinear_with_clamped_ends(r, t):
    def clamped(t):
        return np.clip(ramp(t), 0.5, 2.5), np.clip(slow(t), -1.0, 1.0)

    def bilinear(t):  # the table is 1 + 2x - y + xy/2 at its breakpoints: exact inside
        x, y = clamped(t)
        return 1.0 + 2.0 * x - y + 0.5 * x * y

    assert_matches(t, r["look2"], bilinear, 1e-12)
    table = RegularGridInterpolator((X_POINTS, Y_POINTS), np.array(IRREGULAR))
    assert_matches(t, r["look2_irregular"], lambda t: table(np.column_stack(clamped(t))), 1e-12)


def test_gain_schedule(r, t):
    assert_matches(t, r["sched1"], lambda t: (1.0 + np.minimum(ramp(t), 2.0)) * wave(t), 1e-12)

    def gain2(t):  # bilinear in (x/2, (y + 2)/4) between 1, 2 (x = 0) and 3, 5 (x = 2)
        fx, fy = np.minimum(ramp(t), 2.0) / 2.0, (slow(t) + 2.0) / 4.0
        return (1 - fx) * ((1 - fy) * 1.0 + fy * 2.0) + fx * ((1 - fy) * 3.0 + fy * 5.0)

    assert_matches(t, r["sched2"], lambda t: -gain2(t), 1e-12)


def test_transport_delay_pade(r, t):
    # a Padé approximant matches exp(-τ s) to order 2n at s = 0: the step response settles
    # at 1, encloses the area τ with the undelayed step (∫(1 - y) dt = -G'(0) = τ), and
    # starts at the direct feedthrough (-1)^n
    y = r["delay_step"]
    assert y[0] == pytest.approx(-1.0, abs=1e-12)
    assert y[t > 1.5] == pytest.approx(1.0, abs=1e-6)
    area = np.sum(0.5 * (2.0 - y[1:] - y[:-1])) * H
    assert area == pytest.approx(0.3, abs=2e-3)
    # a sine: amplitude kept (all-pass), delayed by 0.2 s (phase -ωτ). RK4 integrates the
    # fast Padé poles (|h λ| ≈ 0.3) to about 1e-4
    tail = t >= 1.0 - 1e-9
    amplitude, phase = sine_fit(t[tail], y := r["delay_sine"][tail], math.pi)
    assert amplitude == pytest.approx(2.0, rel=1e-4)
    assert phase == pytest.approx(-math.pi * 0.2, abs=1e-4)
    assert_matches(t[tail], y, lambda t: slow(t - 0.2), 3e-4)


def test_sample_hold_holds_a_ramp(r, t):
    assert_matches(t, r["sh"], lambda t: 0.1 * np.floor(t / 0.1 + 1e-6), 1e-12)


# --- noise --------------------------------------------------------------------------------

NOISE = {
    "references": {"base": {"initial": 1.0}},
    "blocks": {
        "n_fast": {"type": "noise", "input": "base", "standard_deviation": 0.5},
        "n_other": {"type": "noise", "input": "base", "standard_deviation": 0.5},
        "n_held": {"type": "noise", "input": "-base", "standard_deviation_deg": 2.0,
                   "sample_time": 0.05},
    },
}  # fmt: skip
NOISE_DURATION = 20.0


@pytest.fixture(scope="module")
def noisy():
    """The noise scenario with seeds 0 (twice) and 1."""
    return [run(NOISE, duration=NOISE_DURATION, seed=seed) for seed in (0, 0, 1)]


def test_noise_statistics(noisy):
    # a new sample every step: N = 2001 samples of u + σ n; bounds of 4 standard errors
    r = noisy[0]
    n = (r["n_fast"] - 1.0) / 0.5
    N = n.size
    assert N == round(NOISE_DURATION / H) + 1
    assert abs(n.mean()) < 4.0 / math.sqrt(N)
    assert n.std() == pytest.approx(1.0, abs=4.0 / math.sqrt(2 * N))
    within = np.mean(np.abs(n) < 1.0)  # 68.27 % of a normal distribution within ±σ
    assert within == pytest.approx(0.6827, abs=4.0 * math.sqrt(0.68 * 0.32 / N))
    assert np.unique(n).size == N  # a new value every step
    # another block's noise is another stream: uncorrelated
    other = (r["n_other"] - 1.0) / 0.5
    assert abs(np.corrcoef(n, other)[0, 1]) < 4.0 / math.sqrt(N)


def test_noise_is_held_over_its_sample_time(noisy):
    r = noisy[0]
    t, y = r.time, r["n_held"]
    changes = t[1:][np.diff(y) != 0.0]
    # a new sample only at multiples of 0.05 s (here at every one of them)
    assert np.allclose(changes / 0.05, np.round(changes / 0.05), atol=1e-9)
    assert changes.size == round(NOISE_DURATION / 0.05)
    assert np.all(np.ptp(y[:-1].reshape(-1, 5), axis=1) == 0.0)  # 5 steps per sample
    samples = (y[::5] + 1.0) / (2.0 * DEG)  # 401 samples of n
    assert abs(samples.mean()) < 4.0 / math.sqrt(samples.size)
    assert samples.std() == pytest.approx(1.0, abs=4.0 / math.sqrt(2 * samples.size))


def test_noise_is_deterministic_for_a_seed(noisy):
    first, again, other = noisy
    for name in ("n_fast", "n_other", "n_held"):
        assert np.array_equal(first[name], again[name])
        assert abs(np.corrcoef(first[name], other[name])[0, 1]) < 0.25


# --- the steady start and the start at zero -------------------------------------------------

STARTS = {
    "references": {"vref": {"initial": "trim V"}},
    "blocks": {
        "lag_V": {"type": "first_order", "input": "V", "time_constant": 0.5},
        "wash_V": {"type": "washout", "input": "V", "time_constant": 1.0},
        "tf_V": {"type": "transfer_function", "input": "V", "num": [1.0, 3.0],
                 "den": [1.0, 3.0, 2.0]},
        "so_V": {"type": "second_order", "input": "V", "natural_frequency_hz": 1.0,
                 "damping": 0.5},
        "ll_theta": {"type": "lead_lag", "input": "theta", "lead_time_constant": 0.3,
                     "lag_time_constant": 0.1, "gain": 2.0},
        "pid_theta": {"type": "pid", "input": "theta", "kp": 1.5, "kd": 0.2,
                      "derivative_filter_hz": 3.0},
        "int_V": {"type": "integrator", "input": "V", "gain": 0.1, "initial": 2.0},
        "rl_V": {"type": "rate_limit", "input": "V", "rate": 10.0, "time_constant": 0.05},
        "delay_V": {"type": "transport_delay", "input": "V", "delay": 0.2},
    },
}  # fmt: skip
TAU_START = 1.0 / (2.0 * math.pi * 3.0)  # the derivative filter of pid_theta


@pytest.fixture(scope="module")
def starts():
    """(steady start, the default; start at zero)."""
    record = ["states", "control"]
    return run(STARTS, record=record), run({**STARTS, "start": "zero"}, record=record)


def _trim(r):
    V, theta = r["V"], r["theta"]
    assert np.ptp(V) < 1e-6 and np.ptp(theta) < 1e-9  # the aircraft stays in trim
    return V[0], theta[0]


def test_steady_start_starts_the_filters_in_equilibrium(starts):
    r = starts[0]
    t = r.time
    V, theta = _trim(r)
    assert np.all(r["vref"] == V)  # initial: trim V
    tol = 1e-9 * V
    for name, gain in (("lag_V", 1.0), ("so_V", 1.0), ("tf_V", 1.5), ("rl_V", 1.0),
                       ("delay_V", 1.0)):  # fmt: skip
        assert_matches(t, r[name], lambda t, g=gain: np.full_like(t, g * V), tol)
    assert_matches(t, r["wash_V"], np.zeros_like, tol)
    assert_matches(t, r["ll_theta"], lambda t: np.full_like(t, 2.0 * theta), 1e-12)
    assert_matches(t, r["pid_theta"], lambda t: np.full_like(t, 1.5 * theta), 1e-12)  # no kick
    # integrators keep their initial value
    assert_matches(t, r["int_V"], lambda t: 2.0 + 0.1 * V * t, 1e-9)


def test_zero_start_starts_the_filters_at_rest(starts):
    r = starts[1]
    t = r.time
    V, theta = _trim(r)
    assert np.all(r["vref"] == V)
    assert r["lag_V"][0] == 0.0 and r["so_V"][0] == 0.0
    assert_matches(t, r["lag_V"], lambda t: V * (1.0 - np.exp(-t / 0.5)), 1e-6 * V)
    assert_matches(t, r["wash_V"], lambda t: V * np.exp(-t), 1e-6 * V)
    assert_matches(t, r["tf_V"], lambda t: V * (1.5 - 2.0 * np.exp(-t) + 0.5 * np.exp(-2 * t)),
                   1e-6 * V)  # fmt: skip
    assert_matches(t, r["so_V"], lambda t: step_response_second_order(t, 2 * math.pi, 0.5, V),
                   1e-6 * V)  # fmt: skip
    assert_matches(t, r["ll_theta"], lambda t: 2.0 * theta * (1.0 + 2.0 * np.exp(-t / 0.1)),
                   rk4(0.1, 4.0 * abs(theta)))  # fmt: skip
    kick = 0.2 / TAU_START * theta
    assert_matches(t, r["pid_theta"], lambda t: 1.5 * theta + kick * np.exp(-t / TAU_START),
                   rk4(TAU_START, abs(kick)))  # fmt: skip
    assert_matches(t, r["int_V"], lambda t: 2.0 + 0.1 * V * t, 1e-9)
    # from 0 towards V ≈ 45 at the rate 10: 10 t throughout the 3 s
    assert_matches(t, r["rl_V"], lambda t: 10.0 * t, 1e-9)
    assert r["delay_V"][-1] == pytest.approx(V, rel=1e-6)
