"""Events of a run marked in its figures: stops, recorded events, autopilot mode changes."""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Event:
    time: float
    label: str
    member: int | None = None


def events_of(results) -> list[Event]:
    """Stop events, recorded events (metadata 'events': [{time, label}]) and mode changes.

    A single run that did not complete normally gets its stop time; an ensemble one event per
    member that stopped early. Mode changes are value changes of signals named '*mode*' in the
    'autopilot' group.
    """
    meta = results.metadata
    found: list[Event] = []
    reasons = meta.get("member_stop_reason")
    if results.members is not None and reasons is not None:
        times = list(meta.get("member_stop_time", []))
        for i, reason in enumerate(reasons):
            if reason not in ("completed", "") and i < len(times):
                found.append(Event(float(times[i]), str(reason), i))
    else:
        reason = str(meta.get("stop_reason", "") or "")
        if reason not in ("", "completed") and len(results.time):
            found.append(Event(float(results.time[-1]), reason))
    recorded = meta.get("events")
    if isinstance(recorded, str):
        try:
            recorded = json.loads(recorded)
        except ValueError:
            recorded = None
    if isinstance(recorded, list):
        for item in recorded:
            if isinstance(item, dict) and "time" in item:
                label = item.get("label") or item.get("name") or item.get("mode") or "event"
                found.append(Event(float(item["time"]), str(label)))
    for group, signals in results.groups.items():
        if group.split("/")[0] != "autopilot":
            continue
        for name, values in signals.items():
            if "mode" not in name.lower() or results.members is not None:
                continue
            values = np.asarray(values)
            finite = np.isfinite(values[1:]) & np.isfinite(values[:-1])  # NaN: not recorded
            change = np.nonzero((np.diff(values) != 0) & finite)[0]
            for k in change[:50]:
                found.append(Event(float(results.time[k + 1]), f"{name} → {values[k + 1]:g}"))
    return found
