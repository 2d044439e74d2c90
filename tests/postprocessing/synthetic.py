"""Results objects built by hand (no simulation): an autopilot run whose modes, references
and events are known exactly."""

from __future__ import annotations

import json

import numpy as np

from fdc_cli.simulation.results import Results


def autopilot_results(stop_reason: str = "completed") -> Results:
    """60 s of an ILS approach then a go-around: ALH/LOC armed, LOC coupled at 10 s, GS armed at
    10.1 s, GS coupled at 25 s, GA at 40 s (the mode codes of autopilot/mode_table.py)."""
    t = np.linspace(0.0, 60.0, 601)
    sym = np.where(t < 10.1, 2.0, np.where(t < 40.0, 4.0, 5.0))  # ALH, GS, GA
    sym_phase = np.where((t >= 25.0) & (t < 40.0), 1.0, 0.0)
    asym = np.full_like(t, 4.0)  # LOC
    asym_phase = np.where(t >= 10.0, 1.0, 0.0)
    theta = 0.1 + 0.02 * np.tanh(t - 40.0)
    theta_ref = np.where(t < 40.0, 0.08, 0.12)
    H = 300.0 - np.clip(t - 25.0, 0.0, 15.0) * 3.0
    H_ref = np.full_like(t, 300.0 - 1e-4)  # flat, just below 300 m
    log = [
        {"time": 0.0, "symmetric": "ALH", "asymmetric": "LOC armed"},
        {"time": 10.0, "symmetric": "ALH", "asymmetric": "LOC coupled"},
        {"time": 10.1, "symmetric": "GS armed", "asymmetric": "LOC coupled"},
        {"time": 25.0, "symmetric": "GS coupled", "asymmetric": "LOC coupled"},
        {"time": 40.0, "symmetric": "GA", "asymmetric": "LOC coupled"},
    ]
    checks = [
        {"name": 'H > 50 m & <"safe">', "type": "bounds", "passed": True, "value": 255.0,
         "limit": ">= 50", "message": "min 255 m"},
        {"name": "pitch <b>bold</b>", "type": "max_abs", "passed": False, "value": 7.0,
         "limit": "<= 5", "message": "7 deg > 5 deg"},
    ]  # fmt: skip
    groups = {
        "states": {"theta": theta, "H": H},
        "autopilot": {
            "sym_mode": sym, "sym_phase": sym_phase, "asym_mode": asym,
            "asym_phase": asym_phase, "loc_captured": asym_phase,
            "gs_captured": sym_phase, "theta_ref": theta_ref, "H_ref": H_ref,
        },
    }  # fmt: skip
    units = {
        "states": {"theta": "rad", "H": "m"},
        "autopilot": {"sym_mode": "1", "sym_phase": "1", "asym_mode": "1", "asym_phase": "1",
                      "loc_captured": "1", "gs_captured": "1", "theta_ref": "rad",
                      "H_ref": "m"},
    }  # fmt: skip
    metadata = {
        "scenario_file": "approach & go-around.yaml",
        "scenario_text": 'description: <approach> & "go-around"\ntime: {duration: 60}\n',
        "seed": 7,
        "complete": stop_reason == "completed",
        "stop_reason": stop_reason,
        "autopilot_mode_changes": json.dumps(log),
        "checks": json.dumps(checks),
        "warnings": json.dumps(["airspeed near the model's <limit>"]),
        "fdc_version": "test",
    }
    trim = {"condition": {"speed": 45.0, "altitude": 300.0, "rpm": 1800.0},
            "state": {"V": 45.0, "theta": 0.1}, "inputs": {"deltae": -0.02},
            "converged": True, "residual_norm": 1e-12}  # fmt: skip
    return Results(t, groups, None, units, {}, trim, metadata)
