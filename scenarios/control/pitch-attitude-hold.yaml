# Pitch-attitude hold (controllers/pitch-attitude-hold.yaml) flying a 2 deg step of the
# attitude reference at t = 5 s from level flight at 45 m/s, 1000 m. It should reach the new
# attitude within about 2 s with an overshoot of about 14 %, and hold it within 0.2 deg while
# the phugoid changes the speed; the elevator stays well inside its limits.
description: pitch-attitude hold, 2 deg attitude step (design A)
initial:
  trim: {speed: 45, altitude: 1000}
time: {duration: 20, step: 0.01}
control: {file: controllers/pitch-attitude-hold.yaml}
checks:
  - {name: attitude overshoot below 15 %, type: overshoot, signal: theta_deg, max_percent: 15,
     window: [5, 20]}
  - {name: attitude held within 0.3 deg, type: bounds, signal: theta_error_deg, min: -0.3,
     max: 0.3, window: [9, 20]}
