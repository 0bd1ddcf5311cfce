frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q, motion: "sqrt(t-1)"}
