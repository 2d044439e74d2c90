"""VOR bearing and course deviation (spec 05 §5.4; ICAO Annex 10 Vol. I §3.3).

    QDR = atan2(ye − yVOR, xe − xVOR) in 0…2π (the radial the aircraft is on; a full-circle
          bearing, not FDC's plain arctan, 09 row 18), plus an optional bias and noise
    R_VOR = horizontal distance; elevation = atan2(H − HVOR, R_VOR)

Course deviation and TO/FROM, two modes (column VOR_MODE):

- radial (0, default; spec 05 §5.4, FDC): Γ = CD − QDR wrapped to ±180°; TO when
  |ψ − QDR| > 90° (wrapped) — the course datum CD is the radial to track outbound.
- course (1; an OBS receiver): TO when |CD − QDR| > 90°; the deviation is referred to the course
  line through the station, Γ = CD − QDR (FROM) or 180° − (CD − QDR) wrapped (TO), so that it
  reads the same sense flying to and from the station along the selected course.

In both, positive Γ: the selected course lies to the right (fly right). Then the scale error
Γ·(1 + e/100) (FDC's VORERR) and the CDI limit ±10° (full-scale deflection). Cone of silence:
elevation above 40°. Range: R_max = 1000·(−2.3570e-6·ΔH² + 5.7087e-2·ΔH + 80.8612) m with
ΔH = H − HVOR; out of range when R_VOR > R_max.
"""

from __future__ import annotations

import math

import numpy as np

from ..model._jit import kernel
from .layout import (
    O_CDI_SAT,
    O_CONE,
    O_ELEV,
    O_GVOR,
    O_GVOR_UNLIM,
    O_QDR,
    O_QDR_TRUE,
    O_RVOR,
    O_RVOR_MAX,
    O_TO,
    O_VOR_RANGE,
    VOR_BIAS,
    VOR_CDI,
    VOR_CONE,
    VOR_COURSE,
    VOR_H,
    VOR_MODE,
    VOR_SCALE,
    VOR_SIGNALS,
    VOR_X,
    VOR_Y,
    named,
)

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
MODES = {"radial": 0.0, "course": 1.0}


@kernel
def wrap_pi(angle):
    """angle wrapped to [−π, π)."""
    return angle - TWO_PI * math.floor((angle + math.pi) / TWO_PI)


@kernel
def wrap_2pi(angle):
    """angle wrapped to [0, 2π)."""
    a = angle - TWO_PI * math.floor(angle / TWO_PI)
    return 0.0 if a >= TWO_PI else a


@kernel
def vor_range(dH):
    """VOR range R_max [m] at a height dH [m] above the station (FDC's fit)."""
    return 1000.0 * (-2.3570e-6 * dH * dH + 5.7087e-2 * dH + 80.8612)


@kernel
def vor_signals(xe, ye, H, psi, prm, noise, out):
    """Fill `out` (at least len(VOR_SIGNALS)) with the VOR signals at (xe, ye, H) [m], heading
    psi [rad]; noise: bearing noise [rad] (0 for none). Order: layout.VOR_SIGNALS."""
    dx, dy = xe - prm[VOR_X], ye - prm[VOR_Y]
    dH = H - prm[VOR_H]
    R = math.sqrt(dx * dx + dy * dy)
    qdr_true = wrap_2pi(math.atan2(dy, dx))
    qdr = wrap_2pi(qdr_true + prm[VOR_BIAS] + noise)
    d = wrap_pi(prm[VOR_COURSE] - qdr)
    if prm[VOR_MODE] < 0.5:
        to = abs(wrap_pi(psi - qdr)) > HALF_PI
        dev = d
    else:
        to = abs(d) > HALF_PI
        dev = wrap_pi(math.pi - d) if to else d
    dev = dev * prm[VOR_SCALE]
    limit = prm[VOR_CDI]
    dev_lim = min(max(dev, -limit), limit)
    elev = math.atan2(dH, R)
    R_max = vor_range(dH)

    out[O_QDR] = qdr
    out[O_QDR_TRUE] = qdr_true
    out[O_RVOR] = R
    out[O_GVOR] = dev_lim
    out[O_GVOR_UNLIM] = dev
    out[O_TO] = 1.0 if to else 0.0
    out[O_CONE] = 1.0 if elev > prm[VOR_CONE] else 0.0
    out[O_VOR_RANGE] = 1.0 if R_max < R else 0.0
    out[O_ELEV] = elev
    out[O_RVOR_MAX] = R_max
    out[O_CDI_SAT] = 1.0 if abs(dev) >= limit else 0.0


@kernel
def _vor_many(xe, ye, H, psi, prm, noise, out):
    for k in range(xe.shape[0]):
        vor_signals(xe[k], ye[k], H[k], psi[k], prm, noise[k], out[k])


def vor(xe, ye, H, psi, prm, noise=0.0) -> dict[str, np.ndarray]:
    """VOR signals at positions of any (broadcast) shape: name -> array (units: VOR_UNITS)."""
    arrays = np.broadcast_arrays(
        *(np.asarray(v, dtype=np.float64) for v in (xe, ye, H, psi, noise))
    )
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(v).reshape(-1) for v in arrays]
    out = np.empty((flat[0].size, len(VOR_SIGNALS)))
    _vor_many(*flat[:4], np.ascontiguousarray(prm, dtype=np.float64), flat[4], out)
    return named(out, VOR_SIGNALS, shape)


VOR_UNITS = {s.name: s.units for s in VOR_SIGNALS}
