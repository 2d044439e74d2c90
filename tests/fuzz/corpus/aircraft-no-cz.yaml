# issue 16: an aircraft without CZ (validated before)
# "Testplane" — a MADE-UP aircraft for testing fdc. Not a real aircraft; do not fly it.
#
# It exercises the generic coefficient model with terms the Beaver does not have (alpha*beta,
# beta^2 in CX, an alpha-dependent CY_betadot) and is exactly left-right symmetric: no CY0, Cl0,
# Cn0, no asymmetric propeller terms, Jxy = Jyz = 0. Lateral coefficients are odd, longitudinal
# ones even, in the lateral variables (beta, pb2V, rb2V, deltaa, deltar), so mirrored inputs
# must give a mirrored response. Numbers are of a plausible light-aircraft size, invented.
format: fdc-aircraft/1
name: Testplane (made up)
description: A made-up, exactly symmetric light aircraft for fdc's tests.
provenance:
  source: invented for fdc's test suite; no relation to any real aircraft
  licence: public domain
geometry:
  chord: 1.5
  span: 11.0
  wing_area: 16.0
mass_properties:
  mass: 1100.0
  Ix: 1300.0
  Iy: 1800.0
  Iz: 2800.0
  Jxy: 0.0
  Jxz: 60.0
  Jyz: 0.0
aerodynamics:
  CX:
    CX0: -0.03
    CXa: {value: 0.15, times: alpha}
    CXa2: {value: 3.2, times: alpha^2}
    CXb2: {value: -0.2, times: beta^2}
    CXq: {value: -0.4, times: qc_V}
    CXdf: {value: -0.08, times: deltaf}
  CY:
    CYb: {value: -0.6, times: beta}
    CYp: {value: -0.05, times: pb2V}
    CYr: {value: 0.3, times: rb2V}
    CYdr: {value: 0.15, times: deltar}
    CYbdot: {value: -0.1, times: betadot_b2V}
    CYabdot: {value: -0.4, times: alpha*betadot_b2V}
  Cl:
    Clb: {value: -0.08, times: beta}
    Clab: {value: -0.3, times: alpha*beta}
    Clp: {value: -0.45, times: pb2V}
    Clr: {value: 0.12, times: rb2V}
    Clda: {value: -0.12, times: deltaa}
    Cldr: {value: 0.01, times: deltar}
  Cm:
    Cm0: 0.05
    Cma: {value: -0.8, times: alpha}
    Cmq: {value: -12.0, times: qc_V}
    Cmde: {value: -1.3, times: deltae}
    Cmb2: {value: -0.2, times: beta^2}
    Cmdf: {value: -0.05, times: deltaf}
  Cn:
    Cnb: {value: 0.07, times: beta}
    Cnp: {value: -0.04, times: pb2V}
    Cnr: {value: -0.09, times: rb2V}
    Cnda: {value: -0.005, times: deltaa}
    Cndr: {value: -0.07, times: deltar}
    Cnb3: {value: 0.05, times: beta^3}
propulsion:
  engine:
    type: piston-dpt
    power_unit_kW: 0.7355
    c0: -200.0
    c1: 0.003
    pz_offset_inHg: 5.0
    n_offset_rpm: 1500.0
    c2: 250.0
    c3: -0.06
    rho_ref: 1.225
    d0: 0.05
    d1: 150.0
  coefficients:
    CXp:
      CXdpt: {value: 0.12, times: dpt}
    CZp:
      CZadpt: {value: -0.2, times: alpha*dpt}
    Cmp:
      Cmdpt: {value: -0.03, times: dpt}
envelope:
  airspeed_valid: [30.0, 60.0]
limits:
  deltae_deg: [-25.0, 20.0]
  deltaa_deg: [-20.0, 20.0]
  deltar_deg: [-25.0, 25.0]
  deltaf_deg: [0.0, 30.0]
  n_rpm: [1200.0, 2700.0]
  pz_inHg: [10.0, 30.0]
