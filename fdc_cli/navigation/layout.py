"""The float64 vectors that carry navigation aids into compiled code, and their outputs.

One parameter vector (length N_PARAMS) per aid; column P_TYPE holds the aid's type code. The ILS,
VOR and DME fields occupy separate column ranges, so that a VOR/DME row holds both sets and the
VOR and DME kernels each read their own columns. All values SI and radians; a noise channel is
a row of the run's noise table (-1: no noise).

Outputs: each kernel fills an output vector in the order of ILS_SIGNALS, VOR_SIGNALS or
DME_SIGNALS (index constants O_*); a VOR/DME fills the VOR signals followed by the DME signals.
Flags are 1.0 (set) or 0.0 in the kernels, booleans in the named arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# type codes (column P_TYPE)
ILS, VOR, DME, VORDME = 1, 2, 3, 4
TYPE_CODES = {"ils": ILS, "vor": VOR, "dme": DME, "vordme": VORDME}
P_TYPE = 0

# ILS columns
ILS_X = 1  # runway threshold, north [m]
ILS_Y = 2  # runway threshold, east [m]
ILS_H = 3  # threshold elevation HRW [m]
ILS_PSI = 4  # runway heading psiRW [rad]
ILS_COS = 5  # cos(psiRW)
ILS_SIN = 6  # sin(psiRW)
ILS_XLOC = 7  # localizer antenna distance beyond the threshold x_loc [m]
ILS_XGS = 8  # glideslope antenna distance beyond the threshold x_gs [m]
ILS_YGS = 9  # glideslope antenna lateral position y_gs [m], positive right
ILS_GAMMA = 10  # glide path angle gamma_gs [rad], negative
ILS_SLOC = 11  # localizer sensitivity S_loc = 1.4 x_loc [uA/rad]
ILS_SGS = 12  # glideslope sensitivity S_gs = 625/|gamma_gs| [uA/rad]
ILS_KLOC = 13  # localizer sensitivity factor K_S (1: none)
ILS_DLOC = 14  # localizer misalignment D_loc [uA]
ILS_KGS = 15  # glideslope sensitivity factor K_S
ILS_DGS = 16  # glideslope misalignment D_gs [uA]
ILS_NOISE_LOC = 17  # noise channel of the localizer current (-1: none)
ILS_NOISE_GS = 18  # noise channel of the glideslope current (-1: none)

# VOR columns
VOR_X = 20  # station, north [m]
VOR_Y = 21  # station, east [m]
VOR_H = 22  # station elevation [m]
VOR_COURSE = 23  # selected course CD [rad]
VOR_SCALE = 24  # deviation scale factor 1 + e/100
VOR_BIAS = 25  # bearing bias [rad], added to the radial
VOR_CDI = 26  # CDI full-scale limit [rad]
VOR_MODE = 27  # 0: radial mode (spec 05 §5.4, FDC), 1: course mode (OBS receiver)
VOR_CONE = 28  # cone of silence: elevation angle above which it begins [rad] (40°)
VOR_NOISE = 29  # noise channel of the bearing (-1: none)

# DME columns
DME_X = 32  # station, north [m]
DME_Y = 33  # station, east [m]
DME_H = 34  # station elevation [m]
DME_BIAS = 35  # range bias [m]
DME_RANGE = 36  # maximum range [m] (inf: none)
DME_NOISE = 37  # noise channel of the range (-1: none)

N_PARAMS = 40

FULL_SCALE_UA = 150.0  # deviation indicator full scale [uA]
DDM_LOC_FULL = 0.155  # localizer DDM at 150 uA
DDM_GS_FULL = 0.175  # glideslope DDM at 150 uA


@dataclass(frozen=True)
class NavSignal:
    name: str
    units: str
    description: str
    flag: bool = False


ILS_SIGNALS = (
    NavSignal("xf", "m", "runway frame: distance beyond the threshold along the landing direction"),
    NavSignal("yf", "m", "runway frame: distance right of the runway centreline"),
    NavSignal("Hf", "m", "runway frame: height above the threshold elevation"),
    NavSignal("R_loc", "m", "horizontal distance to the localizer antenna"),
    NavSignal("R_gs", "m", "horizontal distance to the glideslope antenna"),
    NavSignal("Gamma_loc", "rad", "geometric localizer deviation angle, positive right"),
    NavSignal("Gamma_gs", "rad", "lateral angle from the glideslope antenna (coverage)"),
    NavSignal("eps_gs", "rad", "geometric glideslope deviation angle, positive above"),
    NavSignal("d_gs", "m", "perpendicular distance from the glide path, positive above"),
    NavSignal("i_loc", "uA", "localizer deviation current, indicated (errors, noise, ±150 µA)"),
    NavSignal("i_loc_unsat", "uA", "localizer deviation current before the ±150 µA saturation"),
    NavSignal("ddm_loc", "1", "localizer difference in depth of modulation (0.155 at 150 µA)"),
    NavSignal("loc_dev", "rad", "measured localizer deviation angle i_loc_unsat / S_loc"),
    NavSignal("loc_saturated", "1", "localizer current at full scale (|i| >= 150 µA)", True),
    NavSignal("loc_flag", "1", "localizer outside its ICAO coverage (not receivable)", True),
    NavSignal("i_gs", "uA", "glideslope deviation current, indicated (errors, noise, ±150 µA)"),
    NavSignal("i_gs_unsat", "uA", "glideslope deviation current before the ±150 µA saturation"),
    NavSignal("ddm_gs", "1", "glideslope difference in depth of modulation (0.175 at 150 µA)"),
    NavSignal("gs_dev", "rad", "measured glideslope deviation angle i_gs_unsat / S_gs"),
    NavSignal("gs_saturated", "1", "glideslope current at full scale (|i| >= 150 µA)", True),
    NavSignal("gs_flag", "1", "glideslope outside its ICAO coverage (not receivable)", True),
)
(
    O_XF, O_YF, O_HF, O_RLOC, O_RGS, O_GLOC, O_GGS, O_EPS, O_DGS,
    O_ILOC, O_ILOC_UNSAT, O_DDM_LOC, O_LOC_DEV, O_LOC_SAT, O_LOC_FLAG,
    O_IGS, O_IGS_UNSAT, O_DDM_GS, O_GS_DEV, O_GS_SAT, O_GS_FLAG,
) = range(len(ILS_SIGNALS))  # fmt: skip

VOR_SIGNALS = (
    NavSignal("QDR", "rad", "indicated radial (bearing from the station, 0…2π; bias and noise)"),
    NavSignal("QDR_true", "rad", "geometric radial, 0…2π"),
    NavSignal("R_vor", "m", "horizontal distance to the VOR station"),
    NavSignal("Gamma_vor", "rad", "indicated course deviation (scale error, CDI limit)"),
    NavSignal("Gamma_vor_unlim", "rad", "course deviation before the CDI limit"),
    NavSignal("to_flag", "1", "TO indication (FROM when false)", True),
    NavSignal("cone_flag", "1", "inside the cone of silence above the station", True),
    NavSignal("vor_range_flag", "1", "beyond the VOR's range", True),
    NavSignal("elev_vor", "rad", "elevation angle of the aircraft seen from the station"),
    NavSignal("R_vor_max", "m", "VOR range at the current height above the station"),
    NavSignal("cdi_saturated", "1", "course deviation at the CDI limit", True),
)
(
    O_QDR, O_QDR_TRUE, O_RVOR, O_GVOR, O_GVOR_UNLIM, O_TO, O_CONE, O_VOR_RANGE,
    O_ELEV, O_RVOR_MAX, O_CDI_SAT,
) = range(len(VOR_SIGNALS))  # fmt: skip

DME_SIGNALS = (
    NavSignal("dme", "m", "DME slant range (bias and noise)"),
    NavSignal("dme_nm", "NM", "DME slant range in nautical miles"),
    NavSignal("dme_ground", "m", "horizontal distance to the DME station"),
    NavSignal("dme_range_flag", "1", "beyond the DME's range", True),
)
O_DME, O_DME_NM, O_DME_GROUND, O_DME_RANGE = range(len(DME_SIGNALS))

SIGNALS_OF = {
    "ils": ILS_SIGNALS,
    "vor": VOR_SIGNALS,
    "dme": DME_SIGNALS,
    "vordme": VOR_SIGNALS + DME_SIGNALS,
}
N_OUT = max(len(s) for s in SIGNALS_OF.values())


def named(out: np.ndarray, signals, shape) -> dict[str, np.ndarray]:
    """Columns of a kernel output block as named arrays (flags as booleans)."""
    result = {}
    for k, sig in enumerate(signals):
        column = out[:, k].reshape(shape)
        result[sig.name] = column > 0.5 if sig.flag else column.copy()
    return result
