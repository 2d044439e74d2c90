# FDC's APILOT1 with heading hold (and pitch attitude hold): the heading reference steps by
# +20° at t = 2 s. HH (Kψ·Δψ into the roll attitude loop, bank command limited to ±30°) banks to
# about 19°, turns and captures the new heading without overshoot; the mode changes and the
# references are in the `autopilot` group (`fdc plot` marks the mode changes).
description: APILOT1 — heading hold, +20 deg step at 2 s, with pitch attitude hold
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.02, output_interval: 0.1}
autopilot:
  modes: [PAH, HH]
  references:
    heading_deg: {steps: [{at: 2, size: 20}]}
