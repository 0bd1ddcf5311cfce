name: bad
frames:
  - {name: crank, joint: {type: revolute, axis: z, coordinate: q1, motion: "t"}}
points:
  - {name: O, frame: I}
  - {name: A, frame: crank, position: [0.3, 0, 0]}
graphical:
  polygons:
    sliding:
      - {point: A, on: crank}
