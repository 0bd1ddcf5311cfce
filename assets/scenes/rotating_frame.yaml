# The seed's worked example: frame B rotates about z through phi(t); the point P at
# B_r_OP = (0, -l, 0) has B_v_P = (l phi_dot, 0, 0), by rotating the inertial derivative and by
# differentiating in the moving frame.
name: rotating_frame
title: Point in a rotating frame
description: B_v_P = d(B_r_OP)/dt + B_omega_IB x B_r_OP = (l phi_dot, 0, 0)
parameters:
  l: 1.0
  w: 0.6
time: {start: 0, end: 6, fps: 30, figure: 0.9}
frames:
  - name: B
    label: "B"
    joint: {type: revolute, axis: z, coordinate: phi, motion: "w*t"}
points:
  - {name: O, frame: I}
  - {name: P, frame: B, position: [0, -l, 0]}
vectors:
  - {from: O, to: P, label: "_B r_OP", in: B}
bodies:
  - {frame: B, shape: cylinder, radius: 1.1, length: 0.02, position: [0, 0, -0.05], color: [0.85, 0.88, 0.93]}
  - {frame: B, shape: link, to: [0, -l, 0], width: 0.05, color: grey}
show:
  frames: [I, B]
  frame_size: 0.45
  points: [O, P]
  velocity: [P]
  angular_velocity: [B]
  traces: [P]
  scale: {velocity: 0.8}
