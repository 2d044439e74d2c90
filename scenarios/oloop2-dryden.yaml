# FDC's OLOOP2: the Beaver in Dryden turbulence (L = 150 m, sigma = 1 m/s on all axes, the
# filters following the airspeed as FDC's UDRYD2/VDRYD2/WDRYD2), controls held at the trim,
# 60 s. The white noise has variance 1/dt at the 0.01 s sample time, so the turbulence strength
# does not depend on the integration step (FDC's did); the seed makes it reproducible.
description: OLOOP2 — Dryden turbulence, L = 150 m, sigma = 1 m/s, controls at trim, 60 s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.01, output_interval: 0.05}
turbulence:
  model: dryden
  sigma: 1.0
  scale_length: 150.0
seed: 1
