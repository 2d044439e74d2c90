# FDC's APILOT1 with Altitude Select: from a level trim at 45 m/s, 2000 ft, ALS climbs toward a
# selected altitude 50 m higher at a selected 2 m/s and engages altitude hold when it captures
# it (the capture band scales with the climb rate); the altitude overshoot stays near 3 m.
# The Beaver has no autothrottle: the pilot adds 2 inch Hg. FDC's ALS law is a lag on the
# climb-rate error (u_ALS = K_Hdot/(s + 0.15)·(dHdot_ref - dHdot)), not an integrator, so the
# climb settles at about 1.4 m/s rather than the selected 2 m/s.
description: APILOT1 — altitude select, +50 m at 2 m/s with automatic capture into ALH
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 90, step: 0.01, output_interval: 0.05}
inputs:
  pz:
    - {type: rate_limited_step, start: 1, amplitude: 2, rate: 2}
autopilot:
  modes: [ALS]
  references:
    altitude: {value: 659.6}
    climb_rate: {value: 2.0}
