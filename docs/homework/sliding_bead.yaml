# Homework 2: a bead P slides along a rod that turns about the z axis of I. Frame A turns with
# the rod (phi), frame S slides along A's x axis (s); the bead is S's origin. Relative to A the
# bead moves along the rod (v_rel, a_rel); the rod's turning adds omega x r, the centripetal
# omega x (omega x r) and the Coriolis term 2 omega x v_rel.
name: sliding_bead
title: A bead sliding on a spinning rod
description: a_P = alpha x r + omega x (omega x r) + 2 omega x v_rel + a_rel
parameters:
  w: 1.2
time: {start: 0, end: 3, fps: 30, figure: 1}
frames:
  - name: A
    label: "A"
    joint: {type: revolute, axis: z, coordinate: phi, motion: "w*t"}
  - name: S
    label: "S"
    parent: A
    joint: {type: prismatic, axis: x, coordinate: s, motion: "0.2 + 0.3*t"}
points:
  - {name: O, frame: I}
  - {name: P, frame: S, label: "P"}
bodies:
  - {frame: A, shape: link, from: [-0.1, 0, 0], to: [1.4, 0, 0], width: 0.04, color: grey}
  - {frame: S, shape: box, size: [0.12, 0.1, 0.06], color: [0.55, 0.70, 0.92, 1]}
annotations:
  - {type: pin, at: O}
show:
  frames: [I, A]
  frame_size: 0.3
  points: [P]
  velocity: [P]
  acceleration: [P]
  traces: [P]
  scale: {velocity: 0.5, acceleration: 0.3}
