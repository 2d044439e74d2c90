"""Scenarios with small control laws for the loop-analysis tests, and an independent
computation of a loop's crossovers (numpy and scipy on the state-space matrices)."""

from __future__ import annotations

import copy
import math

import numpy as np
import yaml
from scipy.optimize import brentq

#: a pitch damper: q through a 0.1 s sensor lag, gain K to the elevator through a 0.1 s
#: first-order actuator (no rate limit: the loop stays linear for small perturbations)
DAMPER_GAIN = 0.3
DAMPER = {
    "description": "pitch damper with a sensor lag and an elevator actuator",
    "aircraft": "beaver",
    "initial": {"trim": {"speed": 45, "altitude": 1000}},
    "time": {"duration": 15, "step": 0.01},
    "control": {
        "blocks": {
            "q_sensor": {"type": "first_order", "input": "q", "time_constant": 0.1},
            "damper": {"type": "gain", "input": "q_sensor", "gain": DAMPER_GAIN},
        },
        "outputs": {"deltae": "damper"},
        "actuators": {"deltae": {"type": "first_order", "time_constant": 0.1}},
    },
}

#: a loop inside the controller: e = -y3, y1 = e/(s+1), y2 = y1/(s+1), y3 = k y2/(s+1), so
#: L(s) = k/(s+1)^3 wherever it is broken; y3 also drives the flaps (a loop-free output)
ANALYTIC = {
    "description": "three unit lags in a negative-feedback loop",
    "aircraft": "beaver",
    "initial": {"trim": {"speed": 45, "altitude": 1000}},
    "time": {"duration": 5, "step": 0.01},
    "control": {
        "blocks": {
            "e": {"type": "sum", "inputs": ["-y3"]},
            "y1": {"type": "first_order", "input": "e", "time_constant": 1.0},
            "y2": {"type": "lag", "input": "y1", "time_constant": 1.0},
            "y3": {"type": "first_order", "input": "y2", "time_constant": 1.0, "gain": 2.0},
        },
        "outputs": {"deltaf": "y3"},
    },
}
ANALYTIC_GAIN = ANALYTIC["control"]["blocks"]["y3"]["gain"]


def with_gain(scenario: dict, block: str, gain: float) -> dict:
    data = copy.deepcopy(scenario)
    data["control"]["blocks"][block]["gain"] = gain
    return data


def write(scenario: dict, path) -> str:
    path.write_text(yaml.safe_dump(scenario, sort_keys=False), encoding="utf-8")
    return str(path)


def response(model, omega: float) -> complex:
    """L(jω) = C (jωI - A)^-1 B + D of a SISO LinearModel, by a linear solve."""
    n = model.A.shape[0]
    x = np.linalg.solve(1j * omega * np.eye(n) - model.A, model.B[:, 0])
    return complex(model.C[0] @ x + model.D[0, 0])


def crossovers(model, low: float = 1e-3, high: float = 1e3, points: int = 6000):
    """(gain crossovers [(ω, phase margin deg)], phase crossovers [(ω, gain margin)]) of a
    SISO LinearModel, by bracketing on a log grid and brentq."""
    omega = np.logspace(math.log10(low), math.log10(high), points)
    values = np.array([response(model, w) for w in omega])
    gains, phases = [], []
    magnitude = np.abs(values) - 1.0
    for k in np.nonzero(np.diff(np.sign(magnitude)))[0]:
        w = brentq(lambda x: abs(response(model, x)) - 1.0, omega[k], omega[k + 1], xtol=1e-13)
        angle = math.degrees(np.angle(response(model, w)))
        gains.append((w, (angle % 360.0) - 180.0))
    for k in np.nonzero(np.diff(np.sign(values.imag)))[0]:
        w = brentq(lambda x: response(model, x).imag, omega[k], omega[k + 1], xtol=1e-13)
        value = response(model, w)
        if value.real < 0.0:
            phases.append((w, -1.0 / value.real))
    return gains, phases
