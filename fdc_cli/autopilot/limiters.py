"""Limiters of the autopilot (spec 07 §7.4–§7.6).

- `saturate`: the symmetric saturations of the laws (±2 V, ±3.75 V, ±20°, ±30°) and the
  ±10 V command limiters of the "delay & limiters" block; `saturate2` for the asymmetric
  pitch-reference limit [−8°, +18°]. Volts are radians with 1 V ≙ 1° (07 §7.1).
- `clamped_rate`: the derivative of an integrator with output clamp ±L (the PI integrators,
  I clamped to ±10 V (PAH) and ±1 V (RAH)): integration stops while the state is at a limit and
  the input drives it further out, and a state beyond the limit (an integration overshoot) is
  driven back; the integrator's output is `saturate(I, L)`.
- `rate_limit`: a discrete rate limiter (not in FDC's laws; provided for discrete FCCs and
  actuator studies).
"""

from __future__ import annotations

from ..model._jit import kernel


@kernel
def saturate(value, limit):
    """value limited to [−limit, +limit]."""
    if value > limit:
        return limit
    if value < -limit:
        return -limit
    return value


@kernel
def saturate2(value, low, high):
    """value limited to [low, high]."""
    if value > high:
        return high
    if value < low:
        return low
    return value


@kernel
def clamped_rate(state, rate, limit):
    """Derivative of an integrator clamped to ±limit (anti-windup by conditional integration)."""
    if state >= limit and rate > 0.0:
        return 0.0 if state - limit < 1e-12 else -(state - limit) * 100.0
    if state <= -limit and rate < 0.0:
        return 0.0 if -limit - state < 1e-12 else (-limit - state) * 100.0
    return rate


@kernel
def rate_limit(previous, target, max_rate, dt):
    """target limited so that it moves at most max_rate·dt away from previous."""
    step = max_rate * dt
    if target > previous + step:
        return previous + step
    if target < previous - step:
        return previous - step
    return target
