# A small grid campaign: FDC's OLOOP1 elevator block (3 deg for 2 s) flown from level trims at
# three airspeeds. The points differ only in a numeric field of `initial`, so the three runs go
# as one vectorised ensemble (ensembles/ens-00001.h5). The same deflection gives a larger peak
# pitch rate and a larger airspeed excursion of the phugoid at higher speed (the elevator's
# moment grows with the dynamic pressure).
#   fdc campaign run scenarios/campaigns/oloop1-speed-grid.yaml
#   fdc campaign plot oloop1-speed-grid-results/summary.h5 q_max_abs_deg_s --against param.initial.trim.speed
description: OLOOP1 at 40, 45 and 50 m/s
scenario: ../oloop1-elevator-block.yaml
set:
  time.duration: 30
grid:
  - {path: initial.trim.speed, values: [40, 45, 50]}
metrics:
  - {name: theta_max_abs_deg, signal: theta_deg, stat: max_abs}
  - {name: q_max_abs_deg_s, signal: q_deg, stat: max_abs}
  - {name: V_range, signal: V, stat: range}
checks:
  - {name: no guard stop, type: stop_reason, forbidden: [model validity]}
