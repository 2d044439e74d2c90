"""FDC's troposphere model (ATMOSPH), valid below 11 000 m.

All functions are elementwise: they take floats inside the compiled kernels and numpy arrays
when called from Python.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel
from .constants import G0, P0, R_AIR, R_EARTH, SUTHERLAND_BETA, SUTHERLAND_S, T0

# FDC writes the pressure exponent's denominator as 1.86584 = 0.0065 * 287.053, rounded; the
# rounded value reproduces FDC's tables (94214.20 Pa at 2000 ft, against 94214.22 unrounded).
_LAPSE_TIMES_R = 1.86584


@kernel
def gravity(H):
    """Gravitational acceleration g [m/s^2] at altitude H [m] (inverse-square law)."""
    return G0 * (R_EARTH / (R_EARTH + H)) ** 2


@kernel
def atmosphere(H):
    """Return (g, T, ps, rho, mu) at altitude H [m].

    g [m/s^2], temperature T [K], static pressure ps [Pa], density rho [kg/m^3] and dynamic
    viscosity mu [kg/(m s)] (Sutherland's law). The pressure exponent uses the local gravity,
    as FDC does.
    """
    g = gravity(H)
    T = T0 - 0.0065 * H
    ps = P0 * (T / T0) ** (g / _LAPSE_TIMES_R)
    rho = ps / (R_AIR * T)
    mu = SUTHERLAND_BETA * T * np.sqrt(T) / (T + SUTHERLAND_S)
    return g, T, ps, rho, mu
