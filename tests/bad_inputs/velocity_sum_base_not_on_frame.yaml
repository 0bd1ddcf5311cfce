name: bad
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
  - {name: F2, parent: F1, position: [1, 0, 0], joint: {type: revolute, axis: z, coordinate: theta2, motion: "2*t"}}
points:
  - {name: M, frame: F1, position: [0.5, 0, 0]}
  - {name: Q, frame: F2, position: [1, 0, 0]}
show:
  velocity: [M, Q]
  velocity_sum: [{point: Q, base: M, frame: F2}]
