frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
time: {start: 0, end: 1}
panels:
  list:
    - {time: 0, frames: [I]}
    - {time: 1, frames: [Bee]}
