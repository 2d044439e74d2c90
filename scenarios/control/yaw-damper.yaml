# A yaw damper: the yaw rate through a 1 s washout (so that steady turns are not opposed)
# and a gain to the rudder, excited by an aileron doublet at t = 2 s. The Dutch roll, lightly
# damped without it (compare scenarios/aileron-doublet.yaml), should die out within about two
# cycles; the washout lets the rudder return to trim once the yaw rate is steady.
description: yaw damper with washout, aileron doublet
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 20, step: 0.01}
inputs:
  deltaa: [{type: doublet, start: 2, half_duration: 1, amplitude_deg: 2}]
control:
  blocks:
    yaw_damper: {type: washout, input: r, time_constant: 1.0, gain: 1.5}
  outputs: {deltar: yaw_damper}
  actuators:
    deltar: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 40, limits_deg: [-15, 15]}
checks:
  - {name: yaw rate damped, type: max_abs, signal: r_deg, limit: 1.0, window: [12, 20]}
