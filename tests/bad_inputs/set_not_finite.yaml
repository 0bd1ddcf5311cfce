frames:
  - name: A
    joint: {type: revolute, coordinate: theta1, motion: "0.3*t"}
