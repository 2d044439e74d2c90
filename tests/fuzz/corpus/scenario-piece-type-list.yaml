# issue 16: an input piece whose type is a list
time: {duration: 1}
inputs:
  deltae:
    - type: []
