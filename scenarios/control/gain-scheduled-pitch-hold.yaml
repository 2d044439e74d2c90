# A gain-scheduled pitch-attitude hold flown across the speed range: the attitude reference
# ramps 6 deg nose-down over 20 s from 38 m/s, and the Beaver accelerates to about 60 m/s.
# The proportional and integral gains are scheduled on the airspeed (lower at high speed,
# where the elevator is more effective), so that the loop keeps its damping at both ends;
# theta should track the reference within about 0.3 deg throughout.
description: pitch-attitude hold with gains scheduled on V, 38 to 60 m/s
initial:
  trim: {speed: 38, altitude: 1500}
time: {duration: 40, step: 0.01}
control:
  references:
    theta_ref:
      initial: trim theta
      pieces: [{type: ramp, start: 5, duration: 20, amplitude_deg: -6}]
  blocks:
    theta_error: {type: sum, inputs: [theta_ref, -theta]}
    error_scheduled: {type: gain_schedule, input: theta_error, schedule: [V],
                      breakpoints: [[35, 45, 55, 65]], gains: [1.4, 1.0, 0.7, 0.5]}
    attitude: {type: pid, input: error_scheduled, kp: -1.6, ki: -0.5,
               output_limits_deg: [-15, 15], anti_windup: back_calculation}
    damping_gain: {type: gain_schedule, input: q, schedule: [V],
                   breakpoints: [[35, 45, 55, 65]], gains: [0.8, 0.6, 0.45, 0.35]}
    elevator: {type: sum, inputs: [attitude, damping_gain]}
  outputs: {deltae: elevator}
  actuators:
    deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}
checks:
  - {name: attitude tracks within 0.5 deg, type: bounds, signal: theta_error_deg, min: -0.5,
     max: 0.5}
