name: bad
annotations:
  - {type: dimention, from: [0, 0], to: [1, 0]}
