name: bad
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
bodies:
  - {frame: F1, shape: link, from: [0, 0, 0], to: [1, 0, 0], width: 0.1}
styles:
  ghost: {label: theta}
