# A force law reading a coordinate that does not exist (a typo for theta1's rate).
frames:
  - name: L1
    joint:
      type: revolute
      coordinate: theta1
      motion: {simulate: 0.3, force: "-20*(theta1 - 0.5) - 5*theta1_dt + gravity(theta1)"}
    inertia: {mass: 1, com: [0.5, 0, 0]}
