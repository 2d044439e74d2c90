# Pitch-attitude hold, design B: a stiffer PID (higher proportional and integral gains, a
# filtered derivative instead of the separate q damper). Compared with design A in
# campaigns/compare-pitch-designs.yaml: faster, but more elevator activity.
description: pitch-attitude hold, design B (PID with filtered derivative)
references:
  theta_ref: {initial: trim theta, pieces: [{type: step, start: 5, amplitude_deg: 2}]}
blocks:
  theta_error: {type: sum, inputs: [theta_ref, -theta]}
  elevator: {type: pid, input: theta_error, kp: -2.5, ki: -0.8, kd: -0.6,
             derivative_filter_hz: 5, output_limits_deg: [-15, 15], anti_windup: clamping}
outputs: {deltae: elevator}
actuators:
  deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}
