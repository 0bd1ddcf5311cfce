# The seed's two-link planar manipulator: joint angles theta1(t), theta2(t), link lengths a1, a2.
# P is fixed to both links (the elbow), Q to link 2 (the tip). The figure shows
# v_Q = v_P + omega_F0F2 x r_PQ as a vector sum at Q. The links are uniform bars (masses m1, m2,
# centres of mass at their middles, I = m a^2 / 12 about them) under gravity -9.81 e2, so
# `kinviz eval two_link --json` prints the joint torques the motion needs (docs/dynamics.md).
name: two_link
title: Two-link planar manipulator
description: Tip velocity two ways - direct differentiation and v_Q = v_P + omega x r_PQ
parameters:
  a1: 1.0
  a2: 0.75
  m1: 2.0
  m2: 1.5
time: {start: 0, end: 4.5, fps: 30, figure: 0.25}
frames:
  - name: F1
    label: "F_1"
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "pi/6 + 0.45*sin(0.9*t)"}
    inertia: {mass: m1, com: [a1/2, 0, 0], tensor: [0, m1*a1^2/12, m1*a1^2/12]}
  - name: F2
    label: "F_2"
    parent: F1
    position: [a1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "pi/3 + 0.6*sin(1.4*t)"}
    inertia: {mass: m2, com: [a2/2, 0, 0], tensor: [0, m2*a2^2/12, m2*a2^2/12]}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0]}
  - {name: Q, frame: F2, position: [a2, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
  - {from: P, to: Q, label: "r_PQ"}
bodies:
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.09, color: "#4a78c2"}
  - {frame: F2, shape: link, to: [a2, 0, 0], width: 0.07, color: "#8796aa"}
annotations:
  - {type: pin, at: O}
  - {type: angle, coordinate: theta1, radius: 0.22, reference: false}
  - {type: angle, coordinate: theta2, radius: 0.25}
show:
  frames: [I]
  frame_size: 0.3
  points: [O, P, Q]
  velocity: [P, Q]
  velocity_sum: [{point: Q, base: P, frame: F2}]
  traces: [Q]
  scale: {velocity: 0.7}
