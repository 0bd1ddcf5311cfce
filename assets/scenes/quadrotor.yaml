# A quadrotor flying a figure-eight: a free-flying body (free joint: position x, y, z and
# z-y-x attitude) with four rotors spinning relative to it. Body versus inertial velocities,
# and composition of angular velocities: I_omega_I,rotor = I_omega_IB + I_omega_B,rotor.
name: quadrotor
title: Quadrotor on a figure-eight
description: Free-flying body; rotor angular velocity = body's + rotor's relative
parameters:
  A: 1.5
  w: 0.7
  h: 1.0
  arm: 0.3
  spin: 30
time: {start: 0, end: 8.976, fps: 30, figure: 1.3}
frames:
  - name: body
    label: "B"
    joint:
      type: free
      sequence: zyx
      coordinates: [x, y, z, yaw, pitch, roll]
      motion:
        - "A*sin(w*t)"
        - "A/2*sin(2*w*t)"
        - "h + 0.15*sin(w*t)"
        - "0.4*sin(w*t)"
        - "-0.25*sin(w*t)"
        - "0.25*sin(2*w*t)"
  - {name: rotor1, label: "R_1", parent: body, position: [arm, 0, 0.05], joint: {type: revolute, axis: z, motion: "spin*t"}}
  - {name: rotor2, label: "R_2", parent: body, position: [0, arm, 0.05], joint: {type: revolute, axis: z, motion: "-spin*t"}}
  - {name: rotor3, label: "R_3", parent: body, position: [-arm, 0, 0.05], joint: {type: revolute, axis: z, motion: "spin*t"}}
  - {name: rotor4, label: "R_4", parent: body, position: [0, -arm, 0.05], joint: {type: revolute, axis: z, motion: "-spin*t"}}
points:
  - {name: G, frame: body, label: "G"}
  - {name: T1, frame: rotor1, position: [0.12, 0, 0], label: "T"}
bodies:
  - {frame: body, shape: box, size: [0.16, 0.16, 0.06], color: [0.3, 0.32, 0.36, 1]}
  - {frame: body, shape: link, from: [-0.3, 0, 0], to: [0.3, 0, 0], width: 0.03, color: [0.3, 0.32, 0.36, 1]}
  - {frame: body, shape: link, from: [0, -0.3, 0], to: [0, 0.3, 0], width: 0.03, color: [0.3, 0.32, 0.36, 1]}
  - {frame: rotor1, shape: box, size: [0.26, 0.03, 0.01], color: [0.85, 0.3, 0.25, 1]}
  - {frame: rotor2, shape: box, size: [0.26, 0.03, 0.01], color: [0.25, 0.5, 0.85, 1]}
  - {frame: rotor3, shape: box, size: [0.26, 0.03, 0.01], color: [0.85, 0.3, 0.25, 1]}
  - {frame: rotor4, shape: box, size: [0.26, 0.03, 0.01], color: [0.25, 0.5, 0.85, 1]}
show:
  frames: [I, body]
  frame_size: 0.3
  points: [G]
  velocity: [G]
  angular_velocity: [body]
  traces: [G]
  grid: true
  planar: false
  scale: {velocity: 0.35, angular_velocity: 0.5}
camera: {projection: perspective, azimuth: -60, elevation: 30, focus: body}
