"""DME slant range (not in FDC; ICAO Annex 10 Vol. I §3.5).

    dme = √((xe − xDME)² + (ye − yDME)² + (H − HDME)²) + bias + noise   (not below 0)

reported in metres and nautical miles (1 NM = 1852 m), with the horizontal distance and a flag
beyond the station's range (none by default).
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel
from ..units import NM
from .layout import (
    DME_BIAS,
    DME_H,
    DME_RANGE,
    DME_SIGNALS,
    DME_X,
    DME_Y,
    O_DME,
    O_DME_GROUND,
    O_DME_NM,
    O_DME_RANGE,
    named,
)


@kernel
def dme_signals(xe, ye, H, prm, noise, out):
    """Fill `out` (at least len(DME_SIGNALS)) with the DME signals at (xe, ye, H) [m];
    noise: range noise [m] (0 for none). Order: layout.DME_SIGNALS."""
    dx, dy, dH = xe - prm[DME_X], ye - prm[DME_Y], H - prm[DME_H]
    ground = math.sqrt(dx * dx + dy * dy)
    slant = math.sqrt(ground * ground + dH * dH)
    d = max(slant + prm[DME_BIAS] + noise, 0.0)
    out[O_DME] = d
    out[O_DME_NM] = d / NM
    out[O_DME_GROUND] = ground
    out[O_DME_RANGE] = 1.0 if slant > prm[DME_RANGE] else 0.0


@kernel
def _dme_many(xe, ye, H, prm, noise, out):
    for k in range(xe.shape[0]):
        dme_signals(xe[k], ye[k], H[k], prm, noise[k], out[k])


def dme(xe, ye, H, prm, noise=0.0) -> dict[str, np.ndarray]:
    """DME signals at positions of any (broadcast) shape: name -> array (units: DME_UNITS)."""
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (xe, ye, H, noise)))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(v).reshape(-1) for v in arrays]
    out = np.empty((flat[0].size, len(DME_SIGNALS)))
    _dme_many(*flat[:3], np.ascontiguousarray(prm, dtype=np.float64), flat[3], out)
    return named(out, DME_SIGNALS, shape)


DME_UNITS = {s.name: s.units for s in DME_SIGNALS}
