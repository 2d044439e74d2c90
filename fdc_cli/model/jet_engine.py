"""A jet engine with a first-order power lag (the F-16 engine of Stevens & Lewis, after NASA
TP-1538): the throttle commands a power level through a gearing, the power level `pow`
[percent] is a state that follows it with a lag, and the thrust is interpolated in altitude
and Mach number between tables for idle, military and maximum power.

    P_c  = k_low thtl                          (thtl <= thtl_break)
         = k_high thtl + offset                (above)
    dpow/dt = r (P_t - pow)
         pow >= 50:  P_t = P_c (40 if P_c < 50),  r = 5 1/s
         pow <  50:  P_t = P_c (60 if P_c >= 50), r = 1 (P_t - pow <= 25), 0.1 (>= 50),
                     1.9 - 0.036 (P_t - pow) between                               [1/s]
    T = T_idle + (T_mil - T_idle) pow / 50     (pow < 50)
      = T_mil + (T_max - T_mil) (pow - 50) / 50                                     [N]

The thrust acts along the body x axis through the centre of gravity; the engine's angular
momentum h_e [kg m^2/s] along body x adds the gyroscopic moment -omega x (h_e, 0, 0).
The gearing and the lag law are the book's; the constants of the gearing, the thrust tables
and the angular momentum come from the aircraft file.
"""

from __future__ import annotations

import numpy as np

from ._jit import inline_kernel
from .tables import interpolate

JET_PARAMETERS = {
    "throttle_break": "throttle setting where the gearing's slope changes (0..1)",
    "gain_low_percent": "commanded power per unit throttle below the break [percent]",
    "gain_high_percent": "commanded power per unit throttle above the break [percent]",
    "offset_high_percent": "commanded power at zero throttle of the upper line [percent]",
    "angular_momentum": "engine angular momentum along body x [kg m^2/s]",
}
N_JET = len(JET_PARAMETERS)
J_BREAK, J_LOW, J_HIGH, J_OFFSET, J_MOMENTUM = range(N_JET)
#: the thrust tables (in altitude [m] and Mach number), in the order of the table index
THRUST_TABLES = ("idle", "military", "maximum")
MILITARY = 50.0  # the power level of military thrust [percent]


@inline_kernel
def commanded_power(throttle, e):
    """The commanded power level [percent] of a throttle setting (0..1), e the parameters."""
    if throttle <= e[J_BREAK]:
        return e[J_LOW] * throttle
    return e[J_HIGH] * throttle + e[J_OFFSET]


def steady_power(throttle, engine) -> np.ndarray:
    """The power level [percent] in equilibrium with the throttle (0..1; an array): the
    commanded power, where dpow/dt is zero on either side of military power (power_rate).
    engine: the parameters by name (JET_PARAMETERS)."""
    throttle = np.asarray(throttle, dtype=float)
    low = engine["gain_low_percent"] * throttle
    high = engine["gain_high_percent"] * throttle + engine["offset_high_percent"]
    return np.where(throttle <= engine["throttle_break"], low, high)


@inline_kernel
def _reciprocal_time_constant(dp):
    if dp <= 25.0:
        return 1.0
    if dp >= 50.0:
        return 0.1
    return 1.9 - 0.036 * dp


@inline_kernel
def power_rate(power, commanded):
    """d pow / dt [percent/s] of the power level `power` towards the commanded level."""
    if commanded >= MILITARY:
        if power >= MILITARY:
            target, rate = commanded, 5.0
        else:
            target = 60.0
            rate = _reciprocal_time_constant(target - power)
    elif power >= MILITARY:
        target, rate = 40.0, 5.0
    else:
        target = commanded
        rate = _reciprocal_time_constant(target - power)
    return rate * (target - power)


@inline_kernel
def thrust(power, H, M, p, base, first):
    """Thrust [N] at power level `power` [percent], altitude H [m] and Mach number M; the
    idle, military and maximum tables are tables first, first + 1, first + 2 of those packed
    at p[base:] (tables.py)."""
    military = interpolate(p, base, first + 1, H, M, 0.0)
    if power < MILITARY:
        idle = interpolate(p, base, first, H, M, 0.0)
        return idle + (military - idle) * power * 0.02
    maximum = interpolate(p, base, first + 2, H, M, 0.0)
    return military + (maximum - military) * (power - MILITARY) * 0.02
