# F-16 — the nonlinear model of Stevens & Lewis, "Aircraft Control and Simulation", 2nd ed.
# (2003), section 3.6 and appendix A (the F16 subroutine and its tables), after the low-speed
# wind-tunnel data of NASA TP-1538 (Nguyen et al., 1979).
#
# fdc aircraft data file, format fdc-aircraft/1 (reference: docs/aircraft-file.md).
# SI units and radians inside; the tables' axes are in degrees where their names say so
# (alpha_deg, beta_deg, deltae_deg) and the thrust tables in lbf over altitude in ft, as the
# book gives them. The book's constants converted exactly (1 ft = 0.3048 m, 1 lbf =
# 4.4482216152605 N, 1 slug = 1 lbf s²/ft = 14.593902937 kg):
#   S = 300 ft², b = 30 ft, cbar = 11.32 ft, 1/m = 1.57e-3 1/slug (the book's constant;
#   20 500 lbf / 32.17 ft/s² would be 0.05 % heavier), Jx = 9496, Jy = 55 814, Jz = 63 100,
#   Jxz = 982 slug ft², engine angular momentum 160 slug ft²/s, reference cg 0.35 cbar.
# The book's degrees become radians in the term values: deltaa_deg/20 is deltaa * (180/pi)/20,
# CY = -0.02 beta_deg is -0.02 (180/pi) beta, (beta_deg/57.3)² is ((180/pi)/57.3)² beta².
#
# Where the public transcriptions differ (checked entry by entry, tests/model/test_f16.py):
#   source A = AlexS12/FlightMechanicsSimulator.jl, lib/f16_fortran/src/f16_aero.f (commit
#              22bf2eb8): the tables as used there, with an older set in comment lines;
#   source B = gyzhangqm/F16-simulation, f16_deq.f (commit b25aa6e6): the aerodynamic tables
#              and the engine; the thrust tables also agree with olwyk/FYP2019 f16_engine.m.
#   All other entries of all tables agree (1 098 numbers). The 24 that differ:
#   - Cl, 18 entries at alpha = 15, 20, 25 deg for |beta| = 5 … 30 deg (e.g. alpha 25,
#     beta 10: A -0.037, B -0.040); dLdr at alpha 30, beta -10 (A -0.002, B 0.000); dNda at
#     alpha 35, beta -20 (A 0.015, B 0.016). Used: A. The book's check case (xcg = 0.4) is
#     reproduced with A's Cl and dLdr to 4e-7 in every derivative; with B's, pdot is off by
#     2e-3 and rdot by 7e-4. The check case does not read the dNda entry: A's value, from
#     the same transcription the check case confirms.
#   - CYp at alpha 45 deg: A and B -0.227, A's comment -2.27; Cmq at alpha -5 deg: A and B
#     -5.40, A's comment -0.540 (E.A. Morelli's corrections). Used: -0.227 and -5.40; the
#     others are tenfold outliers of smooth columns (typing errors). The check case
#     (alpha = 28.6 deg) reads neither.
format: fdc-aircraft/1
name: F-16 (Stevens & Lewis)
description: >-
  General Dynamics F-16 fighter, the low-fidelity nonlinear model of Stevens & Lewis (2003):
  aerodynamic tables in angle of attack, sideslip and elevator from NASA TP-1538 (no
  leading-edge flap, no Mach effects), an afterburning turbofan with a first-order power lag.
  Valid for -10 to 45 deg angle of attack and |sideslip| up to 30 deg (linearly extrapolated
  beyond), Mach 0 to 1 and altitudes to 50 000 ft.
provenance:
  source: >-
    B.L. Stevens, F.L. Lewis, "Aircraft Control and Simulation", 2nd ed., Wiley (2003),
    section 3.6 and appendix A; after L.T. Nguyen et al., "Simulator Study of Stall/Post-Stall
    Characteristics of a Fighter Airplane With Relaxed Longitudinal Static Stability", NASA
    TP-1538 (1979). Tables as transcribed in AlexS12/FlightMechanicsSimulator.jl
    (lib/f16_fortran/src/f16_aero.f) and gyzhangqm/F16-simulation (f16_deq.f), compared entry
    by entry; thrust tables also in olwyk/FYP2019 (f16_engine.m).
  licence: >-
    NASA TP-1538 is a work of the US government (public domain); the model's published
    figures as reproduced in the book's appendix.
  notes: >-
    Where the transcriptions differ: Cl, dLdr and dNda as in AlexS12's f16_aero.f (these
    reproduce the book's check case); CYp(45 deg) = -0.227 and Cmq(-5 deg) = -5.40 (the
    tenfold outliers -2.27 and -0.540 taken for typing errors). See the comments at the top
    of this file. Air data: the book's fit (atmosphere: stevens-lewis), g = 32.17 ft/s².

