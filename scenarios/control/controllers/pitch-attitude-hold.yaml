# Pitch-attitude hold with a pitch damper (design A): a PI law on the attitude error, limited
# to ±15 deg with back-calculation anti-windup, plus q feedback for damping, through a 0.05 s
# elevator actuator limited to 30 deg/s. Flown by pitch-attitude-hold.yaml and, sampled at
# 20 Hz, by pitch-attitude-hold-20hz.yaml; compared with design B in the campaign.
description: pitch-attitude hold, design A (PI on theta, q damper)
references:
  theta_ref: {initial: trim theta, pieces: [{type: step, start: 5, amplitude_deg: 2}]}
blocks:
  theta_error: {type: sum, inputs: [theta_ref, -theta]}
  attitude: {type: pid, input: theta_error, kp: -1.6, ki: -0.5, output_limits_deg: [-15, 15],
             anti_windup: back_calculation}
  pitch_damper: {type: gain, input: q, gain: 0.6}
  elevator: {type: sum, inputs: [attitude, pitch_damper]}
outputs: {deltae: elevator}
actuators:
  deltae: {type: first_order, time_constant: 0.05, rate_limit_deg_s: 30}
