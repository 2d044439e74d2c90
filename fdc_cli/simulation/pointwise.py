"""The loop's state derivative and signal vector at one point, for Python callers: scipy's
adaptive integrators, linearisation and the loops broken for margins (kernel.py holds the
loop itself)."""

from __future__ import annotations

import numpy as np

from ..model._jit import managed_kernel
from .kernel import derivative_call, new_work, signal_vector
from .layout import N_SIGNALS


def state_vector(y) -> np.ndarray:
    """`y` as these kernels take a state: a writable C-contiguous float64 vector, copied only
    when it is not one (a column of scipy's solution is strided). The jet aircraft's
    equations take C-contiguous arrays only, and any other array type would compile the
    kernels once more."""
    return np.require(y, dtype=np.float64, requirements="CW")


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
