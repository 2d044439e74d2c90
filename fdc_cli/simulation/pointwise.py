"""The loop's state derivative and signal vector at one point, for Python callers: scipy's
adaptive integrators, linearisation and the loops broken for margins (kernel.py holds the
loop itself)."""

from __future__ import annotations

import numpy as np

from ..model._jit import managed_kernel
from .kernel import derivative_call, new_work, signal_vector
from .layout import N_SIGNALS


@managed_kernel
def derivative_one(t, y, config, model, member, autopilot, control, i, noise):
    """State derivative of member i (scipy's adaptive integrators, linearisation)."""
    ydot = np.empty(y.shape[0])
    derivative_call(t, y, ydot, config, model, member, autopilot, control, i, noise,
                    new_work(config, model), np.empty(0))  # fmt: skip
    return ydot


@managed_kernel
def signals_one(t, y, config, model, member, autopilot, control, i, noise):
    """The signal vector of member i (for scipy's adaptive integrators)."""
    sig = np.empty(N_SIGNALS + config.control_signals)
    signal_vector(t, y, config, model, member, autopilot, control, i, noise, sig)
    return sig
