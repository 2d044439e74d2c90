# issue 16: a 75 degree climb (no trim; numpy warnings before)
time: {duration: 1}
initial:
  trim: {speed: 45, altitude: 300, gamma_deg: 75}
