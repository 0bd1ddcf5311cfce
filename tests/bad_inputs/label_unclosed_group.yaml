name: bad
frames:
  - {name: F1, label: "F_{1", joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
