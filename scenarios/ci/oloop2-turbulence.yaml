# CI: FDC's OLOOP2 in Dryden turbulence (sigma 1 m/s, L = 150 m): the turbulence has the
# intended strength and the aircraft stays well inside its envelope.
description: CI — OLOOP2 Dryden turbulence statistics and envelope
aircraft: beaver
initial:
  trim: {speed: 45, altitude: 609.6}
time: {duration: 60, step: 0.01, output_interval: 0.05}
turbulence: {model: dryden, sigma: 1.0, scale_length: 150.0}
seed: 1
checks:
  - {name: turbulence present, type: max_abs, signal: wg, limit: 6}
  - {name: airspeed band, type: bounds, signal: V, min: 35, max: 55}
  - {name: bank angle bounded, type: max_abs, signal: phi_deg, limit: 30}
  - {name: no model-validity stop, type: stop_reason, forbidden: [model validity]}
