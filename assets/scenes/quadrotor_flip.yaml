# A flip: during [1, 1.5] s the desired attitude turns once about x_B (a quintic profile in
# the angle, its rate and acceleration fed forward), the collective thrust held at 70 % of the
# weight or more; the attitude is integrated as a unit quaternion, so the upside-down pose
# is no singularity (the z-y-x angles shown jump at roll = 180 deg, the pose does not). Then
# the position loop brings the quadrotor back to (0, 0, 1.5).
name: quadrotor_flip
title: "Quadrotor flip"
description: "A full roll of the Newton-Euler quadrotor: attitude tracking through 360 degrees"
parameters:
  arm: 0.3
  spin: 30
time: {start: 0, end: 5, fps: 30, figure: 1.3}
simulation: {step: 0.001}
frames:
  - name: body
    label: "B"
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
  - {name: rotor1, label: "R_1", parent: body, position: [arm, 0, 0.05], joint: {type: revolute, axis: z, motion: "spin*t"}}
  - {name: rotor2, label: "R_2", parent: body, position: [0, arm, 0.05], joint: {type: revolute, axis: z, motion: "-spin*t"}}
  - {name: rotor3, label: "R_3", parent: body, position: [-arm, 0, 0.05], joint: {type: revolute, axis: z, motion: "spin*t"}}
  - {name: rotor4, label: "R_4", parent: body, position: [0, -arm, 0.05], joint: {type: revolute, axis: z, motion: "-spin*t"}}
quadrotors:
  - frame: body
    mass: 0.5
    inertia: [2.3e-3, 2.3e-3, 4.0e-3]
    arm: arm
    drag: 0.02
    start: {position: [0, 0, 1.5]}
    control:
      position: ["0", "0", "1.5"]
      yaw: "0"
      frequency: {position: 2, attitude: 14}
      flip: {start: 1, duration: 0.5, thrust: 0.7}
points:
  - {name: C, frame: body, label: "C"}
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
  points: [C]
  velocity: [C]
  traces: [C]
  grid: true
  planar: false
  scale: {velocity: 0.35}
camera: {projection: perspective, eye: [2.0, -2.8, 2.2], target: [0, 0, 1.0], fov: 35}
