# A wind-shear encounter: level at 300 m, a 10 m/s headwind (from 0°, the aircraft flies north)
# that dies out linearly over 5 s from t = 10 s — modelled as a constant headwind plus a
# tailwind component ramped in over the same time. The airspeed drops by about the lost
# headwind (10 m/s) at first; the phugoid then trades height for speed. Controls at trim.
description: Headwind loss of 10 m/s over 5 s at 300 m, controls at trim
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 300}
time: {duration: 90, step: 0.01, output_interval: 0.1}
wind:
  constant: {speed: 10, from_deg: 0}
  components:
    - {type: constant, speed: 10, from_deg: 180, switch_on: 10, ramp: 5}
