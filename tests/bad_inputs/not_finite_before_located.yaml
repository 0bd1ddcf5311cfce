frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q, motion: "sqrt(t - 0.5)"}
points:
  - {name: P, frame: A, position: [1, 0, 0]}
  - {name: Q, frame: A, position: [2, 0, 0]}
show:
  velocity_sum: [{point: Q, base: P, frame: A}]
