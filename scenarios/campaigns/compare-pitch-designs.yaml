# Two competing pitch-attitude holds (the FCS design cycle's steps 3-4: evolve competing
# designs, compare them): design A (PI + q damper) and design B (stiffer PID with a filtered
# derivative) fly the same 2 deg attitude step, each at three speeds. The checks ask for an
# overshoot below 15 % and settling within 0.2 deg by t = 12 s; the metrics compare the
# overshoot (the most negative attitude error) and the elevator activity. Design B overshoots
# less and settles faster at every speed, for about 1.4x the peak elevator deflection; design A
# narrowly misses the settling requirement at 38 m/s (so the campaign exits 5).
#   fdc campaign run scenarios/campaigns/compare-pitch-designs.yaml
description: pitch-attitude hold, design A against design B
scenario: ../control/pitch-attitude-hold.yaml
grid:
  - path: control.file
    values: [controllers/pitch-attitude-hold.yaml, controllers/pitch-attitude-hold-stiff.yaml]
  - {path: initial.trim.speed, values: [38, 45, 55]}
metrics:
  - {name: theta_error_min_deg, signal: theta_error_deg, stat: min}
  - {name: elevator_rms_deg, signal: deltae_applied_deg, stat: rms}
  - {name: elevator_max_deg, signal: deltae_applied_deg, stat: max_abs}
checks:
  - {name: overshoot below 15 %, type: overshoot, signal: theta_deg, max_percent: 15,
     window: [5, 20]}
  - {name: settled within 0.2 deg by 12 s, type: settles, signal: theta_error_deg, value: 0,
     tolerance: 0.2, by: 12}
