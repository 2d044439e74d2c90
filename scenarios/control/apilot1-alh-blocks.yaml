# FDC's APILOT1 altitude hold (../apilot1-alh.yaml) flown by the autopilot written as blocks
# (controllers/beaver-pitch-autopilot.yaml) instead of the built-in ALH mode: +20 m altitude
# reference step at t = 5 s. It flies the same as the built-in mode (to 1e-9).
description: APILOT1 ALH, +20 m step at 5 s, the autopilot as control blocks
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 90, step: 0.02, output_interval: 0.1}
control:
  file: controllers/beaver-pitch-autopilot.yaml
  references:
    alh_on: {initial: 1}
    dH_ref: {pieces: [{type: step, start: 5, amplitude: 20}]}
