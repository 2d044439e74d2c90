"""Which signals a figure or table shows, and in which units: names and globs, degrees,
axis labels, time windows."""

from __future__ import annotations

import fnmatch
from collections.abc import Iterable

import numpy as np

from ..units import DEG, RAD_TO_DEG

DEGREE_UNITS = {"rad": "deg", "rad/s": "deg/s", "rad/s^2": "deg/s^2", "1/rad": "1/deg"}

# readable symbols for axis labels (the canonical name is used for anything else)
SYMBOLS = {
    "alpha": "α",
    "beta": "β",
    "psi": "ψ",
    "theta": "θ",
    "phi": "φ",
    "deltae": "δe",
    "deltaa": "δa",
    "deltar": "δr",
    "deltaf": "δf",
    "alphadot": "α̇",
    "betadot": "β̇",
    "psidot": "ψ̇",
    "thetadot": "θ̇",
    "phidot": "φ̇",
    "gamma": "γ",
    "chi": "χ",
    "Phi": "Φ",
    "rho": "ρ",
    "mu": "μ",
}


def _is_glob(pattern: str) -> bool:
    return any(c in pattern for c in "*?[")


def select_signals(results, patterns: Iterable[str], *, strict: bool = True) -> list[str]:
    """Full names ('group/name') of the signals matching names or globs, in recording order.

    A bare name or glob (no '/') matches signal names in any group; 'outputs/C*' matches in a
    group. strict: a pattern matching nothing raises KeyError (with close-match suggestions
    for names); otherwise it is skipped.
    """
    names = results.signal_names()
    chosen: list[str] = []
    for pattern in patterns:
        pattern = pattern.strip()
        if not pattern:
            continue
        if _is_glob(pattern):
            if "/" in pattern:
                found = [n for n in names if fnmatch.fnmatchcase(n, pattern)]
            else:
                found = [n for n in names if fnmatch.fnmatchcase(n.rpartition("/")[2], pattern)]
            if not found and strict:
                raise KeyError(f"no signal matches {pattern!r}")
        else:
            try:
                group, bare = results.resolve(pattern)
                found = [f"{group}/{bare}"]
            except KeyError:
                if strict:
                    raise
                found = []
        chosen.extend(n for n in found if n not in chosen)
    return chosen


def display_units(units: str, deg: bool) -> tuple[str, float]:
    """(units shown, factor applied to values) for a signal's units."""
    if deg and units in DEGREE_UNITS:
        return DEGREE_UNITS[units], (DEG if units == "1/rad" else RAD_TO_DEG)
    return units, 1.0


def axis_label(name: str, units: str) -> str:
    """'α [deg]', 'V [m/s]', 'CX [-]' (dimensionless), 'name' (units unknown)."""
    bare = name.rpartition("/")[2]
    symbol = SYMBOLS.get(bare, bare)
    if not units:
        return symbol
    return f"{symbol} [{'-' if units == '1' else units}]"


def time_mask(time: np.ndarray, time_window) -> np.ndarray:
    """Boolean mask of the samples in (start, end) (either may be None); ValueError if empty."""
    if time_window is None:
        return np.ones(len(time), dtype=bool)
    start, end = time_window
    start = -np.inf if start is None else start
    end = np.inf if end is None else end
    if end <= start:
        raise ValueError(f"time window {start:g}:{end:g} is empty (END must exceed START)")
    mask = (time >= start) & (time <= end)
    if not mask.any():
        raise ValueError(
            f"time window {start:g}:{end:g} holds no samples (the results cover "
            f"{time[0]:g} to {time[-1]:g} s)"
        )
    return mask
