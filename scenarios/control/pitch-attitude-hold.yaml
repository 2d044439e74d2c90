# A pitch damper and pitch-attitude hold on the elevator, flown through a 2 deg step of the
# pitch-attitude reference at t = 5 s. It should settle on the new attitude within about
# 5 s with little overshoot; the elevator actuator is a 0.05 s lag limited to 30 deg/s.
description: pitch-attitude hold (PID on theta, pitch damping from q), 2 deg step
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 1000}
time: {duration: 20, step: 0.01}
control:
  references:
    theta_ref: {initial: trim theta, pieces: [{type: step, start: 5, amplitude_deg: 2}]}
  blocks:
    theta_error: {type: sum, inputs: [theta_ref, -theta]}
    attitude: {type: pid, input: theta_error, kp: -1.6, ki: -0.5, kd: 0.0,
               output_limits_deg: [-15, 15], anti_windup: back_calculation}
    pitch_damper: {type: gain, input: q, gain: 0.6}
    elevator: {type: sum, inputs: [attitude, pitch_damper]}
  outputs: {deltae: elevator}
  actuators:
    deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}
