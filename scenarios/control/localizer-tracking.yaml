# Localizer tracking from the navigation signals: the Beaver descends on a 3° ILS glide path
# whose runway lies 2° off its track, so open loop the localizer deviation angle Gamma_loc
# grows past 0.5° in a minute. The blocks read the deviation (RWY27.Gamma_loc, with the
# receiver's noise) and bank the aircraft towards the centreline: a PD law on Γ gives the
# bank demand (y ≈ R Γ and ÿ ≈ g φ, so ωn² = g kp / R: kp = 12, kd = 100 at R ≈ 4 km), an
# aileron loop follows it. The deviation should stay within about 0.1° (some 7 m) after the
# first 30 s, with the bank angle within ±2°.
description: localizer tracking with control blocks reading RWY27.Gamma_loc
initial:
  trim: {speed: 45, altitude: 300, heading_deg: 270, gamma_deg: -3}
time: {duration: 90, step: 0.01, output_interval: 0.1}
stop: {altitude_below: 20}
navaids:
  RWY27:
    type: ils
    description: ILS runway 27, its centreline 2° off the aircraft's initial track
    threshold: {on_glide_path: true}
    runway_heading_deg: 268
    elevation: 0
    glide_path_deg: -3
    noise: {localizer: agard, glideslope: agard}
record: [states, inputs, control, navigation]
control:
  blocks:
    deviation: {type: sum, inputs: [RWY27.Gamma_loc], description: localizer deviation angle}
    bank_demand: {type: pid, input: deviation, kp: -12, kd: -100, derivative_filter_hz: 1,
                  output_limits_deg: [-20, 20]}
    bank_error: {type: sum, inputs: [bank_demand, -phi]}
    aileron: {type: pid, input: bank_error, kp: -1.2, ki: -0.1, kd: -0.2,
              derivative_filter_hz: 4, output_limits_deg: [-15, 15]}
  outputs: {deltaa: aileron}
  actuators:
    deltaa: {type: first_order, time_constant: 0.1, rate_limit_deg_s: 40}
checks:
  - {name: on the centreline within 0.15 deg, type: max_abs, signal: navigation/RWY27/Gamma_loc_deg,
     limit: 0.15, window: [30, 90]}
  - {name: bank within 3 deg, type: max_abs, signal: phi_deg, limit: 3}
