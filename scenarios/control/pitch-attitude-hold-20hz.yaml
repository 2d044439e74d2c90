# The same pitch-attitude hold as pitch-attitude-hold.yaml on a discrete flight-control
# computer at 20 Hz: references and blocks are sampled every 0.05 s, the PID's filters are
# discretised (Tustin), and the command is held between samples (zero-order hold) ahead of the
# continuous actuator. The response should stay close to the continuous one (within about
# 0.05 deg of theta); compare the two with `fdc plot`.
description: pitch-attitude hold on a 20 Hz flight-control computer
initial:
  trim: {speed: 45, altitude: 1000}
time: {duration: 20, step: 0.01}
control: {file: controllers/pitch-attitude-hold.yaml, sample_rate_hz: 20}
