# CI: a level trim at 45 m/s, 2000 ft holds with the controls fixed: airspeed, altitude and
# attitude stay at the trim values for 60 s.
description: CI — level trim at 45 m/s, 2000 ft holds for 60 s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.01, output_interval: 0.1}
checks:
  - {name: airspeed holds, type: bounds, signal: V, min: 44.95, max: 45.05}
  - {name: altitude holds, type: settles, signal: H, value: 609.6, tolerance: 0.5, by: 0}
  - {name: wings stay level, type: max_abs, signal: phi_deg, limit: 0.01}
  - {name: no pitch rate, type: max_abs, signal: q_deg, limit: 0.01}
  - {name: runs to the end, type: stop_reason, expected: completed}
