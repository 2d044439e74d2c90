"""Summary statistics of recorded signals: min, max, mean, final value, times of min and max.

    rows = signal_statistics(res)                        # every signal
    rows = signal_statistics(res, ["V", "outputs/C*"], time_window=(0, 10))
    rows = signal_statistics(ensemble, per_member=True)  # one row per signal and member

Values are in the signals' own units (SI, rad). NaN samples (ensemble members that stopped
early hold NaN after their stop time) are left out. The mean is the mean of the samples
(recorded at a constant output interval, so it is the time average to sampling accuracy).
For an ensemble without per_member the statistics are across members: min and max over every
member and sample (with the member where they occur), the mean over all samples, and the
final value as the mean of the members' final values (with their standard deviation).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

STAT_FIELDS = ("min", "max", "mean", "final", "t_min", "t_max")


@dataclass
class SignalStats:
    """Statistics of one signal (of one member, when `member` is set)."""

    name: str
    units: str
    min: float
    max: float
    mean: float
    final: float
    t_min: float
    t_max: float
    member: int | None = None
    member_of_min: int | None = None
    member_of_max: int | None = None
    final_std: float | None = None

    def to_dict(self) -> dict:
        """JSON-ready dict (NaN as None; absent ensemble fields left out)."""
        data = {}
        for key, value in asdict(self).items():
            if value is None and key in ("member", "member_of_min", "member_of_max", "final_std"):
                continue
            if isinstance(value, float) and not math.isfinite(value):
                value = None
            data[key] = value
        return data


def _row_stats(t: np.ndarray, values: np.ndarray) -> tuple[float, ...]:
    ok = np.isfinite(values)
    if not ok.any():
        nan = float("nan")
        return nan, nan, nan, nan, nan, nan
    tv, v = t[ok], values[ok]
    i_min, i_max = int(np.argmin(v)), int(np.argmax(v))
    return (
        float(v[i_min]),
        float(v[i_max]),
        float(np.mean(v)),
        float(v[-1]),
        float(tv[i_min]),
        float(tv[i_max]),
    )


def _names(results, signals: Sequence[str] | None) -> list[str]:
    if signals is None:
        return results.signal_names()
    from .selection import select_signals

    return select_signals(results, signals)


def _mask(time: np.ndarray, time_window) -> np.ndarray:
    from .selection import time_mask

    return time_mask(time, time_window)


def signal_statistics(
    results,
    signals: Sequence[str] | None = None,
    *,
    time_window: tuple[float | None, float | None] | None = None,
    per_member: bool = False,
) -> list[SignalStats]:
    """Statistics per signal (names or globs; default all), optionally in a time window."""
    mask = _mask(results.time, time_window)
    t = results.time[mask]
    rows: list[SignalStats] = []
    for name in _names(results, signals):
        units = results.units_of(name)
        values = np.asarray(results[name], dtype=float)[..., mask]
        if values.ndim == 1:
            rows.append(SignalStats(name, units, *_row_stats(t, values)))
            continue
        members = [_row_stats(t, row) for row in values]
        if per_member:
            rows.extend(SignalStats(name, units, *s, member=i) for i, s in enumerate(members))
            continue
        rows.append(_across(name, units, t, values, members))
    return rows


def _across(name, units, t, values, members) -> SignalStats:
    finite = np.isfinite(values)
    nan = float("nan")
    if not finite.any():
        return SignalStats(name, units, nan, nan, nan, nan, nan, nan, final_std=nan)
    low = np.where(finite, values, np.inf)
    high = np.where(finite, values, -np.inf)
    m_min, k_min = np.unravel_index(int(np.argmin(low)), values.shape)
    m_max, k_max = np.unravel_index(int(np.argmax(high)), values.shape)
    finals = np.array([s[3] for s in members])
    finals = finals[np.isfinite(finals)]
    return SignalStats(
        name,
        units,
        float(values[m_min, k_min]),
        float(values[m_max, k_max]),
        float(np.mean(values[finite])),
        float(np.mean(finals)),
        float(t[k_min]),
        float(t[k_max]),
        member_of_min=int(m_min),
        member_of_max=int(m_max),
        final_std=float(np.std(finals)),
    )


def format_statistics(rows: Sequence[SignalStats], deg: bool = False) -> str:
    """A fixed-width text table of the statistics (angles in degrees with deg=True)."""
    from .selection import display_units

    ensemble = any(r.member_of_min is not None for r in rows)
    per_member = any(r.member is not None for r in rows)
    head = f"{'signal':<24}{'units':<9}"
    if per_member:
        head += f"{'member':>7}"
    head += "".join(f"{c:>13}" for c in STAT_FIELDS)
    if ensemble:
        head += f"{'final std':>13}{'m(min)':>8}{'m(max)':>8}"
    lines = [head]
    for r in rows:
        units, factor = display_units(r.units, deg)
        cells = [r.min * factor, r.max * factor, r.mean * factor, r.final * factor]
        line = f"{r.name:<24}{units or '':<9}"
        if per_member:
            line += f"{r.member:>7}"
        line += "".join(f"{v:>13.6g}" for v in cells)
        line += f"{r.t_min:>13.6g}{r.t_max:>13.6g}"
        if ensemble:
            line += f"{(r.final_std or 0.0) * factor:>13.6g}{r.member_of_min:>8}"
            line += f"{r.member_of_max:>8}"
        lines.append(line.rstrip())
    return "\n".join(lines)


__all__ = ["STAT_FIELDS", "SignalStats", "format_statistics", "signal_statistics"]
