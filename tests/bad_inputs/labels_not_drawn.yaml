name: bad
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [1, 0, 0]}
show:
  velocity: [P]
labels:
  acceleration.P: "a_1"
