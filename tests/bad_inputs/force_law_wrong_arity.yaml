# computed_torque takes the coordinate, kp, kd and one reference per simulated coordinate (two).
frames:
  - name: L1
    joint:
      type: revolute
      coordinate: theta1
      motion: {simulate: 0.3, force: "computed_torque(theta1, 40, 12, sin(t))"}
    inertia: {mass: 1, com: [0.5, 0, 0]}
  - name: L2
    parent: L1
    position: [1, 0, 0]
    joint: {type: revolute, coordinate: theta2, motion: {simulate: 0}}
    inertia: {mass: 1, com: [0.5, 0, 0]}
