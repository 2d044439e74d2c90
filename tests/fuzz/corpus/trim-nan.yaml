# issue 16: a trim file with V = NaN (scipy ValueError in fdc linearize before)
# fdc trim file (format fdc-trim/1): state and inputs in SI units and rad
format: fdc-trim/1
fdc_version: 0.1.0
aircraft:
  name: DHC-2 Beaver
  file: beaver
  sha256: 2afe309ac82f635e8cc080cbd6a75bc196933ffa4770ba0a751248b1ad4b839e
condition:
  kind: wings-level
  description: level flight at 45 m/s, 600 m
  method: root
  speed: 45.0
  speed_type: 'true'
  altitude: 600.0
  heading_deg: 0.0
  flaps_deg: 0.0
  rpm: 1800.0
  pitch_rate_deg_s: 0.0
  roll_rate_deg_s: 0.0
  roll_axis: stability
state:
  V: .nan
  alpha: 0.12589132504904024
  beta: -0.013706116797311414
  p: 0.0
  q: 0.0
  r: 0.0
  psi: 0.0
  theta: 0.12589132504904021
  phi: 0.0
  xe: 0.0
  ye: 0.0
  H: 600.0
inputs:
  deltae: -0.02889917991502994
  deltaa: 0.00929123874970732
  deltar: -0.044144517672170085
  deltaf: 0.0
  n: 1800.0
  pz: 22.67119156504436
derivatives:
  Vdot: 1.998151002683286e-16
  alphadot: 3.5054030941521094e-17
  betadot: -2.807812301269751e-19
  pdot: 2.049627263721384e-18
  qdot: 3.2815120869056554e-17
  rdot: 3.313304274641481e-17
  psidot: 0.0
  thetadot: 0.0
  phidot: 0.0
  xedot: 44.99577326932188
  yedot: -0.6167559450699758
  Hdot: 0.0
residual_norm: 2.0816764847064312e-16
converged: true
warnings: []
