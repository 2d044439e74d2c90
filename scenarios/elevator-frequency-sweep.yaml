# Elevator frequency sweep for a pitch frequency response: an exponential sine sweep
# (sine_sweep, Tischler & Remple ch. 5) from 0.1 to 2 Hz over 60 s, ±1°, faded in and out
# over 3 s, from a level trim at 45 m/s. The low frequencies excite the phugoid, the high
# ones the short period; q/deltae and theta/deltae from this record give the pitch frequency
# response (Bode plot) by spectral analysis.
description: Elevator sine sweep 0.1-2 Hz, 1 deg, 60 s, from a level trim at 45 m/s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 65, step: 0.01, output_interval: 0.02}
inputs:
  deltae:
    - {type: sine_sweep, start: 2, duration: 60, f_min_hz: 0.1, f_max_hz: 2,
       amplitude_deg: 1, fade_in: 3, fade_out: 3}
record: [states, inputs, outputs]
