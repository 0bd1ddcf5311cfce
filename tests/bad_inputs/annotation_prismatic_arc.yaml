name: bad
frames:
  - {name: S, joint: {type: prismatic, axis: x, coordinate: s, motion: "t"}}
annotations:
  - {type: angle, coordinate: s}
