# FDC's APILOT1 with pitch attitude hold: the Beaver autopilot (docs/autopilot.md) flies the
# nonlinear model closed loop from a level trim at 45 m/s, 2000 ft. At t = 5 s the pitch
# reference steps by +3° above the trim attitude; PAH (a PI law on Δθ with the pitch damper Kq)
# settles on it with about 12 % overshoot. There is no autothrottle, so the airspeed falls by
# about 5 m/s as the Beaver climbs. The autopilot's signals (references, commands, limited
# actuator inputs, deflections added to the trim inputs, modes) are in the `autopilot` group.
description: APILOT1 — pitch attitude hold, +3 deg step at 5 s, from a level trim at 45 m/s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 40, step: 0.01, output_interval: 0.05}
autopilot:
  modes: [PAH]
  references:
    pitch_deg: {steps: [{at: 5, size: 3}]}
