# An offset ILS approach, open loop: the Beaver starts 4 NM before the threshold of runway 27,
# 600 m left of the extended centreline and about 200 m above the glide path, on a constant
# heading of 285° (15° towards the centreline) in a steady -4° descent. It shows
# - the localizer current saturated at -150 µA (loc_saturated), sweeping through zero as the
#   aircraft crosses the centreline (after about 55 s), and saturated at +150 µA beyond it;
# - the glideslope current saturated at +150 µA all the way (far above the path: fly down),
#   with i_gs_unsat and ddm_gs showing how far beyond full scale it is;
# - the glideslope coverage flag (gs_flag) once the aircraft is more than 8° to the side of the
#   glideslope antenna (after about 93 s);
# - category II errors at 100 % (FDC's settings) and the AGARD noise on both currents.
description: Offset, converging ILS approach from above the glide path (saturation and flags)
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 600, heading_deg: 285, gamma_deg: -4}
time: {duration: 100, step: 0.01, output_interval: 0.1}
stop: {altitude_below: 20}
seed: 6
navaids:
  RWY27:
    type: ils
    threshold: {ahead_nm: 4, aircraft_offset: -600}
    runway_heading_deg: 270
    elevation: 0
    localizer_distance: 2200
    glideslope_distance: 300
    glideslope_offset: -100
    glide_path_deg: -3
    errors: {category: II, sensitivity_percent: 100, misalignment_percent: 100}
    noise: {localizer: agard, glideslope: agard}
