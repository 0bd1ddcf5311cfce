frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
panels:
  title: "Panels"
