"""fdc: flight dynamics and control toolkit built around the nonlinear DHC-2 Beaver model.

from fdc_cli import load_aircraft
ac = load_aircraft("beaver")            # or a path to an aircraft data file
xdot = ac.derivatives(x, u, wind=None)  # x (12,) or (N, 12); u (6,) or (N, 6)
out = ac.outputs(x, u)                  # name -> value or (N,) array
"""

from __future__ import annotations

from .version import __version__

__all__ = ["__version__", "load_aircraft"]


def load_aircraft(name_or_path="beaver"):
    """Load an aircraft data file (YAML or TOML) or a bundled aircraft by name."""
    from .formats.aircraft_file import load_aircraft as _load

    return _load(name_or_path)
