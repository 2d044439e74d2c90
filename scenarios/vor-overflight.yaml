# A VOR/DME overflight: the Beaver flies level at 600 m, heading east, straight over a VOR/DME
# placed 6 km ahead on its initial track, with course 090 selected (an OBS receiver,
# `mode: course`). It shows
# - the TO/FROM flag changing from TO to FROM as the station passes abeam (after about 133 s);
# - the cone of silence (cone_flag) while the aircraft is seen more than 40° above the
#   station's horizon (within about 715 m of it, some 32 s);
# - the radial (QDR) jumping from 270° to 090° over the station while the course deviation
#   (Gamma_vor) stays near zero, and the DME slant range falling to 600 m (0.32 NM) overhead.
description: Level VOR/DME overflight, course 090 (TO/FROM change, cone of silence)
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 600, heading_deg: 90}
time: {duration: 240, step: 0.01, output_interval: 0.1}
navaids:
  SPY:
    type: vordme
    description: VOR/DME on the extended flight path
    position: {ahead: 6000}
    elevation: 0
    course_deg: 90
    mode: course
