frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
panels:
  list:
    - {time: 0, captoin: "B"}
