# A link 1e308 long with a mass: its inertia from the shape overflows (found by the fuzz driver).
name: infinite_body_inertia
parameters:
  a: -1e308
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
bodies:
  - {frame: A, shape: link, to: [a, 0, 0], width: 0.07, mass: 1}
