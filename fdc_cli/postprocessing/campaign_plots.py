"""Figures of campaign and batch summaries: a metric's histogram over the runs, or its
scatter against a parameter (coloured by a second one). The one figure `fdc campaign plot`
and `fdc plot summary.h5` draw.

    columns, attrs = read_summary_h5("summary.h5")          # fdc_cli.batch.summary
    fig = campaign_figure(columns, "theta_max_abs_deg", attrs=attrs)
    fig = campaign_figure(columns, "V_min", against="param.initial.trim.speed",
                          color="param.control.file", attrs=attrs)
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from .ticks import integer_ticks, plain_formatter

BASE_UNITS = {"wall_time": "s", "simulated_time": "s", "seed": "", "member": "", "exit_code": ""}
PARAMETER_UNITS = {"speed": "m/s", "altitude": "m", "rpm": "rpm", "pz": "inHg", "duration": "s",
                   "climb_rate": "m/s", "step": "s"}  # fmt: skip


def _signal_units(signal: str) -> str:
    if signal.endswith("_deg"):
        return "deg"
    from ..model.signals import INPUTS, OUTPUTS, STATES

    for item in (*STATES, *INPUTS, *OUTPUTS):
        if item.name == signal:
            return "" if item.units in ("1", "-") else item.units
    return ""


def _campaign_metrics(attrs: Mapping) -> dict[str, str]:
    """{metric name: signal} of the campaign file held in the summary's attributes."""
    text = attrs.get("campaign_text")
    if not isinstance(text, str):
        return {}
    try:
        import yaml

        data = yaml.safe_load(text)
    except Exception:  # a summary's text is informative only
        return {}
    metrics = data.get("metrics") if isinstance(data, dict) else None
    return {
        str(m["name"]): str(m["signal"])
        for m in metrics or []
        if isinstance(m, dict) and "name" in m and "signal" in m
    }


def column_units(column: str, attrs: Mapping | None = None) -> str:
    """Units of a summary column ('' when dimensionless or unknown): metrics by their signal
    (a _deg suffix: degrees), the key figures (V_min: m/s), times, parameters by their name."""
    from ..batch.metrics import KEY_FIGURES

    if column in BASE_UNITS:
        return BASE_UNITS[column]
    if column.startswith("param."):
        leaf = column.rsplit(".", 1)[-1]
        return "deg" if leaf.endswith("_deg") else PARAMETER_UNITS.get(leaf, "")
    if column.startswith("check.") and column.endswith(".value"):
        return ""
    signals = {name: signal for name, signal, _ in KEY_FIGURES}
    signals.update(_campaign_metrics(attrs or {}))
    if column in signals:
        return _signal_units(signals[column])
    return "deg" if column.endswith("_deg") else ""


def _label(column: str, attrs) -> str:
    units = column_units(column, attrs)
    return f"{column} [{units}]" if units else column


def campaign_name(attrs: Mapping | None, path: str | Path | None = None) -> str:
    """The campaign's file name (or the summary's folder) for titles."""
    attrs = attrs or {}
    if attrs.get("campaign_file"):
        return Path(str(attrs["campaign_file"])).name
    return Path(path).parent.name if path else "summary"


def _numbers(values) -> np.ndarray:
    try:
        return np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        return np.full(len(values), np.nan)


def campaign_figure(
    columns: Mapping[str, np.ndarray],
    metric: str,
    against: str | None = None,
    bins: int = 20,
    *,
    color: str | None = None,
    attrs: Mapping | None = None,
    path: str | Path | None = None,
) -> Figure:
    """Histogram of `metric` over the runs (whole-number count ticks), or its scatter against
    the column `against`, coloured by the column `color` (numbers: a colour bar; text: a
    legend). Titles name the campaign, labels carry the units."""
    attrs = dict(attrs or {})
    name = campaign_name(attrs, path)
    y = _numbers(columns[metric])
    fig = Figure(figsize=(7.5, 4.8), layout="constrained")
    ax = fig.subplots()
    finite = y[np.isfinite(y)]
    if against:
        x = _numbers(columns[against])
        _scatter(fig, ax, x, y, columns, color, attrs)
        ax.set_xlabel(_label(against, attrs))
        ax.set_ylabel(_label(metric, attrs))
        ax.xaxis.set_major_formatter(plain_formatter())
        ax.yaxis.set_major_formatter(plain_formatter())
        by = f"\ncolour: {color}" if color else ""
        ax.set_title(f"{name}: {metric} against {against} ({finite.size} runs){by}", fontsize=10)
    else:
        ax.hist(finite, bins=max(1, min(bins, max(finite.size, 1))), edgecolor="white")
        ax.set_xlabel(_label(metric, attrs))
        ax.set_ylabel("runs")
        integer_ticks(ax.yaxis)
        ax.xaxis.set_major_formatter(plain_formatter())
        units = column_units(metric, attrs)
        stats = (f"mean {finite.mean():.4g} {units}, std {finite.std():.4g} {units}"
                 if finite.size else "no finite values")  # fmt: skip
        ax.set_title(f"{name}: {metric} over {finite.size} runs\n{stats}", fontsize=10)
    ax.grid(True, alpha=0.3)
    return fig


def _scatter(fig, ax, x, y, columns, color, attrs) -> None:
    if not color:
        ax.plot(x, y, "o", ms=4, alpha=0.75)
        return
    values = np.asarray(columns[color])
    numbers = _numbers(values)
    if np.isfinite(numbers).any():
        points = ax.scatter(x, y, c=numbers, s=22, cmap="viridis", alpha=0.85)
        fig.colorbar(points, ax=ax, label=_label(color, attrs))
        return
    for k, level in enumerate(dict.fromkeys(str(v) for v in values)):
        chosen = np.array([str(v) == level for v in values])
        ax.plot(x[chosen], y[chosen], "o", ms=4, alpha=0.8, color=f"C{k % 10}",
                label=Path(level).name or "(none)")  # fmt: skip
    ax.legend(fontsize=7, title=color, title_fontsize=7)
