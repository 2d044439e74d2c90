"""Air data: speed of sound, Mach number, dynamic and impact pressure, airspeeds.

Constants are FDC's (AIRDATA1-3), which reproduce its published numbers.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel
from .constants import AIRDATA_GAMMA_R, AIRDATA_SEVEN_P0_OVER_RHO0, AIRDATA_TWO_OVER_RHO0, P0


@kernel
def air_data(V, rho, ps, T, mu, cbar):
    """Return (a, M, qdyn, qc, Ve, Vc, Tt, Re, Rc) for true airspeed V [m/s].

    a speed of sound [m/s], M Mach number, qdyn = rho V^2 / 2 [Pa], qc impact pressure [Pa],
    Ve equivalent and Vc calibrated airspeed [m/s], Tt total temperature [K], Re Reynolds
    number per metre [1/m], Rc Reynolds number based on the mean chord cbar [m].
    """
    a = np.sqrt(AIRDATA_GAMMA_R * T)
    M = V / a
    qdyn = 0.5 * rho * V * V
    qc = ps * ((1.0 + 0.2 * M * M) ** 3.5 - 1.0)
    Ve = np.sqrt(AIRDATA_TWO_OVER_RHO0 * qdyn)
    Vc = np.sqrt(AIRDATA_SEVEN_P0_OVER_RHO0 * ((1.0 + qc / P0) ** (1.0 / 3.5) - 1.0))
    Tt = T * (1.0 + 0.2 * M * M)
    Re = rho * V / mu
    Rc = Re * cbar
    return a, M, qdyn, qc, Ve, Vc, Tt, Re, Rc
