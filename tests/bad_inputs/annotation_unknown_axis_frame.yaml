name: bad
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
annotations:
  - {type: angle, from: I.x, to: F2.x}
