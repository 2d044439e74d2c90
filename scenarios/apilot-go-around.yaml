# A go-around from the coupled ILS approach of apilot2-ils-approach.yaml (still air, ideal ILS):
# LOC and GS are captured as there and the autopilot follows both beams down; at 60 m above
# the threshold (an event on the recorded navigation signal RWY27.Hf, t ≈ 193 s) it engages GA:
# pitch attitude hold at +4° above the trim attitude, wings level. There is no autothrottle:
# the pilot adds full power (manifold pressure +12 inHg from t = 193 s), and the Beaver stops
# descending within about 2 m and climbs away at about 1.4 m/s and 39 m/s. (The default GA
# attitude, +8°, is more than the Beaver's power sustains: the airspeed decays towards 32 m/s.)
description: Go-around at 60 m above the threshold from a coupled ILS approach
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 300, heading_deg: 300}
time: {duration: 260, step: 0.01, output_interval: 0.1}
stop: {altitude_below: 10}
inputs:
  pz:
    - {type: rate_limited_step, start: 88, amplitude: -8.5, rate: 2}
    - {type: rate_limited_step, start: 193, amplitude: 12, rate: 4}
navaids:
  RWY27:
    type: ils
    description: ILS runway 27, ideal signals
    threshold: {ahead_nm: 5, aircraft_offset: -1000}
    runway_heading_deg: 270
    elevation: 0
    glide_path_deg: -3
autopilot:
  modes: [ALH, LOC]
  events:
    - {when: {captured: LOC}, engage: [GS]}
    - {when: {signal: RWY27.Hf, below: 60}, engage: [GA]}
  go_around_pitch_deg: 4
  go_around_lateral: wings_level
