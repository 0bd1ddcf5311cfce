parameters:
  a: .nan
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q1, motion: a*t}
