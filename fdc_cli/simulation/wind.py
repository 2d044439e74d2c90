"""Wind: Earth-axis wind vectors and their conversion to the model's body-axis wind input.

The model takes w = [uw, vw, ww, uwdot, vwdot, wwdot], the body-axis components of the air's
velocity over the ground and their time derivatives. From an Earth-axis wind W_E (north, east,
down) and its total time derivative along the flight path dW_E/dt (spec 02 §2.3):

    w_b = T_EB W_E,    dw_b/dt = T_EB dW_E/dt - omega x w_b

with T_EB the 3-2-1 Earth-to-body rotation and omega = [p, q, r]. A constant, uniform wind then
produces no wind forces: the aircraft flies through the moving air mass as through still air.
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel


def constant_wind_vector(speed: float, from_deg: float, vertical: float = 0.0) -> np.ndarray:
    """Earth-axis wind [north, east, down] [m/s] of a wind blowing FROM `from_deg`.

    A 270° wind of 10 m/s blows from the west toward the east: [0, 10, 0]. `vertical` is
    positive upward (an updraught), so the down component is -vertical.
    """
    towards = math.radians(from_deg) + math.pi
    return np.array([speed * math.cos(towards), speed * math.sin(towards), -vertical])


@kernel
def body_wind(x, E, w):
    """Fill w (6,) with the body-axis wind and its derivative.

    x: aircraft state (12,); E (6,): Earth-axis wind W = [north, east, down] [m/s] followed by
    its total time derivative dW/dt [m/s^2].
    """
    W0, W1, W2, D0, D1, D2 = E[0], E[1], E[2], E[3], E[4], E[5]
    p, q, r = x[3], x[4], x[5]
    spsi, cpsi = np.sin(x[6]), np.cos(x[6])
    sth, cth = np.sin(x[7]), np.cos(x[7])
    sphi, cphi = np.sin(x[8]), np.cos(x[8])
    # rows of T_EB = R_x(phi) R_y(theta) R_z(psi)
    t11, t12, t13 = cth * cpsi, cth * spsi, -sth
    t21 = sphi * sth * cpsi - cphi * spsi
    t22 = sphi * sth * spsi + cphi * cpsi
    t23 = sphi * cth
    t31 = cphi * sth * cpsi + sphi * spsi
    t32 = cphi * sth * spsi - sphi * cpsi
    t33 = cphi * cth
    uw = t11 * W0 + t12 * W1 + t13 * W2
    vw = t21 * W0 + t22 * W1 + t23 * W2
    ww = t31 * W0 + t32 * W1 + t33 * W2
    w[0], w[1], w[2] = uw, vw, ww
    w[3] = t11 * D0 + t12 * D1 + t13 * D2 - (q * ww - r * vw)
    w[4] = t21 * D0 + t22 * D1 + t23 * D2 - (r * uw - p * ww)
    w[5] = t31 * D0 + t32 * D1 + t33 * D2 - (p * vw - q * uw)


#: Layout of a member's wind parameter vector (extended by later wind models).
WIND_PARAMETERS = ("north", "east", "down")


@kernel
def earth_wind(t, x, wprm, E):
    """Fill E (6,) with the Earth-axis wind [north, east, down] and its total time derivative.

    t [s], x the aircraft state; wprm: the member's wind parameters (WIND_PARAMETERS): a
    constant, uniform wind.
    """
    E[0], E[1], E[2] = wprm[0], wprm[1], wprm[2]
    E[3], E[4], E[5] = 0.0, 0.0, 0.0
