frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
panels:
  list:
    - {frames: [B]}
