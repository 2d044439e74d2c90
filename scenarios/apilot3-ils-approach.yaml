# FDC's APILOT3: the coupled ILS approach of apilot2-ils-approach.yaml in realistic conditions.
# The ILS has the ICAO category II steady-state errors at 100 % (sensitivity and misalignment:
# the indicated glide path lies 0.225° above the geometric one, the indicated localizer course
# 7.5 m left of the centreline at the threshold) and the NASA CR-2022 receiver noise on both
# deviation currents (the AGARD R-632 localizer noise, sigma = 15 µA, would alone come close to
# the ±35 µA bound); the autopilot senses V, H and Ḣ through APILOT3's
# transport delays (0.4 s, 0.4 s, 0.8 s; the altitude quantised to 4 ft and averaged); the wind
# is FDC's boundary-layer profile from 270° (a headwind on runway 27, 2.9 m/s at 300 m falling
# towards the ground) with Dryden turbulence (L = 150 m, sigma = 1 m/s). LOC and GS are captured
# as in APILOT2 and the autopilot follows the indicated beams down to 30 m: from the GS capture
# to 60 m the indicated deviations stay within ±35 µA (localizer) and ±75 µA (glideslope), while
# the aircraft flies the category's offset path (about 11 m above and 14 m left of the nominal
# one on average). The headwind delays the GS capture (t ≈ 100–112 s) and the shallower air path
# needs more power than in still air, so the pilot reduces the manifold pressure by 7.5 inHg
# from t = 105 s. Each seed gives other turbulence and noise. 100 Hz.
description: APILOT3 — coupled ILS approach, cat. II errors, ILS noise, sensor delays, wind, turbulence
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 300, heading_deg: 300}
time: {duration: 300, step: 0.01, output_interval: 0.1}
stop: {altitude_below: 30}
seed: 3
inputs:
  pz:
    - {type: rate_limited_step, start: 105, amplitude: -7.5, rate: 2}
wind:
  components:
    - {type: boundary_layer, from_deg: 270}
turbulence:
  model: dryden
  sigma: 1.0
  scale_length: 150.0
navaids:
  RWY27:
    type: ils
    description: ILS runway 27, category II errors at 100 %, NASA noise
    threshold: {ahead_nm: 5, aircraft_offset: -1000}
    runway_heading_deg: 270
    elevation: 0
    glide_path_deg: -3
    errors: {category: II, sensitivity_percent: 100, misalignment_percent: 100}
    noise: {localizer: nasa, glideslope: nasa}
autopilot:
  modes: [ALH, LOC]
  events:
    - {when: {captured: LOC}, engage: [GS]}
  sensors: {delays: true, altitude: averaged}
