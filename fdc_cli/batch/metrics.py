"""Scalar metrics of a run for summaries: `{name, signal, stat, window}`.

    metric_value(results, Metric(name="theta_max", signal="theta_deg", stat="max_abs"))

stat: max, min, max_abs, mean, rms, std, final, initial, range (max - min). A signal name ending
in `_deg` is an angle in degrees, as in checks. NaN samples are left out; a metric without
samples is NaN. A metric of a signal the run will not record is refused before the run
(engine.simulate's `signals`); metric_values reports one on results read back (NaN, with a
message suggesting the names meant). A metric's name is a summary
column: it must not be one of the built-in columns, start like the parameter and check
columns, contain '/' (an HDF5 group) or repeat another metric's name.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field, field_validator

from ..fields import Name, Strict
from .summary import BASE_COLUMNS

STATS = ("max", "min", "max_abs", "mean", "rms", "std", "final", "initial", "range")

#: key figures of every batch run: (name, signal, stat)
KEY_FIGURES = (
    ("V_min", "V", "min"),
    ("V_max", "V", "max"),
    ("H_final", "H", "final"),
    ("theta_max_abs_deg", "theta_deg", "max_abs"),
    ("phi_max_abs_deg", "phi_deg", "max_abs"),
)


class Metric(Strict):
    """A scalar figure of each run, written to the campaign summary."""

    name: Name = Field(description="column name in the summary (printable text)")
    signal: str = Field(min_length=1, description="signal name (a _deg suffix: in degrees)")
    stat: Literal["max", "min", "max_abs", "mean", "rms", "std", "final", "initial", "range"] = (
        Field(description="statistic of the signal over the window")
    )
    window: tuple[float, float] | None = Field(None, description="[start, end] [s]")

    @field_validator("name")
    @classmethod
    def _check_name(cls, name: str) -> str:
        if name in BASE_COLUMNS:
            raise ValueError(
                f"{name!r} is a built-in column of the summary; choose another name "
                f"(built-in: {', '.join(BASE_COLUMNS)})"
            )
        if name.startswith(("param.", "check.")):
            raise ValueError(f"{name!r}: names starting param. or check. are the summary's")
        if "/" in name:
            raise ValueError(f"{name!r}: a metric name must not contain '/'")
        return name


def repeated_names(metrics: list[dict]) -> list[tuple[tuple, str]]:
    """(location (index, 'name'), message) of each metric that repeats an earlier name."""
    seen: dict = {}
    problems = []
    for i, metric in enumerate(metrics):
        name = metric.get("name") if isinstance(metric, dict) else None
        if not isinstance(name, str):  # not a name at all: the metric's own validation says so
            continue
        if name in seen:
            problems.append(((i, "name"), f"{name!r} is also the name of metric {seen[name] + 1}"))
        else:
            seen[name] = i
    return problems


def _reduce(values: np.ndarray, stat: str) -> float:
    if values.size == 0:
        return math.nan
    if stat == "max":
        return float(np.max(values))
    if stat == "min":
        return float(np.min(values))
    if stat == "max_abs":
        return float(np.max(np.abs(values)))
    if stat == "mean":
        return float(np.mean(values))
    if stat == "rms":
        return float(np.sqrt(np.mean(values**2)))
    if stat == "std":
        return float(np.std(values))
    if stat == "final":
        return float(values[..., -1]) if values.ndim == 1 else float(np.mean(values[..., -1]))
    if stat == "initial":
        return float(values[0])
    return float(np.max(values) - np.min(values))


def metric_value(results, metric: Metric) -> float:
    """The metric on a single run (for an ensemble: over all members' finite samples); NaN
    when the run has no such signal."""
    try:
        return _value(results, metric)
    except KeyError:
        return math.nan


def metric_values(results, metrics: list[Metric]) -> tuple[dict[str, float], list[str]]:
    """The metrics of a run by name, and a message for each one whose signal the run does
    not have (its value NaN)."""
    values, errors = {}, []
    for metric in metrics:
        try:
            values[metric.name] = _value(results, metric)
        except KeyError as exc:
            values[metric.name] = math.nan
            errors.append(f"metric {metric.name}: {exc.args[0] if exc.args else exc}")
    return values, errors


def _value(results, metric: Metric) -> float:
    from ..simulation.checks import _signal

    values, _ = _signal(results, metric.signal)
    t = np.asarray(results.time)
    keep = np.ones(len(t), bool)
    if metric.window is not None:
        keep = (t >= metric.window[0] - 1e-9) & (t <= metric.window[1] + 1e-9)
    values = values[..., keep]
    if values.ndim == 2:
        if metric.stat in ("final", "initial"):
            picks = [_reduce(row[np.isfinite(row)], metric.stat) for row in values]
            return float(np.nanmean(picks)) if np.isfinite(picks).any() else math.nan
        values = values[np.isfinite(values)]
    else:
        values = values[np.isfinite(values)]
    return _reduce(values, metric.stat)


def key_figures(results) -> dict[str, float]:
    """The key figures of a run that has the signals (V, H, theta, phi)."""
    figures = {}
    for name, signal, stat in KEY_FIGURES:
        value = metric_value(results, Metric(name=name, signal=signal, stat=stat))
        if not math.isnan(value):
            figures[name] = value
    return figures
