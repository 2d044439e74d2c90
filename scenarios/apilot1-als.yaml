# FDC's APILOT1 with Altitude Select: from a level trim at 45 m/s, 2000 ft, ALS climbs toward a
# selected altitude 100 m higher at a selected 2 m/s, wings held level by RAH (φ_ref = 0).
# Within |Ḣ_ref|·5 s = 10 m of the selected altitude ALS tapers the climb rate to
# (H_sel − H)/5 s, and it engages altitude hold 2 m short of it.
# The Beaver has no autothrottle: the pilot sets climb power at 1 s (+6.8 inHg, the power that
# `fdc trim --speed 45 --altitude 630 --climb-rate 2` needs) and takes it off again at 50 s,
# about 11 m below the selected altitude. The climb settles at the selected 2 m/s at about
# 45.6 m/s; the altitude overshoot is about 3 m.
description: APILOT1 — altitude select, +100 m at 2 m/s with automatic capture into ALH
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 120, step: 0.01, output_interval: 0.05}
inputs:
  pz:
    - {type: rate_limited_step, start: 1, amplitude: 6.8, rate: 2}
    - {type: rate_limited_step, start: 50, amplitude: -6.8, rate: 2}
autopilot:
  modes: [ALS, RAH]
  references:
    altitude: {value: 709.6}
    climb_rate: {value: 2.0}
