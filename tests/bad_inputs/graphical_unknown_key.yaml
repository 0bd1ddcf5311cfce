name: bad
frames:
  - {name: crank, joint: {type: revolute, axis: z, coordinate: q1, motion: "t"}}
points:
  - {name: A, frame: crank, position: [0.3, 0, 0]}
graphical:
  polygon:
    links: []
