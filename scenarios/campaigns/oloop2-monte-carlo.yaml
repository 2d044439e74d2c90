# Monte-Carlo campaign: FDC's OLOOP2 (Dryden turbulence, controls at trim) over 200 turbulence
# seeds derived from the campaign seed. The 200 runs differ only in their seed, so they run as
# ONE vectorised 200-member ensemble (ensembles/ens-00001.h5); the summary (summary.csv,
# summary.h5) has one row per run with its seed, the metrics and the check outcomes.
#   fdc campaign run scenarios/campaigns/oloop2-monte-carlo.yaml
#   fdc campaign plot oloop2-monte-carlo-results/summary.h5 theta_max_abs_deg
description: OLOOP2 over 200 turbulence seeds
scenario: ../oloop2-dryden.yaml
set:
  record: [states, turbulence]      # keep the ensemble file small (about 35 MB)
seed: 2024
seeds: 200
metrics:
  - {name: V_std, signal: V, stat: std}
  - {name: V_min, signal: V, stat: min}
  - {name: H_range, signal: H, stat: range}
  - {name: theta_max_abs_deg, signal: theta_deg, stat: max_abs}
  - {name: phi_max_abs_deg, signal: phi_deg, stat: max_abs}
  - {name: wg_rms, signal: wg, stat: rms}
checks:
  - {name: airspeed stays above 35 m/s, type: bounds, signal: V, min: 35}
  - {name: bank within 30 deg, type: max_abs, signal: phi_deg, limit: 30}
  - {name: no guard stop, type: stop_reason, forbidden: [model validity]}
