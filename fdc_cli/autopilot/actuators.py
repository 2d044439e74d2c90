"""Actuator-and-cable models of the Beaver autopilot (spec 07 §7.6; 09 row 15).

Three linear third-order models per set (elevator, ailerons, rudder), with inputs
[command (V ≙ rad, 1 V = 1°), dimensionless rate of the axis] and output the deflection
change Δδ [rad]:

    x' = A x + B [u_cmd, rate],   Δδ = k C x        (D = 0 in all sets)

with rate = q·c̄/V (elevator), p·b/2V (ailerons), r·b/2V (rudder), and k = 2 for the
ailerons (FDC uses 2·Cail), 1 otherwise. The rates fed to the models are deviations from the
trim values, so that a trimmed condition starts in equilibrium.

Data: the sets measured at 35, 45 and 55 m/s, fdc_cli/data/autopilot/actuators.json,
converted unchanged from FDC's actmod35/45/55.dat (© M.O. Rauw, DOSSL). actmod45's output
gains (67.1621 elevator, 83.8753 ailerons, where the other sets have 57.2958) are used as
given (09 row 15); a scenario may choose the set, the default is the set nearest the trim
airspeed (07 §7.7).
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

import numpy as np

from ..layout import Layout
from ..model._jit import kernel

SETS = (35, 45, 55)
CHANNELS = ("elevator", "aileron", "rudder")
OUTPUT_FACTOR = {"elevator": 1.0, "aileron": 2.0, "rudder": 1.0}
N_ACT_STATES = 3
#: a channel's block: A (3 x 3), B (3 x 2: command, rate), k·C (1 x 3), row-major
ACTUATOR = Layout(("A", N_ACT_STATES**2), ("B", N_ACT_STATES * 2), ("C", N_ACT_STATES))
AC_A, AC_B, AC_C = ACTUATOR.offset("A"), ACTUATOR.offset("B"), ACTUATOR.offset("C")
ACT_WIDTH = ACTUATOR.size


@lru_cache(maxsize=1)
def load_data() -> dict:
    """The actuator data file (fdc_cli/data/autopilot/actuators.json) as a dict."""
    path = resources.files("fdc_cli").joinpath("data/autopilot/actuators.json")
    return json.loads(path.read_text(encoding="utf-8"))


def matrices(set_speed: int, channel: str) -> dict[str, np.ndarray]:
    """A (3, 3), B (3, 2), C (1, 3), D (1, 2) of one channel, as in FDC's file (no factor 2)."""
    if set_speed not in SETS:
        raise ValueError(f"actuator set {set_speed!r}: expected one of 35, 45, 55")
    if channel not in CHANNELS:
        raise ValueError(f"actuator channel {channel!r}: expected one of {', '.join(CHANNELS)}")
    raw = load_data()["sets"][str(set_speed)][channel]
    return {m: np.array(raw[m], dtype=np.float64) for m in "ABCD"}


def nearest_set(speed: float) -> int:
    """The set nearest a true airspeed [m/s] (ties go to the lower set)."""
    return min(SETS, key=lambda s: (abs(s - speed), s))


def encode_channel(set_speed: int, channel: str) -> np.ndarray:
    """The prm block (ACT_WIDTH,) of a channel: A row-major, B row-major, k·C."""
    m = matrices(set_speed, channel)
    block = np.empty(ACT_WIDTH)
    block[ACTUATOR.slice("A")] = m["A"].reshape(-1)
    block[ACTUATOR.slice("B")] = m["B"].reshape(-1)
    block[ACTUATOR.slice("C")] = OUTPUT_FACTOR[channel] * m["C"].reshape(-1)
    return block


def state_space(set_speed: int, channel: str):
    """(A, B, C, D) with the output factor applied (for linear analysis and tests)."""
    m = matrices(set_speed, channel)
    return m["A"], m["B"], OUTPUT_FACTOR[channel] * m["C"], m["D"]


def dc_gain(set_speed: int, channel: str) -> np.ndarray:
    """Steady-state gains (1, 2) from [command, rate] to the deflection."""
    A, B, C, D = state_space(set_speed, channel)
    return D - C @ np.linalg.solve(A, B)


@kernel
def actuator_output(y, k, block):
    """Deflection change Δδ [rad] of the channel with states y[k:k+3]."""
    return block[AC_C] * y[k] + block[AC_C + 1] * y[k + 1] + block[AC_C + 2] * y[k + 2]


@kernel
def actuator_derivative(y, k, block, command, rate, ydot):
    """x' = A x + B [command, rate] into ydot[k:k+3]."""
    for i in range(3):
        acc = block[AC_B + 2 * i] * command + block[AC_B + 2 * i + 1] * rate
        for j in range(3):
            acc += block[AC_A + 3 * i + j] * y[k + j]
        ydot[k + i] = acc
