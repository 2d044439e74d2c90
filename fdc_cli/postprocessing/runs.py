"""The runs a figure shows: results with the labels they carry in legends and titles."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any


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


def describe(runs: Sequence[Run]) -> str:
    """Text naming the scenario and file(s), for figure titles."""
    if len(runs) == 1:
        run = runs[0]
        name = Path(run.path).name if run.path else run.label
        scenario = run.scenario
        return f"{scenario} ({name})" if scenario and scenario != name else name
    return " vs ".join(r.label for r in runs)
