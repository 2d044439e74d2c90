# issue 16: a table file that is not a table
time: {duration: 1}
inputs:
  deltae:
    - {type: table, file: /etc/passwd}
