# A trimmed Beaver flying north in a 10 m/s westerly wind (from 270°): its air-relative state
# stays in equilibrium while the ground track drifts east at 10 m/s. The heading stays 0°, the
# track angle chi is atan(10/45) ≈ 12.5°.
description: Level trim at 45 m/s heading north in a constant 10 m/s wind from the west
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.01, output_interval: 0.1}
wind:
  constant: {speed: 10, from_deg: 270}
