frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q1, motion: t}
points: [{name: P, frame: A}