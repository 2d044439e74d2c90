# The F-16 in a steady coordinated turn at 60 deg of bank (a 2 g turn) at 502 ft/s and
# 10 000 ft: the trim gives the turn rate g tan(60 deg) / V (about 6.4 deg/s), the rudder
# that keeps the lateral specific force Ay at zero (the ball centred) and the throttle for
# the drag of 2 g. Flown for 60 s the aircraft turns through about 380 deg at constant
# airspeed, altitude and bank.
description: F-16 coordinated turn, 60 deg bank (2 g), 153 m/s at 10 000 ft, for 60 s
aircraft: f16
initial:
  trim: {speed: 153.0, altitude: 3048, bank_deg: 60}
time: {duration: 60, step: 0.01, output_interval: 0.05}
checks:
  - {name: bank holds, type: bounds, signal: phi_deg, min: 59.9, max: 60.1}
  - {name: airspeed holds, type: bounds, signal: V, min: 152.9, max: 153.1}
  - {name: altitude holds, type: bounds, signal: H, min: 3047, max: 3049}
  - {name: the ball stays centred, type: max_abs, signal: Ay, limit: 1.0e-9}
  - {name: runs to the end, type: stop_reason, expected: completed}
