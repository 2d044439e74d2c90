# Altitude hold cascaded on the pitch-attitude hold: a PI law on the altitude error, with
# climb-rate damping, commands a pitch-attitude change (limited to ±8 deg) that the inner PI loop and
# the q damper fly through the elevator actuator. A 20 m step of the altitude reference at
# t = 5 s should be flown without overshooting by more than 15 % and settle within 2 m by
# t = 45 s; the speed sags while the Beaver climbs at constant power.
description: altitude hold on a pitch-attitude hold, 20 m altitude step
initial:
  trim: {speed: 45, altitude: 300}
time: {duration: 60, step: 0.01}
control:
  references:
    H_ref: {initial: trim H, pieces: [{type: step, start: 5, amplitude: 20}]}
    theta_trim: {initial: trim theta}
  blocks:
    H_error: {type: sum, inputs: [H_ref, -H]}
    climb_command: {type: pid, input: H_error, kp: 0.008, ki: 0.0015, units: rad,
                    output_limits_deg: [-8, 8]}
    climb_damping: {type: gain, input: Hdot, gain: -0.01, units: rad}
    attitude_command: {type: sum, inputs: [climb_command, climb_damping]}
    attitude_limited: {type: saturation, input: attitude_command, limits_deg: [-8, 8]}
    theta_error: {type: sum, inputs: [theta_trim, attitude_limited, -theta]}
    attitude: {type: pid, input: theta_error, kp: -1.6, ki: -0.5, output_limits_deg: [-15, 15],
               anti_windup: back_calculation}
    pitch_damper: {type: gain, input: q, gain: 0.6}
    elevator: {type: sum, inputs: [attitude, pitch_damper]}
  outputs: {deltae: elevator}
  actuators:
    deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}
checks:
  - {name: altitude overshoot below 15 %, type: overshoot, signal: H, target: 320,
     initial: 300, max_percent: 15}
  - {name: altitude settles within 2 m, type: settles, signal: H, value: 320, tolerance: 2,
     by: 45}
