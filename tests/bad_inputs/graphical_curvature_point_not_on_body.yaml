name: bad
frames:
  - {name: crank, joint: {type: revolute, axis: z, coordinate: q1, motion: "t"}}
  - {name: rod, parent: crank, position: [0.3, 0, 0], joint: {type: revolute, axis: z, coordinate: q2, motion: "-2*t"}}
points:
  - {name: O, frame: I}
  - {name: A, frame: crank, position: [0.3, 0, 0]}
  - {name: B, frame: rod, position: [1, 0, 0]}
graphical:
  curvature: {body: crank, points: [A, B]}
