"""Steady-state trim, linearisation and modal analysis of an aircraft model (spec 06).

    from fdc_cli import load_aircraft
    from fdc_cli.analysis import TrimCondition, trim, linearize, modes

    ac = load_aircraft("beaver")
    result = trim(ac, TrimCondition(speed=45.0, altitude=609.6))
    lin = linearize(ac, result.x, result.u)
    for mode in modes(lin.longitudinal().A, lin.longitudinal().states):
        print(mode.name, mode.eigenvalue, mode.wn, mode.zeta)

Everything is SI and radians; degrees appear only at the CLI and file boundaries.
"""

from __future__ import annotations

from .linearize import LinearModel, linearize
from .modes import ModalAnalysis, Mode, analyse, modes
from .trim import TrimCondition, TrimResult, sweep, trim, true_airspeed

__all__ = [
    "LinearModel",
    "ModalAnalysis",
    "Mode",
    "TrimCondition",
    "TrimResult",
    "analyse",
    "linearize",
    "modes",
    "sweep",
    "trim",
    "true_airspeed",
]
