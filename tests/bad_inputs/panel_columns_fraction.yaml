frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
panels:
  columns: 1.5
  list:
    - {time: 0}
