"""Closed-loop stability of each autopilot loop with its gain as designed and with the gain's
sign flipped. Run as a script with FDC_DISABLE_JIT=1 (the kernels are then plain Python, so
the gain schedule can be wrapped); prints JSON {label: [nominal, flipped]} of the largest
real part of the closed-loop eigenvalues [1/s], the linear Beaver at 45 m/s, 609.6 m.
"""

from __future__ import annotations

import json
import sys

import numpy as np

import fdc_cli.autopilot.kernels as kernels
from fdc_cli.autopilot import schedules
from fdc_cli.autopilot.kernels import autopilot_update

from .harness import LinearLoop

#: (label, autopilot section, the gain of the loop under test)
LOOPS = [
    ("PAH pitch attitude", {"modes": ["PAH"]}, schedules.G_KTHETA),
    ("PAH pitch damper", {"modes": ["PAH"]}, schedules.G_KQ),
    ("ALH altitude", {"modes": ["ALH"]}, schedules.G_KH),
    ("ALS climb rate", {"modes": ["ALS"], "references": {"climb_rate": {"value": 1.0}}},
     schedules.G_KHDOT),
    ("RAH roll attitude", {"modes": ["PAH", "RAH"]}, schedules.G_KPHI),
    ("HH heading", {"modes": ["PAH", "HH"]}, schedules.G_KPSI),
]  # fmt: skip


def largest_real_part(section: dict, flipped: int | None) -> float:
    original = schedules.gains

    def gains(V, g):
        original(V, g)
        if flipped is not None:
            g[flipped] = -g[flipped]

    kernels.gains = gains
    try:
        loop = LinearLoop(section)
        y0 = loop.y.copy()
        autopilot_update(0.0, y0, 12, loop.prm, loop.disc, loop.meas, loop.nav, loop.work)
        n = y0.size
        J = np.empty((n, n))
        for j in range(n):
            step = 1e-6 * max(1.0, abs(y0[j]))
            yp, ym = y0.copy(), y0.copy()
            yp[j] += step
            ym[j] -= step
            J[:, j] = (loop.derivative(0.0, yp) - loop.derivative(0.0, ym)) / (2 * step)
        # xe and ye (and with the heading loop open, psi) are pure integrators: drop xe, ye
        keep = [i for i in range(n) if i not in (9, 10)]
        return float(np.linalg.eigvals(J[np.ix_(keep, keep)]).real.max())
    finally:
        kernels.gains = original


def main() -> None:
    result = {
        label: [largest_real_part(section, None), largest_real_part(section, gain)]
        for label, section, gain in LOOPS
    }
    json.dump(result, sys.stdout)


if __name__ == "__main__":
    main()
