# The symmetric part of FDC's Beaver autopilot (docs/autopilot.md; spec 07 §7.3-§7.6),
# written as blocks: pitch attitude hold (PAH) and altitude hold (ALH) with FDC's gain
# schedules, limiters, turn compensation, 0.03 s computational delay (Padé, order 2), ±10 V
# command limiter and the actuator-and-cable models (actmod45) of all three channels. It flies
# the same as the built-in modes (the tests compare apilot1-pah-blocks.yaml and
# apilot1-alh-blocks.yaml with FDC's APILOT1 scenarios to 1e-9).
# Volts are carried as radians, 1 V = 1 deg; the reference alh_on (0 or 1) selects the mode.
description: FDC's Beaver autopilot, PAH and ALH, as blocks
start: zero                               # as the built-in autopilot: every state at 0
references:
  alh_on: {initial: 0, units: "1"}        # 1: altitude hold (outer loop on)
  dtheta_ref: {initial: 0, units: rad}    # PAH: pitch reference minus the trim attitude
  dH_ref: {initial: 0, units: m}          # ALH: altitude reference minus the trim altitude
  theta_trim: {initial: trim theta}
  H_trim: {initial: trim H}
blocks:
  # gain schedules in the measured airspeed (07 §7.3, fdc_cli/autopilot/schedules.py)
  Ktheta: {type: polynomial, input: V, coefficients: [-4.8031, 0.1575, -1.375e-3]}
  Kq: {type: polynomial, input: V, coefficients: [-1.5931, 0.0540, -4.75e-4]}
  a0: {type: polynomial, input: V, coefficients: [0.2875, -2.5e-3]}
  Kt_PAH: {type: polynomial, input: V, coefficients: [0.9375, -0.03, 5.0e-4]}
  Kt_ALH: {type: polynomial, input: V, coefficients: [0.25, 0.03]}
  KH: {type: polynomial, input: V,        # (-1e-4 V² + 0.015 V - 0.5975) deg/m, in rad/m
       coefficients: [-0.010428342280666119, 2.617993877991494e-4, -1.7453292519943296e-6]}
  # altitude hold: KH (ΔH_ref - ΔH) / Kθ as the pitch reference
  dH: {type: sum, inputs: [H, -H_trim]}
  H_error: {type: sum, inputs: [dH_ref, -dH]}
  u_alh: {type: product, inputs: [KH, H_error]}
  inv_Ktheta: {type: function, input: Ktheta, function: reciprocal}
  dtheta_outer: {type: product, inputs: [u_alh, inv_Ktheta]}
  # pitch attitude hold core
  dtheta: {type: sum, inputs: [theta, -theta_trim]}
  dtheta_r_in: {type: switch, condition: {signal: alh_on, above: 0.5}, when_true: dtheta_outer,
                when_false: dtheta_ref}
  dtheta_r: {type: saturation, input: dtheta_r_in, limits_deg: [-8, 18]}
  washout_error: {type: sum, inputs: [dtheta, -washout]}
  washout_rate: {type: product, inputs: [a0, washout_error]}
  washout: {type: integrator, input: washout_rate, units: rad}   # a0(V) (Δθ - x)
  washout_limited: {type: saturation, input: washout, limits_deg: [-20, 20]}
  dtheta_washed: {type: sum, inputs: [dtheta, -washout_limited]}
  theta_feedback: {type: switch, condition: {signal: alh_on, above: 0.5},
                   when_true: dtheta_washed, when_false: dtheta}
  theta_error: {type: sum, inputs: [dtheta_r, -theta_feedback]}
  u1_unlimited: {type: product, inputs: [Ktheta, theta_error]}
  u1: {type: saturation, input: u1_unlimited, limits_deg: [-2, 2]}
  integral: {type: integrator, input: u1, gain: 0.5, limits_deg: [-10, 10]}
  # turn compensation: r tan(phi) + Kt (1/cos(phi + offset) - 1), offset 2 deg with ALH
  tan_phi: {type: function, input: phi, function: tan}
  yaw_term: {type: product, inputs: [r, tan_phi]}
  cos_phi: {type: function, input: phi, function: cos}
  sec_phi: {type: function, input: cos_phi, function: reciprocal}
  sec_phi_less_1: {type: sum, inputs: [sec_phi], bias: -1}
  bank_term_pah: {type: product, inputs: [Kt_PAH, sec_phi_less_1]}
  phi_offset: {type: sum, inputs: [phi], bias: 0.03491}
  cos_phi_offset: {type: function, input: phi_offset, function: cos}
  sec_phi_offset: {type: function, input: cos_phi_offset, function: reciprocal}
  sec_phi_offset_less_1: {type: sum, inputs: [sec_phi_offset], bias: -1}
  bank_term_alh: {type: product, inputs: [Kt_ALH, sec_phi_offset_less_1]}
  bank_term: {type: switch, condition: {signal: alh_on, above: 0.5}, when_true: bank_term_alh,
              when_false: bank_term_pah}
  q_tc: {type: sum, inputs: [yaw_term, bank_term]}
  q_error: {type: sum, inputs: [q, -q_tc]}
  damping: {type: product, inputs: [Kq, q_error]}
  cmd_e: {type: sum, inputs: [u1, integral, -damping], units: rad}
  # computational delay and the ±10 V limiter
  delayed_e: {type: transport_delay, input: cmd_e, delay: 0.03, pade_order: 2}
  act_in_e: {type: saturation, input: delayed_e, limits_deg: [-10, 10]}
  # the dimensionless rates the actuator-and-cable models receive (deviations from trim: 0)
  inv_V: {type: function, input: V, function: reciprocal}
  q_over_V: {type: product, inputs: [q, inv_V]}
  elevator_rate: {type: gain, input: q_over_V, gain: 1.5875}      # q c̄/V
  p_over_V: {type: product, inputs: [p, inv_V]}
  aileron_rate: {type: gain, input: p_over_V, gain: 7.315}        # p b/2V
  r_over_V: {type: product, inputs: [r, inv_V]}
  rudder_rate: {type: gain, input: r_over_V, gain: 7.315}         # r b/2V
  # actuator-and-cable models, actmod45 (FDC, (c) M.O. Rauw; fdc_cli/data/autopilot):
  # x' = A x + B [command, rate], deflection = k C x (k = 2 for the ailerons); the lateral
  # commands are zero in PAH and ALH, so only the rate columns of B remain
  elevator_actuator:
    type: state_space
    units: rad
    inputs: [act_in_e, elevator_rate]
    A: [[-10.950988937452216, 8.806838161077065, 25.18558341908641], [0.0, 0.0, 1.0],
        [7.344618834533876, -809.7962022076373, -20.19716981221667]]
    B: [[25.156772968805655, 0.0004589445270921659], [0.0, 0.0],
        [5.8694172396024635, -0.051648842269840206]]
    C: [0.0, 67.16211274523509, 0.0]
  aileron_actuator:
    type: state_space
    units: rad
    inputs: [aileron_rate]
    A: [[-10.59697084495741, -3.2325747878841686, -9.251548086837145], [0.0, 0.0, 1.0],
        [1.0876849496000154, -684.827409265076, -19.622887844065623]]
    B: [[-0.005413522763322938], [0.0], [-1.1144262207979532]]
    C: [0.0, 167.75058325840243, 0.0]
  rudder_actuator:
    type: state_space
    units: rad
    inputs: [rudder_rate]
    A: [[-9.213114206863477, 4.855021680840611, 14.088938943802015], [0.0, 0.0, 1.0],
        [0.671982197983402, -809.2956986360726, -50.347763240279846]]
    B: [[0.004162021231457091], [0.0], [-0.7415915246227759]]
    C: [0.0, 57.29577951308232, 0.0]
outputs: {deltae: elevator_actuator, deltaa: aileron_actuator, deltar: rudder_actuator}
