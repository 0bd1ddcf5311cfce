name: bad
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [1, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
bodies:
  - {frame: F1, shape: link, to: [1, 0, 0], width: 0.1}
show:
  frames: [I, F1]
  points: [P]
  traces: [P]
styles:
  vectors: {r_OP: {dash: [6, 4, 2]}}
