# issue 16: a trim altitude outside the atmosphere model
time: {duration: 1}
initial:
  trim: {speed: 45, altitude: -300}
