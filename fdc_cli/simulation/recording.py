"""What a run records, and where its samples go while it runs.

    recorded_groups(scenario, signals)   the signal groups a run records, in file order
    RecordSink                           receives the samples chunk by chunk as they are
                                         computed (formats/results_file.py writes them to a
                                         results file that grows with the run)

A scenario's `record` list says which groups to record. Without one, a run records every
group it has, except an ensemble of LARGE_ENSEMBLE members or more: it records what was
asked of it — the states and inputs, the groups of what the scenario adds (turbulence, the
autopilot, control laws, navigation aids) and the groups of the signals its checks (and a
campaign's metrics) name. Wind, derivatives and outputs, two thirds of the file of a calm
ensemble, are then left out unless `record` names them.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..model.signals import Signal
from .layout import group_columns
from .scenario import RECORD_GROUPS, RECORDABLE, Scenario

#: ensembles of this many members or more record only what was asked unless `record` is set
LARGE_ENSEMBLE = 10
#: what such an ensemble always records
ENSEMBLE_GROUPS = ("states", "inputs")


def recorded_groups(scenario: Scenario, signals: Iterable[str] = ()) -> list[str]:
    """The groups a run of `scenario` records, in file order: its `record` (default: every
    group, or for a large ensemble what was asked, see the module docstring), without the
    groups the run cannot have (outputs of the linear model, turbulence, autopilot, control
    and navigation of a scenario without them). `signals`: more signal names the caller will
    look up (a campaign's metrics)."""
    members = scenario.ensemble.members if scenario.ensemble else 1
    if "record" in scenario.model_fields_set or members < LARGE_ENSEMBLE:
        asked = set(scenario.record)
    else:
        asked = set(ENSEMBLE_GROUPS) | {"turbulence", "autopilot", "control", "navigation"}
        names = [c.signal for c in scenario.checks if getattr(c, "signal", None)]
        for name in (*names, *signals):
            asked |= _groups_of(name)
    absent = {
        "outputs": scenario.model == "linear",  # undefined for the linear model
        "turbulence": scenario.turbulence is None,
        "autopilot": scenario.autopilot is None,
        "control": scenario.control is None,
        "navigation": not scenario.navaids.root,
    }
    return [g for g in RECORDABLE if g in asked and not absent.get(g, False)]


def _groups_of(name: str) -> set[str]:
    """The recorded groups that hold a signal named `name` ('group/name', a bare name, or an
    angle's `_deg` name); empty when none does (the run's check of names reports it)."""
    if "/" in name:
        return {name.split("/", 1)[0]}
    bare = name.removesuffix("_deg")
    return {g for g in RECORD_GROUPS for s, _ in group_columns(g) if s.name in (name, bare)}


@dataclass(frozen=True)
class RecordLayout:
    """What a sink is told before the first sample: the recorded signals as (group, signal)
    in column order, the members (None for a single run) and the samples a complete run
    records."""

    columns: tuple[tuple[str, Signal], ...]
    members: int | None
    samples: int


class RecordSink(Protocol):
    """Where a run's samples go as they are computed (fixed-step integration, between
    chunks). The adaptive integrators, member by member, append nothing: the sink gets every
    sample with the finished results."""

    def begin(self, layout: RecordLayout) -> None:
        """Before the integration: the recorded signals."""

    def append(self, time: np.ndarray, records: np.ndarray) -> None:
        """The next samples: time (n,) [s] and records (N, n, columns), finished for every
        member (a member that stopped holds NaN after its stop)."""
