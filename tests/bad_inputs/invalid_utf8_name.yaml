frames:
  - name: "Aÿþ"
    joint: {type: revolute, axis: z, coordinate: q1, motion: t}
