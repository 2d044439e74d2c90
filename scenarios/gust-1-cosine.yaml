# A vertical 1-cosine gust: an updraught of 3 m/s rising over 15 m (a third of a second at
# 45 m/s, short against the short-period response), held afterwards, from t = 2 s. The angle
# of attack jumps by about 3/45 rad = 3.8° at the gust's peak, then the aircraft weathervanes
# into the new relative wind and climbs with the air mass.
description: Vertical 1-cosine ramp-and-hold gust, 3 m/s over 15 m, at t = 2 s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 20, step: 0.005, output_interval: 0.01}
wind:
  components:
    - {type: gust, axis: up, amplitude: 3.0, length: 15.0, start_time: 2.0}
