"""The runs a figure shows: results with the labels they carry in legends and titles."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..units import RAD_TO_DEG


@dataclass
class Run:
    """A results object with the label it carries in legends and titles."""

    results: Any
    label: str
    path: str | None = None

    @classmethod
    def from_path(cls, path: str | Path, label: str | None = None) -> Run:
        from ..formats.hdf5_results import read_results

        # a file handed to a plot may come from anywhere: read with a time limit
        return cls(read_results(path, guard=True), label or Path(path).name, str(path))

    @property
    def scenario(self) -> str:
        name = str(self.results.metadata.get("scenario_file") or "")
        return Path(name).name if name else ""


RunsLike = Any  # Results | Run | (label, Results) | a sequence of those


def as_runs(runs: RunsLike) -> list[Run]:
    """Normalise a Results, a Run, a (label, Results) pair or a sequence of them to [Run]."""
    if isinstance(runs, (Run, tuple)) or hasattr(runs, "signal_names"):
        runs = [runs]
    out: list[Run] = []
    for k, item in enumerate(runs):
        if isinstance(item, Run):
            out.append(item)
        elif isinstance(item, tuple):
            label, results = item
            out.append(Run(results, str(label)))
        else:
            scenario = Path(str(item.metadata.get("scenario_file") or "")).stem
            out.append(Run(item, scenario or f"run {k + 1}"))
    if not out:
        raise ValueError("no results to plot")
    labels = [r.label for r in out]
    if len(set(labels)) < len(labels):  # make legend entries distinct
        out = [Run(r.results, f"{r.label} ({k + 1})", r.path) for k, r in enumerate(out)]
    return out


def trim_text(trim: dict) -> str:
    """'trim 45 m/s, 300 m, 1800 rpm, γ 3°': a run's trim condition, '' when not trimmed."""
    condition = (trim or {}).get("condition") or {}
    if not isinstance(condition, dict) or condition.get("speed") is None:
        return ""
    parts = [f"{condition['speed']:g} m/s"]
    if condition.get("speed_type") not in (None, "true"):
        parts[0] += f" {condition['speed_type']}"
    if condition.get("altitude") is not None:
        parts.append(f"{condition['altitude']:g} m")
    if condition.get("rpm") is not None:
        parts.append(f"{condition['rpm']:g} rpm")
    for key, symbol, factor, unit in (
        ("gamma", "γ", RAD_TO_DEG, "°"), ("climb_rate", "Ḣ", 1.0, " m/s"),
        ("bank", "φ", RAD_TO_DEG, "°"), ("turn_rate", "ψ̇", RAD_TO_DEG, "°/s"),
        ("flaps", "δf", RAD_TO_DEG, "°"),
    ):  # fmt: skip
        value = condition.get(key)
        if isinstance(value, (int, float)) and value:
            parts.append(f"{symbol} {value * factor:.3g}{unit}")
    return "trim " + ", ".join(parts)


def describe(runs: Sequence[Run]) -> str:
    """Text naming the scenario and file(s), the trim condition and the seed, for titles."""
    if len(runs) == 1:
        run = runs[0]
        name = Path(run.path).name if run.path else run.label
        scenario = run.scenario
        text = f"{scenario} ({name})" if scenario and scenario != name else name
        meta = run.results.metadata
        extra = [trim_text(run.results.trim)]
        if meta.get("seed") is not None:
            extra.append(f"seed {meta['seed']}")
        if run.results.members is not None:
            extra.append(f"{run.results.members} members")
        return " · ".join([text, *(e for e in extra if e)])
    return " vs ".join(r.label for r in runs)
