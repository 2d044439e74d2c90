"""Assembling the Results of a run: recorded groups, stop reasons and metadata."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from datetime import datetime, timezone

import numpy as np

from ..version import __version__
from . import kernel
from .results import Results
from .run import PreparedRun
from .validity import envelope_warnings


@dataclass(frozen=True)
class RunInfo:
    """What the caller knows of a run besides its arrays."""

    scenario_text: str = ""  # the scenario file's text (default: the scenario as JSON)
    scenario_file: str = ""
    wall_time: float = 0.0  # [s] preparation and integration
    integration_time: float = 0.0  # [s] the integration alone
    interrupted: bool = False
    compile_time: float = 0.0  # [s] compiling or loading the kernels (compilation.prepare)


def member_outcomes(run: PreparedRun, interrupted: bool) -> tuple[list[str], list[float], bool]:
    """(stop reason, simulated time [s]) of every member, and whether a guard stopped one."""
    reasons, times, guard_stop = [], [], False
    for i in range(len(run.members)):
        reason, guard = stop_message(run, i)
        if not reason:
            reasons.append("interrupted" if interrupted else "completed")
            times.append(run.steps_done * run.h)
            continue
        guard_stop |= guard
        reasons.append(reason)
        times.append(int(run.status[i, kernel.ST_STEP]) * run.h)
    return reasons, times, guard_stop


def stop_message(run: PreparedRun, i: int) -> tuple[str, bool]:
    """Why member i stopped ("model validity: … at t = … s", or "" running) and whether a
    model-validity guard stopped it."""
    code, step = int(run.status[i, kernel.ST_REASON]), int(run.status[i, kernel.ST_STEP])
    if code == 0:
        return "", False
    message, guard = run.stop_reason(code)
    kind = "model validity" if guard else "stop condition"
    return f"{kind}: {message} at t = {step * run.h:.6g} s", guard


def _recorded_span(run: PreparedRun) -> tuple[np.ndarray, np.ndarray]:
    """The records and sample times kept: the samples computed, up to the last sample of the
    member that went furthest (a run stopped or interrupted ends there)."""
    kept = run.samples_done()
    return run.records[:, :kept], run.sample_times(0, kept)


def assemble_results(run: PreparedRun, info: RunInfo) -> Results:
    """The Results of a run (integrated, stopped or interrupted)."""
    n = len(run.members)
    reasons, times, guard_stop = member_outcomes(run, info.interrupted)
    records, time = _recorded_span(run)
    if n == 1:
        stop_reason = reasons[0]
    else:
        stopped = [r for r in reasons if r not in ("completed", "interrupted")]
        stop_reason = "interrupted" if info.interrupted else "completed"
        if stopped:
            stop_reason = f"{len(stopped)} of {n} members stopped early; first: {stopped[0]}"
    groups, units, descriptions = {}, {}, {}
    for k, column in enumerate(run.columns):
        data = records[:, :, k]
        name = column.signal.name
        groups.setdefault(column.group, {})[name] = data[0].copy() if n == 1 else data.copy()
        units.setdefault(column.group, {})[name] = column.signal.units
        descriptions.setdefault(column.group, {})[name] = column.signal.description
    metadata = _metadata(
        run, info, times, stop_reason, complete=not (guard_stop or info.interrupted)
    )
    envelope = envelope_warnings(time, groups, units, run.aircraft.envelope)
    metadata["warnings"] = json.dumps(json.loads(metadata["warnings"]) + envelope)
    if n > 1:
        metadata["member_stop_reason"] = reasons
        metadata["member_stop_time"] = np.array(times)
        metadata["member_seed"] = np.array([m.seed for m in run.members], dtype=np.int64)
    return Results(
        time=time,
        members=None if n == 1 else n,
        groups=groups,
        units=units,
        descriptions=descriptions,
        trim=run.members[0].trim,
        metadata=metadata,
    )


def _metadata(run: PreparedRun, info: RunInfo, times, stop_reason: str, complete: bool) -> dict:
    scenario, aircraft = run.scenario, run.aircraft
    text = info.scenario_text or scenario.model_dump_json(indent=2)
    digest_text = info.scenario_text or scenario.model_dump_json()
    metadata = {
        "fdc_version": __version__,
        "scenario_file": info.scenario_file,
        "scenario_text": text,
        "scenario_sha256": hashlib.sha256(digest_text.encode()).hexdigest(),
        "aircraft": aircraft.name,
        "aircraft_file": aircraft.file or "",
        "aircraft_sha256": aircraft.file_sha256 or "",
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "seed": scenario.seed,
        "model": scenario.model,
        "integrator": scenario.integrator.method,
        "step": run.h,
        "output_interval": run.every * run.h,
        "duration": scenario.time.duration,
        "simulated_time": float(max(times)),
        "steps": round(max(times) / run.h),
        "member_steps": round(sum(times) / run.h),
        "wall_time": info.wall_time,
        "integration_time": info.integration_time,
        "compile_time": info.compile_time,
        "complete": complete,
        "stop_reason": stop_reason,
        "warnings": json.dumps(sorted({w for m in run.members for w in m.warnings})),
    }
    if run.has_autopilot:
        from ..autopilot import mode_changes

        logs = [mode_changes(disc) for disc in run.autopilot.disc]
        metadata["autopilot_mode_changes"] = json.dumps(logs[0] if len(logs) == 1 else logs)
        metadata["autopilot_actuators"] = run.members[0].autopilot.actuator_set
        metadata["autopilot_states"] = json.dumps(list(run.members[0].autopilot.state_names))
    return metadata
