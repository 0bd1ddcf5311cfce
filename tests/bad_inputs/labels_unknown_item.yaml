name: bad
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}}
points:
  - {name: O, frame: I}
  - {name: P_1, frame: F1, position: [1, 0, 0]}
show:
  velocity: [P_1]
  icr: [F1]
labels:
  velocity.P_1: "v_1"
  velocty.P_1: "v_P"
