# Flap extension as in FDC's OLOOP1 flap input: a 5° step through a rate limiter of 1°/s
# (5 s to extend). The flaps pitch the Beaver nose up (Cm_deltaf > 0) and raise the drag:
# the aircraft slows down and climbs before the phugoid settles.
description: Flaps 0 -> 5 deg at 1 deg/s from a level trim at 45 m/s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 90, step: 0.01, output_interval: 0.1}
inputs:
  deltaf:
    - {type: rate_limited_step, start: 2, amplitude_deg: 5, rate_deg_s: 1}
# With 10° at 2°/s and the elevator fixed, the nose-up moment slows the Beaver below its
# valid envelope and departs: fdc stops the run at a model-validity guard (exit status 4).
