frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q1, motion: "t"}
---
frames:
  - name: B
