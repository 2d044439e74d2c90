# The F-16's pitch response to an elevator doublet (+1 deg for 0.5 s, then -1 deg for 0.5 s)
# from level flight at 502 ft/s (153 m/s) and 5000 ft. The bare airframe at the file's centre
# of gravity (xcg = 0.35) is nearly neutrally stable in pitch: `fdc linearize -a f16 --speed 153
# --altitude 1524` gives a fast real short-period root (-1.71 1/s), a heavily damped phugoid
# pair and an unstable real root (+0.12 1/s, doubling in 5.8 s). The response shows both: the
# pitch rate's pulse dies within about 2 s, then the aircraft slowly noses down and speeds up.
# (Stevens & Lewis's oscillatory short period, -1.2039 ± 1.4922j, is at xcg = 0.30.)
description: F-16 elevator doublet, 1 deg, 0.5 s per half, level flight at 153 m/s, 5000 ft
aircraft: f16
initial:
  trim: {speed: 153.0, altitude: 1524}
time: {duration: 20, step: 0.01, output_interval: 0.02}
inputs:
  deltae:
    - {type: doublet, start: 1, half_duration: 0.5, amplitude_deg: 1}
checks:
  - {name: the pitch pulse dies out, type: settles, signal: q_deg, value: 0, tolerance: 0.5, by: 4}
  - {name: no stall, type: bounds, signal: alpha_deg, min: 0, max: 5}
  - {name: runs to the end, type: stop_reason, expected: completed}
