parameters:
  t: 1
