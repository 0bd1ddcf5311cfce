frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
time: {start: 0, end: 1}
panels:
  list:
    - {time: 0, arrow: "R_z(q)"}
    - {time: 1}
