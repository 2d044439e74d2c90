# DHC-2 "Beaver" — the nonlinear model of FDC 1.3.3 (M.O. Rauw), from Tjee & Mulder (1988).
#
# fdc aircraft data file, format fdc-aircraft/1 (reference: docs/aircraft-file.md).
# SI units and radians unless a field name says otherwise.
# Every force and moment coefficient is a sum of named terms: `value` times the product
# `times` of model variables (alpha, beta, pb2V, qc_V, rb2V, deltae, deltaa, deltar, deltaf,
# dpt, betadot_b2V). A bare number is a constant term. Note qc_V = q*cbar/V (full chord).
format: fdc-aircraft/1
name: DHC-2 Beaver
description: >-
  De Havilland Canada DHC-2 "Beaver" (PH-VTH), single piston engine, as modelled in FDC 1.3.3.
  Valid for 35-55 m/s true airspeed, attached flow, no stall model.
provenance:
  source: >-
    R.T.H. Tjee, J.A. Mulder, "Stability and Control Derivatives of the De Havilland DHC-2
    'Beaver' Aircraft", TU Delft report LR-556 (1988); numbers as in FDC 1.3.3 aircraft.dat
    (M.O. Rauw, Dutchroll Software).
  licence: >-
    FDC 1.3.3 data, Dutchroll Open Source Software License (aircraft/LICENSE-DOSSL.txt),
    (c) M.O. Rauw.
  notes: >-
    Control limits are assumed, not from LR-556 (take-off power of the R-985 engine is
    36.5 inHg at 2300 rpm). Engine constants from FDC's FMPROP.

geometry:
  chord: 1.5875        # mean aerodynamic chord cbar [m]
  span: 14.63          # b [m]
  wing_area: 23.23     # S [m^2]

mass_properties:       # [kg], [kg m^2]; inertia coefficients are computed from these
  mass: 2288.231
  Ix: 5368.39
  Iy: 6928.93
  Iz: 11158.75
  Jxy: 0.0
  Jxz: 117.64
  Jyz: 0.0

aerodynamics:
  CX:
    CX0: -0.03554
    CXa: {value: 0.002920, times: alpha}
    CXa2: {value: 5.459, times: alpha^2}
    CXa3: {value: -5.162, times: alpha^3}
    CXq: {value: -0.6748, times: qc_V}
    CXdr: {value: 0.03412, times: deltar}
    CXdf: {value: -0.09447, times: deltaf}
    CXadf: {value: 1.106, times: alpha*deltaf}
  CY:
    CY0: -0.002226
    CYb: {value: -0.7678, times: beta}
    CYp: {value: -0.1240, times: pb2V}
    CYr: {value: 0.3666, times: rb2V}
    CYda: {value: -0.02956, times: deltaa}
    CYdr: {value: 0.1158, times: deltar}
    CYadr: {value: 0.5238, times: alpha*deltar}
    CYbdot: {value: -0.1600, times: betadot_b2V}
  CZ:
    CZ0: -0.05504
    CZa: {value: -5.578, times: alpha}
    CZa3: {value: 3.442, times: alpha^3}
    CZq: {value: -2.988, times: qc_V}
    CZde: {value: -0.3980, times: deltae}
    CZb2de: {value: -15.93, times: beta^2*deltae}
    CZdf: {value: -1.377, times: deltaf}
    CZadf: {value: -1.261, times: alpha*deltaf}
  Cl:
    Cl0: 0.0005910
    Clb: {value: -0.06180, times: beta}
    Clp: {value: -0.5045, times: pb2V}
    Clr: {value: 0.1695, times: rb2V}
    Clda: {value: -0.09917, times: deltaa}
    Cldr: {value: 0.006934, times: deltar}
    Clada: {value: -0.08269, times: alpha*deltaa}
  Cm:
    Cm0: 0.09448
    Cma: {value: -0.6028, times: alpha}
    Cma2: {value: -2.140, times: alpha^2}
    Cmq: {value: -15.56, times: qc_V}
    Cmde: {value: -1.921, times: deltae}
    Cmb2: {value: 0.6921, times: beta^2}
    Cmr: {value: -0.3118, times: rb2V}
    Cmdf: {value: 0.4072, times: deltaf}
  Cn:
    Cn0: -0.003117
    Cnb: {value: 0.006719, times: beta}
    Cnp: {value: -0.1585, times: pb2V}
    Cnr: {value: -0.1112, times: rb2V}
    Cnda: {value: -0.003872, times: deltaa}
    Cndr: {value: -0.08265, times: deltar}
    Cnq: {value: 0.1595, times: qc_V}
    Cnb3: {value: 0.1373, times: beta^3}

propulsion:
  engine:
    # P [kW] = power_unit_kW * [c0 + c1 (pz + pz_offset_inHg)(n + n_offset_rpm)
    #                           + (c2 + c3 n)(1 - rho/rho_ref)]
    # dpt    = d0 + d1 * P / (rho V^3 / 2)
    type: piston-dpt
    power_unit_kW: 0.7355   # metric horsepower
    c0: -326.5
    c1: 0.00412
    pz_offset_inHg: 7.4
    n_offset_rpm: 2010.0
    c2: 408.0
    c3: -0.0965
    rho_ref: 1.225
    d0: 0.08696
    d1: 191.18
  coefficients:
    CXp:
      CXdpt: {value: 0.1161, times: dpt}
      CXadpt2: {value: 0.1453, times: alpha*dpt^2}
    CZp:
      CZdpt: {value: -0.1563, times: dpt}
    Clp:
      Cla2dpt: {value: -0.01406, times: alpha^2*dpt}
    Cmp:
      Cmdpt: {value: -0.07895, times: dpt}
    Cnp:
      Cndpt3: {value: -0.003026, times: dpt^3}

envelope:
  airspeed_valid: [35.0, 55.0]     # [m/s] TAS band of the model (FDC); warn outside
  airspeed_guard: [15.0, 90.0]     # [m/s] simulations stop outside
  alpha_guard_deg: [-15.0, 30.0]   # simulations stop outside
  altitude_max: 11000.0            # [m] troposphere model

inputs:                            # the input vector: control surfaces, then the engine's
  deltae: {units: rad, description: elevator deflection (positive trailing edge down)}
  deltaa: {units: rad, description: aileron deflection (positive gives a negative rolling moment)}
  deltar: {units: rad, description: rudder deflection (positive gives a negative yawing moment)}
  deltaf: {units: rad, description: flap deflection}
  n: {units: rpm, description: engine speed}           # the piston-dpt engine's inputs
  pz: {units: inHg, description: manifold pressure}

limits:                            # assumed, not from LR-556
  deltae_deg: [-25.0, 20.0]
  deltaa_deg: [-20.0, 20.0]
  deltar_deg: [-25.0, 25.0]
  deltaf_deg: [0.0, 40.0]
  n_rpm: [1500.0, 2300.0]
  pz_inHg: [10.0, 36.5]

nominal:                           # the operating point of trims and explicit initial states
  airspeed: 45.0                   # true airspeed [m/s], mid-band of the valid 35-55 m/s
  inputs: {n: 1800.0, pz: 20.0}    # by input name: n [rpm], pz [inch Hg]; others 0
