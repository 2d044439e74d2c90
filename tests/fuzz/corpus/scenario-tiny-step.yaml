# issue 16: a step that made record_every spin forever
time: {duration: 10, step: 1.0e-300}
