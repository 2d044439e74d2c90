# A crosswind approach-like descent: a 3° glide at 45 m/s heading north from 300 m, in a wind
# from 300° whose speed follows the MIL-F-8785C logarithmic shear (W20 = 8 m/s), plus light
# MIL-F-8785C turbulence (intensity and scale lengths from the altitude). Controls are held
# at the trim (open loop): watch the track drift (chi vs psi), the sideslip and the airspeed
# change as the headwind component shrinks toward the ground. The run stops at 15 m.
description: Open-loop 3 deg descent in a logarithmic crosswind shear with light turbulence
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 300, gamma_deg: -3}
time: {duration: 110, step: 0.01, output_interval: 0.1}
wind:
  components:
    - {type: logarithmic, speed_20ft: 8.0, from_deg: 300, roughness: 0.15}
turbulence:
  model: dryden
  intensity: light
stop:
  altitude_below: 15
seed: 7
