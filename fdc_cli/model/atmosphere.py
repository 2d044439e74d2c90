"""Atmosphere models: FDC's troposphere (ATMOSPH, below 11 000 m), the default, and the
air-data fit of Stevens & Lewis's F-16 model (an aircraft file's `atmosphere` chooses).

FDC's functions are elementwise: they take floats inside the compiled kernels and numpy
arrays when called from Python; the fit's takes a float (it branches at 35 000 ft).
"""

from __future__ import annotations

import numpy as np

from ..units import FT, RANKINE, SLUG
from ._jit import kernel, managed_kernel
from .constants import G0, P0, R_AIR, R_EARTH, SUTHERLAND_BETA, SUTHERLAND_S, T0

# FDC writes the pressure exponent's denominator as 1.86584 = 0.0065 * 287.053, rounded; the
# rounded value reproduces FDC's tables (94214.20 Pa at 2000 ft, against 94214.22 unrounded).
_LAPSE_TIMES_R = 1.86584


# managed (reference counted: model/_jit.py), as both accept arrays of altitudes too
@managed_kernel
def gravity(H):
    """Gravitational acceleration g [m/s^2] at altitude H [m] (inverse-square law)."""
    return G0 * (R_EARTH / (R_EARTH + H)) ** 2


@managed_kernel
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


# The air-data fit of Stevens & Lewis's F-16 model (its ADC subroutine), in its own units and
# converted here: T = 519 (1 - 0.703e-5 h) °R (390 °R from 35 000 ft), rho = 2.377e-3
# (1 - 0.703e-5 h)^4.14 slug/ft^3, a = sqrt(1.4 * 1716.3 T), ps = 1715 rho T, with h in ft;
# gravity is the book's constant 32.17 ft/s^2.
_SL_LAPSE = 0.703e-5 / FT  # [1/m]
_SL_T0 = 519.0 * RANKINE  # [K]
_SL_T_STRATOSPHERE = 390.0 * RANKINE  # [K]
_SL_H_STRATOSPHERE = 35000.0 * FT  # [m]
_SL_RHO0 = 2.377e-3 * SLUG / FT**3  # [kg/m^3]
_SL_GAMMA_R = 1.4 * 1716.3 * FT * FT / RANKINE  # gamma R [m^2/(s^2 K)]
_SL_R_PS = 1715.0 * FT * FT / RANKINE  # the gas constant of its static pressure [J/(kg K)]
SL_GRAVITY = 32.17 * FT  # [m/s^2]


@kernel
def stevens_lewis_atmosphere(H):
    """Return (g, T, ps, rho, mu, a) of Stevens & Lewis's air-data fit at altitude H [m].

    The same quantities and units as `atmosphere`, and the speed of sound a [m/s]; mu by
    Sutherland's law (the fit gives none).
    """
    tfac = 1.0 - _SL_LAPSE * H
    T = _SL_T_STRATOSPHERE if H >= _SL_H_STRATOSPHERE else _SL_T0 * tfac
    rho = _SL_RHO0 * tfac**4.14
    ps = _SL_R_PS * rho * T
    mu = SUTHERLAND_BETA * T * np.sqrt(T) / (T + SUTHERLAND_S)
    return SL_GRAVITY, T, ps, rho, mu, np.sqrt(_SL_GAMMA_R * T)
