# Power changes as in FDC's OLOOP1 engine inputs: engine speed +200 rpm at 50 rpm/s from
# t = 5 s, and manifold pressure +4 inch Hg at 1 inch Hg/s from t = 30 s. More power makes the
# Beaver climb (the phugoid is excited); the propeller slipstream also changes the trim moments.
description: Engine speed +200 rpm, then manifold pressure +4 inHg, from a level trim
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 120, step: 0.01, output_interval: 0.1}
inputs:
  n:
    - {type: rate_limited_step, start: 5, amplitude: 200, rate: 50}
  pz:
    - {type: rate_limited_step, start: 30, amplitude: 4, rate: 1}
