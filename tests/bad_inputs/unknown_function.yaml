frames:
  - name: A
    joint: {type: revolute, motion: "0.5*sinn(t)"}
