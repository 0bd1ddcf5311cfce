name: first
name: second
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
