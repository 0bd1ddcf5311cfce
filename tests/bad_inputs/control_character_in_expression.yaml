frames:
  - name: A
    joint: {type: revolute, motion: "sin(t)\x01"}