geometry:
  chord: 3.450336      # 11.32 ft [m]
  span: 9.144                    # 30 ft [m]
  wing_area: 27.870912   # 300 ft² [m²]
  xcg_ref: 0.35                   # the coefficients' moment reference, fraction of cbar

mass_properties:                  # [kg], [kg m²]
  mass: 9295.479577838447        # 1/m = 1.57e-3 1/slug
  Ix: 12874.847237354978            # 9496 slug ft²
  Iy: 75673.62296816877            # 55 814 slug ft²
  Iz: 85552.11253971136            # 63 100 slug ft²
  Jxz: 1331.413225261435          # 982 slug ft²
  xcg: 0.35                       # centre of gravity, fraction of cbar (the check case: 0.4)

atmosphere: stevens-lewis         # the book's air-data fit and g = 32.17 ft/s²

aerodynamics:
  CX:
    CX_table:
      table:
        axes:
          deltae_deg: [-24, -12, 0, 12, 24]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        outside: extrapolate
        values:  # a row per deltae, the columns alpha = -10 … 45 deg
          - [-0.099, -0.081, -0.081, -0.063, -0.025, 0.044, 0.097, 0.113, 0.145, 0.167, 0.174, 0.166]
          - [-0.048, -0.038, -0.040, -0.021, 0.016, 0.083, 0.127, 0.137, 0.162, 0.177, 0.179, 0.167]
          - [-0.022, -0.020, -0.021, -0.004, 0.032, 0.094, 0.128, 0.130, 0.154, 0.161, 0.155, 0.138]
          - [-0.040, -0.038, -0.039, -0.025, 0.006, 0.062, 0.087, 0.085, 0.100, 0.110, 0.104, 0.091]
          - [-0.083, -0.073, -0.076, -0.072, -0.046, 0.012, 0.024, 0.025, 0.043, 0.053, 0.047, 0.040]
    CXq:  # CXq(alpha) q cbar/2V (qc_V is q cbar/V)
      value: 0.5
      times: qc_V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-0.267, -0.110, 0.308, 1.340, 2.080, 2.910, 2.760, 2.050, 1.500, 1.490, 1.830, 1.210]
  CY:
    CYb: {value: -1.1459155902616465, times: beta}       # -0.02 per deg
    CYda: {value: 0.060160568488736445, times: deltaa}   # 0.021 deltaa_deg/20
    CYdr: {value: 0.16424790127083597, times: deltar}   # 0.086 deltar_deg/30
    CYr:
      times: rb2V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [0.882, 0.852, 0.876, 0.958, 0.962, 0.974, 0.819, 0.483, 0.590, 1.210, -0.493, -1.040]
    CYp:
      times: pb2V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-0.108, -0.108, -0.188, 0.110, 0.258, 0.226, 0.344, 0.362, 0.611, 0.529, 0.298, -0.227]
  CZ:
    CZ_table:                     # CZ(alpha) (1 - (beta_deg/57.3)²): this term and CZ_beta2
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [0.770, 0.241, -0.100, -0.416, -0.731, -1.053, -1.366, -1.646, -1.917, -2.120, -2.248, -2.229]
    CZ_beta2:
      value: -0.9998526934909023     # -((180/pi)/57.3)²
      times: beta^2
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [0.770, 0.241, -0.100, -0.416, -0.731, -1.053, -1.366, -1.646, -1.917, -2.120, -2.248, -2.229]
    CZde: {value: -0.43544792429942564, times: deltae}   # -0.19 deltae_deg/25
    CZq:
      value: 0.5
      times: qc_V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-8.800, -25.80, -28.90, -31.40, -31.20, -30.70, -27.70, -28.20, -29.00, -29.80, -38.30, -35.30]
  Cl:
    Cl_table:  # odd in beta, given on |beta|
      table:
        axes:
          beta_deg: [0, 5, 10, 15, 20, 25, 30]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        symmetry: {beta: odd}
        outside: extrapolate
        values:  # a row per beta, the columns alpha = -10 … 45 deg
          - [0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000]
          - [-0.001, -0.004, -0.008, -0.012, -0.016, -0.019, -0.020, -0.020, -0.015, -0.008, -0.013, -0.015]
          - [-0.003, -0.009, -0.017, -0.024, -0.030, -0.034, -0.040, -0.037, -0.016, -0.002, -0.010, -0.019]
          - [-0.001, -0.010, -0.020, -0.030, -0.039, -0.044, -0.050, -0.049, -0.023, -0.006, -0.014, -0.027]
          - [0.000, -0.010, -0.022, -0.034, -0.047, -0.046, -0.059, -0.061, -0.033, -0.036, -0.035, -0.035]
          - [0.007, -0.010, -0.023, -0.034, -0.049, -0.046, -0.068, -0.071, -0.060, -0.058, -0.062, -0.059]
          - [0.009, -0.011, -0.023, -0.037, -0.050, -0.047, -0.074, -0.079, -0.091, -0.076, -0.077, -0.076]
    Clda:  # dLda(beta, alpha) deltaa_deg/20
      value: 2.864788975654116
      times: deltaa
      table:
        axes:
          beta_deg: [-30, -20, -10, 0, 10, 20, 30]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        outside: extrapolate
        values:  # a row per beta, the columns alpha = -10 … 45 deg
          - [-0.041, -0.052, -0.053, -0.056, -0.050, -0.056, -0.082, -0.059, -0.042, -0.038, -0.027, -0.017]
          - [-0.041, -0.053, -0.053, -0.053, -0.050, -0.051, -0.066, -0.043, -0.038, -0.027, -0.023, -0.016]
          - [-0.042, -0.053, -0.052, -0.051, -0.049, -0.049, -0.043, -0.035, -0.026, -0.016, -0.018, -0.014]
          - [-0.040, -0.052, -0.051, -0.052, -0.048, -0.048, -0.042, -0.037, -0.031, -0.026, -0.017, -0.012]
          - [-0.043, -0.049, -0.048, -0.049, -0.043, -0.042, -0.042, -0.036, -0.025, -0.021, -0.016, -0.011]
          - [-0.044, -0.048, -0.048, -0.047, -0.042, -0.041, -0.020, -0.028, -0.013, -0.014, -0.011, -0.010]
          - [-0.043, -0.049, -0.047, -0.045, -0.042, -0.037, -0.003, -0.013, -0.010, -0.003, -0.007, -0.008]
    Cldr:  # dLdr(beta, alpha) deltar_deg/30
      value: 1.909859317102744
      times: deltar
      table:
        axes:
          beta_deg: [-30, -20, -10, 0, 10, 20, 30]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        outside: extrapolate
        values:  # a row per beta, the columns alpha = -10 … 45 deg
          - [0.005, 0.017, 0.014, 0.010, -0.005, 0.009, 0.019, 0.005, -0.000, -0.005, -0.011, 0.008]
          - [0.007, 0.016, 0.014, 0.014, 0.013, 0.009, 0.012, 0.005, 0.000, 0.004, 0.009, 0.007]
          - [0.013, 0.013, 0.011, 0.012, 0.011, 0.009, 0.008, 0.005, -0.002, 0.005, 0.003, 0.005]
          - [0.018, 0.015, 0.015, 0.014, 0.014, 0.014, 0.014, 0.015, 0.013, 0.011, 0.006, 0.001]
          - [0.015, 0.014, 0.013, 0.013, 0.012, 0.011, 0.011, 0.010, 0.008, 0.008, 0.007, 0.003]
          - [0.021, 0.011, 0.010, 0.011, 0.010, 0.009, 0.008, 0.010, 0.006, 0.005, 0.000, 0.001]
          - [0.023, 0.010, 0.011, 0.011, 0.011, 0.010, 0.008, 0.010, 0.006, 0.014, 0.020, 0.000]
    Clr:
      times: rb2V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-0.126, -0.026, 0.063, 0.113, 0.208, 0.230, 0.319, 0.437, 0.680, 0.100, 0.447, -0.330]
    Clp:
      times: pb2V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-0.360, -0.359, -0.443, -0.420, -0.383, -0.375, -0.329, -0.294, -0.230, -0.210, -0.120, -0.100]
  Cm:
    Cm_table:
      table:
        axes:
          deltae_deg: [-24, -12, 0, 12, 24]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        outside: extrapolate
        values:  # a row per deltae, the columns alpha = -10 … 45 deg
          - [0.205, 0.168, 0.186, 0.196, 0.213, 0.251, 0.245, 0.238, 0.252, 0.231, 0.198, 0.192]
          - [0.081, 0.077, 0.107, 0.110, 0.110, 0.141, 0.127, 0.119, 0.133, 0.108, 0.081, 0.093]
          - [-0.046, -0.020, -0.009, -0.005, -0.006, 0.010, 0.006, -0.001, 0.014, 0.000, -0.013, 0.032]
          - [-0.174, -0.145, -0.121, -0.127, -0.129, -0.102, -0.097, -0.113, -0.087, -0.084, -0.069, -0.006]
          - [-0.259, -0.202, -0.184, -0.193, -0.199, -0.150, -0.160, -0.167, -0.104, -0.076, -0.041, -0.005]
    Cmq:
      value: 0.5
      times: qc_V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-7.210, -5.400, -5.230, -5.260, -6.110, -6.640, -5.690, -6.000, -6.200, -6.400, -6.600, -6.000]
  Cn:
    Cn_table:  # odd in beta, given on |beta|
      table:
        axes:
          beta_deg: [0, 5, 10, 15, 20, 25, 30]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        symmetry: {beta: odd}
        outside: extrapolate
        values:  # a row per beta, the columns alpha = -10 … 45 deg
          - [0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000]
          - [0.018, 0.019, 0.018, 0.019, 0.019, 0.018, 0.013, 0.007, 0.004, -0.014, -0.017, -0.033]
          - [0.038, 0.042, 0.042, 0.042, 0.043, 0.039, 0.030, 0.017, 0.004, -0.035, -0.047, -0.057]
          - [0.056, 0.057, 0.059, 0.058, 0.058, 0.053, 0.032, 0.012, 0.002, -0.046, -0.071, -0.073]
          - [0.064, 0.077, 0.076, 0.074, 0.073, 0.057, 0.029, 0.007, 0.012, -0.034, -0.065, -0.041]
          - [0.074, 0.086, 0.093, 0.089, 0.080, 0.062, 0.049, 0.022, 0.028, -0.012, -0.002, -0.013]
          - [0.079, 0.090, 0.106, 0.106, 0.096, 0.080, 0.068, 0.030, 0.064, 0.015, 0.011, -0.001]
    Cnda:
      value: 2.864788975654116
      times: deltaa
      table:
        axes:
          beta_deg: [-30, -20, -10, 0, 10, 20, 30]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        outside: extrapolate
        values:  # a row per beta, the columns alpha = -10 … 45 deg
          - [0.001, -0.027, -0.017, -0.013, -0.012, -0.016, 0.001, 0.017, 0.011, 0.017, 0.008, 0.016]
          - [0.002, -0.014, -0.016, -0.016, -0.014, -0.019, -0.021, 0.002, 0.012, 0.015, 0.015, 0.011]
          - [-0.006, -0.008, -0.006, -0.006, -0.005, -0.008, -0.005, 0.007, 0.004, 0.007, 0.006, 0.006]
          - [-0.011, -0.011, -0.010, -0.009, -0.008, -0.006, 0.000, 0.004, 0.007, 0.010, 0.004, 0.010]
          - [-0.015, -0.015, -0.014, -0.012, -0.011, -0.008, -0.002, 0.002, 0.006, 0.012, 0.011, 0.011]
          - [-0.024, -0.010, -0.004, -0.002, -0.001, 0.003, 0.014, 0.006, -0.001, 0.004, 0.004, 0.006]
          - [-0.022, 0.002, -0.003, -0.005, -0.003, -0.001, -0.009, -0.009, -0.001, 0.003, -0.002, 0.001]
    Cndr:
      value: 1.909859317102744
      times: deltar
      table:
        axes:
          beta_deg: [-30, -20, -10, 0, 10, 20, 30]
          alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
        outside: extrapolate
        values:  # a row per beta, the columns alpha = -10 … 45 deg
          - [-0.018, -0.052, -0.052, -0.052, -0.054, -0.049, -0.059, -0.051, -0.030, -0.037, -0.026, -0.013]
          - [-0.028, -0.051, -0.043, -0.046, -0.045, -0.049, -0.057, -0.052, -0.030, -0.033, -0.030, -0.008]
          - [-0.037, -0.041, -0.038, -0.040, -0.040, -0.038, -0.037, -0.030, -0.027, -0.024, -0.019, -0.013]
          - [-0.048, -0.045, -0.045, -0.045, -0.044, -0.045, -0.047, -0.048, -0.049, -0.045, -0.033, -0.016]
          - [-0.043, -0.044, -0.041, -0.041, -0.040, -0.038, -0.034, -0.035, -0.035, -0.029, -0.022, -0.009]
          - [-0.052, -0.034, -0.036, -0.036, -0.035, -0.028, -0.024, -0.023, -0.020, -0.016, -0.010, -0.014]
          - [-0.062, -0.034, -0.027, -0.028, -0.027, -0.027, -0.023, -0.023, -0.019, -0.009, -0.025, -0.010]
    Cnr:
      times: rb2V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [-0.380, -0.363, -0.378, -0.386, -0.370, -0.453, -0.550, -0.582, -0.595, -0.637, -1.020, -0.840]
    Cnp:
      times: pb2V
      table:
        axes: {alpha_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
        outside: extrapolate
        values: [0.061, 0.052, 0.052, -0.012, -0.013, -0.024, 0.050, 0.150, 0.130, 0.158, 0.240, 0.150]

propulsion:
  engine:
    # commanded power [%] = gain_low_percent thtl up to throttle_break, else
    # gain_high_percent thtl + offset_high_percent; the power level lags it (jet_engine.py)
    type: jet-power-lag
    throttle_break: 0.77
    gain_low_percent: 64.94
    gain_high_percent: 217.38
    offset_high_percent: -117.38
    angular_momentum: 216.93087173302408   # 160 slug ft²/s [kg m²/s] along body x
    thrust:                       # a row per altitude, the columns Mach 0 … 1
      altitude_ft: [0, 10000, 20000, 30000, 40000, 50000]
      mach: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
      unit: lbf
      outside: extrapolate
      idle:
        - [1060.0, 635.0, 60.0, -1020.0, -2700.0, -3600.0]
        - [670.0, 425.0, 25.0, -710.0, -1900.0, -1400.0]
        - [880.0, 690.0, 345.0, -300.0, -1300.0, -595.0]
        - [1140.0, 1010.0, 755.0, 350.0, -247.0, -342.0]
        - [1500.0, 1330.0, 1130.0, 910.0, 600.0, -200.0]
        - [1860.0, 1700.0, 1525.0, 1360.0, 1100.0, 700.0]
      military:
        - [12680.0, 12680.0, 12610.0, 12640.0, 12390.0, 11680.0]
        - [9150.0, 9150.0, 9312.0, 9839.0, 10176.0, 9848.0]
        - [6200.0, 6313.0, 6610.0, 7090.0, 7750.0, 8050.0]
        - [3950.0, 4040.0, 4290.0, 4660.0, 5320.0, 6100.0]
        - [2450.0, 2470.0, 2600.0, 2840.0, 3250.0, 3800.0]
        - [1400.0, 1400.0, 1560.0, 1660.0, 1930.0, 2310.0]
      maximum:
        - [20000.0, 21420.0, 22700.0, 24240.0, 26070.0, 28886.0]
        - [15000.0, 15700.0, 16860.0, 18910.0, 21075.0, 23319.0]
        - [10800.0, 11225.0, 12250.0, 13760.0, 15975.0, 18300.0]
        - [7000.0, 7323.0, 8154.0, 9285.0, 11115.0, 13484.0]
        - [4000.0, 4435.0, 5000.0, 5700.0, 6860.0, 8642.0]
        - [2500.0, 2600.0, 2835.0, 3215.0, 3950.0, 5057.0]

envelope:
  airspeed_valid: [39.6, 274.4]    # [m/s] 130 … 900 ft/s, the book's trim range
  airspeed_guard: [20.0, 350.0]    # [m/s] simulations stop outside
  alpha_guard_deg: [-20.0, 60.0]   # the tables end at -10 and 45 deg (extrapolated beyond)
  beta_guard_deg: [-30.0, 30.0]
  altitude_max: 15240.0            # [m] 50 000 ft, the top of the thrust tables

limits:                            # the book's control limits
  deltae_deg: [-25.0, 25.0]
  deltaa_deg: [-21.5, 21.5]
  deltar_deg: [-30.0, 30.0]
  throttle: [0.0, 1.0]

nominal:
  airspeed: 152.4                  # 500 ft/s [m/s]
  inputs: {throttle: 0.2}
