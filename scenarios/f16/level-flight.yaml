# The F-16 of Stevens & Lewis (aircraft/f16.yaml) in steady level flight at 502 ft/s
# (153.0 m/s) at sea level, the book's standard trim (xcg = 0.35: alpha 2.1 deg, elevator
# -0.76 deg, throttle 0.139): with the controls fixed nothing moves for 30 s, the trim is an
# equilibrium of the simulated model too (the engine's power level included).
description: F-16 level flight at 153 m/s (502 ft/s), sea level, held for 30 s
aircraft: f16
initial:
  trim: {speed: 153.0, altitude: 0}
time: {duration: 30, step: 0.01, output_interval: 0.05}
checks:
  - {name: airspeed holds, type: bounds, signal: V, min: 152.99, max: 153.01}
  - {name: altitude holds, type: max_abs, signal: H, limit: 0.01}
  - {name: no pitch rate, type: max_abs, signal: q_deg, limit: 0.001}
  - {name: the engine's power level holds, type: bounds, signal: pow, min: 8.99, max: 9.0}
  - {name: runs to the end, type: stop_reason, expected: completed}
