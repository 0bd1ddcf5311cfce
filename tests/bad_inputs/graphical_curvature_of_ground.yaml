name: bad
frames:
  - {name: crank, joint: {type: revolute, axis: z, coordinate: q1, motion: "t"}}
  - {name: base, position: [1, 0, 0]}
points:
  - {name: A, frame: crank, position: [0.3, 0, 0]}
graphical:
  curvature: {body: base, points: [A]}
