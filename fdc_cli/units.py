"""Unit conversions: the one definition of every factor fdc uses (exact where defined so).

fdc works in SI units and radians inside; user-facing fields in other units say so in their
name (`amplitude_deg`, `speed_kt`). Multiply a value in the named unit by the factor to get SI:
`math.radians` is `x * DEG`, feet to metres `x * FT`.
"""

from __future__ import annotations

import math

DEG = math.pi / 180.0  # radians per degree
RAD_TO_DEG = 180.0 / math.pi  # degrees per radian
FT = 0.3048  # metres per foot (exact)
NM = 1852.0  # metres per nautical mile (exact)
# metres per second per knot, rounded to six digits (the exact 1852/3600 = 0.5144444...
# would change turbulence intensities given in knots at the 1e-6 level)
KT = 0.514444
LBF = 0.45359237 * 9.80665  # newtons per pound-force (exact: the avoirdupois pound times g0)
SLUG = LBF / FT  # kilograms per slug (lbf s^2 / ft)
RANKINE = 1.0 / 1.8  # kelvin per degree Rankine
