# issue 16: 1e7 s at 0.01 s: valid, but far too large to record
time: {duration: 1.0e+7, step: 0.01}
