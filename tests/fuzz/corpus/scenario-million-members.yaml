# issue 16: a million members
time: {duration: 1}
ensemble: {members: 1000000}
