# FDC's OLOOP1: the open-loop response to a 3° elevator block of 2 s, from a level trim at
# 45 m/s, 2000 ft. Shows the short-period response during the block, then the lightly damped
# phugoid (period about 25 s) in V, theta and H over two minutes.
description: OLOOP1 — 3 deg elevator block 0-2 s from a level trim at 45 m/s, 120 s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 120, step: 0.01, output_interval: 0.1}
inputs:
  deltae:
    - {type: block, start: 0, duration: 2, amplitude_deg: 3}
