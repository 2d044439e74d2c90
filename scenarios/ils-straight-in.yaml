# A straight-in ILS approach, open loop: the Beaver is trimmed in a steady -3° descent at 45 m/s
# on a heading of 270°, and the runway threshold is placed ahead on the extended centreline at
# the distance that puts the initial position on the 3° glide path (`on_glide_path`). With no
# pilot inputs and no wind, the aircraft stays on the localizer centreline and close to the
# glide path: the localizer and glideslope currents (navigation/RWY27/i_loc, i_gs) stay near
# zero for the whole descent from 300 m to about 50 m; the DME (co-located with the glideslope
# antenna) counts down from about 3.1 NM.
description: Open-loop straight-in descent along a 3 deg ILS glide path (LOC and GS near zero)
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 300, heading_deg: 270, gamma_deg: -3}
time: {duration: 100, step: 0.01, output_interval: 0.1}
stop: {altitude_below: 20}
navaids:
  RWY27:
    type: ils
    description: ILS runway 27, ideal signals (no category errors, no noise)
    threshold: {on_glide_path: true}
    # no runway_heading_deg: the runway is aligned with the initial ground track (the trimmed
    # Beaver flies with a little sideslip, so its track differs from its heading of 270°)
    elevation: 0
    glide_path_deg: -3
  RWY27-DME:
    type: dme
    colocated_with: RWY27
    ils_antenna: glideslope
