frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q1, coordinate: q2, motion: "t"}
