# FDC's APILOT1 with roll attitude hold (and pitch attitude hold on the symmetric axis): the
# roll reference steps to +10° at t = 2 s. RAH (a PI law on Δφ with r-feedback to the ailerons
# and the turn coordinator on the rudder) rolls in with about 1.9° of adverse sideslip and then
# holds the bank with |β| < 1°; PAH's turn compensation keeps the nose up in the turn.
description: APILOT1 — roll attitude hold, +10 deg step at 2 s, with pitch attitude hold
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 40, step: 0.02, output_interval: 0.1}
autopilot:
  modes: [PAH, RAH]
  references:
    roll_deg: {steps: [{at: 2, size: 10}]}
