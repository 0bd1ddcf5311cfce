frames:
  - {name: A, joint: {type: revolute}
