# issue 16: control characters and XML specials in a check name
time: {duration: 1}
checks:
  - {name: "\e[31mred <&\"> \x01", type: max_abs, signal: theta_deg, limit: 10}
