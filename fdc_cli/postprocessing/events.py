"""Events of a run marked in its figures: stops, recorded events, autopilot mode changes."""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Event:
    """An event at `time` [s]: kind 'stop' (member: the ensemble member, else None),
    'event' (recorded) or 'mode' (an autopilot mode change)."""

    time: float
    label: str
    member: int | None = None
    kind: str = "event"


def events_of(results) -> list[Event]:
    """Stop events, recorded events (metadata 'events': [{time, label}]) and mode changes.

    A single run that did not complete normally gets its stop time; an ensemble one event per
    member that stopped early. Mode changes (single runs): see mode_events.
    """
    meta = results.metadata
    found: list[Event] = []
    reasons = meta.get("member_stop_reason")
    if results.members is not None and reasons is not None:
        times = list(meta.get("member_stop_time", []))
        for i, reason in enumerate(reasons):
            if reason not in ("completed", "") and i < len(times):
                found.append(Event(float(times[i]), str(reason), i, "stop"))
    else:
        reason = str(meta.get("stop_reason", "") or "")
        if reason not in ("", "completed") and len(results.time):
            found.append(Event(float(results.time[-1]), reason, kind="stop"))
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
    found += mode_events(results)
    return found


def mode_log(results) -> list[dict]:
    """The autopilot's mode-change log ([{time, symmetric, asymmetric}]; an ensemble's first
    member), [] when the file has none."""
    log = results.metadata.get("autopilot_mode_changes")
    if isinstance(log, str):
        try:
            log = json.loads(log)
        except ValueError:
            return []
    if isinstance(log, list) and log and isinstance(log[0], list):
        log = log[0]
    return [e for e in log if isinstance(e, dict) and "time" in e] if isinstance(log, list) else []


def mode_events(results) -> list[Event]:
    """Autopilot mode changes named as the mode table names them ('GS coupled', 'GA'): from
    the mode-change log, else from value changes of the recorded '*mode*' signals."""
    if results.members is not None:
        return []  # members change modes at different times; the band rows show member 0
    log = mode_log(results)
    if log:
        found, previous = [], {}
        for entry in log:
            for axis in ("symmetric", "asymmetric"):
                name = str(entry.get(axis, ""))
                if name and name != "off" and name != previous.get(axis):
                    found.append(Event(float(entry["time"]), name, kind="mode"))
                previous[axis] = name
        return found
    found = []
    for group, signals in results.groups.items():
        if group.split("/")[0] != "autopilot":
            continue
        for name, values in signals.items():
            if "mode" not in name.lower():
                continue
            values = np.asarray(values)
            finite = np.isfinite(values[1:]) & np.isfinite(values[:-1])  # NaN: not recorded
            change = np.nonzero((np.diff(values) != 0) & finite)[0]
            for k in change[:50]:
                text = f"{name} → {values[k + 1]:g}"
                found.append(Event(float(results.time[k + 1]), text, kind="mode"))
    return found
