# CI: a 2 deg aileron doublet (1 s each half) from a level trim: the roll response is bounded
# and the spiral mode does not diverge within 30 s.
description: CI — aileron doublet roll response
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 30, step: 0.01, output_interval: 0.1}
inputs:
  deltaa:
    - {type: doublet, start: 1, half_duration: 1, amplitude_deg: 2}
checks:
  - {name: roll rate bounded, type: max_abs, signal: p_deg, limit: 15}
  - {name: bank angle bounded, type: max_abs, signal: phi_deg, limit: 20}
  - {name: sideslip small, type: max_abs, signal: beta_deg, limit: 5}
  - {name: runs to the end, type: stop_reason, expected: completed}
