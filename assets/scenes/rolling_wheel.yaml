# A wheel rolling without slipping along the ground line: its ICR is the contact point C, the
# centre moves at v = r * omega, and a rim point traces a cycloid.
name: rolling_wheel
title: Rolling wheel, ICR and cycloid
description: Rolling without slipping - the ICR is the contact point; a rim point traces a cycloid
parameters:
  r: 0.5
  w: 1.6
time: {start: 0, end: 5, fps: 30, figure: 2.6}
frames:
  - name: W
    label: "W"
    position: [0, r, 0]
    joint: {type: rolling, radius: r, axis: z, along: x, coordinate: phi, motion: "-w*t"}
points:
  - {name: M, frame: W, label: "M"}
  - {name: R, frame: W, position: [0, -r, 0], label: "R"}
  - {name: T, frame: W, position: [0, r, 0], label: "T"}
bodies:
  - {frame: W, shape: cylinder, radius: r, length: 0.05, color: [0.80, 0.84, 0.90]}
  - {frame: W, shape: link, from: [0, -r, 0], to: [0, r, 0], width: 0.03, position: [0, 0, 0.04], color: grey}
annotations:
  - {type: ground, from: [-0.8, 0], to: [4.8, 0]}
show:
  frames: [I]
  frame_size: 0.25
  points: [M, R, T]
  velocity: [M, R, T]
  icr: [W]
  centrodes: [W]
  traces: [R]
  scale: {velocity: 0.35}
