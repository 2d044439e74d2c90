# issue 16: a complex key
time: {duration: 1}
? [a, b]
: 1
