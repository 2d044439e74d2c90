# An ensemble of 50 members run together in one vectorised simulation: the OLOOP1 elevator
# block with the block's amplitude drawn from a normal distribution (mean 3°, sigma 1°) and
# the initial airspeed of each member's trim spread uniformly over 40-50 m/s.
description: 50-member ensemble of elevator blocks with random amplitude and trim speed
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.01, output_interval: 0.1}
inputs:
  deltae:
    - {type: block, start: 0, duration: 2, amplitude_deg: 3}
seed: 2024
ensemble:
  members: 50
  vary:
    - {path: "inputs.deltae[0].amplitude_deg", normal: [3.0, 1.0]}
    - {path: initial.trim.speed, uniform: [40.0, 50.0]}
