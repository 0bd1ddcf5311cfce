parameters:
  a: !foo 1.0
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q1, motion: "a*t"}
