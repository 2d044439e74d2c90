# FDC's APILOT1 with altitude hold: from a level trim at 45 m/s, 2000 ft, the altitude
# reference steps by +20 m at t = 5 s; ALH (KH·ΔH through the pitch attitude loop) climbs and
# captures it with about 13 % overshoot at trim power (no autothrottle: the climb costs about
# 4.5 m/s of airspeed, recovered as the Beaver levels off). Step 0.02 s (the autopilot's Padé
# delay is stable with RK4 up to 0.02 s).
description: APILOT1 — altitude hold, +20 m step at 5 s, from a level trim at 45 m/s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 90, step: 0.02, output_interval: 0.1}
autopilot:
  modes: [ALH]
  references:
    altitude: {steps: [{at: 5, size: 20}]}
