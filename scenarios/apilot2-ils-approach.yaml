# FDC's APILOT2: a coupled ILS approach flown by the Beaver autopilot. The Beaver is trimmed
# level at 45 m/s, 300 m, heading 300°, 5 NM before the threshold of runway 27 and 1 km to the
# side of the extended centreline, below the 3° glide path. Altitude hold (ALH) and the
# localizer (LOC, armed: heading hold) are engaged at t = 0; the localizer is captured when
# its 10 s prediction crosses the beam (t ≈ 36 s), which arms the glideslope (GS, armed:
# altitude hold). The glideslope is captured as the aircraft reaches the glide path (t ≈ 91 s)
# and the autopilot follows both beams down to 30 m. There is no autothrottle: the pilot
# reduces the manifold pressure by 8.5 inHg from t = 88 s (about the descent's trim power), so
# the airspeed stays near 45 m/s. Mode changes: metadata autopilot_mode_changes, and
# autopilot/sym_mode, asym_mode, *_phase (marked by `fdc plot`).
description: APILOT2 — coupled ILS approach, LOC capture then GS capture, to 30 m
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 300, heading_deg: 300}
time: {duration: 230, step: 0.01, output_interval: 0.1}
stop: {altitude_below: 30}
inputs:
  pz:
    - {type: rate_limited_step, start: 88, amplitude: -8.5, rate: 2}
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
