# issue 16: a billion seconds
time: {duration: 1.0e+9}
