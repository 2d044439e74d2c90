# Lateral response to an aileron doublet (+2° for 1 s, then -2° for 1 s) from a level trim:
# roll subsidence in p, the Dutch roll in beta and r, and the slow spiral mode in phi and psi.
description: Aileron doublet, 2 deg, 1 s per half, from a level trim at 45 m/s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.01, output_interval: 0.05}
inputs:
  deltaa:
    - {type: doublet, start: 1, half_duration: 1, amplitude_deg: 2}
