# The seed's one-link manipulator: r_OP = a1 cos(theta1) e1 + a1 sin(theta1) e2,
# v_P = (-a1 s1 theta1_dot, a1 c1 theta1_dot). The link is a uniform bar of mass m1 under gravity
# -9.81 e2: turning it at the constant rate w takes the torque tau = m1 g (a1/2) cos(theta1).
name: one_link
title: One-link manipulator
description: Position and velocity of the tip P of a single rotating link
parameters:
  a1: 1.0
  w: 0.8
  m1: 1.0
time: {start: 0, end: 4, fps: 30, figure: 1.0}
frames:
  - name: F1
    label: "F_1"
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "pi/8 + w*t"}
    inertia: {mass: m1, com: [a1/2, 0, 0], tensor: [0, m1*a1^2/12, m1*a1^2/12]}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
bodies:
  - {frame: F1, shape: link, to: [a1, 0, 0], width: 0.09, color: "#4a78c2"}
annotations:
  - {type: pin, at: O}
  - {type: angle, coordinate: theta1, radius: 0.2, reference: false}
show:
  frames: [I, F1]
  points: [O, P]
  velocity: [P]
  acceleration: [P]
  traces: [P]
  scale: {velocity: 0.5, acceleration: 0.5}
