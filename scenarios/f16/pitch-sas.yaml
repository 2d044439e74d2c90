# A pitch stability augmentation system for the F-16 (a control law of fdc's `control:`
# section): the angle of attack's deviation from trim and the pitch rate fed back to the
# elevator, de = stick + 0.8 (alpha - alpha_trim) + 0.4 s q, through Stevens & Lewis's elevator
# actuator 20.2/(s + 20.2) with its 60 deg/s rate and 25 deg travel. The bare airframe at
# xcg = 0.35 diverges slowly (scenarios/f16/pitch-doublet.yaml: a real root +0.12 1/s); with the
# feedback the linear model's short period is -3.0 ± 1.8j (zeta 0.86) and the phugoid
# -0.007 ± 0.072j: the same doublet, now a stick command, dies out and alpha returns to trim.
description: F-16 pitch SAS (alpha and q feedback), stick doublet, 153 m/s at 5000 ft
aircraft: f16
initial:
  trim: {speed: 153.0, altitude: 1524}
time: {duration: 20, step: 0.01, output_interval: 0.02}
control:
  references:
    alpha_trim: {initial: trim alpha}
    stick: {initial: 0, pieces: [{type: doublet, start: 1, half_duration: 0.5, amplitude_deg: 1}]}
  blocks:
    alpha_error: {type: sum, inputs: [alpha, -alpha_trim]}
    alpha_feedback: {type: gain, input: alpha_error, gain: 0.8}
    pitch_damper: {type: gain, input: q, gain: 0.4}
    elevator: {type: sum, inputs: [stick, alpha_feedback, pitch_damper]}
  outputs: {deltae: elevator}
  actuators:
    deltae: {type: first_order, time_constant: 0.0495, rate_limit_deg_s: 60,
             limits_deg: [-25, 25]}
checks:
  - {name: the pitch pulse dies out, type: settles, signal: q_deg, value: 0, tolerance: 0.05, by: 5}
  - {name: alpha back at trim, type: settles, signal: alpha_error_deg, value: 0, tolerance: 0.05,
     by: 6}
  - {name: runs to the end, type: stop_reason, expected: completed}
