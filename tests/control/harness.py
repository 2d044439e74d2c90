"""Running control sections on their own: blocks fed by references and wired to no aircraft
input, so the aircraft stays in trim while the blocks' outputs are recorded."""

from __future__ import annotations

import numpy as np

from fdc_cli import simulate

TRIM = {"trim": {"speed": 45, "altitude": 1000}}


def scenario(control: dict, duration: float = 3.0, step: float = 0.01, **fields) -> dict:
    """A scenario flying `control` from trim, every step recorded (control group only)."""
    data = {
        "initial": TRIM,
        "time": {"duration": duration, "step": step, "output_interval": step},
        "record": ["control"],
        "control": control,
    }
    data.update(fields)
    return data


def run(control: dict, duration: float = 3.0, step: float = 0.01, **fields):
    """simulate(scenario(...)): the Results."""
    return simulate(scenario(control, duration, step, **fields))


def assert_matches(t, y, expected, atol, shift=0.0, where=None):
    """|y - expected(t)| <= atol at every sample (or where `where` holds).

    shift > 0 allows the response to lead or lag by up to `shift` seconds: y(t) must lie within
    the range of expected(t - s) for s in [-shift, shift] (plus atol). That is the tolerance
    of a discontinuity (a step, a limit reached) within an integration step: the fixed-step
    integrator places it somewhere in that step.
    """
    t, y = np.asarray(t, float), np.asarray(y, float)
    mask = np.ones(t.shape, bool) if where is None else np.asarray(where, bool)
    if shift == 0.0:
        lo = hi = np.asarray(expected(t), float)
    else:
        shifted = np.array([expected(t - s) for s in np.linspace(-shift, shift, 41)])
        lo, hi = shifted.min(axis=0), shifted.max(axis=0)
    bad = mask & ((y < lo - atol) | (y > hi + atol))
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        worst = np.max(np.where(mask, np.maximum(lo - y, y - hi), 0.0))
        raise AssertionError(
            f"{bad.sum()} of {mask.sum()} samples off by more than {atol:g} (shift {shift:g} s); "
            f"first at t = {t[k]:.6g}: got {y[k]:.10g}, expected {lo[k]:.10g}..{hi[k]:.10g}; "
            f"worst {worst:.3g}"
        )


def sine_fit(t, y, omega):
    """(amplitude, phase) of the best fit y ≈ A sin(ω t + φ) + c (least squares)."""
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(np.hypot(a, b)), float(np.arctan2(b, a))


def step_response_second_order(t, omega, zeta, gain=1.0):
    """Unit-step response of gain ω²/(s² + 2ζω s + ω²), 0 < ζ < 1, from rest at t = 0."""
    t = np.asarray(t, float)
    wd = omega * np.sqrt(1.0 - zeta**2)
    decay = np.exp(-zeta * omega * t)
    y = 1.0 - decay * (np.cos(wd * t) + zeta / np.sqrt(1.0 - zeta**2) * np.sin(wd * t))
    return gain * np.where(t >= 0.0, y, 0.0)
