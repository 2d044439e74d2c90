# The controller of `make bench` (bench_control.py): ten blocks (attitude hold with a pitch
# damper, yaw damper, a lag, a limiter and a scheduled gain) with an elevator actuator, from a
# level trim at 45 m/s; a 1 deg attitude step at 5 s.
description: bench - a ten-block controller
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 600, step: 0.01, output_interval: 0.1}
control:
  references:
    theta_ref: {initial: trim theta, pieces: [{type: step, start: 5, amplitude_deg: 1}]}
  blocks:
    theta_error: {type: sum, inputs: [theta_ref, -theta]}
    error_scheduled: {type: gain_schedule, input: theta_error, schedule: [V],
                      breakpoints: [[35, 45, 55]], gains: [1.2, 1.0, 0.8]}
    attitude: {type: pid, input: error_scheduled, kp: -1.6, ki: -0.5, kd: -0.2,
               derivative_filter_hz: 5, output_limits_deg: [-15, 15],
               anti_windup: back_calculation}
    q_filtered: {type: first_order, input: q, cutoff_hz: 8}
    pitch_damper: {type: gain, input: q_filtered, gain: 0.6}
    elevator_sum: {type: sum, inputs: [attitude, pitch_damper]}
    elevator: {type: saturation, input: elevator_sum, limits_deg: [-20, 20]}
    r_washout: {type: washout, input: r, time_constant: 1.0}
    yaw_gain: {type: gain, input: r_washout, gain: 1.5}
    rudder: {type: rate_limit, input: yaw_gain, rate_deg_s: 40}
  outputs: {deltae: elevator, deltar: rudder}
  actuators:
    deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}
