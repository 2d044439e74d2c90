"""Figures of campaign summaries: a metric's histogram, or a scatter against a parameter."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure


def campaign_figure(
    columns: Mapping[str, np.ndarray], metric: str, against: str | None = None, bins: int = 20
) -> Figure:
    """Histogram of `metric` over the runs, or its scatter against the column `against`."""
    y = np.asarray(columns[metric], dtype=float)
    fig = Figure(figsize=(7, 4.5), layout="constrained")
    ax = fig.subplots()
    if against:
        ax.plot(np.asarray(columns[against], dtype=float), y, "o", ms=4, alpha=0.7)
        ax.set_xlabel(against)
        ax.set_ylabel(metric)
    else:
        finite = y[np.isfinite(y)]
        ax.hist(finite, bins=bins)
        ax.set_xlabel(metric)
        ax.set_ylabel("runs")
        if finite.size:
            ax.set_title(f"{metric}: mean {finite.mean():.4g}, std {finite.std():.4g}, "
                         f"n = {finite.size}")  # fmt: skip
    ax.grid(True, alpha=0.3)
    return fig
