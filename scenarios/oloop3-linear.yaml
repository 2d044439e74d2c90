# FDC's OLOOP3: the linear model about the trim (A and B from `fdc linearize`), with the same
# 3° elevator block as OLOOP1. Compare with oloop1-elevator-block.yaml: for this small input
# the responses agree closely; make the block 15° and they visibly do not.
description: OLOOP3 — linear model about the 45 m/s trim, 3 deg elevator block 0-2 s
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
model: linear
time: {duration: 120, step: 0.01, output_interval: 0.1}
inputs:
  deltae:
    - {type: block, start: 0, duration: 2, amplitude_deg: 3}
