"""Gain schedules of the Beaver autopilot in measured true airspeed (spec 07 §7.3).

Every gain is a quadratic or linear function of the measured airspeed V [m/s], fitted by
Rauw/Wever through design values at 35, 45 and 55 m/s. `gains(V, g)` fills g (N_GAINS) with
the G_* gains; the gains are in the units the laws use (rad per rad, rad per m, ...):
KH and KḢ include the factor π/180 of the spec's table (deg/m → rad/m), Kε,gs does not (the
GS law applies π/180 itself, since it was tuned with ε in degrees). Outside 35–55 m/s the
polynomials are evaluated as they are (no clamping), as in FDC.
"""

from __future__ import annotations

import numpy as np

from ..layout import Layout
from ..model._jit import kernel
from ..units import DEG

GAIN_NAMES = ("Ktheta", "Kq", "a0", "Kt_PAH", "Kt_ALH", "KH", "KHdot", "Keps_gs", "Kphi", "Kpsi",
              "drr", "Kr", "dar", "KGamma_loc", "KGamma_VOR", "Ki_PAH", "Ki_RAH")  # fmt: skip
GAINS = Layout(*GAIN_NAMES)
G_KTHETA = GAINS.offset("Ktheta")
G_KQ = GAINS.offset("Kq")
G_A0 = GAINS.offset("a0")
G_KT_PAH = GAINS.offset("Kt_PAH")
G_KT_ALH = GAINS.offset("Kt_ALH")
G_KH = GAINS.offset("KH")
G_KHDOT = GAINS.offset("KHdot")
G_KEPS_GS = GAINS.offset("Keps_gs")
G_KPHI = GAINS.offset("Kphi")
G_KPSI = GAINS.offset("Kpsi")
G_DRR = GAINS.offset("drr")
G_KR = GAINS.offset("Kr")
G_DAR = GAINS.offset("dar")
G_KGAMMA_LOC = GAINS.offset("KGamma_loc")
G_KGAMMA_VOR = GAINS.offset("KGamma_VOR")
G_KI_PAH = GAINS.offset("Ki_PAH")
G_KI_RAH = GAINS.offset("Ki_RAH")
N_GAINS = GAINS.size

#: The design table of spec 07 §7.3 (KH, KḢ in deg/m, deg/(m/s), as printed; Kr·g/V omitted).
TABLE_SPEEDS = (35.0, 40.0, 45.0, 50.0, 55.0)
TABLE = {
    "Ktheta": (-0.9750, -0.7031, -0.5000, -0.3656, -0.3000),
    "Kq": (-0.2850, -0.1931, -0.1250, -0.0806, -0.0600),
    "a0": (0.2000, 0.1875, 0.1750, 0.1625, 0.1500),
    "Kt_PAH": (0.5000, 0.5375, 0.6000, 0.6875, 0.8000),
    "Kt_ALH": (1.300, 1.450, 1.600, 1.750, 1.900),
    "KH_deg": (-0.1950, -0.1575, -0.1250, -0.0975, -0.0750),
    "KHdot_deg": (-0.1700, -0.1141, -0.0775, -0.0603, -0.0625),
    "Keps_gs": (0.00300, 0.00201, 0.00130, 0.00088, 0.00075),
    "Kphi": (-0.2500, -0.4244, -0.5500, -0.6269, -0.6550),
    "Kpsi": (0.650, 0.900, 1.150, 1.400, 1.650),
    "drr": (-0.2200, -0.2006, -0.1850, -0.1731, -0.1650),
    "Krg_V": (-1.1208, -0.9807, -0.8717, -0.7845, -0.7132),
    "KGamma_loc": (-0.001350, -0.002244, -0.002750, -0.002869, -0.002600),
    "KGamma_VOR": (-20.000, -33.969, -45.250, -53.844, -59.750),
}


@kernel
def gains(V, g):
    """Fill g (N_GAINS,) with the scheduled gains at measured true airspeed V [m/s]."""
    V2 = V * V
    g[G_KTHETA] = -1.375e-3 * V2 + 0.1575 * V - 4.8031
    g[G_KQ] = -4.75e-4 * V2 + 0.0540 * V - 1.5931
    g[G_A0] = -2.5e-3 * V + 0.2875
    g[G_KT_PAH] = 5.0e-4 * V2 - 0.03 * V + 0.9375
    g[G_KT_ALH] = 0.03 * V + 0.25
    g[G_KH] = (-1.0e-4 * V2 + 0.015 * V - 0.5975) * DEG
    g[G_KHDOT] = (-3.875e-4 * V2 + 0.04025 * V - 1.1041) * DEG
    g[G_KEPS_GS] = (0.00575 * V2 - 0.63 * V + 18.00625) / 1000.0
    g[G_KPHI] = 9.75e-4 * V2 - 0.108 * V + 2.335625
    g[G_KPSI] = 0.05 * V - 1.1
    g[G_DRR] = -7.5e-5 * V2 + 0.0095 * V - 0.4606
    g[G_KR] = -4.0
    g[G_DAR] = 0.165
    g[G_KGAMMA_LOC] = (7.75e-3 * V2 - 0.76 * V + 15.75625) / 1000.0
    g[G_KGAMMA_VOR] = 5.375e-2 * V2 - 6.825 * V + 153.03125
    g[G_KI_PAH] = 0.5
    g[G_KI_RAH] = 0.25


def gain_table(V) -> dict[str, np.ndarray]:
    """The gains at airspeeds V (any shape) by name (for inspection and tests)."""
    V = np.asarray(V, dtype=np.float64)
    out = np.empty((*V.shape, N_GAINS))
    flat = out.reshape(-1, N_GAINS)
    for k, v in enumerate(V.reshape(-1)):
        gains(float(v), flat[k])
    return {name: out[..., j] for j, name in enumerate(GAIN_NAMES)}
