# FDC's APILOT1 pitch attitude hold (../apilot1-pah.yaml) flown by the autopilot written as
# blocks (controllers/beaver-pitch-autopilot.yaml) instead of the built-in PAH mode: +3 deg
# pitch reference step at t = 5 s. It flies the same as the built-in mode (to 1e-9).
description: APILOT1 PAH, +3 deg step at 5 s, the autopilot as control blocks
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 40, step: 0.01, output_interval: 0.05}
control:
  file: controllers/beaver-pitch-autopilot.yaml
  references:
    dtheta_ref: {pieces: [{type: step, start: 5, amplitude_deg: 3}]}
