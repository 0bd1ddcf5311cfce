name: bad
frames:
  - {name: arm, joint: {type: revolute, axis: z, coordinate: q1, motion: "t"}}
  - {name: forearm, parent: arm, position: [1, 0, 0], joint: {type: revolute, axis: y, coordinate: q2, motion: "t"}}
points:
  - {name: O, frame: I}
  - {name: P, frame: forearm, position: [1, 0, 0]}
graphical:
  instant_centres: [I, arm, forearm]
