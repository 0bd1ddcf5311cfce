# A step in the desired position at t = 1 s: from (0, 0, 1) to (1, 0, 1.5). The position loop
# (natural frequency 2 rad/s, critically damped) asks for a tilted thrust; the attitude loop
# (12 rad/s) tilts the body by unequal rotor thrusts, and the quadrotor settles at the new
# point within about 3 s. Thrust arrows f_1 ... f_4 show the rotors at work.
name: quadrotor_step
title: "Quadrotor: a step in position"
description: "Newton-Euler quadrotor answering a 1 m step in x and 0.5 m in z"
parameters:
  arm: 0.3
  spin: 30
time: {start: 0, end: 6, fps: 30, figure: 1.6}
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
    start: {position: [0, 0, 1]}
    control:
      position: ["0.5 + 0.5*sign(t - 1)", "0", "1.25 + 0.25*sign(t - 1)"]
      yaw: "0"
      frequency: {position: 2, attitude: 12}
      damping: 1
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
camera: {projection: perspective, eye: [2.0, -2.6, 2.3], target: [0.5, 0, 1.0], fov: 35}
