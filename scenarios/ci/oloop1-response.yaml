# CI: FDC's OLOOP1 (3 deg elevator block for 2 s) — the short-period pitch response and the
# lightly damped phugoid stay within known bounds, and the airspeed returns towards the trim.
description: CI — OLOOP1 elevator block response within bounds
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 120, step: 0.01, output_interval: 0.1}
inputs:
  deltae:
    - {type: block, start: 0, duration: 2, amplitude_deg: 3}
checks:
  - {name: pitch attitude bounded, type: max_abs, signal: theta_deg, limit: 20}
  - {name: pitch rate in the block, type: max_abs, signal: q_deg, limit: 15, window: [0, 5]}
  - {name: airspeed within the phugoid band, type: bounds, signal: V, min: 35, max: 55}
  - {name: altitude band, type: bounds, signal: H, min: 520, max: 700}
  - {name: sideslip small, type: max_abs, signal: beta_deg, limit: 3}
  - {name: no model-validity stop, type: stop_reason, forbidden: [model validity]}
