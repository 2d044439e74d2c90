# A VOR radial intercept flown by the Beaver autopilot: level at 600 m on heading 060, 2 km
# south and 15 km east of a VOR whose radial 090 is selected (radial mode: fly outbound along
# it). Altitude hold and NAV are engaged at t = 0; NAV is armed (heading hold of 060) until the
# aircraft crosses the radial, about 18.5 km from the station (t ≈ 87 s, a 30° intercept), then
# couples and turns onto the radial, overshooting to a heading of about 107° and settling on
# about 090 with the course deviation Gamma_vor within 0.3° from 60 s after the capture. (Close
# to the station the beam is too narrow for the VOR law's fixed gains: an intercept 3.5 km out
# ends in a sustained weave.) Signals: autopilot/asym_mode, asym_phase, nav_captured, and
# navigation/VOR1 (QDR, Gamma_vor).
description: VOR NAV — intercept and track radial 090 outbound, NAV armed then coupled
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 600, heading_deg: 60}
time: {duration: 240, step: 0.02, output_interval: 0.1}
navaids:
  VOR1:
    type: vor
    description: VOR 2 km north and 15 km west of the initial position, radial 090 selected
    position: {relative: [2000, -15000]}
    elevation: 0
    course_deg: 90
autopilot:
  modes: [ALH, NAV]
