# Rudder doublet (+3° / -3°, 1.5 s each): excites the Dutch roll (period about 6 s,
# damping ratio about 0.47) seen in beta, r and p.
description: Rudder doublet, 3 deg, 1.5 s per half, from a level trim at 45 m/s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 40, step: 0.01, output_interval: 0.05}
inputs:
  deltar:
    - {type: doublet, start: 1, half_duration: 1.5, amplitude_deg: 3}
