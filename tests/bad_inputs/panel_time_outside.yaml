frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
time: {start: 0, end: 1}
panels:
  list:
    - {time: 0}
    - {time: 2.5}
