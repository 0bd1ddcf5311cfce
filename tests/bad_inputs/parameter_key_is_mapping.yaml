parameters:
  {a: 1}: 2
