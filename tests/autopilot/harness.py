"""A small closed-loop driver for the autopilot kernels: the Beaver's linear model about a trim,
integrated with RK4 calling the kernels as the engine does (the discrete update at each step
boundary, the derivative at the RK4 stages). Independent of fdc_cli.simulation."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from fdc_cli import load_aircraft
from fdc_cli.analysis.linearize import linearize
from fdc_cli.analysis.trim import TrimCondition, trim
from fdc_cli.autopilot import encode_autopilot
from fdc_cli.autopilot.kernels import (
    N_SIGNALS,
    SIGNALS,
    autopilot_deflections,
    autopilot_derivative,
    autopilot_signals,
    autopilot_update,
    new_work,
)
from fdc_cli.autopilot.layout import CHANGED_DERIVATIVE, N_MEAS
from fdc_cli.autopilot.sensors import build_measurements
from fdc_cli.navigation.layout import N_OUT


@lru_cache(maxsize=4)
def beaver_linear(speed: float = 45.0, altitude: float = 609.6):
    """(x0, u0, xdot0, A, B) of the Beaver trimmed in level flight."""
    ac = load_aircraft("beaver")
    result = trim(ac, TrimCondition(speed=speed, altitude=altitude))
    lm = linearize(ac, result.x, result.u)
    return result.x, result.u, result.xdot, lm.A, lm.B[:, :6], ac


class LinearLoop:
    """Linear Beaver + autopilot, y = [x (12), autopilot states]."""

    def __init__(self, section, speed=45.0, altitude=609.6, step=0.01, dpz=0.0):
        self.x0, self.u0, self.xdot0, self.A, self.B, ac = beaver_linear(speed, altitude)
        self.enc = encode_autopilot(section, self.x0, self.u0, None, aircraft=ac,
                                    trim_xdot=self.xdot0)  # fmt: skip
        self.h = step
        self.y = np.concatenate([self.x0, self.enc.y0])
        self.disc = self.enc.discrete.copy()
        self.prm = self.enc.params
        self.nav = np.zeros((0, N_OUT))
        self.work = new_work()
        self.meas = np.zeros(N_MEAS)
        self.uc = np.zeros(3)
        self.t = 0.0
        # manifold-pressure change [inHg], or a function of t (no autothrottle: the pilot
        # sets the power)
        self.dpz = dpz

    def derivative(self, t, y):
        ydot = np.zeros_like(y)
        autopilot_deflections(y, 12, self.prm, self.uc)
        du = np.zeros(6)
        du[:3] = self.uc
        du[5] = self.dpz(t) if callable(self.dpz) else self.dpz
        ydot[:12] = self.xdot0 + self.A @ (y[:12] - self.x0) + self.B @ du
        build_measurements(y, ydot, self.meas)
        autopilot_derivative(t, y, 12, self.prm, self.disc, self.meas, self.nav, self.uc, ydot,
                             self.work)  # fmt: skip
        return ydot

    def run(self, duration):
        n = round(duration / self.h)
        h = self.h
        rows = []
        sig = np.zeros(N_SIGNALS)
        for k in range(n + 1):
            t = k * h
            f1 = self.derivative(t, self.y)
            if autopilot_update(t, self.y, 12, self.prm, self.disc, self.meas, self.nav,
                                self.work) & CHANGED_DERIVATIVE:  # fmt: skip
                f1 = self.derivative(t, self.y)
            autopilot_signals(t, self.y, 12, self.prm, self.disc, self.meas, self.nav, self.work,
                              sig)  # fmt: skip
            rows.append(np.concatenate([[t], self.y[:12], [f1[11]], sig]))
            if k == n:
                break
            f2 = self.derivative(t + h / 2, self.y + h / 2 * f1)
            f3 = self.derivative(t + h / 2, self.y + h / 2 * f2)
            f4 = self.derivative(t + h, self.y + h * f3)
            self.y = self.y + h / 6 * (f1 + 2 * f2 + 2 * f3 + f4)
        data = np.array(rows)
        names = ["t", "V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi", "xe", "ye", "H",
                 "Hdot", *(s[0] for s in SIGNALS)]  # fmt: skip
        return {name: data[:, j] for j, name in enumerate(names)}
